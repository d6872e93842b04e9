#pragma once
// Private: reading and checking a URDF file into the builder's links and joints (urdf_parse.cpp),
// before robot_model.cpp applies the robot YAML (locked joints, motors, feet) to it.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/robot_model_impl.hpp"
#include "sim/urdf_links.hpp"

namespace selfmodel {

/// A URDF as read: links in depth-first order (index 0 = root) and their joints
/// (joints[i] belongs to links[i + 1]), with the builder data of every link.
struct ParsedUrdf {
  std::string robot_name;
  bool fixed_base = false;
  std::vector<LinkInfo> links;
  std::vector<JointInfo> joints;
  std::vector<LinkDesc> desc;
  double total_mass = 0.0;
  int num_dofs = 0;
};

/// The whole text of a robot file (`what` names it in messages: "URDF", "robot YAML"); throws
/// RobotError if it is missing, a directory, larger than 16 MiB or empty.
std::string read_text(const std::filesystem::path& file, const char* what);

/// Hostile-input checks before urdfdom (xml = true) or yaml-cpp sees `text`; throws RobotError.
void check_before_parse(const std::filesystem::path& file, const std::string& text, bool xml);

/// Throws RobotError if the robot name or a link or joint name is not valid UTF-8 text.
void check_names_utf8(const std::filesystem::path& file, const std::string& robot_name, const ParsedUrdf& u);

/// Reads and validates a URDF (urdfdom, then our own checks on every link and joint); sets
/// options.mesh.urdf_dir to the file's folder. Throws RobotError naming file and element.
ParsedUrdf parse_urdf(const std::filesystem::path& file, UrdfOptions& options);

}  // namespace selfmodel
