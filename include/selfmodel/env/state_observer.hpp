#pragma once
/// @file
/// Reading a Bullet World into a state vector of a StateLayout: the one place where env meets
/// sim's World (BulletVecEnv and the data collection use it; the layout, the tasks and VecEnv
/// do not need it).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "selfmodel/sim/world.hpp"

namespace selfmodel {

/// Per-episode memory of the observer (PyBullet's initial_z and the one-step contact lag).
struct ObserverMemory {
  double initial_z = 0.0;
  bool started = false;
  Eigen::VectorXd prev_contacts;  ///< (num_feet)
};

/// Reads a World into a state vector of a given layout. Holds preallocated scratch space, so
/// observe() does not allocate.
class StateObserver {
 public:
  /// An observer of `robot` for `layout` (joint ranges for PyBullet's scaled joints taken from the robot).
  StateObserver(const RobotModel& robot, const StateLayout& layout);
  /// Starts an episode: records initial_z and clears the contact lag. Call right after reset.
  void begin_episode(const World& world, ObserverMemory& memory);
  /// Writes the current state of `world` into `out` (layout.dim()).
  void observe(const World& world, ObserverMemory& memory, Eigen::Ref<Eigen::VectorXd> out);
  /// PyBullet's walk_target_dist (m) to the target at (1000, 0), from the parts mean
  /// (WalkerBase.calc_state).
  static double walk_target_distance(const World& world);

 private:
  StateLayout layout_;
  std::vector<double> lower_, upper_;
  std::optional<double> fixed_initial_z_;
  Eigen::VectorXd q_, qd_, contacts_;
};

}  // namespace selfmodel
