#pragma once
/// @file
/// One policy-training run, as selfmodel-train-policy does it: PPO on the real (Bullet) robot,
/// or PPO inside a self-model (Dyna, plain or iterative) evaluated on the real robot. The run
/// writes its files into a RunDir: ppo.csv (one row per update), policy.smpol,
/// learning_curve.svg and, for the imagined env, dyna.csv and dyna.svg (plus model.smself when
/// it fits the model itself, rounds.csv and real_data.npz in iterative mode).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/sweep.hpp"

namespace selfmodel {

/// Which env PPO trains in (config key env.kind).
enum class EnvKind {
  kReal,   ///< real: the Bullet robot (BulletVecEnv)
  kModel,  ///< model: the learned self-model (ModelVecEnv, Dyna)
};
/// YAML names of the env kinds: real, model.
inline const EnumNames<EnvKind>& enum_names(EnvKind) {
  static const EnumNames<EnvKind> names{{EnvKind::kReal, "real"}, {EnvKind::kModel, "model"}};
  return names;
}

/// The environment section of a train-policy run (config section `env`): which env PPO trains
/// in, plus the Bullet env's own options (used by the real env and the real evaluations).
struct TrainPolicyEnvOptions {
  EnvKind kind = EnvKind::kReal;  ///< the Bullet robot or the self-model (Dyna)
  BulletEnvOptions bullet;    ///< the Bullet env (its keys sit directly in `env`)
  std::string data;           ///< kind model: the random-motion dataset (start states, clip box)
  std::string model_file;     ///< kind model: a self-model file; empty = fit one on `data`
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("kind", kind, "real: the Bullet robot; model: the learned self-model (Dyna)", EnumStyle::kQuoted);
    bullet.visit(v);
    v("data", data, "kind model: dataset of the self-model (episode starts and clip box)");
    v("model_file", model_file, "kind model: self-model file (empty: fit one on `data` first)");
  }
};

/// The whole configuration of a train-policy run (the YAML file of selfmodel-train-policy).
struct TrainPolicyConfig {
  std::uint64_t seed = 0;         ///< root random seed
  std::string robot = "hopper";   ///< shipped robot name or path to a robot .yaml/.urdf
  TrainPolicyEnvOptions env;      ///< training environment
  TaskOptions task;               ///< reward and termination
  PpoOptions ppo;                 ///< env.kind real: PPO on the robot
  SelfModelOptions model;         ///< env.kind model without env.model_file: the fit
  DynaOptions dyna;               ///< env.kind model: PPO in the model and its evaluations
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root random seed");
    v("robot", robot, "shipped robot name or path to a robot .yaml/.urdf");
    v.section("env", env, "training environment");
    v.section("task", task, "reward and termination");
    v.section("ppo", ppo, "env.kind real: PPO (CleanRL ppo_continuous_action defaults)");
    v.section("model", model, "env.kind model without a model file: the self-model fit");
    v.section("dyna", dyna, "env.kind model: PPO inside the self-model (dyna.ppo) and evaluations");
  }
};

/// Loads `config` (the file plus any --set, already applied) into a TrainPolicyConfig and
/// validates the sections the run uses. `transitions` > 0 is |D|, a small real-data budget of
/// exactly that many real env steps (selfmodel-train-policy --transitions): env.num_envs defaults to 4 (set in `config` when absent) and the
/// PPO options start from ppo_options_for_budget, underneath any ppo.* key of `config`; 0 means
/// none. Task `pybullet` without env.state.kind sets env.state.kind=pybullet in `config`.
/// Throws ConfigError for an unknown env.kind (naming the valid kinds), a budget with env.kind model, env.kind model
/// without env.data, or a bad field.
TrainPolicyConfig load_train_policy_config(Config& config, std::int64_t transitions = 0);

/// What train_policy_run did.
struct TrainPolicyResult {
  PpoSummary ppo;                ///< the PPO run (in the real env or inside the model)
  nlohmann::json summary;        ///< the run's summary.json (robot, task, env, PPO summary, evaluations)
  /// env.kind model: the final deterministic evaluations of the policy in the imagined and in
  /// the real env (eval_episodes each); empty for env.kind real.
  std::optional<PolicyEvaluation> imagined_eval, real_eval;
};

/// Runs one training as configured by `config` (from load_train_policy_config) and writes its
/// files into `run` (see the file comment; config.yaml and run.json are the caller's). PPO
/// reports progress through `progress` (may be empty); milestones go to log_info. The policy
/// file's metadata names the robot, the task, the state/physics/task YAML, the layout
/// signature, the env steps, the seed and the env kind. Throws ConfigError (robot, data or
/// model not matching the config), RobotError, FormatError, IoError.
TrainPolicyResult train_policy_run(const TrainPolicyConfig& config, const RunDir& run,
                                   const ProgressCallback& progress = {});

/// selfmodel-train-policy's run: creates the run directory out.path (RunDir::create, reusing a
/// non-empty one only with out.force), writes config.yaml (to_yaml(config)) and run.json
/// (config.seed, out.command_line), then train_policy_run. Throws as RunDir::create and
/// train_policy_run.
TrainPolicyResult train_policy_to_dir(const TrainPolicyConfig& config, const RunOutput& out,
                                      const ProgressCallback& progress = {});

/// selfmodel-train-policy --sweep FILE --cell KEY: runs the sweep cell `key` of `sweep` from
/// its CellPlan (cell_plan: the plan the sweep hashes and runs, through run_cell_arm), so its
/// figures are the sweep cell's to the byte, and keeps what a sweep cell does not: creates
/// out.path (RunDir::create), writes config.yaml (the resolved sweep config), run.json,
/// result.json (the cell's cells/<key>/result.json without `timing`), ppo.csv, policy.smpol,
/// learning_curve.svg, summary.json and, for the self-model arms, dyna.csv, dyna.svg,
/// model.smself (and, for self_model_iterative, rounds.csv and real_data.npz: every real
/// transition the last fit used, for selfmodel-eval --model --data). The policy's metadata seed is the
/// cell's train seed. Throws ConfigError for an unknown key or a random-arm cell (it trains no
/// policy), and as RunDir::create and run_cell_arm.
TrainPolicyResult train_policy_cell_to_dir(const SweepConfig& sweep, const std::string& key,
                                           const RunOutput& out, const ProgressCallback& progress = {});

}  // namespace selfmodel
