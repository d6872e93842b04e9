#pragma once
/// @file
/// Iterative self-modelling under a fixed real-data budget (MBPO's data loop, with PPO trained
/// inside the model as in train_dyna): |D| real transitions are spent first as random motion
/// and then in rounds of real episodes of the current policy (with its exploration noise); the
/// self-model is refitted on all real data so far between rounds, and PPO continues in the new
/// model. The model-free comparison gets exactly the same |D| (docs/dyna.md).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"

namespace selfmodel {

/// The real-data budget of each part: random motion first, then one share per round.
struct RealBudget {
  std::int64_t random = 0;             ///< transitions of random motion (the first ones of the data)
  std::vector<std::int64_t> rounds;    ///< transitions of policy episodes, per round
  /// random + Σ rounds (= |D| exactly).
  std::int64_t total() const;
};

/// Splits |D| = `budget` real transitions: random = max(1, round(random_fraction · budget))
/// capped so every round gets at least 1; the rest split evenly over the rounds (the first
/// rounds take the remainder, one each). ConfigError if budget < rounds + 1.
RealBudget split_real_budget(std::int64_t budget, const IterativeOptions& options);

/// Records exactly `steps` transitions of `policy` acting in BulletVecEnv(robot, env with one
/// world, task) from resets drawn with `seed`: actions sampled with the policy's noise
/// (Rng(seed).derive("policy_data")) or its mean, clipped to [−1, 1]; an episode ends where the
/// task ends it (termination or time limit), the last one is cut at `steps`. The result is a
/// Dataset of the env's state layout (terminated marks task terminations and numerical
/// failures). The policy's normaliser is used frozen. If `episode_returns` is non-null, the
/// task return of every episode that ended within the steps is appended to it. Throws
/// ConfigError if steps < 1 or the policy does not fit the env.
Dataset collect_policy_transitions(std::shared_ptr<const RobotModel> robot,
                                   const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                   const GaussianPolicy& policy, std::int64_t steps,
                                   bool sample_actions, std::uint64_t seed,
                                   std::vector<double>* episode_returns = nullptr);

/// One round of the iterative mode.
struct IterativeRound {
  int round = 0;                      ///< 0: the random-motion fit; r ≥ 1: after policy round r
  std::int64_t added = 0;             ///< real transitions collected in this round
  std::int64_t real_transitions = 0;  ///< real transitions the model of this round is fitted on
  int episodes = 0;                   ///< real episodes of the round that ended within its budget
  double collected_return = 0.0;      ///< their mean task return (NaN: none ended)
  int real_ppo_updates = 0;           ///< PPO updates on the real episodes (ppo_on_real; else 0)
  FitSummary fit;                     ///< the fit of this round's model
  DynaResult dyna;                    ///< PPO in this round's model (its curve and final evaluation)
};

/// What train_dyna_iterative did.
struct IterativeResult {
  DynaResult final;                   ///< the last round's training (final policy, evaluations)
  std::vector<IterativeRound> rounds; ///< R + 1 entries, round 0 first
  Dataset real_data;                  ///< every real transition used (random first, then rounds)
  std::shared_ptr<const SelfModel> model;  ///< the last model
  /// Real transitions used in all (= the budget).
  std::int64_t real_transitions() const { return real_data.num_transitions(); }
};

/// The iterative mode. `random_data` holds at least budget.random transitions of random motion
/// (its first ones are used). Round 0 fits a self-model (model_options, transitions ignored) on
/// them and trains PPO for a 1/(R+1) share of options.ppo.total_steps imagined steps (a multiple
/// of the imagined envs; the last phase takes the remainder); each round r = 1..R collects its
/// share of real transitions with the current policy (collect_policy_transitions), refits on all
/// real data so far and continues PPO from the current policy (train_dyna's `initial`). With
/// options.iterative.ppo_on_real the round's real transitions are those of a model-free PPO
/// phase on the real robot from the current policy (options.ppo with ppo_options_for_budget's
/// rollout size and minibatches, seed …derive("real_ppo")), and the imagined phase continues
/// from the policy it leaves. Seeds:
/// fit r with Rng(seed).derive("iterative").derive(r).derive("fit"), PPO phase r with
/// …derive("ppo"), collection with …derive("collect"). Exactly budget real transitions are used.
/// Throws ConfigError on bad options or too little random data, std::invalid_argument for a
/// null robot or task.
IterativeResult train_dyna_iterative(std::shared_ptr<const RobotModel> robot,
                                     const BulletEnvOptions& real_env,
                                     std::shared_ptr<const Task> task, const Dataset& random_data,
                                     std::int64_t budget, const SelfModelOptions& model_options,
                                     const DynaOptions& options, std::uint64_t seed,
                                     const DynaCallbacks& callbacks = {});

/// The rounds as CSV (header + one row per round): round, added, real_transitions, episodes,
/// collected_return, fit_holdout_loss (ensemble, normalised Δs), imagined_steps (of the phase),
/// imagined_return, real_return (final evaluation of the phase), halt_rate of the phase.
std::string iterative_rounds_csv(const std::vector<IterativeRound>& rounds);
/// iterative_rounds_csv of result.rounds.
inline std::string iterative_rounds_csv(const IterativeResult& result) { return iterative_rounds_csv(result.rounds); }
/// The same as a JSON array of objects (for summary.json).
nlohmann::json iterative_rounds_json(const std::vector<IterativeRound>& rounds);
/// iterative_rounds_json of result.rounds.
inline nlohmann::json iterative_rounds_json(const IterativeResult& result) { return iterative_rounds_json(result.rounds); }

}  // namespace selfmodel
