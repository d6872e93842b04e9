#pragma once
/// @file
/// Dyna: PPO trained entirely inside the self-model (ModelVecEnv), evaluated on the real
/// (simulated) robot (docs/dyna.md). The same policy is scored in the imagined and in the real
/// env every K updates; their gap is the model-exploitation signal. An MBPO-style option trains
/// on short branched rollouts started from any dataset state and truncated (value bootstrap)
/// after k steps.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// Options of the iterative mode (config section `dyna.iterative`; rounds = 0 is plain Dyna).
struct IterativeOptions {
  int rounds = 0;                ///< R policy-data rounds after the random motion (0 = off)
  double random_fraction = 0.5;  ///< share of |D| spent as random motion before round 1
  bool sample_actions = true;    ///< real episodes use sampled (noisy) actions, else the mean
  /// The hybrid: PPO also learns from each round's real episodes (a model-free PPO phase on the
  /// real robot, from the current policy, whose transitions are the round's data) before the
  /// imagined phase continues from the policy it leaves. Needs rounds ≥ 1.
  bool ppo_on_real = false;
  /// Throws ConfigError naming the bad field (dyna.iterative.*).
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("rounds", rounds, "rounds of real episodes of the current policy (0 = plain Dyna)",
      Range::non_negative());
    v("random_fraction", random_fraction, "share of |D| spent as random motion first",
      Range::open(0.0, 1.0));
    v("sample_actions", sample_actions, "real episodes use sampled actions (else the mean)");
    v("ppo_on_real", ppo_on_real,
      "hybrid: PPO also trains on each round's real episodes (model-free PPO on the real robot, "
      "from the current policy) before the imagined phase");
  }
};

/// Options of train_dyna (config section `dyna`).
struct DynaOptions {
  /// PPO in the self-model; the imagined-step budget is ppo.total_steps (all envs). Defaults:
  /// CleanRL's, except num_steps = 128 so that 16 imagined envs give CleanRL's batch of 2048.
  PpoOptions ppo;
  /// The imagined env (num_envs, member_mode, clip, penalty). Default num_envs = 16.
  ModelEnvOptions model_env;
  int eval_every = 0;       ///< real and imagined evaluation every K PPO updates; 0 = final only
  int eval_episodes = 10;   ///< deterministic (mean-action) episodes per evaluation
  /// MBPO-style branching: k > 0 = episodes start from any dataset state and are truncated after
  /// k steps (sets model_env.start = dataset_states and model_env.rollout_length = k); 0 = full
  /// task episodes from the dataset's episode starts.
  int rollout_length = 0;
  /// Branch for the model's trusted horizon: as rollout_length = max(1, h*), with h* the model's
  /// info()["trusted_horizon"] (measured on its fit's hold-out episodes; selfmodel-train-model
  /// always records it, fit_arm_self_model and the iterative rounds when this is set). Excludes
  /// rollout_length > 0.
  bool rollout_length_auto = false;
  /// Iterative self-modelling under the same real budget (train_dyna_iterative; rounds 0 = off).
  IterativeOptions iterative;

  DynaOptions() {
    ppo.num_steps = 128;
    model_env.num_envs = 16;
  }
  /// Throws ConfigError naming the bad field (dyna.*).
  void validate() const;
  /// The imagined env's options after applying rollout_length (with rollout_length_auto: after
  /// applying `trusted_horizon`, the model's h*, as max(1, h*)).
  ModelEnvOptions training_env(int trusted_horizon = 0) const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v.section("ppo", ppo, "PPO inside the self-model (total_steps = imagined-step budget)");
    v.section("model_env", model_env, "the imagined env");
    v("eval_every", eval_every, "evaluate in the real and imagined env every K updates (0: final only)",
      Range::non_negative());
    v("eval_episodes", eval_episodes, "deterministic episodes per evaluation", Range::at_least(1));
    v("rollout_length", rollout_length,
      "MBPO-style: k > 0 = k-step rollouts branched from any dataset state (0: full episodes)",
      Range::non_negative());
    v("rollout_length_auto", rollout_length_auto,
      "branch for the model's trusted horizon h* (max(1, h*) steps from any dataset state)");
    v.section("iterative", iterative, "iterative self-modelling under the same real budget");
  }
};

/// The branch length dyna.rollout_length_auto uses for `model`: max(1, h*) with h* its
/// info()["trusted_horizon"]. ConfigError if the model does not record one.
int trusted_rollout_length(const SelfModel& model);

/// One evaluation of the policy during training.
struct DynaEvalPoint {
  int update = 0;                    ///< PPO updates done (1-based index of the last one)
  std::int64_t imagined_steps = 0;   ///< imagined env steps collected so far
  PolicyEvaluation imagined;         ///< full task episodes from dataset episode starts
  PolicyEvaluation real;             ///< the real (Bullet) env, same task
  /// The training env's guard counters since the previous evaluation point (HALT rate, mean
  /// penalty, mean disagreement over the imagined training steps of that interval).
  GuardStats guards;
  /// imagined − real mean return (the model-exploitation gap).
  double gap() const { return imagined.ci.estimate - real.ci.estimate; }
};

/// What train_dyna did.
struct DynaResult {
  PpoResult ppo;                       ///< the policy (normaliser frozen), summary, history
  /// Steps of an imagined training episode before truncation (branch length; 0 = full task
  /// episodes from the episode starts).
  int rollout_length = 0;
  std::vector<DynaEvalPoint> curve;    ///< every eval_every updates, and always the final policy
  PolicyEvaluation imagined_eval, real_eval;  ///< of the final policy (= curve.back())
};

/// Optional hooks of train_dyna.
struct DynaCallbacks {
  /// Progress: PPO's as stage "imagined PPO"; train_dyna_iterative reports "round r/R: fit",
  /// "round r/R: real episodes" and "round r/R: imagined PPO", each phase its own stage.
  ProgressCallback progress;
  std::function<void(const PpoUpdateStats&)> on_update;   ///< after every PPO update
  std::function<void(const DynaEvalPoint&)> on_eval;      ///< after every evaluation
};

/// Trains PPO in ModelVecEnv(model, task, data, options.training_env()) for
/// options.ppo.total_steps imagined steps (train_ppo with `seed`), and evaluates the same
/// policy, with the mean action, in a separate imagined env (the same model_env options but
/// full task episodes from the episode starts) and in the real BulletVecEnv(robot, real_env with
/// num_envs = eval_episodes, task), every eval_every updates and at the end. Every evaluation
/// uses the seed Rng(seed).derive("dyna").derive("eval").next_u64() (the same episodes each
/// time) on a copy of the policy, so evaluating never changes the training trajectory: the
/// final policy's bytes do not depend on eval_every. `task` must be built for the model's
/// layout, which must be the real env's (robot, real_env.state). Throws ConfigError on bad
/// options, a layout mismatch or a task that needs RealInfo, std::invalid_argument for a null
/// robot, task or model. With options.model_env.halt_threshold > 0,
/// data.disagreement_max must be calibrated (model_env_data(data, |D|, model)). If `initial` is
/// non-null PPO continues from a copy of it (train_ppo's `initial`).
DynaResult train_dyna(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& real_env,
                      std::shared_ptr<const Task> task, std::shared_ptr<const SelfModel> model,
                      const ModelEnvData& data, const DynaOptions& options, std::uint64_t seed,
                      const DynaCallbacks& callbacks = {}, const GaussianPolicy* initial = nullptr);

/// CSV header of the evaluation curve (matching dyna_csv_row), with a trailing newline:
/// update, imagined_steps, imagined_return, imagined_lo, imagined_hi, real_return, real_lo,
/// real_hi, gap (95 % CIs over the evaluation episodes), then the training env's guards over
/// the interval since the previous row: halt_rate (HALTs per imagined step), mean_penalty
/// (uncertainty penalty per step), mean_disagreement (MOReL's d per step; 0 when unmeasured).
std::string dyna_csv_header();
/// One CSV line of an evaluation point, with a trailing newline.
std::string dyna_csv_row(const DynaEvalPoint& point);
/// Writes the imagined and real return curves (mean and 95 % CI band edges) against imagined
/// steps as an SVG line plot, atomically. Throws IoError if the file cannot be written.
void write_dyna_plot(const std::filesystem::path& path, const std::vector<DynaEvalPoint>& curve,
                     const std::string& title);

}  // namespace selfmodel
