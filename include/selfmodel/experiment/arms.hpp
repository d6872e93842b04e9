#pragma once
/// @file
/// The arms of the paper's comparison as typed pipeline steps: the self-model arm (fit a
/// self-model on random motion, then Dyna: PPO inside it), the iterative self-model arm (the
/// same real budget spent partly on the policy's own episodes, the model refitted between
/// rounds), the model-free arm (PPO on the real robot) and the random-action reference. Each
/// returns an ArmResult carrying the policy, the real transitions it used (|D|), the fit and
/// PPO summaries and the evaluations. The sweep's run_cell and selfmodel-train-policy's
/// train_policy_run are both built from these steps.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/dyna_iterative.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/rl/ppo.hpp"

namespace selfmodel {

/// An arm of the comparison (a sweep cell's arm).
enum class Arm {
  kSelfModel,           ///< self_model: fit on |D| random-motion transitions, then Dyna
  kSelfModelIterative,  ///< self_model_iterative: dyna.iterative rounds under the same |D|
  kModelFree,           ///< model_free: PPO on exactly |D| real steps
  kRandom,              ///< random: uniform random actions, no training
};
/// YAML/JSON names of the arms, in this order: self_model, self_model_iterative, model_free,
/// random.
inline const EnumNames<Arm>& enum_names(Arm) {
  static const EnumNames<Arm> names{{Arm::kSelfModel, "self_model"},
                                    {Arm::kSelfModelIterative, "self_model_iterative"},
                                    {Arm::kModelFree, "model_free"},
                                    {Arm::kRandom, "random"}};
  return names;
}
/// The arm's name as files write it ("self_model", ...). Throws std::invalid_argument for a
/// value outside the enum (a cast from a bad integer).
inline const std::string& arm_name(Arm arm) {
  for (const auto& [value, name] : enum_names(arm))
    if (value == arm) return name;
  throw std::invalid_argument("arm_name: " + std::to_string(static_cast<int>(arm)) + " is not an Arm");
}
/// True for the arms that train in a self-model (their benefit over model_free is reported).
inline bool is_self_model_arm(Arm arm) { return arm == Arm::kSelfModel || arm == Arm::kSelfModelIterative; }

/// The final real evaluation of an arm's policy: deterministic (or sampled) episodes in
/// BulletVecEnv(robot, env with options.num_envs envs, task) with reset seed `seed`.
struct ArmEvaluation {
  BulletEnvOptions env;      ///< the real env of the evaluation (num_envs, threads from options)
  TaskOptions task;          ///< the task, as built for the arm's own task object
  RealEvalOptions options;   ///< episodes, envs, threads, deterministic
  std::uint64_t seed = 0;    ///< reset (and random-action) seed, shared by every arm of a cell
};

/// What every arm step shares: the robot, its task, the hooks and the final evaluation.
struct ArmContext {
  std::shared_ptr<const RobotModel> robot;  ///< the robot (not null)
  std::shared_ptr<const Task> task;         ///< reward and termination, for the real env's layout (not null)
  /// PPO progress, every PPO update (all training arms) and every Dyna evaluation (self-model
  /// arms); empty members are not called.
  DynaCallbacks callbacks;
  /// Set: the final policy (or, for the random arm, the random controller) is evaluated on the
  /// real robot into ArmResult::real_eval. Required by run_random_arm.
  std::optional<ArmEvaluation> evaluation;
  /// true: milestones (fit, PPO start, HALT calibration) go to log_info.
  bool verbose = false;
};

/// What one arm did.
struct ArmResult {
  Arm arm = Arm::kRandom;  ///< which arm ran
  /// The PPO run: the policy (normaliser frozen), its summary and per-update history; for the
  /// self-model arms the last PPO phase inside the model. Unset for the random arm.
  std::optional<PpoResult> ppo;
  /// Real transitions (self-model arms) or real env steps (model-free) the arm trained on, i.e.
  /// the |D| actually used; 0 for the random arm.
  std::int64_t real_transitions = 0;
  /// self_model arm with a model it fitted itself: the fit (hold-out losses, epochs, timings).
  std::optional<FitSummary> fit;
  /// Self-model arms: the (last) self-model PPO trained in.
  std::shared_ptr<const SelfModel> model;
  /// Self-model arms: the imagined and real evaluations during training (train_dyna's curve,
  /// the final point last; iterative: the last round's).
  std::vector<DynaEvalPoint> curve;
  /// Self-model arms: train_dyna's final evaluation of the policy in the imagined env.
  std::optional<PolicyEvaluation> imagined_eval;
  /// Self-model arms: train_dyna's final evaluation of the policy in the real env.
  std::optional<PolicyEvaluation> dyna_real_eval;
  /// self_model arm with HALT on (dyna.model_env.halt_threshold > 0): the model's disagreement
  /// on its own |D|, the scale of the HALT threshold.
  std::optional<DisagreementStats> disagreement;
  /// self_model_iterative: the rounds (round 0 first) and every real transition used.
  std::vector<IterativeRound> rounds;
  /// self_model_iterative: every real transition used (random motion first, then the rounds).
  std::optional<Dataset> real_data;
  /// ArmContext::evaluation set: the final evaluation on the real robot.
  std::optional<PolicyEvaluation> real_eval;
};

/// A self-model fitted for an arm, with what the fit did.
struct FittedSelfModel {
  std::shared_ptr<const SelfModel> model;  ///< the ensemble; its info()["fit"] holds fit.to_json()
  FitSummary fit;                          ///< |D| used (train + hold-out), losses, epochs, timings
};

/// Fits a self-model on the first options.transitions (0: all) transitions of `data` with
/// `seed` (fit_self_model, progress through `progress`) and records the fit summary in the
/// model's info()["fit"]. Throws ConfigError on bad options or a dataset that does not fit
/// them (fewer transitions than options.transitions, fewer than 2 episodes).
/// With `trusted_horizon` true it also measures h* on the fit's hold-out episodes
/// (measure_trusted_horizon) and records it as info()["trusted_horizon"], which
/// dyna.rollout_length_auto reads.
FittedSelfModel fit_arm_self_model(const Dataset& data, const SelfModelOptions& options, std::uint64_t seed,
                                   const ProgressCallback& progress = {}, bool trusted_horizon = false);

/// The self_model arm: fit_arm_self_model(data, model_options, seed, context's progress), then
/// run_dyna_arm on that model with transitions = the fit's |D|; ArmResult::fit is set. Throws
/// ConfigError on bad options or a dataset that does not fit them, std::invalid_argument for a
/// null robot or task in `context`.
ArmResult run_self_model_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                             const Dataset& data, const SelfModelOptions& model_options,
                             const DynaOptions& dyna, std::uint64_t seed);

/// Dyna in a given self-model: the imagined env starts from (and clips to) the first
/// `transitions` transitions of `data` (0: all), with the HALT threshold calibrated on them
/// when dyna.model_env.halt_threshold > 0; then train_dyna(robot, real_env, task, model, …,
/// dyna, seed, context.callbacks) and the optional final evaluation. real_transitions =
/// `transitions` (all of `data` for 0). Throws ConfigError on bad options or a layout
/// mismatch, std::invalid_argument for a null model, robot or task.
ArmResult run_dyna_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                       std::shared_ptr<const SelfModel> model, const Dataset& data,
                       std::int64_t transitions, const DynaOptions& dyna, std::uint64_t seed);

/// The self_model_iterative arm: train_dyna_iterative on `random_data` under a real budget of
/// `budget` transitions (model_options.transitions is ignored), then the optional final
/// evaluation. real_transitions = the transitions actually used (= budget unless PPO stopped
/// early on a non-finite loss). Throws ConfigError on bad options or too little random data,
/// std::invalid_argument for a null robot or task.
ArmResult run_iterative_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                            const Dataset& random_data, std::int64_t budget,
                            const SelfModelOptions& model_options, const DynaOptions& dyna,
                            std::uint64_t seed);

/// The model_free arm: train_ppo(BulletVecEnv(robot, train_env, task), ppo, seed) (for the
/// paper's baseline at |D| real steps pass ppo_options_for_budget(|D|, train_env.num_envs)),
/// then the optional final evaluation. real_transitions = the env steps PPO took. Throws
/// ConfigError on bad options (e.g. total_steps not a multiple of num_envs),
/// std::invalid_argument for a null robot or task.
ArmResult run_model_free_arm(const ArmContext& context, const BulletEnvOptions& train_env,
                             const PpoOptions& ppo, std::uint64_t seed);

/// The random arm: uniform random actions (Baseline::kRandom) on the evaluation's episodes
/// (the same resets as the policies evaluated with the same seed). Throws
/// std::invalid_argument if context.evaluation is unset or the robot is null.
ArmResult run_random_arm(const ArmContext& context);

}  // namespace selfmodel
