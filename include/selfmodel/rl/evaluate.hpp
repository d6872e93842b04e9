#pragma once
/// @file
/// Policy evaluation on any VecEnv: complete episodes with the mean action (or sampled
/// actions), their returns and a 95 % confidence interval.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "selfmodel/core/stats.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"

namespace selfmodel {

class VecEnv;

/// Returns of evaluation episodes.
struct PolicyEvaluation {
  std::vector<double> returns;  ///< one per episode, in episode order
  std::vector<int> lengths;     ///< steps per episode
  ConfidenceInterval ci;        ///< mean return with a 95 % Student-t interval (NaN bounds if < 2)
  /// {"episodes", "mean_return", "ci95": [lo, hi], "stddev", "returns", "lengths"}.
  nlohmann::json to_json() const;
};

/// Called with (env index, episode index, step) right after a reset (step 0) and after every
/// step that did not end the episode — i.e. whenever the env's state is that episode's current
/// state (ended episodes are reset by the env before step() returns).
using EvalObserver = std::function<void(int env, int episode, int step)>;

/// Any controller: fills actions (action_dim × N) for raw observations obs (obs_dim × N).
/// Actions are clipped to [−1, 1] afterwards.
using ActionFunction = std::function<void(const Eigen::MatrixXd& obs, Eigen::MatrixXd& actions)>;

/// As evaluate_policy, with actions from `act` (same rounds and reset seeds; `act` draws its
/// own randomness, if any). episodes ≥ 1.
PolicyEvaluation evaluate_actions(VecEnv& env, const ActionFunction& act, int episodes,
                                  std::uint64_t seed, const EvalObserver& observer = {});

/// The seed with which evaluate_policy and evaluate_actions reset the env in round `round`
/// (>= 0): Rng(seed).derive("eval").derive(round).next_u64(). A run that resets a VecEnv with
/// eval_reset_seed(seed) starts its env i where evaluation episode round·N + i starts.
std::uint64_t eval_reset_seed(std::uint64_t seed, int round = 0);

/// Runs `episodes` complete episodes, env.num_envs() at a time: round k resets the env with
/// seed eval_reset_seed(seed, k) and steps until every env has finished
/// one episode (extra episodes of the last round are ignored). Actions are the policy's mean
/// if `deterministic`, else sampled from Rng(seed).derive("eval/noise"), clipped to [−1, 1].
/// The policy's normaliser is used as is (frozen after load_policy). episodes ≥ 1.
PolicyEvaluation evaluate_policy(VecEnv& env, GaussianPolicy& policy, int episodes, std::uint64_t seed,
                                 bool deterministic = true, const EvalObserver& observer = {});

}  // namespace selfmodel
