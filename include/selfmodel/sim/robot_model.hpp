#pragma once
/// @file
/// A robot definition: a URDF file (loaded with urdfdom) plus a small YAML file naming the motors,
/// feet, torso, initial pose, reset noise and alive rule. Parsed and validated once into an
/// immutable RobotModel; every World (one per environment instance) is built from it.
///
/// Robot YAML format (documented with a worked example in docs/robots.md):
/// ```yaml
/// name: hopper                      # optional, defaults to the file stem
/// urdf: hopper.urdf                 # relative to this YAML file
/// torso: torso                      # link whose COM/orientation define the torso state
/// motors:                           # action order = observation order
///   - {joint: thigh_joint, max_torque: 75.0}
///   - {joint: leg_joint,   max_torque: 75.0, actuator: {type: torque}}   # per-motor override
/// actuator: {type: torque}          # default of every motor: torque, dc_motor or position
/// locked: []                        # joints held at a fixed angle (lighter DoF variants)
/// feet: [foot]                      # links reported as foot contacts, in this order
/// base: {position: [0, 0, 0], rpy: [0, 0, 0]}   # initial base pose (floating base only)
/// reset_noise: 0.1                  # joint angles ~ U(-noise, noise) at reset
/// alive: {min_z: 0.8, max_abs_pitch: 1.0, bonus: 1.0, forbidden_contacts: []}
/// collision: {self_collision: true, exclude_all_parents: true}
/// friction: {default: 0.8, links: {}}   # lateral friction per link
/// pybullet: {electricity_cost: -2.0, stall_torque_cost: -0.1, initial_z: null}
/// ```
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace selfmodel {

/// Joint kinds supported by the builder (URDF planar and floating joints are rejected).
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// One link of the multibody, in Bullet's order (parents before children). Units: kg, m, kg·m².
struct LinkInfo {
  std::string name;
  int parent = -1;                           ///< index into RobotModel::links(), -1 for the base
  double mass = 0.0;                         ///< may be 0 for massless intermediate links
  std::array<double, 3> com{};               ///< inertial-frame origin in the link frame (m)
  std::array<double, 3> inertia_diagonal{};  ///< principal inertia in the inertial frame
};

/// One joint (connecting a link to its parent). Angles in rad, positions in m.
struct JointInfo {
  std::string name;
  JointType type = JointType::kFixed;
  int child_link = -1;                   ///< index into RobotModel::links()
  std::array<double, 3> axis{0, 0, 1};   ///< as written in the URDF, not normalised (PyBullet)
  bool limited = false;
  double lower = 0.0, upper = 0.0;
  int dof_index = -1;                    ///< index into the multibody's joint coordinates, -1 if fixed
};

/// How a motor turns its action a in [-1, 1] into a joint torque (docs/robots.md, "Actuators").
enum class ActuatorType {
  /// An ideal torque source: τ = max_torque · clip(a, −1, 1) at any speed (PyBullet's
  /// locomotion robots; the default).
  kTorque,
  /// A DC motor: the command τ_cmd = max_torque · clip(a) (max_torque is the stall torque) is
  /// limited by the torque–speed line, τ ≤ max_torque · (1 − |ω|/no_load_speed) in the
  /// direction of motion, plus the motor's viscous damping −damping · ω.
  kDcMotor,
  /// A position servo (a hobby servo): the action is a target angle in `range`, reached by a PD
  /// loop evaluated at every physics substep, τ = kp (q* − q) − kd ω, limited to ±max_torque,
  /// and a speed limit on the commanded joint velocity.
  kPosition,
};

/// Actuator parameters of one motor (robot YAML `actuator:`, for all motors or per motor).
/// Units: rad, rad/s, N·m (m, m/s, N for prismatic joints).
struct ActuatorInfo {
  ActuatorType type = ActuatorType::kTorque;
  double no_load_speed = 0.0;  ///< dc_motor: speed at which the line reaches 0 torque (> 0)
  double damping = 0.0;        ///< dc_motor: viscous damping (N·m·s/rad, ≥ 0)
  double kp = 0.0;             ///< position: proportional gain (N·m/rad, > 0)
  double kd = 0.0;             ///< position: derivative gain (N·m·s/rad, ≥ 0)
  double max_speed = 0.0;      ///< position: limit on the commanded joint speed (rad/s, > 0)
  /// position: a = −1 targets range_lower, a = +1 range_upper, linearly between (rad); the
  /// joint's URDF limits unless the YAML gives `range`.
  double range_lower = 0.0, range_upper = 0.0;
};

/// A motor: an actuated 1-DoF joint with a torque limit and an actuator model; with the default
/// (torque) actuator, action a in [-1, 1] gives torque = max_torque * clip(a, -1, 1) (N·m, or N
/// for prismatic joints).
struct MotorInfo {
  std::string joint;
  int joint_index = -1;  ///< index into RobotModel::joints()
  double max_torque = 0.0;
  ActuatorInfo actuator;  ///< how the action becomes a torque
};

/// PyBullet's alive rule: +bonus while torso z > min_z and |pitch| < max_abs_pitch and none of
/// forbidden_contacts touches the ground, else -1 (and the pybullet task ends the episode).
struct AliveRule {
  std::optional<double> min_z;
  std::optional<double> max_abs_pitch;
  double bonus = 1.0;
  std::vector<std::string> forbidden_contacts;
};

/// The PyBullet reward's robot-specific constants (WalkerBaseBulletEnv.step:
/// alive bonus rule, electricity and joint-limit costs).
struct PybulletRewardParams {
  double electricity_cost = -2.0;
  double stall_torque_cost = -0.1;
  std::optional<double> initial_z;  ///< fixed initial_z (Humanoid: 0.8); else measured at reset
};

/// Immutable, validated robot description.
class RobotModel {
 public:
  /// The robot's name (robot YAML, else the URDF's <robot name>).
  const std::string& name() const;
  /// The URDF file it was loaded from.
  const std::filesystem::path& urdf_path() const;
  const std::filesystem::path& yaml_path() const;  ///< empty if built from a URDF alone
  /// True if the base is fixed to the world.
  bool fixed_base() const;
  const std::vector<LinkInfo>& links() const;    ///< links()[0] is the base
  const std::vector<JointInfo>& joints() const;  ///< every non-base link's joint, link order
  const std::vector<MotorInfo>& motors() const;  ///< action order
  /// Number of motors m (the action dimension).
  int num_motors() const;
  /// The motors' joint names, in action order.
  std::vector<std::string> motor_names() const;
  /// Names of the foot links, in the order of the contact channels.
  const std::vector<std::string>& foot_links() const;
  /// Number of feet f.
  int num_feet() const;
  /// Name of the torso link (its COM gives position, velocity and orientation).
  const std::string& torso_link() const;
  /// Index of the torso link in links().
  int torso_link_index() const;
  std::array<double, 3> base_position() const;   ///< initial base position (m)
  std::array<double, 4> base_orientation() const;  ///< initial base quaternion (x, y, z, w)
  double reset_noise() const;                    ///< joint-angle noise half-width (rad)
  /// When an episode of this robot ends early (fall detection).
  const AliveRule& alive_rule() const;
  /// Parameters of PyBullet's walker reward for this robot.
  const PybulletRewardParams& pybullet_reward() const;
  /// Total mass of all links (kg).
  double total_mass() const;

  struct Impl;
  /// Internal: built by load_robot.
  explicit RobotModel(std::shared_ptr<const Impl> impl);
  /// Internal: the parsed robot (sim/ only).
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Loads a robot. `name_or_path` is either the name of a shipped robot ("hopper", "ant",
/// "quadruped12", ... resolved under the data directory's configs/robots/<name>.yaml) or a path to
/// a robot YAML file, or a path to a bare URDF file (then every non-fixed joint is a motor with
/// max_torque 1 and no feet). Throws RobotError naming the file, element and rule violated.
std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_path);

/// Names of the shipped robots: the file names (without .yaml) of every configs/robots/*.yaml
/// of the data directories ($SELFMODEL_DATA_DIR, the source tree, the install prefix), in DoF
/// order (motor count, then name). Adding a robot is adding its YAML (and URDF) there. Loads
/// each robot once for its motor count; throws RobotError if one of them does not load.
std::vector<std::string> shipped_robot_names();
/// The YAML file of shipped robot `name`: configs/robots/<name>.yaml in the first data
/// directory holding one (the file load_robot(name) reads), or nullopt.
std::optional<std::filesystem::path> shipped_robot_file(const std::string& name);

}  // namespace selfmodel
