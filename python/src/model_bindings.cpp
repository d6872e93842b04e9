// selfmodel._core.SelfModel and Dataset: self-model files, batched predict (GIL released, the
// result written straight into a fresh numpy array), fits with selfmodel-train-model's config,
// and the .npz datasets as numpy views of the C++ matrices (an (S × N) column-major matrix is
// an (N, S) C-order array, so no copy is made).
#include <cstring>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/train_model.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/fit_threads.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel::python {
namespace {

// A self-model plus the scratch space of its predict calls (one call at a time).
class PyModel {
 public:
  explicit PyModel(SelfModel m) : model_(std::make_shared<const SelfModel>(std::move(m))) {}
  const SelfModel& model() const { return *model_; }
  const std::shared_ptr<const SelfModel>& shared() const { return model_; }

  py::array predict(const py::handle& states_in, const py::handle& actions_in,
                    const std::string& mode, int member, std::optional<std::uint64_t> seed) {
    const SelfModel& m = *model_;
    const bool one = py::isinstance<py::array>(states_in) &&
                     py::reinterpret_borrow<py::array>(states_in).ndim() == 1;
    const auto states = as_matrix(states_in, "states", -1, m.state_dim(), true, true);
    const auto actions = as_matrix(actions_in, "actions", states.shape(0), m.action_dim(), true, true);
    const PredictMode pm = mode == "mean"     ? PredictMode::kMean
                           : mode == "member" ? PredictMode::kMember
                           : mode == "random" ? PredictMode::kRandomMember
                                              : throw py::value_error(
                                                    "predict: mode must be 'mean', 'member' or "
                                                    "'random', found '" + mode + "'");
    if (pm == PredictMode::kMember && (member < 0 || member >= m.ensemble_size()))
      throw py::value_error("predict: member must be in [0, " + std::to_string(m.ensemble_size()) +
                            "), found " + std::to_string(member));
    if (pm == PredictMode::kRandomMember && !seed)
      throw py::value_error("predict: mode='random' needs a seed");
    py::array_t<double, py::array::c_style> out({states.shape(0), states.shape(1)});
    Eigen::Map<Eigen::MatrixXd> next = columns_of(out);
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      if (states.shape(0) > prepared_) {
        m.prepare(ws_, states.shape(0));
        prepared_ = states.shape(0);
      }
      Rng rng(seed.value_or(0));
      m.predict(columns_of(states), columns_of(actions), next, ws_, pm, member, &rng);
    }
    if (one) return out.reshape({states.shape(1)});
    return std::move(out);
  }

 private:
  std::shared_ptr<const SelfModel> model_;
  PredictWorkspace ws_;
  py::ssize_t prepared_ = 0;
  std::mutex mutex_;
};

using DatasetPtr = std::shared_ptr<Dataset>;

// An (S × N) matrix of the dataset as an (N, S) array viewing it.
py::array matrix_view(const DatasetPtr& d, const Eigen::MatrixXd& m) {
  return view(m.data(), {m.cols(), m.rows()}, owner_of(d));
}

Eigen::MatrixXd matrix_from(const py::handle& a, const std::string& what, py::ssize_t rows,
                            py::ssize_t cols) {
  const auto arr = as_matrix(a, what, rows, cols, false);
  return columns_of(arr);
}

DatasetPtr dataset_from_arrays(const py::handle& states, const py::handle& actions,
                               const py::handle& next_states,
                               const std::vector<std::int64_t>& episode_begin,
                               const std::vector<std::uint8_t>& terminated,
                               const std::string& robot, const std::string& layout_signature,
                               const std::vector<std::string>& state_names,
                               const std::vector<std::string>& action_names, double control_dt,
                               std::uint64_t seed) {
  auto d = std::make_shared<Dataset>();
  const auto s = as_matrix(states, "states", -1, static_cast<py::ssize_t>(state_names.size()), false);
  d->states = columns_of(s);
  d->actions = matrix_from(actions, "actions", s.shape(0), static_cast<py::ssize_t>(action_names.size()));
  d->next_states = matrix_from(next_states, "next_states", s.shape(0), s.shape(1));
  d->episode_begin = episode_begin;
  d->terminated = terminated;
  d->robot = robot;
  d->layout_signature = layout_signature;
  d->state_names = state_names;
  d->action_names = action_names;
  d->control_dt = control_dt;
  d->seed = seed;
  d->validate("Dataset");
  return d;
}

void refuse_overwrite(const std::string& path, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path))
    throw IoError("'" + path + "' exists; pass overwrite=True to replace it");
}

// selfmodel-train-model's fit in memory: the same config (seed, model, metrics), split, fit
// and hold-out metrics; the model's info holds the fit summary as the app's file does. The
// members train on `threads` threads (set_fit_threads: the same model for any value); the
// process setting is restored afterwards.
std::pair<std::unique_ptr<PyModel>, std::string> fit(const DatasetPtr& data,
                                                     const std::string& config_json, int threads) {
  const auto cfg = options_from_json<TrainModelConfig>(config_json, "fit options");
  std::unique_ptr<PyModel> result;
  nlohmann::json report;
  {
    py::gil_scoped_release release;
    struct RestoreThreads {
      int before = fit_threads();
      ~RestoreThreads() { set_fit_threads(before); }
    } restore;
    set_fit_threads(threads);
    const DatasetSplit split = split_for_fit(*data, cfg.model, cfg.seed);
    FitSummary summary;
    SelfModel model = fit_self_model(split, cfg.model, cfg.seed, {}, &summary);
    summary.transitions = split.train.num_transitions() + split.holdout.num_transitions();
    const ModelMetrics holdout = evaluate_self_model(model, split.train, split.holdout, cfg.metrics);
    report = {{"robot", data->robot}, {"seed", cfg.seed}, {"fit", summary.to_json()},
              {"holdout", holdout.to_json()}, {"config", to_json(cfg)}};
    model.info()["fit"] = summary.to_json();
    model.info()["provenance"] = {{"config", to_yaml(cfg)}, {"source", "selfmodel.fit (Python)"}};
    result = std::make_unique<PyModel>(std::move(model));
  }
  return {std::move(result), report.dump()};
}

}  // namespace

std::shared_ptr<const SelfModel> model_of(const py::handle& model) {
  if (!py::isinstance<PyModel>(model))
    throw py::type_error("model: expected a selfmodel.SelfModel, found " +
                         std::string(py::str(py::type::of(model).attr("__name__"))));
  return model.cast<const PyModel&>().shared();
}

std::shared_ptr<const Dataset> dataset_of(const py::handle& data) {
  if (!py::isinstance<Dataset>(data))
    throw py::type_error("data: expected a selfmodel.Dataset, found " +
                         std::string(py::str(py::type::of(data).attr("__name__"))));
  return data.cast<DatasetPtr>();
}

void bind_model(py::module_& m) {
  py::class_<PyModel>(m, "SelfModel", "An ensemble self-model (a .smself file)")
      .def_static("load", [](const std::string& path) { return std::make_unique<PyModel>(load_self_model(path)); },
                  py::arg("path"))
      .def_static("from_bytes", [](const py::bytes& b) {
        return std::make_unique<PyModel>(SelfModel::deserialize(std::string(b), "<bytes>"));
      })
      .def("to_bytes", [](const PyModel& p) { return py::bytes(p.model().serialize()); })
      .def("save", [](const PyModel& p, const std::string& path, bool overwrite) {
        refuse_overwrite(path, overwrite);
        save_self_model(path, p.model());
      }, py::arg("path"), py::arg("overwrite") = false)
      .def("predict", &PyModel::predict, py::arg("states"), py::arg("actions"),
           py::arg("mode") = "mean", py::arg("member") = 0, py::arg("seed") = py::none(),
           "states (B, S), actions (B, A) -> next states (B, S) float64")
      .def_property_readonly("state_dim", [](const PyModel& p) { return p.model().state_dim(); })
      .def_property_readonly("action_dim", [](const PyModel& p) { return p.model().action_dim(); })
      .def_property_readonly("ensemble_size", [](const PyModel& p) { return p.model().ensemble_size(); })
      .def_property_readonly("robot", [](const PyModel& p) { return p.model().robot(); })
      .def_property_readonly("layout_signature", [](const PyModel& p) { return p.model().layout_signature(); })
      .def_property_readonly("state_names", [](const PyModel& p) { return p.model().state_names(); })
      .def_property_readonly("action_names", [](const PyModel& p) { return p.model().action_names(); })
      .def_property_readonly("control_dt", [](const PyModel& p) { return p.model().control_dt(); })
      .def_property_readonly("info_json", [](const PyModel& p) { return p.model().info().dump(); });

  py::class_<Dataset, DatasetPtr>(m, "Dataset", "Random-motion transitions (a .npz file)")
      .def(py::init(&dataset_from_arrays), py::arg("states"), py::arg("actions"),
           py::arg("next_states"), py::arg("episode_begin"), py::arg("terminated"),
           py::arg("robot"), py::arg("layout_signature"), py::arg("state_names"),
           py::arg("action_names"), py::arg("control_dt"), py::arg("seed") = 0)
      .def_static("load", [](const std::string& path) { return std::make_shared<Dataset>(load_dataset(path)); })
      .def("save", [](const DatasetPtr& d, const std::string& path, bool overwrite) {
        refuse_overwrite(path, overwrite);
        save_dataset(path, *d);
      }, py::arg("path"), py::arg("overwrite") = false)
      .def("first_transitions", [](const DatasetPtr& d, std::int64_t n) {
        return std::make_shared<Dataset>(d->first_transitions(n));
      })
      .def_property_readonly("states", [](const DatasetPtr& d) { return matrix_view(d, d->states); })
      .def_property_readonly("actions", [](const DatasetPtr& d) { return matrix_view(d, d->actions); })
      .def_property_readonly("next_states", [](const DatasetPtr& d) { return matrix_view(d, d->next_states); })
      .def_property_readonly("episode_begin", [](const DatasetPtr& d) {
        return view(d->episode_begin.data(), {static_cast<py::ssize_t>(d->episode_begin.size())}, owner_of(d));
      })
      .def_property_readonly("terminated", [](const DatasetPtr& d) {
        return py::array(py::dtype("bool"), {static_cast<py::ssize_t>(d->terminated.size())},
                         d->terminated.data(), owner_of(d));
      })
      .def_readonly("robot", &Dataset::robot)
      .def_readonly("layout_signature", &Dataset::layout_signature)
      .def_readonly("state_names", &Dataset::state_names)
      .def_readonly("action_names", &Dataset::action_names)
      .def_readonly("control_dt", &Dataset::control_dt)
      .def_readonly("seed", &Dataset::seed)
      .def_property_readonly("num_transitions", &Dataset::num_transitions)
      .def_property_readonly("num_episodes", &Dataset::num_episodes);

  m.def("fit_json", &fit, py::arg("data"), py::arg("config_json"), py::arg("threads") = 1);
  m.def("evaluate_json", [](const py::handle& model, const py::handle& train, const py::handle& eval,
                            const std::string& metrics_json) {
    const auto opts = options_from_json<MetricsOptions>(metrics_json, "metrics");
    const std::shared_ptr<const SelfModel> sm = model_of(model);
    const std::shared_ptr<const Dataset> tr = dataset_of(train), ev = dataset_of(eval);
    std::string out;
    {
      py::gil_scoped_release release;
      out = evaluate_self_model(*sm, *tr, *ev, opts).to_json().dump();
    }
    return out;
  }, py::arg("model"), py::arg("train"), py::arg("eval"), py::arg("metrics_json"));
  m.def("collect_json", [](const std::string& robot, const std::string& options_json, std::uint64_t seed) {
    const auto opts = options_from_json<CollectOptions>(options_json, "collect options");
    auto model = load_robot(robot);
    py::gil_scoped_release release;
    return std::make_shared<Dataset>(collect_random_motion(model, opts, seed));
  }, py::arg("robot"), py::arg("options_json"), py::arg("seed"));
}

}  // namespace selfmodel::python
