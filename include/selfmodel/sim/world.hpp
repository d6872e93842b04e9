#pragma once
/// @file
/// One Bullet world holding one robot on a ground plane: the mutable half of the model/data
/// split (RobotModel is shared and immutable, each environment instance owns a World).
/// Physics as pybullet_envs' locomotion envs set it: btMultiBodyDynamicsWorld, gravity -9.8,
/// control step 0.0165 s as 4 substeps, 5 solver iterations, contact ERP 0.9, torque control.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/sim/link_geometry.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// Physics settings; the defaults are what pybullet_envs' locomotion envs set.
struct PhysicsOptions {
  double control_dt = 0.0165;    ///< seconds per control step
  int substeps = 4;              ///< internal steps per control step
  int solver_iterations = 5;
  double gravity = -9.8;         ///< m/s² along world z
  double contact_erp = 0.9;
  double ground_friction = 0.8;
  double ground_restitution = 0.5;
  /// Build one Bullet link for a fixed-joint child and its parent where that is exact: the
  /// merged body keeps at most one link with mass and at most one link with shapes, so
  /// Bullet's per-link damping and the contacts are those of the separate links (rounding
  /// aside). Fewer links make every O(links) Featherstone pass shorter (docs/robots.md, Speed).
  /// The public API (links(), joints, state readers) is unchanged either way.
  bool merge_fixed_links = true;
  /// Throws ConfigError naming the first field out of range.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("control_dt", control_dt, "seconds per control step", Range::positive());
    v("substeps", substeps, "internal physics steps per control step", Range::at_least(1));
    v("solver_iterations", solver_iterations, "constraint solver iterations", Range::at_least(1));
    v("gravity", gravity, "gravity along world z (m/s^2)", Range::any());
    v("contact_erp", contact_erp, "contact error reduction parameter", Range::closed(0.0, 1.0));
    v("ground_friction", ground_friction, "lateral friction of the ground", Range::non_negative());
    v("ground_restitution", ground_restitution, "restitution of the ground", Range::closed(0.0, 1.0));
    v("merge_fixed_links", merge_fixed_links,
      "merge fixed-joint links into their parent's Bullet link where exact (faster, same physics up to rounding)");
  }
};

/// How World::reset places the robot.
enum class ResetMode {
  kZero,   ///< every joint at q = 0, qdot = 0, base at its nominal pose (the reference runs)
  kNoisy,  ///< as kZero, then each motor joint's q ~ U(-reset_noise, reset_noise) (PyBullet reset)
};

/// YAML names of ResetMode values ("zero", "noisy").
inline const EnumNames<ResetMode>& enum_names(ResetMode) {
  static const EnumNames<ResetMode> names{{ResetMode::kZero, "zero"}, {ResetMode::kNoisy, "noisy"}};
  return names;
}

/// A robot in its own Bullet world.
class World {
 public:
  /// A Bullet world holding `robot` on a ground plane, reset to ResetMode::kZero. Throws std::invalid_argument for a null robot, ConfigError for bad options.
  explicit World(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  /// Move (the source is left empty).
  World(World&&) noexcept;
  /// Move assignment.
  World& operator=(World&&) noexcept;

  /// The robot it simulates.
  const RobotModel& robot() const;
  /// The physics settings it was built with.
  const PhysicsOptions& options() const;

  /// Resets the robot (no physics step is taken). `rng` is used only in kNoisy mode.
  void reset(ResetMode mode, Rng& rng);
  /// One control step. A torque motor applies max_torque_i * clip(action_i, -1, 1) held for all
  /// substeps; a dc_motor or position actuator (MotorInfo::actuator) re-evaluates its law at
  /// every substep. action: (num_motors) in [-1, 1]. Afterwards numerically_ok() says whether the state is finite.
  void step(const Eigen::Ref<const Eigen::VectorXd>& action);

  /// False once any state value became non-finite (the episode must end; state is then invalid).
  bool numerically_ok() const;

  // --- State readers (all in world frame unless stated; fill preallocated outputs) ---
  /// Motor joint positions (num_motors), rad (raw btMultiBody coordinates).
  void motor_positions(Eigen::Ref<Eigen::VectorXd> q) const;
  /// Motor joint velocities (num_motors), rad/s.
  void motor_velocities(Eigen::Ref<Eigen::VectorXd> qd) const;
  /// Torques applied during the last step (num_motors), N·m: the mean over its substeps for
  /// dc_motor and position actuators; zeros after reset.
  void applied_torques(Eigen::Ref<Eigen::VectorXd> tau) const;
  /// Torso centre of mass position (m).
  std::array<double, 3> torso_position() const;
  /// Torso orientation quaternion (x, y, z, w).
  std::array<double, 4> torso_orientation() const;
  /// Torso roll, pitch, yaw as PyBullet's getEulerFromQuaternion (R = Rz(yaw) Ry(pitch) Rx(roll)).
  std::array<double, 3> torso_rpy() const;
  /// Torso COM linear velocity (m/s) and angular velocity (rad/s), world frame.
  std::array<double, 3> torso_linear_velocity() const;
  /// Torso angular velocity (world frame, rad/s).
  std::array<double, 3> torso_angular_velocity() const;
  /// Foot contact flags (num_feet), 1 if the foot link has a manifold point with the ground
  /// after the last step (PyBullet's getContactPoints semantics), else 0.
  void foot_contacts(Eigen::Ref<Eigen::VectorXd> contacts) const;
  /// True if the named link currently has a contact point with the ground.
  bool link_touches_ground(int link_index) const;
  /// Mean of the COM world x, y over PyBullet's robot.parts list (every link, massless ones too,
  /// plus the floor at the origin), reproducing the observation quirk of
  /// WalkerBase.calc_state (reset() adds the floor to robot.parts).
  std::array<double, 2> parts_mean_xy() const;
  /// World COM position of every link (links() order), for trajectories and plots.
  void link_positions(std::vector<std::array<double, 3>>& out) const;
  /// World pose of every link frame (URDF link origin, links() order), for viewers: the link's
  /// centre-of-mass frame as simulated, moved back by its URDF inertial origin.
  void link_poses(std::vector<Pose>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace selfmodel
