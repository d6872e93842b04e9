#include "selfmodel/env/state_layout.hpp"

#include <algorithm>
#include <cmath>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

StateKind parse_state_kind(std::string_view name) {
  if (name == "selfmodel") return StateKind::kSelfModel;
  if (name == "pybullet") return StateKind::kPybullet;
  throw ConfigError("state kind: expected 'selfmodel' or 'pybullet', found '" + std::string(name) +
                    "'");
}

std::string to_string(StateKind kind) {
  return kind == StateKind::kSelfModel ? "selfmodel" : "pybullet";
}

void StateLayout::add(const std::string& name, const std::vector<std::string>& value_names) {
  channels_.push_back({name, dim_, static_cast<int>(value_names.size())});
  dim_ += static_cast<int>(value_names.size());
  value_names_.insert(value_names_.end(), value_names.begin(), value_names.end());
}

StateLayout::StateLayout(const RobotModel& robot, const StateOptions& options)
    : options_(options), num_motors_(robot.num_motors()), num_feet_(robot.num_feet()) {
  const std::vector<std::string> motors = robot.motor_names();
  auto per_motor = [&](const std::string& prefix) {
    std::vector<std::string> v;
    for (const auto& m : motors) v.push_back(prefix + "/" + m);
    return v;
  };
  auto per_foot = [&](const std::string& prefix) {
    std::vector<std::string> v;
    for (const auto& f : robot.foot_links()) v.push_back(prefix + "/" + f);
    return v;
  };
  if (options.kind == StateKind::kSelfModel) {
    add("q", per_motor("q"));
    add("qd", per_motor("qd"));
    add("v", {"v/x", "v/y", "v/z"});
    add("roll", {"roll"});
    add("pitch", {"pitch"});
  } else {
    add("dz", {"dz"});
    add("sin_target", {"sin_target"});
    add("cos_target", {"cos_target"});
    add("v_scaled", {"v_scaled/x", "v_scaled/y", "v_scaled/z"});
    add("roll", {"roll"});
    add("pitch", {"pitch"});
    std::vector<std::string> joints;
    for (const auto& m : motors) {
      joints.push_back("joint_pos/" + m);
      joints.push_back("joint_vel/" + m);
    }
    add("joints", joints);
    add("contacts", per_foot("contact"));
  }
  if (options.torso_height) add("z", {"z"});
  if (options.foot_contacts) add("feet", per_foot("foot"));

  signature_ = robot.name() + "|" + to_string(options.kind);
  for (const auto& n : value_names_) signature_ += "|" + n;
}

std::optional<int> StateLayout::find(std::string_view channel) const {
  for (const auto& c : channels_)
    if (c.name == channel) return c.offset;
  return std::nullopt;
}

int StateLayout::offset(std::string_view channel) const {
  if (auto o = find(channel)) return *o;
  std::string names;
  for (const auto& c : channels_) names += (names.empty() ? "" : ", ") + c.name;
  throw ConfigError("state layout has no channel '" + std::string(channel) + "' (it has: " +
                    names + ")");
}

}  // namespace selfmodel
