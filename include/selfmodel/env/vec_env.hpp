#pragma once
/// @file
/// The batched environment interface PPO trains against. Bullet (BulletVecEnv) and the learned
/// self-model (ModelVecEnv) both implement it: the self-model is just another environment.
/// Layout: one column per environment (obs: dim × N, actions: action_dim × N).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "selfmodel/env/state_layout.hpp"

namespace selfmodel {

/// Outputs of one VecEnv::step, sized by the env on the first call (reuse it across steps).
struct VecStep {
  /// Next observations (dim × N). Where an episode ended, the first observation of the next
  /// episode (environments reset themselves), and the last one is in final_obs.
  Eigen::MatrixXd obs;
  /// Last observation of the episode that just ended (dim × N), valid where done(i).
  Eigen::MatrixXd final_obs;
  Eigen::VectorXd reward;                     ///< (N)
  std::vector<std::uint8_t> terminated;       ///< (N) task termination or numerical failure
  std::vector<std::uint8_t> truncated;        ///< (N) time limit reached (bootstrap the value)
  std::vector<std::uint8_t> numerical_failure;  ///< (N) the physics or model produced non-finite values
  Eigen::VectorXd episode_return;             ///< (N) return of the finished episode, where done
  std::vector<int> episode_length;            ///< (N) its length in steps, where done
  /// True if environment i's episode ended at this step.
  bool done(int i) const { return terminated[i] != 0 || truncated[i] != 0; }
  /// Sizes every member for `num_envs` environments of `obs_dim` values.
  void resize(int obs_dim, int num_envs);
  /// Episode bookkeeping every VecEnv shares, for environment i after its next observation was
  /// written to obs.col(i): stores reward (task units) and flags (a numerical failure also
  /// terminates), adds the step to the environment's running totals `running_return` and
  /// `running_length` (steps), and truncates at `max_episode_steps` unless terminated. If the
  /// episode ended, copies obs.col(i) to final_obs.col(i), reports the totals in episode_return
  /// and episode_length, and returns true: the caller then resets environment i (writing the new
  /// first observation into obs.col(i) and zeroing its totals). Touches only entry/column i.
  bool record(int i, double reward, bool terminated, bool numerical_failure, int max_episode_steps,
              double& running_return, int& running_length);
};

/// A batch of N independent environments stepped together.
class VecEnv {
 public:
  virtual ~VecEnv() = default;
  /// Number of parallel environments N (columns of every batch).
  virtual int num_envs() const = 0;
  /// Length of the observation vector (rows of obs).
  virtual int obs_dim() const = 0;
  /// Number of actions per environment (rows of the action batch), each in [-1, 1].
  virtual int action_dim() const = 0;
  /// The layout of the observation vector.
  virtual const StateLayout& layout() const = 0;
  /// Control time step in seconds.
  virtual double control_dt() const = 0;
  /// Resets every environment; environment i draws its randomness from
  /// Rng(seed).derive("env").derive(i). obs: (obs_dim × N).
  virtual void reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) = 0;
  /// Steps every environment with its column of `actions` (action_dim × N, in [−1, 1]; values
  /// outside are clipped). Environments whose episode ends reset themselves.
  virtual void step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) = 0;
};

}  // namespace selfmodel
