#pragma once
/// @file
/// Proximal Policy Optimisation (clipped surrogate) with hand-written gradients, following
/// CleanRL's ppo_continuous_action and "The 37 implementation details of PPO" (Huang et al.
/// 2022). Trains a GaussianPolicy against any VecEnv: the Bullet robots or the self-model.
///
/// One update: collect num_steps steps of every environment (sampled actions, clipped to
/// [−1, 1] only for the env), normalise observations with a running mean/std and scale rewards
/// by the running std of the discounted return, compute GAE(γ, λ) (time-limit truncations
/// bootstrap V(final obs), terminations do not), then `epochs` passes of `num_minibatches`
/// shuffled minibatches: clipped surrogate + clipped value loss − entropy bonus, advantages
/// normalised per minibatch, global gradient-norm clip, Adam with linearly annealed lr.
/// The update's internals (the minibatch, ppo_loss and its gradient, the Adam states,
/// ppo_update and its scratch) are private to the library: src/rl/ppo_internal.hpp.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"

namespace selfmodel {

class VecEnv;

/// Scalar type of the actor and critic inside ppo_update (see PpoOptions::update_precision).
enum class PpoPrecision : std::uint8_t {
  kFloat = 0,   ///< float nets and Adam moments (the default: about 2× the update throughput)
  kDouble = 1,  ///< double throughout (the reference path of the gradient checks)
};
/// YAML names ("float", "double").
inline const EnumNames<PpoPrecision>& enum_names(PpoPrecision) {
  static const EnumNames<PpoPrecision> names{{PpoPrecision::kFloat, "float"},
                                             {PpoPrecision::kDouble, "double"}};
  return names;
}

/// PPO hyper-parameters. Defaults are CleanRL's ppo_continuous_action (with 1 environment,
/// num_steps 2048 gives its batch of 2048 and minibatch of 64).
struct PpoOptions {
  /// Environment steps to collect in total, over all environments (the real-data budget when
  /// the env is real). Must be a multiple of the env's num_envs; collected exactly: the last
  /// rollout is shortened to fit (see train_ppo).
  std::int64_t total_steps = 1000000;
  int num_steps = 2048;        ///< steps per environment per rollout (batch = num_steps · num_envs)
  int epochs = 10;             ///< passes over each batch
  int num_minibatches = 32;    ///< minibatches per epoch (clamped to the batch size)
  double lr = 3e-4;            ///< Adam learning rate (start value when annealed)
  bool anneal_lr = true;       ///< lr decays linearly to 0 over the planned updates
  double adam_eps = 1e-5;      ///< Adam ε
  double gamma = 0.99;         ///< discount
  double gae_lambda = 0.95;    ///< GAE λ
  double clip_coef = 0.2;      ///< surrogate clip ε (ratio kept in [1−ε, 1+ε])
  bool clip_value_loss = true; ///< clip V around V_old by ±clip_coef (CleanRL's clip_vloss)
  bool norm_adv = true;        ///< normalise advantages per minibatch (mean 0, std 1)
  double ent_coef = 0.0;       ///< entropy bonus coefficient
  double vf_coef = 0.5;        ///< value loss coefficient
  double max_grad_norm = 0.5;  ///< global gradient-norm clip over actor, log σ and critic
  std::optional<double> target_kl;  ///< stop the epochs of an update once approx KL exceeds it
  bool normalize_obs = true;   ///< running mean/std observation normalisation (clip: policy.obs_clip)
  bool normalize_reward = true;  ///< divide rewards by the running std of the discounted return
  double reward_clip = 10.0;   ///< clip of scaled rewards (0: off)
  double reward_eps = 1e-8;    ///< variance floor of the return normaliser
  /// Scalar type of the actor and critic inside ppo_update: float (default; about 2× the
  /// update throughput, see docs/ppo.md) or double (the reference path the gradient checks
  /// cover). Rollout inference, log σ, the loss's per-sample math and the saved
  /// policy are double either way; with float the policy's weights are float-representable.
  PpoPrecision update_precision = PpoPrecision::kFloat;
  PolicyNetOptions policy;     ///< actor/critic architecture and initialisation

  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("total_steps", total_steps, "environment steps in total (all envs); a multiple of num_envs",
      Range::at_least(1));
    v("num_steps", num_steps, "steps per environment per rollout", Range::at_least(1));
    v("epochs", epochs, "passes over each batch", Range::at_least(1));
    v("num_minibatches", num_minibatches, "minibatches per epoch", Range::at_least(1));
    v("lr", lr, "Adam learning rate", Range::non_negative());
    v("anneal_lr", anneal_lr, "anneal the learning rate linearly to 0");
    v("adam_eps", adam_eps, "Adam epsilon", Range::positive());
    v("gamma", gamma, "discount factor", Range::closed(0.0, 1.0));
    v("gae_lambda", gae_lambda, "GAE lambda", Range::closed(0.0, 1.0));
    v("clip_coef", clip_coef, "surrogate clipping epsilon", Range::positive());
    v("clip_value_loss", clip_value_loss, "clip the value loss around the old values");
    v("norm_adv", norm_adv, "normalise advantages per minibatch");
    v("ent_coef", ent_coef, "entropy bonus coefficient", Range::non_negative());
    v("vf_coef", vf_coef, "value loss coefficient", Range::non_negative());
    v("max_grad_norm", max_grad_norm, "global gradient norm clip", Range::positive());
    v("target_kl", target_kl, "early-stop KL per update (null: off)", Range::positive());
    v("normalize_obs", normalize_obs, "running mean/std observation normalisation");
    v("normalize_reward", normalize_reward, "scale rewards by the discounted-return std");
    v("reward_clip", reward_clip, "clip of scaled rewards (0: off)", Range::non_negative());
    v("reward_eps", reward_eps, "variance floor of the return normaliser", Range::positive());
    v("update_precision", update_precision,
      "scalar type of the nets in the update: float (fast) or double (reference)");
    v.section("policy", policy, "actor and critic networks");
  }
};

/// Options for a small real-data budget (the model-free baseline at |D| real transitions):
/// CleanRL's defaults except total_steps = budget, num_steps = max(1, 256 / num_envs) (≈ 256
/// samples per update, e.g. 4 envs × 64 steps: |D| = 1000 gives 4 updates of 256, 256, 256 and
/// 232 samples) and num_minibatches = 4 (CleanRL's minibatch of 64). Budget must be a multiple
/// of num_envs (ConfigError otherwise).
PpoOptions ppo_options_for_budget(std::int64_t budget, int num_envs);

/// Diagnostics of one update (one rollout + its epochs).
struct PpoUpdateStats {
  int update = 0;                   ///< 1-based update index
  std::int64_t env_steps = 0;       ///< environment steps collected so far (all envs)
  int batch_size = 0;               ///< samples in this update's rollout
  int episodes = 0;                 ///< episodes that finished during this rollout
  double episode_return = NAN;      ///< mean unscaled return of those episodes (NaN if none)
  double episode_length = NAN;      ///< their mean length
  double policy_loss = 0, value_loss = 0, entropy = 0;  ///< last epoch's minibatch means
  double approx_kl = 0, old_approx_kl = 0, clip_fraction = 0;  ///< means over all minibatches run
  double explained_variance = 0;    ///< 1 − Var(returns − V_old) / Var(returns) over the batch
  double grad_norm = 0;             ///< mean pre-clip global gradient norm
  double lr = 0;                    ///< learning rate used
  double std_mean = 0;              ///< mean σ after the update
  int epochs_run = 0;               ///< < epochs if target_kl stopped early
  double steps_per_s = 0;           ///< env steps of this update / its wall time
  double env_s = 0;                 ///< wall time inside VecEnv::step this update
  double learner_s = 0;             ///< wall time of the policy (rollout inference + update)
};

/// Why train_ppo returned.
enum class PpoStopReason {
  kBudgetReached,     ///< total_steps collected
  kNonFiniteLoss,     ///< a loss or gradient became NaN/inf (the policy before it is kept)
  kCancelled,         ///< the on_update callback returned false
};
/// YAML/JSON names ("budget_reached", "non_finite_loss", "cancelled").
const EnumNames<PpoStopReason>& enum_names(PpoStopReason);

/// What a train_ppo call did.
struct PpoSummary {
  PpoStopReason stop_reason = PpoStopReason::kBudgetReached;
  std::string message;              ///< one line on why it stopped
  std::int64_t env_steps = 0;       ///< environment steps collected
  int updates = 0;
  std::int64_t episodes = 0;        ///< episodes finished
  std::int64_t numerical_failures = 0;  ///< env steps flagged numerical_failure
  double final_return = NAN;        ///< mean return of the last (up to) 20 finished episodes
  double wall_s = 0, env_s = 0, inference_s = 0, update_s = 0;  ///< timings (s)
  /// The summary as a JSON object (for summary.json).
  nlohmann::json to_json() const;
};

/// Optional hooks of train_ppo.
struct PpoCallbacks {
  /// Progress per update: stage "ppo", done/total env steps, metrics (return, kl, ...).
  ProgressCallback progress;
  /// Called after every update; returning false stops training (PpoStopReason::kCancelled).
  std::function<bool(const PpoUpdateStats&)> on_update;
  /// Called after every update (after on_update) with the policy trained so far, for
  /// evaluations during training (e.g. the Dyna trainer's real-env evaluation). Its normaliser
  /// is still live: copy the policy to act with it. Must not change what train_ppo uses.
  std::function<void(const PpoUpdateStats&, const GaussianPolicy&)> on_policy;
};

/// Result of train_ppo: the trained policy (normaliser frozen), the summary and per-update
/// diagnostics.
struct PpoResult {
  GaussianPolicy policy;
  PpoSummary summary;
  std::vector<PpoUpdateStats> history;
};

/// Trains a policy on `env` for exactly options.total_steps environment steps. Rollouts have
/// num_steps steps per env, except the last, which is shortened so that the total is exact
/// (total_steps must be a multiple of env.num_envs(); ConfigError otherwise). The lr anneals over
/// ceil(total_steps / (num_steps · N)) updates. All randomness (initial weights, action noise,
/// minibatch order) comes from Rng(seed).derive("ppo"); the env is reset with `seed`. Same seed,
/// options and env → bit-identical policy. If `initial` is non-null, training continues from a
/// copy of it (its normaliser resumes updating; the Adam state starts fresh) instead of a
/// fresh initialisation.
PpoResult train_ppo(VecEnv& env, const PpoOptions& options, std::uint64_t seed,
                    const PpoCallbacks& callbacks = {}, const GaussianPolicy* initial = nullptr);

/// CSV header of the per-update diagnostics (matching ppo_csv_row), with a trailing newline.
std::string ppo_csv_header();
/// One CSV line of diagnostics, with a trailing newline.
std::string ppo_csv_row(const PpoUpdateStats& stats);

}  // namespace selfmodel
