// Robot loading: robot YAML (yaml-cpp) + URDF (urdfdom), validated before anything reaches Bullet.
#include "selfmodel/sim/robot_model.hpp"
#include "selfmodel/sim/link_geometry.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/input_limits.hpp"
#include "sim/robot_model_impl.hpp"
#include "sim/urdf_links.hpp"
#include "sim/urdf_parse.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------------------
// RobotModel accessors
const std::string& RobotModel::name() const { return impl_->name; }
const fs::path& RobotModel::urdf_path() const { return impl_->urdf_path; }
const fs::path& RobotModel::yaml_path() const { return impl_->yaml_path; }
bool RobotModel::fixed_base() const { return impl_->fixed_base; }
const std::vector<LinkInfo>& RobotModel::links() const { return impl_->links; }
const std::vector<JointInfo>& RobotModel::joints() const { return impl_->joints; }
const std::vector<MotorInfo>& RobotModel::motors() const { return impl_->motors; }
int RobotModel::num_motors() const { return static_cast<int>(impl_->motors.size()); }
std::vector<std::string> RobotModel::motor_names() const {
  std::vector<std::string> out;
  for (const auto& m : impl_->motors) out.push_back(m.joint);
  return out;
}
const std::vector<std::string>& RobotModel::foot_links() const { return impl_->feet; }
int RobotModel::num_feet() const { return static_cast<int>(impl_->feet.size()); }
const std::string& RobotModel::torso_link() const { return impl_->torso; }
int RobotModel::torso_link_index() const { return impl_->torso_index; }
std::array<double, 3> RobotModel::base_position() const { return impl_->base_position; }
std::array<double, 4> RobotModel::base_orientation() const { return impl_->base_orientation; }
double RobotModel::reset_noise() const { return impl_->reset_noise; }
const AliveRule& RobotModel::alive_rule() const { return impl_->alive; }
const PybulletRewardParams& RobotModel::pybullet_reward() const { return impl_->reward; }
double RobotModel::total_mass() const { return impl_->total_mass; }
RobotModel::RobotModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

namespace {

// -------------------------------------------------------------------------------- YAML helpers
std::string at(const fs::path& file, const YAML::Node& n) {
  const auto m = n.Mark();
  if (m.line < 0) return file.string();
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] void yfail(const fs::path& file, const YAML::Node& n, const std::string& msg) {
  throw RobotError(at(file, n) + ": " + msg);
}

// A mapping key as text; a key that is itself a mapping or list (`{a: 1}: x`) is refused.
std::string key_name(const fs::path& file, const YAML::Node& key, const std::string& what) {
  if (!key.IsScalar()) yfail(file, key, "the keys of " + what + " must be plain names, found a mapping or list");
  return key.as<std::string>();
}

void check_keys(const fs::path& file, const YAML::Node& map, const std::string& what,
                const std::set<std::string>& allowed) {
  if (!map.IsMap()) yfail(file, map, what + " must be a mapping");
  for (const auto& kv : map) {
    const auto key = key_name(file, kv.first, what);
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      yfail(file, kv.first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
    }
  }
}

double get_double(const fs::path& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) yfail(file, n, key + " must be a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    yfail(file, n, key + " must be a number (found '" + n.Scalar() + "')");
  }
  if (!std::isfinite(v)) yfail(file, n, key + " must be a finite number");
  return v;
}

std::string get_string(const fs::path& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) yfail(file, n, key + " must be a string");
  return n.as<std::string>();
}

bool get_bool(const fs::path& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) yfail(file, n, key + " must be true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    yfail(file, n, key + " must be true or false (found '" + n.Scalar() + "')");
  }
}

std::array<double, 3> get_vec3(const fs::path& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) yfail(file, n, key + " must be a list of 3 numbers");
  return {get_double(file, n[0], key), get_double(file, n[1], key), get_double(file, n[2], key)};
}

std::vector<std::string> get_string_list(const fs::path& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) yfail(file, n, key + " must be a list of names");
  std::vector<std::string> out;
  for (const auto& e : n) out.push_back(get_string(file, e, key + " entry"));
  return out;
}

int find_link(const ParsedUrdf& u, const std::string& name) {
  for (std::size_t i = 0; i < u.links.size(); ++i)
    if (u.links[i].name == name) return static_cast<int>(i);
  return -1;
}
int find_joint(const ParsedUrdf& u, const std::string& name) {
  for (std::size_t i = 0; i < u.joints.size(); ++i)
    if (u.joints[i].name == name) return static_cast<int>(i);
  return -1;
}

// The robot YAML's loadURDF conventions: inertia, cylinder, package_paths (docs/robots.md).
void read_urdf_options(const fs::path& yaml_file, const YAML::Node& root, UrdfOptions& options) {
  if (root["inertia"]) {
    const std::string v = get_string(yaml_file, root["inertia"], "inertia");
    if (v != "file" && v != "collision")
      yfail(yaml_file, root["inertia"], "inertia must be 'file' or 'collision' (found '" + v + "')");
    options.inertia_from_collision = v == "collision";
  }
  if (root["cylinder"]) {
    const std::string v = get_string(yaml_file, root["cylinder"], "cylinder");
    if (v != "exact" && v != "hull") yfail(yaml_file, root["cylinder"], "cylinder must be 'exact' or 'hull' (found '" + v + "')");
    options.cylinder_hull = v == "hull";
  }
  std::vector<fs::path> dirs;
  if (root["package_paths"])
    for (const auto& d : get_string_list(yaml_file, root["package_paths"], "package_paths")) {
      const fs::path p(d);
      dirs.push_back(p.is_absolute() ? p : (yaml_file.parent_path() / p).lexically_normal());
    }
  options.mesh.package_paths = package_search_path(dirs);
}

// Turns a locked joint into a fixed one at its lock angle (child frame = origin * motion(q)).
void lock_joint(ParsedUrdf& u, int j, double angle) {
  auto& ji = u.joints[j];
  auto& d = u.desc[ji.child_link];
  Eigen::Quaterniond q0 = eq(d.joint_quat);
  Eigen::Vector3d a(ji.axis[0], ji.axis[1], ji.axis[2]);
  if (ji.type == JointType::kPrismatic) {
    Eigen::Vector3d p = Eigen::Vector3d(d.joint_xyz[0], d.joint_xyz[1], d.joint_xyz[2]) + q0 * (a * angle);
    d.joint_xyz = {p.x(), p.y(), p.z()};
  } else {
    Eigen::Quaterniond q = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(angle, a.normalized()));
    d.joint_quat = {q.x(), q.y(), q.z(), q.w()};
  }
  ji.type = JointType::kFixed;
  ji.dof_index = -1;
}

// The actuator of one motor: the robot YAML's top-level `actuator:` block with the motor's own
// `actuator:` block merged over it key by key (either may be absent: an ideal torque source).
// Every key is checked against the type it belongs to, with the file, line and key in the error.
ActuatorInfo read_actuator(const fs::path& file, const YAML::Node& defaults, const YAML::Node& own,
                           const JointInfo& joint) {
  static const std::set<std::string> kAllKeys = {"type", "no_load_speed", "damping", "kp", "kd", "max_speed", "range"};
  std::map<std::string, YAML::Node> keys;  // merged: the motor's own keys win
  for (const YAML::Node* block : {&defaults, &own}) {
    if (!*block) continue;
    check_keys(file, *block, "actuator", kAllKeys);
    for (const auto& kv : *block) keys[kv.first.as<std::string>()] = kv.second;
  }
  ActuatorInfo a;
  const YAML::Node& where = own ? own : defaults;
  if (keys.count("type")) {
    const std::string t = get_string(file, keys["type"], "actuator.type");
    if (t == "torque") a.type = ActuatorType::kTorque;
    else if (t == "dc_motor") a.type = ActuatorType::kDcMotor;
    else if (t == "position") a.type = ActuatorType::kPosition;
    else yfail(file, keys["type"], "actuator.type of '" + joint.name + "' must be torque, dc_motor or position (found '" + t + "')");
  }
  static const std::map<ActuatorType, std::set<std::string>> kTypeKeys = {
      {ActuatorType::kTorque, {"type"}},
      {ActuatorType::kDcMotor, {"type", "no_load_speed", "damping"}},
      {ActuatorType::kPosition, {"type", "kp", "kd", "max_speed", "range"}}};
  static const std::map<ActuatorType, std::string> kTypeName = {
      {ActuatorType::kTorque, "torque"}, {ActuatorType::kDcMotor, "dc_motor"}, {ActuatorType::kPosition, "position"}};
  for (const auto& [k, node] : keys)
    if (!kTypeKeys.at(a.type).count(k))
      yfail(file, node, "actuator key '" + k + "' does not apply to a " + kTypeName.at(a.type) + " actuator (motor '" +
                            joint.name + "')");
  auto number = [&](const char* key, bool required, bool strictly_positive, double& out) {
    if (!keys.count(key)) {
      if (required)
        yfail(file, where, "the " + kTypeName.at(a.type) + " actuator of '" + joint.name + "' needs '" + key + "'");
      return;
    }
    out = get_double(file, keys[key], std::string("actuator.") + key);
    if (strictly_positive ? !(out > 0) : !(out >= 0))
      yfail(file, keys[key], std::string("actuator.") + key + " of '" + joint.name + "' must be " +
                                 (strictly_positive ? "> 0" : ">= 0") + " (found " + std::to_string(out) + ")");
  };
  if (a.type == ActuatorType::kDcMotor) {
    number("no_load_speed", true, true, a.no_load_speed);
    number("damping", false, false, a.damping);
  } else if (a.type == ActuatorType::kPosition) {
    number("kp", true, true, a.kp);
    number("kd", false, false, a.kd);
    number("max_speed", true, true, a.max_speed);
    if (keys.count("range")) {
      const YAML::Node& r = keys["range"];
      if (!r.IsSequence() || r.size() != 2) yfail(file, r, "actuator.range must be a list of 2 numbers [lower, upper]");
      a.range_lower = get_double(file, r[0], "actuator.range");
      a.range_upper = get_double(file, r[1], "actuator.range");
      if (!(a.range_lower < a.range_upper)) yfail(file, r, "actuator.range of '" + joint.name + "' must have lower < upper");
      if (joint.limited && (a.range_lower < joint.lower || a.range_upper > joint.upper))
        yfail(file, r, "actuator.range of '" + joint.name + "' lies outside the joint limits [" +
                           std::to_string(joint.lower) + ", " + std::to_string(joint.upper) + "]");
    } else if (joint.limited && joint.lower < joint.upper) {
      a.range_lower = joint.lower;
      a.range_upper = joint.upper;
    } else {
      yfail(file, where, "the position actuator of '" + joint.name +
                             "' needs 'range': the joint has no limits to map the action onto");
    }
  }
  return a;
}

// build()'s steps for a robot YAML, each reading its keys of `root` (the YAML of `file`) into
// `impl` and `u`. `locked` first: locked joints leave the motor set (the DoF indices are renumbered).
void read_locked(const fs::path& file, const YAML::Node& root, ParsedUrdf& u, RobotModel::Impl& impl) {
  if (root["locked"]) {
    const auto& L = root["locked"];
    if (!L.IsSequence()) yfail(file, L, "locked must be a list of {joint, angle} or joint names");
    for (const auto& e : L) {
      LockedJoint lj;
      if (e.IsScalar()) {
        lj.joint = e.as<std::string>();
      } else {
        check_keys(file, e, "locked entry", {"joint", "angle"});
        if (!e["joint"]) yfail(file, e, "locked entry needs 'joint'");
        lj.joint = get_string(file, e["joint"], "locked.joint");
        if (e["angle"]) lj.angle = get_double(file, e["angle"], "locked.angle");
      }
      const int j = find_joint(u, lj.joint);
      if (j < 0) yfail(file, e, "locked joint '" + lj.joint + "' does not exist in " + impl.urdf_path.string());
      if (u.joints[j].type == JointType::kFixed) yfail(file, e, "locked joint '" + lj.joint + "' is not movable");
      const auto& ji = u.joints[j];
      if (ji.limited && (lj.angle < ji.lower || lj.angle > ji.upper))
        yfail(file, e, "locked angle of '" + lj.joint + "' is outside the joint limits [" +
                                std::to_string(ji.lower) + ", " + std::to_string(ji.upper) + "]");
      for (const auto& o : impl.locked)
        if (o.joint == lj.joint) yfail(file, e, "joint '" + lj.joint + "' is locked twice");
      impl.locked.push_back(lj);
    }
    for (const auto& lj : impl.locked) lock_joint(u, find_joint(u, lj.joint), lj.angle);
    int dof = 0;
    for (auto& j : u.joints)
      if (j.type != JointType::kFixed) j.dof_index = dof++;
    u.num_dofs = dof;
  }
}

// `motors` (action order) with their actuators.
void read_motors(const fs::path& file, const YAML::Node& root, const ParsedUrdf& u, RobotModel::Impl& impl) {
  if (!root["motors"]) throw RobotError(file.string() + ": missing required key 'motors'");
  const auto& M = root["motors"];
  if (!M.IsSequence()) yfail(file, M, "motors must be a list of {joint, max_torque}");
  for (const auto& e : M) {
    check_keys(file, e, "motor entry", {"joint", "max_torque", "actuator"});
    if (!e["joint"] || !e["max_torque"]) yfail(file, e, "a motor entry needs 'joint' and 'max_torque'");
    MotorInfo m;
    m.joint = get_string(file, e["joint"], "motors.joint");
    m.max_torque = get_double(file, e["max_torque"], "motors.max_torque");
    if (m.max_torque <= 0) yfail(file, e["max_torque"], "max_torque of '" + m.joint + "' must be > 0");
    for (const auto& lj : impl.locked)
      if (lj.joint == m.joint) yfail(file, e, "joint '" + m.joint + "' is both a motor and locked");
    const int j = find_joint(u, m.joint);
    if (j < 0) yfail(file, e, "motor joint '" + m.joint + "' does not exist in " + impl.urdf_path.string());
    if (u.joints[j].type == JointType::kFixed) yfail(file, e, "motor joint '" + m.joint + "' is a fixed joint");
    for (const auto& o : impl.motors)
      if (o.joint == m.joint) yfail(file, e, "motor joint '" + m.joint + "' is listed twice");
    m.actuator = read_actuator(file, root["actuator"], e["actuator"], u.joints[j]);
    impl.motors.push_back(m);
  }
}

// `torso`, `feet`, `base` and `reset_noise`.
void read_body_and_pose(const fs::path& file, const YAML::Node& root, const ParsedUrdf& u, RobotModel::Impl& impl) {
  impl.torso = root["torso"] ? get_string(file, root["torso"], "torso") : u.links[0].name;
  if (find_link(u, impl.torso) < 0)
    yfail(file, root["torso"], "torso link '" + impl.torso + "' does not exist in " + impl.urdf_path.string());
  if (root["feet"]) {
    impl.feet = get_string_list(file, root["feet"], "feet");
    for (std::size_t i = 0; i < impl.feet.size(); ++i)
      if (find_link(u, impl.feet[i]) < 0)
        yfail(file, root["feet"][i], "foot link '" + impl.feet[i] + "' does not exist in " + impl.urdf_path.string());
  }
  if (root["base"]) {
    const auto& B = root["base"];
    check_keys(file, B, "base", {"position", "rpy"});
    if (B["position"]) impl.base_position = get_vec3(file, B["position"], "base.position");
    if (B["rpy"]) {
      const auto r = get_vec3(file, B["rpy"], "base.rpy");
      impl.base_orientation = quaternion_from_rpy(r[0], r[1], r[2]);
    }
  }
  if (root["reset_noise"]) {
    impl.reset_noise = get_double(file, root["reset_noise"], "reset_noise");
    if (impl.reset_noise < 0) yfail(file, root["reset_noise"], "reset_noise must be >= 0");
  }
}

// `alive`: when an episode ends early.
void read_alive(const fs::path& file, const YAML::Node& root, const ParsedUrdf& u, RobotModel::Impl& impl) {
  if (root["alive"]) {
    const auto& A = root["alive"];
    check_keys(file, A, "alive", {"min_z", "max_abs_pitch", "bonus", "forbidden_contacts"});
    if (A["min_z"] && !A["min_z"].IsNull()) impl.alive.min_z = get_double(file, A["min_z"], "alive.min_z");
    if (A["max_abs_pitch"] && !A["max_abs_pitch"].IsNull()) {
      impl.alive.max_abs_pitch = get_double(file, A["max_abs_pitch"], "alive.max_abs_pitch");
      if (*impl.alive.max_abs_pitch <= 0) yfail(file, A["max_abs_pitch"], "alive.max_abs_pitch must be > 0");
    }
    if (A["bonus"]) impl.alive.bonus = get_double(file, A["bonus"], "alive.bonus");
    if (A["forbidden_contacts"]) {
      impl.alive.forbidden_contacts = get_string_list(file, A["forbidden_contacts"], "alive.forbidden_contacts");
      for (std::size_t i = 0; i < impl.alive.forbidden_contacts.size(); ++i) {
        const int l = find_link(u, impl.alive.forbidden_contacts[i]);
        if (l < 0)
          yfail(file, A["forbidden_contacts"][i],
                "forbidden contact link '" + impl.alive.forbidden_contacts[i] + "' does not exist");
        impl.forbidden_contact_links.push_back(l);
      }
    }
  }
}

// `collision`, `friction` (into the URDF's link descriptions) and `pybullet`.
void read_contacts_and_reward(const fs::path& file, const YAML::Node& root, ParsedUrdf& u, RobotModel::Impl& impl) {
  if (root["collision"]) {
    const auto& C = root["collision"];
    check_keys(file, C, "collision", {"self_collision", "exclude_all_parents", "deterministic_overlapping_pairs"});
    if (C["self_collision"]) impl.self_collision = get_bool(file, C["self_collision"], "collision.self_collision");
    if (C["exclude_all_parents"])
      impl.exclude_all_parents = get_bool(file, C["exclude_all_parents"], "collision.exclude_all_parents");
    if (C["deterministic_overlapping_pairs"])
      impl.deterministic_overlapping_pairs =
          get_bool(file, C["deterministic_overlapping_pairs"], "collision.deterministic_overlapping_pairs");
  }
  if (root["friction"]) {
    const auto& F = root["friction"];
    check_keys(file, F, "friction", {"default", "links"});
    double def = 0.8;
    if (F["default"]) def = get_double(file, F["default"], "friction.default");
    if (def < 0) yfail(file, F["default"], "friction.default must be >= 0");
    for (auto& d : u.desc)
      if (!d.contact.lateral_friction) d.friction = def;  // a URDF <contact> value stays
    if (F["links"]) {
      if (!F["links"].IsMap()) yfail(file, F["links"], "friction.links must be a mapping link: friction");
      for (const auto& kv : F["links"]) {
        const auto ln = key_name(file, kv.first, "friction.links");
        const int l = find_link(u, ln);
        if (l < 0) yfail(file, kv.first, "friction link '" + ln + "' does not exist");
        const double f = get_double(file, kv.second, "friction of " + ln);
        if (f < 0) yfail(file, kv.second, "friction of '" + ln + "' must be >= 0");
        u.desc[l].friction = f;
      }
    }
  }
  if (root["pybullet"]) {
    const auto& P = root["pybullet"];
    check_keys(file, P, "pybullet", {"electricity_cost", "stall_torque_cost", "initial_z"});
    if (P["electricity_cost"]) impl.reward.electricity_cost = get_double(file, P["electricity_cost"], "electricity_cost");
    if (P["stall_torque_cost"])
      impl.reward.stall_torque_cost = get_double(file, P["stall_torque_cost"], "stall_torque_cost");
    if (P["initial_z"] && !P["initial_z"].IsNull())
      impl.reward.initial_z = get_double(file, P["initial_z"], "initial_z");
  }
}

// The robot of a YAML file: the YAML parsed and checked, its URDF parsed into `u`, then every
// section read.
void read_robot_yaml(const fs::path& file, ParsedUrdf& u, UrdfOptions& options, RobotModel::Impl& impl) {
  YAML::Node root;
  const std::string text = read_text(file, "robot YAML");
  check_before_parse(file, text, false);
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw RobotError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw RobotError(file.string() + ": the robot YAML must be a mapping");
  check_keys(file, root, "robot YAML",
             {"name", "urdf", "torso", "motors", "locked", "feet", "base", "reset_noise", "alive", "collision",
              "friction", "pybullet", "inertia", "cylinder", "package_paths", "actuator"});
  if (!root["urdf"]) throw RobotError(file.string() + ": missing required key 'urdf'");
  const fs::path up = get_string(file, root["urdf"], "urdf");
  impl.urdf_path = up.is_absolute() ? up : (file.parent_path() / up).lexically_normal();
  read_urdf_options(file, root, options);
  u = parse_urdf(impl.urdf_path, options);
  impl.name = root["name"] ? get_string(file, root["name"], "name") : file.stem().string();
  read_locked(file, root, u, impl);
  read_motors(file, root, u, impl);
  read_body_and_pose(file, root, u, impl);
  read_alive(file, root, u, impl);
  read_contacts_and_reward(file, root, u, impl);
}

std::shared_ptr<const RobotModel> build(const fs::path& urdf_file, const fs::path& yaml_file) {
  auto impl = std::make_shared<RobotModel::Impl>();
  impl->urdf_path = urdf_file;
  impl->yaml_path = yaml_file;
  ParsedUrdf u;
  UrdfOptions options;
  if (yaml_file.empty()) {
    options.mesh.package_paths = package_search_path({});
    u = parse_urdf(urdf_file, options);
    impl->name = urdf_file.stem().string();
    for (const auto& j : u.joints)
      if (j.type != JointType::kFixed) impl->motors.push_back({j.name, -1, 1.0, ActuatorInfo{}});
    impl->torso = u.links[0].name;
    impl->self_collision = false;
  } else {
    read_robot_yaml(yaml_file, u, options, *impl);
  }
  for (auto& m : impl->motors) m.joint_index = find_joint(u, m.joint);
  impl->torso_index = find_link(u, impl->torso);
  for (const auto& f : impl->feet) impl->foot_link_indices.push_back(find_link(u, f));
  impl->fixed_base = u.fixed_base;
  check_names_utf8(yaml_file.empty() ? urdf_file : yaml_file, impl->name, u);
  impl->links = std::move(u.links);
  impl->joints = std::move(u.joints);
  impl->link_desc = std::move(u.desc);
  impl->total_mass = u.total_mass;
  impl->num_dofs = u.num_dofs;
  return std::make_shared<RobotModel>(impl);
}

std::vector<fs::path> data_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SELFMODEL_DATA_DIR"); env && *env) dirs.emplace_back(env);
#ifdef SELFMODEL_SOURCE_DIR
  dirs.emplace_back(SELFMODEL_SOURCE_DIR);
#endif
#ifdef SELFMODEL_INSTALL_DATADIR
  dirs.emplace_back(SELFMODEL_INSTALL_DATADIR);
#endif
  return dirs;
}

}  // namespace

std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_path) {
  if (name_or_path.empty()) throw RobotError("load_robot: empty robot name or path");
  const fs::path p(name_or_path);
  const auto ext = p.extension().string();
  if (ext == ".urdf" || ext == ".URDF" || ext == ".xml") return build(p, {});
  if (ext == ".yaml" || ext == ".yml") return build(p, p);
  if (name_or_path.find('/') != std::string::npos) {
    throw RobotError(name_or_path + ": expected a .yaml robot definition or a .urdf file");
  }
  if (const std::optional<fs::path> y = shipped_robot_file(name_or_path)) return build(*y, *y);
  std::string tried;
  for (const auto& d : data_dirs()) tried += (tried.empty() ? "" : ", ") + (d / "configs" / "robots" / (name_or_path + ".yaml")).string();
  std::string names;
  for (const auto& n : shipped_robot_names()) names += (names.empty() ? "" : ", ") + n;
  throw RobotError("unknown robot '" + name_or_path + "' (shipped robots: " + names + "; looked for " + tried +
                   "); pass a path to a .yaml or .urdf file for your own robot");
}

std::optional<fs::path> shipped_robot_file(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
  for (const auto& d : data_dirs()) {
    const fs::path y = d / "configs" / "robots" / (name + ".yaml");
    std::error_code ec;
    if (fs::is_regular_file(y, ec)) return y;
  }
  return std::nullopt;
}

std::vector<std::string> shipped_robot_names() {
  // Every configs/robots/*.yaml of the data directories; a name found in several is the first's.
  std::map<std::string, fs::path> files;
  for (const auto& d : data_dirs()) {
    std::error_code ec;
    for (fs::directory_iterator it(d / "configs" / "robots", ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".yaml" && it->is_regular_file(ec)) files.emplace(it->path().stem().string(), it->path());
  }
  std::vector<std::pair<int, std::string>> by_dof;
  for (const auto& [name, file] : files) {
    // The motor count from the YAML's `motors` list when it has one (loading Laikago's meshes
    // for it would take seconds), else from the loaded robot.
    int dof = -1;
    try {
      const YAML::Node motors = YAML::LoadFile(file.string())["motors"];
      if (motors.IsSequence()) dof = static_cast<int>(motors.size());
    } catch (const YAML::Exception&) {
    }
    by_dof.emplace_back(dof >= 0 ? dof : build(file, file)->num_motors(), name);
  }
  std::sort(by_dof.begin(), by_dof.end());  // DoF, then name
  std::vector<std::string> names;
  for (const auto& [dof, name] : by_dof) names.push_back(name);
  return names;
}

}  // namespace selfmodel
