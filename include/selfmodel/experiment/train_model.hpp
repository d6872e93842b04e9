#pragma once
/// @file
/// One self-model fit, as selfmodel-train-model does it: split a random-motion dataset into
/// training and hold-out episodes, fit the ensemble, measure it on the hold-out episodes (and
/// optionally on a second dataset), and write the model file and its metrics JSON; or measure a
/// saved model again, with other metric settings or on other data.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"

namespace selfmodel {

/// The configuration of a train-model run (the YAML file of selfmodel-train-model).
struct TrainModelConfig {
  std::uint64_t seed = 0;   ///< root random seed (the fit uses Rng(seed).derive("model"))
  SelfModelOptions model;   ///< the self-model: size of |D|, architecture, ensemble, training
  MetricsOptions metrics;   ///< hold-out quality metrics
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root random seed (the fit uses Rng(seed).derive(\"model\"))");
    v.section("model", model, "the self-model: size of |D|, architecture, ensemble, training");
    v.section("metrics", metrics, "hold-out quality metrics");
  }
};

/// Where train_model_file reads and writes.
struct TrainModelFiles {
  std::filesystem::path data;       ///< the random-motion dataset (.npz from selfmodel-collect)
  std::filesystem::path eval_data;  ///< optional second dataset to evaluate on (empty: none)
  /// The model file to write (.smself; its metrics go to `<path>.metrics.json`), --force and
  /// the command line of the provenance.
  RunOutput out;
  /// The metrics file beside the model: out.path + ".metrics.json".
  std::filesystem::path metrics() const { return out.path.string() + ".metrics.json"; }
};

/// What train_model_file did.
struct TrainModelResult {
  std::string robot;                   ///< the dataset's robot
  FitSummary fit;                      ///< the fit; transitions = training + hold-out transitions
  ModelMetrics holdout;                ///< the metrics on the hold-out episodes
  std::optional<ModelMetrics> eval;    ///< the metrics on files.eval_data, if given
  int ensemble_size = 0;               ///< K, the ensemble's members
  std::string spec;                    ///< the member network, as MlpSpec::to_string
};

/// selfmodel-train-model's run: refuses an existing model or metrics file unless
/// files.out.force (IoError "'<model>' (or its .metrics.json) exists; pass --force to overwrite
/// it"), fits a self-model on files.data with `config` (split_for_fit, fit_self_model,
/// evaluate_self_model) and writes files.out.path and files.metrics() (the metrics JSON: robot,
/// data, seed, fit, holdout, optional eval/eval_data, provenance).
/// make_run_info(config.seed, files.out.command_line) becomes the provenance of both, with the
/// resolved config and the dataset's path, robot, seed and size added. The model's
/// info()["trusted_horizon"] is the hold-out h* (metrics "holdout.trusted_horizon.h_star"), which
/// dyna.rollout_length_auto reads. Throws ConfigError,
/// FormatError (bad dataset) or IoError.
TrainModelResult train_model_file(const TrainModelConfig& config, const TrainModelFiles& files,
                                  const ProgressCallback& progress = {});

/// Where measure_model_file reads and writes.
struct MeasureModelFiles {
  std::filesystem::path model;      ///< a model file written by selfmodel-train-model (.smself)
  std::filesystem::path data;       ///< the dataset it was fitted on (its hold-out split is rebuilt)
  std::filesystem::path eval_data;  ///< optional second dataset to evaluate on (empty: none)
  RunOutput out;                    ///< the metrics JSON to write, --force and the command line
};

/// What measure_model_file measured.
struct MeasureModelResult {
  std::string robot;                 ///< the model's robot
  ModelMetrics holdout;              ///< the metrics on the fit's own hold-out episodes
  std::optional<ModelMetrics> eval;  ///< the metrics on files.eval_data, if given
};

/// Measures a saved model again (selfmodel-train-model --measure): reads the fit's configuration
/// and seed from the model's provenance, checks that files.data is the dataset of that fit (robot,
/// collection seed and size as recorded; ConfigError naming both otherwise), rebuilds the fit's
/// split (split_for_fit) and evaluates the model on its hold-out episodes and on
/// files.eval_data with `metrics`. Writes files.out.path (JSON: robot, model, data, holdout,
/// optional eval/eval_data, metrics settings, provenance); refuses an existing file unless
/// files.out.force. ConfigError if the model has no recorded fit configuration (a model not
/// written by selfmodel-train-model), FormatError or IoError for bad files.
MeasureModelResult measure_model_file(const MetricsOptions& metrics, const MeasureModelFiles& files);

}  // namespace selfmodel
