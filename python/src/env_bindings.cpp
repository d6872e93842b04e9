// selfmodel._core.VecEnv: a BulletVecEnv or ModelVecEnv behind numpy arrays. Actions are read
// in place (a C-contiguous float64 (N, A) array is the (A × N) column-major batch the C++ env
// takes); every step's outputs are numpy views of a VecStep the env wrote, recycled once Python
// holds no array of it. The GIL is released while the C++ env steps.
#include <cstdint>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel::python {
namespace {

// One step's outputs plus the done mask; numpy views keep it alive.
struct StepBuffers {
  VecStep step;
  std::vector<std::uint8_t> done;
};

// Views of a StepBuffers that Python no longer references are reused; beyond this many held
// at once, new ones are not pooled (a caller keeping every step's arrays must not pin memory).
constexpr std::size_t kMaxPooled = 4;

class PyVecEnv {
 public:
  PyVecEnv(std::unique_ptr<VecEnv> env, std::shared_ptr<const Task> task,
           const RobotModel& robot, std::string kind, std::uint64_t seed)
      : env_(std::move(env)), task_(std::move(task)), robot_(robot.name()),
        action_names_(robot.motor_names()), kind_(std::move(kind)), seed_(seed) {}

  int num_envs() const { return env_->num_envs(); }
  int obs_dim() const { return env_->obs_dim(); }
  int action_dim() const { return env_->action_dim(); }

  // seed None: the make() seed for the first reset, then seed + 1, + 2, ... (reproducible).
  py::array reset(std::optional<std::uint64_t> seed) {
    check_open();
    const std::uint64_t s = seed ? *seed : (was_reset_ ? seed_ + 1 : seed_);
    py::array_t<double, py::array::c_style> obs({py::ssize_t{num_envs()}, py::ssize_t{obs_dim()}});
    Eigen::Map<Eigen::MatrixXd> cols = columns_of(obs);
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      env_->reset(s, cols);
    }
    seed_ = s;
    was_reset_ = true;
    return std::move(obs);
  }

  py::tuple step(const py::handle& actions_in) {
    check_open();
    if (!was_reset_) throw py::value_error("step: call reset() before the first step()");
    const auto actions = as_matrix(actions_in, "actions", num_envs(), action_dim(), true);
    std::shared_ptr<StepBuffers> buf = free_buffers();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      env_->step(columns_of(actions), buf->step);
    }
    const VecStep& s = buf->step;
    const auto n = static_cast<std::size_t>(num_envs());
    buf->done.resize(n);
    for (std::size_t i = 0; i < n; ++i) buf->done[i] = s.terminated[i] | s.truncated[i];
    const py::capsule owner = owner_of(buf);
    const py::ssize_t N = num_envs(), D = obs_dim();
    auto flags = [&](const std::vector<std::uint8_t>& v) {
      return py::array(py::dtype("bool"), {N}, v.data(), owner);
    };
    py::array done = flags(buf->done);
    py::dict episode;
    episode["r"] = view(s.episode_return.data(), {N}, owner);
    episode["l"] = view(s.episode_length.data(), {N}, owner);
    py::dict info;
    info["final_obs"] = view(s.final_obs.data(), {N, D}, owner);
    info["_final_obs"] = done;
    info["episode"] = episode;
    info["_episode"] = done;
    info["numerical_failure"] = flags(s.numerical_failure);
    return py::make_tuple(view(s.obs.data(), {N, D}, owner), view(s.reward.data(), {N}, owner),
                          flags(s.terminated), flags(s.truncated), info);
  }

  void close() { closed_ = true; }
  bool closed() const { return closed_; }
  const StateLayout& layout() const { return env_->layout(); }
  double control_dt() const { return env_->control_dt(); }
  const std::string& robot() const { return robot_; }
  const std::vector<std::string>& action_names() const { return action_names_; }
  const std::string& kind() const { return kind_; }
  const Task& task() const { return *task_; }
  std::int64_t total_steps() const {
    if (auto* b = dynamic_cast<const BulletVecEnv*>(env_.get())) return b->total_steps();
    return static_cast<const ModelVecEnv&>(*env_).total_steps();
  }

 private:
  void check_open() const {
    if (closed_) throw py::value_error("the " + kind_ + " env of '" + robot_ + "' is closed");
  }
  std::shared_ptr<StepBuffers> free_buffers() {
    for (auto& b : pool_)
      if (b.use_count() == 1) return b;  // no numpy array of it is alive (counts change under the GIL)
    auto b = std::make_shared<StepBuffers>();
    if (pool_.size() < kMaxPooled) pool_.push_back(b);
    return b;
  }

  std::unique_ptr<VecEnv> env_;
  std::shared_ptr<const Task> task_;
  std::string robot_;
  std::vector<std::string> action_names_;
  std::string kind_;
  std::uint64_t seed_;
  bool was_reset_ = false, closed_ = false;
  std::vector<std::shared_ptr<StepBuffers>> pool_;
  std::mutex mutex_;  // one C++ step at a time, whichever Python thread calls
};

TaskOptions task_options(const std::string& task, const std::string& task_json) {
  TaskOptions t;
  t.name = enum_from_string<TaskName>(task);
  if (!task_json.empty()) {
    const Config cfg = Config::from_string(task_json, "task_options");
    switch (t.name) {
      case TaskName::kWalk: load_options(cfg, "", t.walk); break;
      case TaskName::kJump: load_options(cfg, "", t.jump); break;
      case TaskName::kPybullet: load_options(cfg, "", t.pybullet); break;
    }
  }
  return t;
}

std::unique_ptr<PyVecEnv> make_bullet(const std::string& robot_name, const std::string& env_json,
                                      const std::string& task, const std::string& task_json,
                                      std::uint64_t seed) {
  auto robot = load_robot(robot_name);
  const auto opts = options_from_json<BulletEnvOptions>(env_json, "env options");
  opts.validate();
  const StateLayout layout(*robot, opts.state);
  auto task_obj = make_task(*robot, layout, opts.physics.control_dt, task_options(task, task_json));
  auto env = std::make_unique<BulletVecEnv>(robot, opts, task_obj);
  return std::make_unique<PyVecEnv>(std::move(env), task_obj, *robot, "bullet", seed);
}

// The state options whose layout of `robot` has the model's signature (the model file stores
// the signature, not the options).
StateLayout layout_of_model(const RobotModel& robot, const SelfModel& model) {
  for (StateKind kind : {StateKind::kSelfModel, StateKind::kPybullet})
    for (bool z : {false, true})
      for (bool feet : {false, true}) {
        StateOptions o;
        o.kind = kind;
        o.torso_height = z;
        o.foot_contacts = feet;
        StateLayout layout(robot, o);
        if (layout.signature() == model.layout_signature()) return layout;
      }
  throw ConfigError("make_imagined: the model's state layout '" + model.layout_signature() +
                    "' is no state layout of robot '" + robot.name() +
                    "' (pass robot= the robot the model was trained on)");
}

}  // namespace

// Defined in model_bindings.cpp: the C++ objects behind selfmodel.SelfModel and Dataset.
std::shared_ptr<const SelfModel> model_of(const py::handle& model);
std::shared_ptr<const Dataset> dataset_of(const py::handle& data);

namespace {

std::unique_ptr<PyVecEnv> make_model_env(const py::handle& model_obj, const py::handle& data_obj,
                                         const std::string& robot_name, const std::string& task,
                                         const std::string& task_json, const std::string& env_json,
                                         std::int64_t transitions, std::uint64_t seed) {
  auto model = model_of(model_obj);
  auto data = dataset_of(data_obj);
  auto robot = load_robot(robot_name.empty() ? model->robot() : robot_name);
  const StateLayout layout = layout_of_model(*robot, *model);
  auto task_obj = make_task(*robot, layout, model->control_dt(), task_options(task, task_json));
  const auto opts = options_from_json<ModelEnvOptions>(env_json, "model_env options");
  if (transitions < 0) {
    const nlohmann::json& info = model->info();
    transitions = info.contains("fit") && info["fit"].contains("transitions")
                      ? info["fit"]["transitions"].get<std::int64_t>() : 0;
  }
  if (data->layout_signature != model->layout_signature())
    throw ConfigError("make_imagined: the dataset's state layout '" + data->layout_signature +
                      "' is not the model's '" + model->layout_signature() + "'");
  ModelEnvData md = opts.halt_threshold > 0.0 ? model_env_data(*data, transitions, *model)
                                              : model_env_data(*data, transitions);
  auto env = std::make_unique<ModelVecEnv>(model, task_obj, std::move(md), opts);
  return std::make_unique<PyVecEnv>(std::move(env), task_obj, *robot, "imagined", seed);
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<PyVecEnv>(m, "VecEnv", "N environments stepped together (see selfmodel.make)")
      .def_property_readonly("num_envs", &PyVecEnv::num_envs)
      .def_property_readonly("obs_dim", &PyVecEnv::obs_dim)
      .def_property_readonly("action_dim", &PyVecEnv::action_dim)
      .def_property_readonly("control_dt", &PyVecEnv::control_dt, "seconds per step")
      .def_property_readonly("robot", &PyVecEnv::robot)
      .def_property_readonly("kind", &PyVecEnv::kind, "'bullet' or 'imagined'")
      .def_property_readonly("task", [](const PyVecEnv& e) { return e.task().name(); })
      .def_property_readonly("max_episode_steps", [](const PyVecEnv& e) { return e.task().max_episode_steps(); })
      .def_property_readonly("state_names", [](const PyVecEnv& e) { return e.layout().value_names(); })
      .def_property_readonly("action_names", &PyVecEnv::action_names)
      .def_property_readonly("layout_signature", [](const PyVecEnv& e) { return e.layout().signature(); })
      .def_property_readonly("closed", &PyVecEnv::closed)
      .def_property_readonly("total_steps", &PyVecEnv::total_steps)
      .def("reset", &PyVecEnv::reset, py::arg("seed") = py::none(),
           "Resets every environment; returns obs (N, obs_dim) float64")
      .def("step", &PyVecEnv::step, py::arg("actions"),
           "actions (N, action_dim) in [-1, 1] -> (obs, reward, terminated, truncated, info)")
      .def("close", &PyVecEnv::close);
  m.def("make_bullet", &make_bullet, py::arg("robot"), py::arg("env_json"), py::arg("task"),
        py::arg("task_json"), py::arg("seed"));
  m.def("make_model_env", &make_model_env, py::arg("model"), py::arg("data"), py::arg("robot"),
        py::arg("task"), py::arg("task_json"), py::arg("env_json"), py::arg("transitions"),
        py::arg("seed"));
  m.def("shipped_robots", &shipped_robot_names, "names of the shipped robots, in DoF order");
}

}  // namespace selfmodel::python
