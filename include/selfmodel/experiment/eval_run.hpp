#pragma once
/// @file
/// One evaluation of a policy file (or a baseline) on the real robot, as selfmodel-eval does
/// it: the policy's own state, physics and task settings (from its metadata) with overrides,
/// the mean (or sampled) action, a 95 % confidence interval of the returns, and optionally the
/// torso trajectories and a transfer diagnosis against a self-model.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/experiment/transfer_diagnostics.hpp"
#include "selfmodel/experiment/view_record.hpp"

namespace selfmodel {

/// What evaluate_policy_file evaluates and how.
struct PolicyEvalRequest {
  std::string policy;               ///< policy file (.smpol); empty when `baseline` is set
  std::string baseline;             ///< "random" or "zero" instead of a policy; empty: the policy
  std::optional<std::string> robot; ///< robot name or path; unset: the one the policy names
  std::optional<std::string> task;  ///< task.name override; unset: the policy's training task
  std::vector<std::string> sets;    ///< `key=value` overrides of the policy's state/physics/task YAML
  int episodes = 10;                ///< episodes to run (≥ 1)
  int threads = 1;                  ///< env worker threads (≥ 1)
  bool stochastic = false;          ///< sample actions instead of the mean
  std::uint64_t seed = 0;           ///< seed of the env resets and of the sampled actions
  bool record_trajectories = false; ///< keep the torso trajectories (write_policy_eval writes them)
  std::string model;                ///< transfer diagnosis: a self-model file (needs `data`, a policy and a run dir)
  std::string data;                 ///< transfer diagnosis: the model's dataset (clip box)
};

/// What evaluate_policy_file found.
struct PolicyEvalRun {
  nlohmann::json summary;    ///< the evaluation as JSON (returns, CI, robot, task, seed, diagnosis)
  RealEvalResult result;     ///< the evaluation and, if recorded, the trajectories
  std::string title;         ///< "<robot> / <task>", for plots
  std::optional<TransferDiagnosis> diagnosis;  ///< with request.model
  std::optional<ViewScene> view;  ///< with request.model: the diagnosed episodes, real and imagined, for view.html
};

/// Evaluates request.policy (or request.baseline) on the real robot. The state, physics and
/// task settings are the ones in the policy's metadata, then request.sets, then request.task.
/// With request.model, also diagnoses transfer (diagnose_transfer with the model's mean
/// member, its |D| from the model file, and dyna.model_env keys of request.sets). Throws
/// ConfigError (no policy or baseline, unknown baseline, no robot, a layout not matching the
/// policy, a bad override), RobotError, FormatError, IoError.
PolicyEvalRun evaluate_policy_file(const PolicyEvalRequest& request);

/// Writes `run_result` into `run`: trajectories.csv, the trajectory plots, the transfer
/// diagnosis and view.html (the 3D replay of the diagnosed episodes, if any) and summary.json (run.json is the caller's). Throws IoError if a file
/// cannot be written.
void write_policy_eval(const RunDir& run, const PolicyEvalRun& run_result);
/// selfmodel-eval's --out: creates the run directory out.path (RunDir::create_with_run_info:
/// --force, run.json with `seed` and out.command_line), then write_policy_eval into it. Throws
/// IoError.
void write_policy_eval(const RunOutput& out, std::uint64_t seed, const PolicyEvalRun& run_result);

}  // namespace selfmodel
