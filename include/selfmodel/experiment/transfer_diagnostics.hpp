#pragma once
/// @file
/// Why a policy trained in the self-model does or does not work on the robot: the self-model's
/// error along the policy's own real trajectories (one-step and open-loop, against the step
/// index) and the imagined and real trajectories of the same policy from the same start state,
/// side by side (docs/dyna.md, "Diagnostics").
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// One episode seen twice: on the robot and in the self-model, from the same start state.
struct PairedEpisode {
  Eigen::MatrixXd real_states;      ///< S × (T+1): the real states, start first
  Eigen::MatrixXd real_actions;     ///< A × T: the policy's (mean, clipped) actions on the robot
  std::vector<double> real_rewards; ///< T task rewards on the robot
  Eigen::MatrixXd imagined_states;  ///< S × (T'+1): the same policy closed-loop in the model
  std::vector<double> imagined_rewards;  ///< T' task rewards in the model (guards applied)
  /// ‖ŝ_{t+1} − s_{t+1}‖ for the model's one-step prediction from the real (s_t, a_t): RMS over
  /// state values in units of the model's Δs standard deviation (T values).
  std::vector<double> one_step_error;
  /// The model run open-loop on the real actions from the real start: RMS over state values of
  /// (ŝ_t − s_t) / σ_s (σ_s: the model's input normaliser), t = 1..T (T values).
  std::vector<double> open_loop_error;
};

/// The diagnosis of one policy.
struct TransferDiagnosis {
  std::vector<PairedEpisode> episodes;
  std::vector<std::string> state_names;  ///< S names of the state values
  /// Per step index t: the mean over the episodes that reached it of one_step_error and
  /// open_loop_error, and how many did.
  std::vector<double> mean_one_step, mean_open_loop;
  std::vector<int> reached;
  double real_return = 0.0, imagined_return = 0.0;  ///< means over the episodes
};

/// The real half only: `episodes` deterministic (mean-action) episodes of `policy` on
/// BulletVecEnv(robot, env with num_envs = episodes, task), resets drawn with `seed` (env i is
/// reset with Rng(seed).derive("env").derive(i)); fills real_states, real_actions and
/// real_rewards of each episode. Throws ConfigError for episodes < 1 or a policy of other
/// dimensions, std::invalid_argument for a null robot or task.
std::vector<PairedEpisode> run_policy_episodes(std::shared_ptr<const RobotModel> robot,
                                               const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                               const GaussianPolicy& policy, int episodes, std::uint64_t seed);

/// Runs `episodes` deterministic (mean-action) episodes of `policy` on BulletVecEnv(robot, env,
/// task), resets drawn with `seed`; for each, the same policy closed-loop in ModelVecEnv(model,
/// task) from the same start state (member_mode and guards from `model_env`, num_envs and start
/// overridden; the clip box from `data`, whose start states are replaced), and the model's
/// one-step and open-loop errors along the real trajectory. Throws ConfigError on layout
/// mismatches or episodes < 1, std::invalid_argument for a null robot, task or model.
TransferDiagnosis diagnose_transfer(std::shared_ptr<const RobotModel> robot,
                                    const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                    std::shared_ptr<const SelfModel> model, const ModelEnvData& data,
                                    const ModelEnvOptions& model_env, const GaussianPolicy& policy,
                                    int episodes, std::uint64_t seed);

/// Writes diagnostics.csv (step, one_step_error, open_loop_error, episodes reaching the step),
/// paired_trajectories.csv (episode, source real|imagined, step, reward, return so far, every
/// state value), errors.svg (both errors against the step) and returns.svg (return so far,
/// real and imagined, per episode) into `dir` (which must exist), atomically. Throws IoError
/// if a file cannot be written.
void write_transfer_diagnosis(const std::filesystem::path& dir, const TransferDiagnosis& d,
                              const std::string& title);

}  // namespace selfmodel
