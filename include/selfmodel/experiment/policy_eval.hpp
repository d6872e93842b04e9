#pragma once
/// @file
/// Evaluation of a trained policy on the real (simulated) robot: deterministic mean-action
/// episodes, returns with a confidence interval, and optionally the torso trajectories with
/// their CSV and SVG plots (the paper's Figures 4 and 5: the path seen from above; height over
/// time).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"

namespace selfmodel {

/// Options of evaluate_in_real_env.
struct RealEvalOptions {
  int episodes = 10;               ///< complete episodes to run
  int num_envs = 10;               ///< environments stepped together (clamped to episodes)
  int threads = 1;                 ///< worker threads of the env (results do not depend on it)
  bool deterministic = true;       ///< mean action (false: sample from the policy)
  bool record_trajectories = false;  ///< keep the torso COM position of every step
};

/// The torso COM path of one episode: positions after the reset and after every step except
/// the last (the env resets itself when the episode ends). Units: s and m.
struct TorsoTrajectory {
  int episode = 0;
  std::vector<double> t, x, y, z;
};

/// Result of evaluate_in_real_env.
struct RealEvalResult {
  PolicyEvaluation evaluation;
  std::vector<TorsoTrajectory> trajectories;  ///< one per episode if recorded
};

/// Runs the policy on `robot` with a BulletVecEnv built from `env` (num_envs and threads taken
/// from `options`) and the task from `task`. Seeds as evaluate_policy. Throws ConfigError if
/// the policy's dimensions do not match the env or the options are bad (episodes < 1).
RealEvalResult evaluate_in_real_env(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& env,
                                    const TaskOptions& task, GaussianPolicy& policy,
                                    const RealEvalOptions& options, std::uint64_t seed);

/// Controllers without a trained policy, for baselines.
enum class Baseline {
  kRandom,  ///< uniform random actions in [−1, 1] (as the random-motion data collection)
  kZero,    ///< all actions 0 ("no policy": the motors hold their targets at zero)
};
/// YAML/CLI names ("random", "zero").
inline const EnumNames<Baseline>& enum_names(Baseline) {
  static const EnumNames<Baseline> names{{Baseline::kRandom, "random"}, {Baseline::kZero, "zero"}};
  return names;
}

/// The baseline as an ActionFunction; kRandom draws from Rng(seed).derive("eval/noise").
ActionFunction baseline_actions(Baseline baseline, std::uint64_t seed);

/// As evaluate_in_real_env with a baseline controller instead of a policy (options.deterministic
/// is ignored). Same episodes and reset seeds as a policy evaluated with the same seed. Throws
/// ConfigError on bad options.
RealEvalResult evaluate_baseline_in_real_env(std::shared_ptr<const RobotModel> robot,
                                             const BulletEnvOptions& env, const TaskOptions& task,
                                             Baseline baseline, const RealEvalOptions& options,
                                             std::uint64_t seed);

/// Writes "episode,step,t,x,y,z" rows for every trajectory (atomically; IoError on failure).
void write_trajectories_csv(const std::filesystem::path& path,
                            const std::vector<TorsoTrajectory>& trajectories);
/// Writes `dir`/path.svg (x–y path from above, equal axes) and `dir`/height.svg (z over time).
/// Throws IoError if a file cannot be written.
void write_trajectory_plots(const std::filesystem::path& dir,
                            const std::vector<TorsoTrajectory>& trajectories, const std::string& title);

}  // namespace selfmodel
