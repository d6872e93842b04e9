#pragma once
// Private: the parsed robot behind RobotModel (shared by robot_model.cpp, urdf_parse.cpp and the world's build stages, world*.cpp).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "selfmodel/sim/robot_model.hpp"
#include "sim/mesh.hpp"

namespace selfmodel {

/// One collision shape of a link, posed in the link frame.
struct ShapeDesc {
  /// kCylinder: btCylinderShapeZ (`cylinder: exact`); kCylinderHull: PyBullet's 32-vertex
  /// btConvexHullShape (`cylinder: hull`); kMesh: convex hulls of a mesh file.
  enum class Kind { kSphere, kBox, kCylinder, kMultiSphere, kCapsuleZ, kCylinderHull, kMesh };
  Kind kind = Kind::kSphere;
  double radius = 0.0;
  double length = 0.0;                      ///< cylinder / capsule: distance between the end centres
  std::array<double, 3> half_extents{};     ///< box
  std::array<double, 3> xyz{};              ///< collision origin in the link frame
  std::array<double, 4> quat{0, 0, 0, 1};   ///< (x, y, z, w)
  std::shared_ptr<const MeshHulls> mesh;    ///< kMesh
};

/// A link's URDF <contact> element (PyBullet's extension); unset values keep Bullet's defaults.
struct ContactInfo {
  std::optional<double> lateral_friction, rolling_friction, spinning_friction, restitution;
  std::optional<double> stiffness, damping;  ///< applied only as a pair (PyBullet)
  bool friction_anchor = false;
};

/// Builder data of one link (links()[i] <-> link_desc[i]).
struct LinkDesc {
  std::array<double, 3> joint_xyz{};            ///< parent link frame -> this link frame (URDF origin)
  std::array<double, 4> joint_quat{0, 0, 0, 1};
  std::array<double, 3> inertial_xyz{};         ///< inertial frame in the link frame
  std::array<double, 4> inertial_quat{0, 0, 0, 1};
  std::vector<ShapeDesc> shapes;
  double friction = 0.8;
  ContactInfo contact;
};

struct LockedJoint {
  std::string joint;
  double angle = 0.0;
};

/// Principal axes of a symmetric inertia tensor: tensor = rotation * diag(moments) * rotation^T,
/// rotation proper (det +1). PyBullet's convention (btMatrix3x3::diagonalize, Jacobi).
struct PrincipalAxes {
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// Diagonalises `inertia` as PyBullet's URDF importer does (see PrincipalAxes).
PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia);

struct RobotModel::Impl {
  std::string name;
  std::filesystem::path urdf_path;
  std::filesystem::path yaml_path;
  bool fixed_base = false;
  std::vector<LinkInfo> links;
  std::vector<JointInfo> joints;  // joints[i] belongs to links[i + 1]
  std::vector<MotorInfo> motors;
  std::vector<std::string> feet;
  std::vector<int> foot_link_indices;
  std::string torso;
  int torso_index = 0;
  std::array<double, 3> base_position{};
  std::array<double, 4> base_orientation{0, 0, 0, 1};
  double reset_noise = 0.0;
  AliveRule alive;
  PybulletRewardParams reward;
  std::vector<LinkDesc> link_desc;
  bool self_collision = false;
  bool exclude_all_parents = true;
  // PyBullet's setPhysicsEngineParameter(deterministicOverlappingPairs): pybullet_envs sets 1 (the
  // MJCF robots' references), a plain PyBullet client keeps Bullet's default 0 (docs/robots.md).
  bool deterministic_overlapping_pairs = true;
  std::vector<LockedJoint> locked;
  std::vector<int> forbidden_contact_links;
  double total_mass = 0.0;
  int num_dofs = 0;
};

}  // namespace selfmodel
