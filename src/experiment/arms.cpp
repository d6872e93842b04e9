// The arms of the comparison as pipeline steps (experiment/arms.hpp): self-model + Dyna,
// iterative self-modelling, model-free PPO, random actions; each optionally evaluated on the
// real robot at the end.
#include "selfmodel/experiment/arms.hpp"

#include <stdexcept>
#include <utility>

#include "selfmodel/core/log.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

namespace {

void check_context(const ArmContext& c, const char* step) {
  if (!c.robot) throw std::invalid_argument(std::string(step) + ": the robot is null");
  if (!c.task) throw std::invalid_argument(std::string(step) + ": the task is null");
}

// The final real evaluation of a trained policy, when the context asks for one.
void evaluate_final(const ArmContext& c, ArmResult& r) {
  if (!c.evaluation || !r.ppo) return;
  const ArmEvaluation& e = *c.evaluation;
  r.real_eval = evaluate_in_real_env(c.robot, e.env, e.task, r.ppo->policy, e.options, e.seed).evaluation;
}

// A self-model arm's result from its (last) Dyna run.
void take_dyna(ArmResult& r, DynaResult&& dyna) {
  r.ppo = std::move(dyna.ppo);
  r.curve = std::move(dyna.curve);
  r.imagined_eval = std::move(dyna.imagined_eval);
  r.dyna_real_eval = std::move(dyna.real_eval);
}

}  // namespace

FittedSelfModel fit_arm_self_model(const Dataset& data, const SelfModelOptions& options, std::uint64_t seed,
                                   const ProgressCallback& progress, bool trusted_horizon) {
  FittedSelfModel out;
  const DatasetSplit split = split_for_fit(data, options, seed);
  SelfModel m = fit_self_model(split, options, seed, progress, &out.fit);
  m.info()["fit"] = out.fit.to_json();
  if (trusted_horizon) m.info()["trusted_horizon"] = measure_trusted_horizon(m, split);
  out.model = std::make_shared<const SelfModel>(std::move(m));
  return out;
}

ArmResult run_self_model_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                             const Dataset& data, const SelfModelOptions& model_options,
                             const DynaOptions& dyna, std::uint64_t seed) {
  check_context(context, "run_self_model_arm");
  FittedSelfModel fitted =
      fit_arm_self_model(data, model_options, seed, context.callbacks.progress, dyna.rollout_length_auto);
  ArmResult r = run_dyna_arm(context, real_env, std::move(fitted.model), data, fitted.fit.transitions, dyna, seed);
  r.fit = std::move(fitted.fit);
  return r;
}

ArmResult run_dyna_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                       std::shared_ptr<const SelfModel> model, const Dataset& data,
                       std::int64_t transitions, const DynaOptions& dyna, std::uint64_t seed) {
  check_context(context, "run_dyna_arm");
  if (!model) throw std::invalid_argument("run_dyna_arm: the self-model is null");
  ArmResult r;
  r.arm = Arm::kSelfModel;
  r.real_transitions = transitions == 0 ? data.num_transitions() : transitions;
  // The start states and clip box come from the model's own |D| only (no unseen real data), and
  // the HALT threshold is relative to the model's disagreement on that |D|.
  ModelEnvData env_data = model_env_data(data, transitions);
  if (dyna.model_env.halt_threshold > 0.0) {
    const DisagreementStats st = measure_disagreement(*model, data, transitions);
    env_data.disagreement_max = st.max;
    r.disagreement = st;
    if (context.verbose)
      log_info("HALT above " + std::to_string(dyna.model_env.halt_threshold) + " x " + std::to_string(st.max) +
               " (largest disagreement on the data; p50 " + std::to_string(st.p50) + ", p90 " +
               std::to_string(st.p90) + ", p99 " + std::to_string(st.p99) + ")");
  }
  if (context.verbose)
    log_info("training PPO inside the self-model of '" + context.robot->name() + "' / " + context.task->name() +
             " for " + std::to_string(dyna.ppo.total_steps) + " imagined steps (" +
             std::to_string(dyna.model_env.num_envs) + " envs" +
             (dyna.rollout_length > 0 ? ", branched rollouts of " + std::to_string(dyna.rollout_length) + " steps"
              : dyna.rollout_length_auto
                  ? ", branched rollouts of h* = " + std::to_string(trusted_rollout_length(*model)) + " steps"
                  : std::string()) +
             "; start states and clip box from " + std::to_string(r.real_transitions) + " transitions)");
  take_dyna(r, train_dyna(context.robot, real_env, context.task, model, env_data, dyna, seed, context.callbacks));
  r.model = std::move(model);
  evaluate_final(context, r);
  return r;
}

ArmResult run_iterative_arm(const ArmContext& context, const BulletEnvOptions& real_env,
                            const Dataset& random_data, std::int64_t budget,
                            const SelfModelOptions& model_options, const DynaOptions& dyna,
                            std::uint64_t seed) {
  check_context(context, "run_iterative_arm");
  if (context.verbose)
    log_info("iterative self-modelling on '" + context.robot->name() + "' / " + context.task->name() + ": " +
             std::to_string(budget) + " real transitions, " + std::to_string(dyna.iterative.rounds) +
             " policy rounds");
  IterativeResult it = train_dyna_iterative(context.robot, real_env, context.task, random_data, budget,
                                            model_options, dyna, seed, context.callbacks);
  ArmResult r;
  r.arm = Arm::kSelfModelIterative;
  r.real_transitions = it.real_transitions();
  take_dyna(r, std::move(it.final));
  r.model = std::move(it.model);
  r.rounds = std::move(it.rounds);
  r.real_data = std::move(it.real_data);
  evaluate_final(context, r);
  return r;
}

ArmResult run_model_free_arm(const ArmContext& context, const BulletEnvOptions& train_env,
                             const PpoOptions& ppo, std::uint64_t seed) {
  check_context(context, "run_model_free_arm");
  BulletVecEnv env(context.robot, train_env, context.task);
  if (context.verbose)
    log_info("training PPO on '" + context.robot->name() + "' / " + context.task->name() + " for " +
             std::to_string(ppo.total_steps) + " steps (" + std::to_string(env.num_envs()) + " envs, obs " +
             std::to_string(env.obs_dim()) + ", actions " + std::to_string(env.action_dim()) + ")");
  PpoCallbacks cb;
  cb.progress = context.callbacks.progress;
  if (context.callbacks.on_update)
    cb.on_update = [&](const PpoUpdateStats& s) {
      context.callbacks.on_update(s);
      return true;
    };
  ArmResult r;
  r.arm = Arm::kModelFree;
  r.ppo = train_ppo(env, ppo, seed, cb);
  r.real_transitions = r.ppo->summary.env_steps;
  evaluate_final(context, r);
  return r;
}

ArmResult run_random_arm(const ArmContext& context) {
  if (!context.robot) throw std::invalid_argument("run_random_arm: the robot is null");
  if (!context.evaluation) throw std::invalid_argument("run_random_arm: needs ArmContext::evaluation");
  const ArmEvaluation& e = *context.evaluation;
  ArmResult r;
  r.arm = Arm::kRandom;
  r.real_eval =
      evaluate_baseline_in_real_env(context.robot, e.env, e.task, Baseline::kRandom, e.options, e.seed).evaluation;
  return r;
}

}  // namespace selfmodel
