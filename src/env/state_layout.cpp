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

// ------------------------------------------------------------------------------------------

StateObserver::StateObserver(const RobotModel& robot, const StateLayout& layout)
    : layout_(layout),
      fixed_initial_z_(robot.pybullet_reward().initial_z),
      q_(robot.num_motors()),
      qd_(robot.num_motors()),
      contacts_(robot.num_feet()) {
  for (const auto& m : robot.motors()) {
    const JointInfo& j = robot.joints()[static_cast<std::size_t>(m.joint_index)];
    // Unlimited joints have no range to scale by; use [-pi, pi] (documented in docs/robots.md).
    const bool has_range = j.limited && j.upper > j.lower;
    lower_.push_back(has_range ? j.lower : -M_PI);
    upper_.push_back(has_range ? j.upper : M_PI);
  }
}

double StateObserver::walk_target_distance(const World& world) {
  const auto xy = world.parts_mean_xy();
  return std::hypot(1000.0 - xy[0], 0.0 - xy[1]);
}

void StateObserver::begin_episode(const World& world, ObserverMemory& memory) {
  memory.initial_z = fixed_initial_z_ ? *fixed_initial_z_ : world.torso_position()[2];
  memory.started = true;
  memory.prev_contacts.setZero(layout_.num_feet());
}

void StateObserver::observe(const World& world, ObserverMemory& memory,
                            Eigen::Ref<Eigen::VectorXd> out) {
  const int m = layout_.num_motors();
  world.motor_positions(q_);
  world.motor_velocities(qd_);
  const auto rpy = world.torso_rpy();
  const auto vw = world.torso_linear_velocity();
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  // Torso velocity in the yaw-aligned frame: Rz(-yaw) * v_world.
  const double vx = cy * vw[0] + sy * vw[1];
  const double vy = -sy * vw[0] + cy * vw[1];
  const double vz = vw[2];
  int k = 0;
  if (layout_.options().kind == StateKind::kSelfModel) {
    out.segment(0, m) = q_;
    out.segment(m, m) = qd_;
    k = 2 * m;
    out[k++] = vx;
    out[k++] = vy;
    out[k++] = vz;
    out[k++] = rpy[0];
    out[k++] = rpy[1];
  } else {
    const auto pos = world.torso_position();
    const auto xy = world.parts_mean_xy();
    const double theta = std::atan2(0.0 - xy[1], 1000.0 - xy[0]);
    const double angle_to_target = theta - rpy[2];
    if (!memory.started) begin_episode(world, memory);
    out[k++] = pos[2] - memory.initial_z;
    out[k++] = std::sin(angle_to_target);
    out[k++] = std::cos(angle_to_target);
    out[k++] = 0.3 * vx;
    out[k++] = 0.3 * vy;
    out[k++] = 0.3 * vz;
    out[k++] = rpy[0];
    out[k++] = rpy[1];
    for (int i = 0; i < m; ++i) {
      const double mid = 0.5 * (lower_[i] + upper_[i]);
      out[k++] = 2.0 * (q_[i] - mid) / (upper_[i] - lower_[i]);
      out[k++] = 0.1 * qd_[i];
    }
    // PyBullet's observation carries the previous step's contacts (spec §4).
    world.foot_contacts(contacts_);
    out.segment(k, layout_.num_feet()) = memory.prev_contacts;
    memory.prev_contacts = contacts_;
    k += layout_.num_feet();
    for (int i = 0; i < k; ++i) out[i] = std::clamp(out[i], -5.0, 5.0);
  }
  if (layout_.options().torso_height) out[k++] = world.torso_position()[2];
  if (layout_.options().foot_contacts) {
    world.foot_contacts(contacts_);
    out.segment(k, layout_.num_feet()) = contacts_;
    k += layout_.num_feet();
  }
}

}  // namespace selfmodel
