#include "selfmodel/env/state_observer.hpp"

#include <algorithm>
#include <cmath>

namespace selfmodel {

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
    // PyBullet's observation carries the previous step's contacts (WalkerBase.calc_state
    // reads the obs before it refreshes feet_contact).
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
