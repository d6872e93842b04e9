#pragma once
/// @file
/// What a viewer needs of a robot's bodies: the world pose of every link frame, the collision
/// shapes drawn on them (meshes as triangles) and forward kinematics from a torso pose and the
/// motor joint positions (docs/viewer.md). Poses are URDF link frames, not inertial frames.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// A rigid pose: position (m) and orientation quaternion (x, y, z, w), world frame unless stated.
struct Pose {
  std::array<double, 3> position{};
  std::array<double, 4> orientation{0, 0, 0, 1};
};

/// One collision shape of a link, as drawn: posed in the link frame (URDF <collision> origin).
struct LinkShape {
  /// kCylinder and kCapsule run along the origin's z axis; kMesh is a triangle list.
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kMesh };
  Kind kind = Kind::kSphere;
  Pose origin;                                   ///< shape frame in the link frame
  double radius = 0.0;                           ///< sphere, cylinder, capsule (m)
  double length = 0.0;                           ///< cylinder, capsule: distance between end centres (m)
  std::array<double, 3> half_extents{};          ///< box (m)
  std::vector<std::array<double, 3>> vertices;   ///< kMesh: the convex hull's vertices (m, shape frame)
  std::vector<std::array<int, 3>> triangles;     ///< kMesh: indices into vertices
};

/// The collision shapes of every link (outer index: RobotModel::links() order). A mesh becomes
/// one kMesh shape per convex hull the simulation uses (the hull's faces, fan-triangulated), a
/// cylinder built as PyBullet's 32-point hull is drawn as an exact cylinder.
std::vector<std::vector<LinkShape>> link_shapes(const RobotModel& robot);

/// Forward kinematics: the world pose of every link frame (links() order, into `links`) of a
/// robot whose torso centre-of-mass frame is at `torso` (as World::torso_position and
/// torso_orientation report it) and whose motor joints are at `motor_q` (num_motors, rad, or m
/// for prismatic joints; action order). Passive (non-motor) movable joints are taken at 0; locked
/// joints are fixed at their lock angles. Throws ConfigError if motor_q has not num_motors values.
void forward_kinematics(const RobotModel& robot, const Pose& torso,
                        const Eigen::Ref<const Eigen::VectorXd>& motor_q, std::vector<Pose>& links);

/// The quaternion (x, y, z, w) of roll, pitch, yaw as PyBullet's getQuaternionFromEuler
/// (R = Rz(yaw) Ry(pitch) Rx(roll)), rad.
std::array<double, 4> quaternion_from_rpy(double roll, double pitch, double yaw);

}  // namespace selfmodel
