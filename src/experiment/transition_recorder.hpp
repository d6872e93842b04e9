#pragma once
// Records the transitions of one real environment into a Dataset, step by step: shared by
// collect_policy_transitions (a fixed policy acting) and RecordingVecEnv (PPO learning on the
// real robot in the iterative mode's hybrid rounds), so both write the same Dataset layout.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/vec_env.hpp"
#include "selfmodel/model/dataset.hpp"

namespace selfmodel::iterative_detail {

/// Collects `steps` transitions of a one-world env: add() once per step, then finish().
class TransitionRecorder {
 public:
  /// `env` gives the state layout, action names and control step; `seed` is stored in the data.
  TransitionRecorder(const BulletVecEnv& env, const std::string& robot, const std::vector<std::string>& action_names,
                     std::int64_t steps, std::uint64_t seed);
  /// Records step t: state `obs` (obs_dim), the action applied (already clipped to [−1, 1])
  /// and column 0 of the env's step output. Throws Error beyond `steps`.
  void add(const Eigen::Ref<const Eigen::VectorXd>& obs, const Eigen::Ref<const Eigen::VectorXd>& action,
           const VecStep& out);
  /// Transitions recorded so far.
  std::int64_t size() const { return t_; }
  /// Task returns of the episodes that ended so far.
  const std::vector<double>& episode_returns() const { return returns_; }
  /// The Dataset (validated); throws Error unless exactly `steps` transitions were added.
  Dataset finish();

 private:
  Dataset d_;
  std::int64_t steps_ = 0, t_ = 0;
  std::vector<double> returns_;
};

/// A one-world real env that records every transition it steps (for PPO on the real robot):
/// the observation before the step, the action clipped to [−1, 1], the next observation (the
/// episode's last one where it ended). PPO sees the wrapped env unchanged.
class RecordingVecEnv : public VecEnv {
 public:
  /// `env` must have one world and outlive this object.
  RecordingVecEnv(BulletVecEnv& env, TransitionRecorder& recorder);
  int num_envs() const override { return 1; }
  int obs_dim() const override { return env_.obs_dim(); }
  int action_dim() const override { return env_.action_dim(); }
  const StateLayout& layout() const override { return env_.layout(); }
  double control_dt() const override { return env_.control_dt(); }
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) override;
  void step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) override;

 private:
  BulletVecEnv& env_;
  TransitionRecorder& recorder_;
  Eigen::VectorXd obs_, act_;
};

}  // namespace selfmodel::iterative_detail
