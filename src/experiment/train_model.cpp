// One self-model fit with its hold-out metrics, and a saved model measured again
// (selfmodel-train-model, --measure).
#include "selfmodel/experiment/train_model.hpp"

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/model/dataset.hpp"

namespace selfmodel {

namespace {

// The metrics of `model` on a second dataset, if one is given: into `eval` and, with its path,
// into the metrics JSON `j` (keys "eval", "eval_data").
void measure_eval_data(const SelfModel& model, const DatasetSplit& split, const std::filesystem::path& eval_path,
                       const MetricsOptions& metrics, std::optional<ModelMetrics>& eval, nlohmann::json& j) {
  if (eval_path.empty()) return;
  const Dataset data = load_dataset(eval_path);
  eval = evaluate_self_model(model, split.train, data, metrics);
  j["eval"] = eval->to_json();
  j["eval_data"] = eval_path.string();
}

}  // namespace

TrainModelResult train_model_file(const TrainModelConfig& cfg, const TrainModelFiles& files,
                                  const ProgressCallback& progress) {
  const std::filesystem::path model_path = files.out.path, metrics_path = files.metrics();
  if (!files.out.force && (std::filesystem::exists(model_path) || std::filesystem::exists(metrics_path)))
    throw IoError("'" + model_path.string() + "' (or its .metrics.json) exists; pass --force to overwrite it");
  const std::string data_path = files.data.string();
  const Dataset data = load_dataset(files.data);
  const DatasetSplit split = split_for_fit(data, cfg.model, cfg.seed);
  log_info("fitting a self-model of '" + data.robot + "': " +
           std::to_string(split.train.num_transitions()) + " training and " +
           std::to_string(split.holdout.num_transitions()) + " hold-out transitions (" +
           std::to_string(split.holdout.num_episodes()) + " episodes), K = " +
           std::to_string(cfg.model.ensemble) + ", seed " + std::to_string(cfg.seed));
  TrainModelResult out;
  out.robot = data.robot;
  FitSummary& summary = out.fit;
  SelfModel model = fit_self_model(split, cfg.model, cfg.seed, progress, &summary);
  summary.transitions = split.train.num_transitions() + split.holdout.num_transitions();

  out.holdout = evaluate_self_model(model, split.train, split.holdout, cfg.metrics);
  nlohmann::json metrics = {{"robot", data.robot},
                            {"data", data_path},
                            {"seed", cfg.seed},
                            {"fit", summary.to_json()},
                            {"holdout", out.holdout.to_json()}};
  measure_eval_data(model, split, files.eval_data, cfg.metrics, out.eval, metrics);

  nlohmann::json provenance = make_run_info(cfg.seed, files.out.command_line);
  provenance["config"] = to_yaml(cfg);
  provenance["data"] = {{"path", data_path}, {"robot", data.robot}, {"seed", data.seed},
                        {"transitions", data.num_transitions()}};
  model.info()["provenance"] = provenance;
  model.info()["fit"] = summary.to_json();
  // h* on the fit's hold-out episodes, as the Dyna pipeline records it, so that a saved model
  // can be used with dyna.rollout_length_auto (selfmodel-train-policy --env model --model M).
  model.info()["trusted_horizon"] = out.holdout.trusted_horizon;
  save_self_model(model_path, model);
  metrics["provenance"] = provenance;
  write_json(metrics_path, metrics);
  out.ensemble_size = model.ensemble_size();
  out.spec = model.spec().to_string();
  return out;
}

MeasureModelResult measure_model_file(const MetricsOptions& metrics, const MeasureModelFiles& files) {
  validate(metrics, "metrics");
  refuse_overwrite(files.out.path, files.out.force);
  const SelfModel model = load_self_model(files.model);
  const std::string where = "'" + files.model.string() + "'";
  const nlohmann::json& info = model.info();
  if (!info.contains("provenance") || !info["provenance"].contains("config") ||
      !info["provenance"]["config"].is_string() || !info["provenance"].contains("data"))
    throw ConfigError(where + ": expected the fit's configuration in provenance.config and provenance.data "
                      "(a model written by selfmodel-train-model), found none");
  const nlohmann::json& prov = info["provenance"];
  TrainModelConfig fit;
  load_options(Config::from_string(prov["config"].get<std::string>(), files.model.string() + ": provenance.config"),
               "", fit);
  const Dataset data = load_dataset(files.data);
  const nlohmann::json& rec = prov["data"];
  const std::string rec_robot = rec.value("robot", std::string());
  const std::uint64_t rec_seed = rec.value("seed", std::uint64_t{0});
  const std::int64_t rec_n = rec.value("transitions", std::int64_t{-1});
  if (rec_robot != data.robot || rec_seed != data.seed || rec_n != data.num_transitions())
    throw ConfigError("--data '" + files.data.string() + "': expected the dataset " + where + " was fitted on (robot " +
                      rec_robot + ", seed " + std::to_string(rec_seed) + ", " + std::to_string(rec_n) +
                      " transitions), found robot " + data.robot + ", seed " + std::to_string(data.seed) + ", " +
                      std::to_string(data.num_transitions()) + " transitions");
  const DatasetSplit split = split_for_fit(data, fit.model, fit.seed);
  MeasureModelResult out;
  out.robot = data.robot;
  out.holdout = evaluate_self_model(model, split.train, split.holdout, metrics);
  nlohmann::json j = {{"robot", data.robot},
                      {"model", files.model.string()},
                      {"data", files.data.string()},
                      {"seed", fit.seed},
                      {"holdout", out.holdout.to_json()}};
  measure_eval_data(model, split, files.eval_data, metrics, out.eval, j);
  nlohmann::json provenance = make_run_info(fit.seed, files.out.command_line);
  provenance["metrics"] = to_yaml(metrics);
  provenance["model_provenance"] = prov;
  j["provenance"] = provenance;
  write_json(files.out.path, j);
  return out;
}

}  // namespace selfmodel
