// URDF reading: the file's text with hostile-input checks, urdfdom's parse with its console
// errors captured, then our own checks of every link and joint (see urdf_parse.hpp).
#include "sim/urdf_parse.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/input_limits.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxFileBytes = 16u << 20;  // 16 MiB
constexpr int kMaxLinks = 1024;

}  // namespace

std::string read_text(const fs::path& file, const char* what) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw RobotError(file.string() + ": " + what + " file not found");
  if (fs::is_directory(file, ec)) throw RobotError(file.string() + ": " + what + " path is a directory");
  const auto size = fs::file_size(file, ec);
  if (ec) throw RobotError(file.string() + ": cannot read " + what + " file: " + ec.message());
  if (size > kMaxFileBytes)
    throw RobotError(file.string() + ": " + what + " file too large (" + std::to_string(size) +
                     " bytes, limit " + std::to_string(kMaxFileBytes) + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RobotError(file.string() + ": cannot open " + what + " file");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw RobotError(file.string() + ": " + what + " file is empty");
  return text;
}

// Hostile-input checks before urdfdom's (recursive) XML parser or yaml-cpp sees the text: valid
// UTF-8 without control bytes, then bounded XML element nesting and count, or YAML nesting.
void check_before_parse(const fs::path& file, const std::string& text, bool xml) {
  std::string problem = check_utf8_text(text);
  if (problem.empty()) problem = xml ? check_xml_structure(text) : check_yaml_nesting(text);
  if (problem.empty() && xml) problem = check_urdf_link_cycles(text);
  if (!problem.empty()) throw RobotError(file.string() + ": " + problem);
}

namespace {

// ---- console_bridge capture (urdfdom reports problems there and may still return a model) ----
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};
std::mutex g_console_mutex;

// Joint names in the order they appear in the file (urdfdom keeps them in a std::map).
std::vector<std::string> joint_file_order(const std::string& xml) {
  std::vector<std::string> names;
  static const std::regex re(R"(<joint\b[^>]*?\bname\s*=\s*["']([^"']*)["'])");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1].str());
  return names;
}

}  // namespace

// Names go into every output file: each must be valid UTF-8 (XML character references such as
// &#xD800; and file names can produce invalid bytes even in a valid file).
void check_names_utf8(const fs::path& file, const std::string& robot_name, const ParsedUrdf& u) {
  auto check = [&](const std::string& what, const std::string& name) {
    const std::string problem = check_utf8_text(name);
    if (!problem.empty()) throw RobotError(file.string() + ": " + what + " is not valid UTF-8 text (" + problem + ")");
  };
  check("the robot name", robot_name);
  check("the URDF <robot> name", u.robot_name);
  for (const auto& l : u.links) check("a link name", l.name);
  for (const auto& j : u.joints) check("a joint name", j.name);
}

namespace {

// urdfdom's model of `xml` (its console errors captured), after the checks that come before
// our own reading: <capsule> (urdfdom drops it silently), parser errors, the link count.
urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const fs::path& file, const std::string& xml) {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(g_console_mutex);
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.errors.push_back(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    errors = handler.errors;
  }
  if (xml.find("<capsule") != std::string::npos)
    fail(file, "<geometry><capsule>",
         "urdfdom does not parse <capsule> (it silently drops every collision of that link); use a "
         "<cylinder> collision named 'capsule' or 'capsule_z' (docs/robots.md)");
  if (!model || !errors.empty()) {
    std::string msg = errors.empty() ? "not a valid URDF" : errors.front();
    for (std::size_t i = 1; i < errors.size() && i < 4; ++i) msg += "; " + errors[i];
    fail(file, "URDF parser", "rejected: " + msg);
  }
  if (model->links_.empty()) fail(file, "<robot>", "no links");
  if (static_cast<int>(model->links_.size()) > kMaxLinks)
    fail(file, "<robot>", "too many links (" + std::to_string(model->links_.size()) + ", limit " +
                              std::to_string(kMaxLinks) + ")");
  return model;
}

// Our own tree, from the joints in file order (never trusting urdfdom's parent pointers):
// `children` gets each link's child joints in file order; returns the one root link.
std::string link_tree(const fs::path& file, const std::string& xml, const urdf::ModelInterface& model,
                      std::map<std::string, std::vector<urdf::JointConstSharedPtr>>& children) {
  std::map<std::string, int> parent_count;
  std::vector<std::string> order = joint_file_order(xml);
  std::set<std::string> seen;
  std::vector<urdf::JointConstSharedPtr> joints;
  for (const auto& n : order) {
    auto it = model.joints_.find(n);
    if (it != model.joints_.end() && seen.insert(n).second) joints.push_back(it->second);
  }
  for (const auto& [n, j] : model.joints_)
    if (seen.insert(n).second) joints.push_back(j);
  for (const auto& j : joints) {
    const std::string where = "joint '" + j->name + "'";
    if (!model.getLink(j->parent_link_name)) fail(file, where, "parent link '" + j->parent_link_name + "' does not exist");
    if (!model.getLink(j->child_link_name)) fail(file, where, "child link '" + j->child_link_name + "' does not exist");
    if (j->parent_link_name == j->child_link_name) fail(file, where, "a joint's parent and child must differ (cycle)");
    if (++parent_count[j->child_link_name] > 1)
      fail(file, where, "link '" + j->child_link_name + "' has more than one parent joint (not a tree)");
    children[j->parent_link_name].push_back(j);
  }
  std::vector<std::string> roots;
  for (const auto& [n, l] : model.links_)
    if (!parent_count.count(n)) roots.push_back(n);
  if (roots.size() != 1) {
    std::string list;
    for (const auto& r : roots) list += (list.empty() ? "" : ", ") + r;
    fail(file, "<robot>", "the links must form one tree with exactly one root (found " +
                              std::to_string(roots.size()) + " roots" + (list.empty() ? " (cycle)" : ": " + list) + ")");
  }
  return roots[0];
}

// The joint `j` above link `index` (its origin into `desc`); a movable joint takes the next DoF
// index from `num_dofs`.
JointInfo read_joint(const fs::path& file, const urdf::Joint& j, int index, LinkDesc& desc, int& num_dofs) {
  const std::string where = "joint '" + j.name + "'";
  check_pose(file, where + " <origin>", j.parent_to_joint_origin_transform);
  const auto& o = j.parent_to_joint_origin_transform;
  desc.joint_xyz = {o.position.x, o.position.y, o.position.z};
  desc.joint_quat = quat_of(o.rotation);
  JointInfo ji;
  ji.name = j.name;
  ji.child_link = index;
  switch (j.type) {
    case urdf::Joint::FIXED: ji.type = JointType::kFixed; break;
    case urdf::Joint::REVOLUTE: ji.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: ji.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: ji.type = JointType::kPrismatic; break;
    case urdf::Joint::PLANAR: fail(file, where, "planar joints are not supported");
    case urdf::Joint::FLOATING: fail(file, where, "floating joints are not supported (a free root is implied)");
    default: fail(file, where, "unknown joint type");
  }
  if (j.dynamics && (j.dynamics->damping != 0.0 || j.dynamics->friction != 0.0))
    fail(file, where + " <dynamics>",
         "joint damping and friction are not supported (found damping " + std::to_string(j.dynamics->damping) +
             ", friction " + std::to_string(j.dynamics->friction) + "); remove them or set them to 0");
  if (ji.type != JointType::kFixed) {
    if (!finite3(j.axis.x, j.axis.y, j.axis.z)) fail(file, where + " <axis>", "axis must be finite numbers");
    if (j.axis.x == 0 && j.axis.y == 0 && j.axis.z == 0) fail(file, where + " <axis>", "axis must be non-zero");
    ji.axis = {j.axis.x, j.axis.y, j.axis.z};  // not normalised (PyBullet)
    ji.dof_index = num_dofs++;
  }
  if (ji.type == JointType::kRevolute || ji.type == JointType::kPrismatic) {
    if (!j.limits) fail(file, where, "revolute and prismatic joints need a <limit>");
    const auto& L = *j.limits;
    if (!std::isfinite(L.lower) || !std::isfinite(L.upper))
      fail(file, where + " <limit>", "lower and upper must be finite numbers");
    if (L.lower > L.upper)
      fail(file, where + " <limit>", "lower must be <= upper (found lower " + std::to_string(L.lower) +
                                         " > upper " + std::to_string(L.upper) + ")");
    if (!std::isfinite(L.effort) || L.effort < 0) fail(file, where + " <limit>", "effort must be a finite number >= 0");
    if (!std::isfinite(L.velocity) || L.velocity < 0)
      fail(file, where + " <limit>", "velocity must be a finite number >= 0");
    ji.limited = true;
    ji.lower = L.lower;
    ji.upper = L.upper;
  }
  return ji;
}

// A massless link on a movable joint needs mass somewhere below it, else its articulated
// inertia is singular (Bullet would produce NaN); and the robot needs some mass.
void check_masses(const fs::path& file, const ParsedUrdf& out) {
  std::vector<double> subtree(out.links.size(), 0.0);
  for (int i = static_cast<int>(out.links.size()) - 1; i >= 0; --i) {
    subtree[i] += out.links[i].mass;
    if (out.links[i].parent >= 0) subtree[out.links[i].parent] += subtree[i];
  }
  for (std::size_t i = 1; i < out.links.size(); ++i) {
    const auto& j = out.joints[i - 1];
    if (j.type != JointType::kFixed && subtree[i] <= 0.0)
      fail(file, "link '" + out.links[i].name + "'",
           "massless link with nothing massive below it on movable joint '" + j.name +
               "' (massless links are allowed only as intermediates)");
  }
  if (out.total_mass <= 0.0) fail(file, "<robot>", "the robot has no mass");
}

}  // namespace

ParsedUrdf parse_urdf(const fs::path& file, UrdfOptions& options) {
  const std::string xml = read_text(file, "URDF");
  check_before_parse(file, xml, true);
  options.mesh.urdf_dir = file.parent_path();
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(file, xml);
  std::map<std::string, std::vector<urdf::JointConstSharedPtr>> children;
  const std::string root = link_tree(file, xml, *model, children);

  const std::map<std::string, ContactInfo> contacts = read_contact_tags(file, xml);
  ParsedUrdf out;
  out.robot_name = model->getName();
  // Iterative pre-order DFS (children in file order): Bullet's link order.
  struct Item {
    std::string link;
    int parent;
    urdf::JointConstSharedPtr joint;
  };
  std::vector<Item> stack{{root, -1, nullptr}};
  std::set<std::string> visited;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (!visited.insert(it.link).second) fail(file, "link '" + it.link + "'", "reached twice (cycle)");
    const auto link = model->getLink(it.link);
    LinkInfo info;
    info.name = it.link;
    info.parent = it.parent;
    LinkDesc desc;
    read_link_physics(file, *link, options, info, desc);
    if (auto c = contacts.find(it.link); c != contacts.end()) {
      desc.contact = c->second;
      if (desc.contact.lateral_friction) desc.friction = *desc.contact.lateral_friction;
    }
    const int index = static_cast<int>(out.links.size());
    if (it.joint) out.joints.push_back(read_joint(file, *it.joint, index, desc, out.num_dofs));
    out.total_mass += info.mass;
    out.links.push_back(info);
    out.desc.push_back(desc);
    auto cit = children.find(it.link);
    if (cit != children.end())
      for (auto r = cit->second.rbegin(); r != cit->second.rend(); ++r)
        stack.push_back({(*r)->child_link_name, index, *r});
  }
  if (visited.size() != model->links_.size())
    fail(file, "<robot>", "some links are not connected to the root (cycle or disconnected part)");
  out.fixed_base = out.links[0].mass == 0.0;
  check_masses(file, out);
  return out;
}

}  // namespace selfmodel
