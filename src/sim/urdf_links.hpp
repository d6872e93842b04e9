#pragma once
// Private: reading one URDF link (inertial, collision shapes, PyBullet's <contact>) into the
// builder's LinkInfo/LinkDesc, with the robot YAML's PyBullet conventions.
#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "sim/robot_model_impl.hpp"

namespace selfmodel {

/// The robot YAML's loadURDF conventions and mesh search path (docs/robots.md).
struct UrdfOptions {
  bool inertia_from_collision = false;  ///< `inertia: collision` (PyBullet's default, flags = 0)
  bool cylinder_hull = false;           ///< `cylinder: hull` (PyBullet's default)
  MeshSearch mesh;                      ///< urdf_dir and package search path
  /// Meshes already read in this load, by resolved path and scale.
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const MeshHulls>> cache;
};

/// Throws RobotError "file: where: rule".
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& where, const std::string& rule);
/// True if all three are finite.
bool finite3(double a, double b, double c);
/// urdfdom rotation as (x, y, z, w).
std::array<double, 4> quat_of(const urdf::Rotation& r);
/// (x, y, z, w) as an Eigen quaternion.
Eigen::Quaterniond eq(const std::array<double, 4>& q);
/// Rejects a non-finite origin.
void check_pose(const std::filesystem::path& file, const std::string& where, const urdf::Pose& p);

/// Reads a link's mass, inertial frame, inertia (from the file or, with `inertia: collision`,
/// from its collision shapes) and collision shapes; throws RobotError naming file and element.
void read_link_physics(const std::filesystem::path& file, const urdf::Link& link, UrdfOptions& options,
                       LinkInfo& info, LinkDesc& desc);

/// The <contact> element of every link that has one (urdfdom drops them), read from the URDF
/// text as PyBullet's UrdfParser reads it; throws RobotError for a malformed element.
std::map<std::string, ContactInfo> read_contact_tags(const std::filesystem::path& file, const std::string& xml);

}  // namespace selfmodel
