#pragma once
/// @file
/// One Bullet robot on the env layer, for code with its own loop over a single robot (random-
/// motion collection, action replays): the robot's World and its StateObserver behind one small
/// interface, so that experiment/ steps robots through env/ instead of driving sim::World.
/// Batched training and evaluation use BulletVecEnv (tasks, auto-reset, worker threads).
#include <Eigen/Core>
#include <array>
#include <memory>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/env/world_options.hpp"
#include "selfmodel/sim/link_geometry.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// The physical quantities of one instant of a robot (world frame), as a replay records them.
struct RobotReading {
  std::array<double, 3> position{};         ///< torso centre of mass (m)
  std::array<double, 3> rpy{};              ///< torso roll, pitch, yaw (PyBullet's convention)
  std::array<double, 3> linear_velocity{};  ///< torso COM linear velocity (m/s)
  Eigen::VectorXd q;         ///< motor joint positions (num_motors), rad
  Eigen::VectorXd qd;        ///< motor joint velocities (num_motors), rad/s
  Eigen::VectorXd contacts;  ///< foot contact flags (num_feet), 0 or 1
  Eigen::VectorXd torques;   ///< torques applied during the last step (num_motors), N·m
};

/// One robot instance: a Bullet world plus the observer of a state layout. Not thread-safe;
/// one per thread. Movable, not copyable.
class BulletEnv {
 public:
  /// A world of `robot` with `physics`, observed in `layout` (built for this robot). Throws
  /// std::invalid_argument for a null robot, ConfigError for bad physics options.
  BulletEnv(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& physics,
            const StateLayout& layout);
  ~BulletEnv();
  /// Moves the world (the source is left empty).
  BulletEnv(BulletEnv&&) noexcept;
  /// Moves the world (the source is left empty).
  BulletEnv& operator=(BulletEnv&&) noexcept;

  /// The robot.
  const RobotModel& robot() const;
  /// The state layout of observe().
  const StateLayout& layout() const;
  /// Resets the robot (`rng` is used in ResetMode::kNoisy) and starts an episode of the observer.
  void reset(ResetMode mode, Rng& rng);
  /// One control step with `action` (num_motors, clipped to [-1, 1] by the world). Returns false
  /// when the physics became non-finite (the episode must end; the state is then invalid).
  bool step(const Eigen::Ref<const Eigen::VectorXd>& action);
  /// The current state vector in layout() (layout().dim() values) into `out`; no allocation.
  void observe(Eigen::Ref<Eigen::VectorXd> out);
  /// The current torso pose and velocity, joints, contacts and torques into `out` (its vectors
  /// are sized on first use).
  void read(RobotReading& out) const;
  /// The world pose of every link frame (RobotModel::links() order) into `out` (World::link_poses).
  void link_poses(std::vector<Pose>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace selfmodel
