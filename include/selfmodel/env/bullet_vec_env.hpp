#pragma once
/// @file
/// N independent Bullet worlds of one robot as a VecEnv, stepped in parallel threads.
#include <memory>

#include "selfmodel/env/task.hpp"
#include "selfmodel/env/vec_env.hpp"
#include "selfmodel/env/world_options.hpp"
#include "selfmodel/sim/world.hpp"

namespace selfmodel {

/// Options of BulletVecEnv: the number of worlds plus WorldOptions (threads, reset_mode, state,
/// physics).
struct BulletEnvOptions : WorldOptions {
  int num_envs = 1;
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("num_envs", num_envs, "environments stepped together", Range::at_least(1));
    visit_worlds(v);
  }
};

/// The real (simulated) robot as a batched environment.
class BulletVecEnv : public VecEnv {
 public:
  /// `task` must have been built for the same layout (make_task with this env's layout()).
  /// Throws std::invalid_argument for a null robot or task (a caller mistake) and ConfigError
  /// for bad options or a task built for another layout.
  BulletVecEnv(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& options,
               std::shared_ptr<const Task> task);
  ~BulletVecEnv() override;

  /// Number of parallel environments N.
  int num_envs() const override;
  /// Length of the observation vector (layout().dim()).
  int obs_dim() const override;
  /// Number of actions (the robot's motors), each in [-1, 1].
  int action_dim() const override;
  /// The layout of the observation vector.
  const StateLayout& layout() const override;
  double control_dt() const override;
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) override;
  void step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) override;

  /// The world of environment i (for trajectories, plots and tests).
  const World& world(int i) const;
  /// Total control steps taken since construction (over all environments).
  std::int64_t total_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace selfmodel
