#include "selfmodel/env/task.hpp"

#include <algorithm>
#include <cmath>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

namespace {

void require_positive_steps(const char* task, int steps) {
  if (steps < 1)
    throw ConfigError(std::string("task.") + task + ".episode_steps: expected an integer >= 1, found " +
                      std::to_string(steps));
}

// Forward/vertical velocity source: the raw "v" channel, or PyBullet's 0.3-scaled one.
void velocity_channel(const StateLayout& layout, int& offset, double& scale) {
  if (auto o = layout.find("v")) {
    offset = *o;
    scale = 1.0;
  } else if (auto s = layout.find("v_scaled")) {
    offset = *s;
    scale = 1.0 / 0.3;
  } else {
    throw ConfigError("task needs a torso velocity channel ('v' or 'v_scaled') in the state");
  }
}

}  // namespace

void Task::begin_episode(const double*, const RealInfo*, TaskMemory& memory) const {
  memory = TaskMemory{};
}

// ------------------------------------------------------------------------------------------
void WalkTaskOptions::validate() const { require_positive_steps("walk", episode_steps); }

WalkTask::WalkTask(const RobotModel& robot, const StateLayout& layout, double dt,
                   const WalkTaskOptions& options)
    : Task(layout, dt), options_(options), alive_(robot.alive_rule()) {
  options_.validate();
  velocity_channel(layout, v_offset_, v_scale_);
  z_offset_ = layout.find("z");
  pitch_offset_ = layout.find("pitch");
}

TaskOutput WalkTask::evaluate(const TaskInput& in, TaskMemory& memory) const {
  ++memory.steps;
  TaskOutput out;
  out.reward = in.next_state[v_offset_] * v_scale_ * dt_;
  if (options_.terminate_on_fall) {
    bool alive = true;
    if (alive_.min_z) {
      double z;
      if (z_offset_) {
        z = in.next_state[*z_offset_];
      } else if (in.real) {
        z = in.real->torso_z;
      } else {
        throw ConfigError(
            "task.walk.terminate_on_fall needs the torso height: add state.torso_height or "
            "disable it inside a self-model");
      }
      alive = alive && z > *alive_.min_z;
    }
    if (alive_.max_abs_pitch && pitch_offset_)
      alive = alive && std::abs(in.next_state[*pitch_offset_]) < *alive_.max_abs_pitch;
    out.terminated = !alive;
  }
  return out;
}

// ------------------------------------------------------------------------------------------
void JumpTaskOptions::validate() const {
  require_positive_steps("jump", episode_steps);
  if (!(target_height > 0.0) || !std::isfinite(target_height))
    throw ConfigError("task.jump.target_height: expected a finite value > 0 (m), found " +
                      std::to_string(target_height));
}

JumpTask::JumpTask(const StateLayout& layout, double dt, const JumpTaskOptions& options)
    : Task(layout, dt), options_(options) {
  options_.validate();
  velocity_channel(layout, v_offset_, v_scale_);
  z_offset_ = layout.find("z");
}

// memory.v[0]: start height (m) where one is known; memory.v[1]: integrated height (m).
void JumpTask::begin_episode(const double* state, const RealInfo* real, TaskMemory& memory) const {
  memory = TaskMemory{};
  if (z_offset_)
    memory.v[0] = state[*z_offset_];
  else if (real)
    memory.v[0] = real->torso_z;
}

TaskOutput JumpTask::evaluate(const TaskInput& in, TaskMemory& memory) const {
  ++memory.steps;
  const double vz = in.next_state[v_offset_ + 2] * v_scale_;
  memory.v[1] += vz * dt_;
  double height;
  if (z_offset_)
    height = in.next_state[*z_offset_] - memory.v[0];
  else if (in.real)
    height = in.real->torso_z - memory.v[0];
  else
    height = memory.v[1];
  TaskOutput out;
  out.reward = std::max(vz, 0.0) * dt_;
  out.terminated = height >= options_.target_height;
  return out;
}

// ------------------------------------------------------------------------------------------
void PybulletTaskOptions::validate() const { require_positive_steps("pybullet", episode_steps); }

PybulletTask::PybulletTask(const RobotModel& robot, const StateLayout& layout, double dt,
                           const PybulletTaskOptions& options)
    : Task(layout, dt),
      options_(options),
      alive_(robot.alive_rule()),
      params_(robot.pybullet_reward()),
      num_motors_(robot.num_motors()) {
  options_.validate();
  if (layout.options().kind != StateKind::kPybullet)
    throw ConfigError("task 'pybullet' needs state.kind: pybullet (found '" +
                      to_string(layout.options().kind) + "')");
  for (const auto& name : alive_.forbidden_contacts) {
    const auto& feet = robot.foot_links();
    auto it = std::find(feet.begin(), feet.end(), name);
    if (it == feet.end())
      throw RobotError("robot '" + robot.name() + "': alive.forbidden_contacts names '" + name +
                       "', which is not in its feet list");
    forbidden_feet_.push_back(static_cast<int>(it - feet.begin()));
  }
}

void PybulletTask::begin_episode(const double*, const RealInfo*, TaskMemory& memory) const {
  memory = TaskMemory{};
}

TaskOutput PybulletTask::evaluate(const TaskInput& in, TaskMemory& memory) const {
  if (!in.real)
    throw ConfigError("task 'pybullet' needs the real environment (it cannot run in a self-model)");
  ++memory.steps;
  const double* s = in.next_state;
  const int pitch = layout_.offset("pitch");
  const int joints = layout_.offset("joints");
  const int contacts = layout_.offset("contacts");

  bool alive = true;
  if (alive_.min_z) alive = alive && in.real->torso_z > *alive_.min_z;
  if (alive_.max_abs_pitch) alive = alive && std::abs(s[pitch]) < *alive_.max_abs_pitch;
  // The Cheetah's rule reads the contacts PyBullet holds at that moment: the lagged ones.
  for (int f : forbidden_feet_) alive = alive && s[contacts + f] == 0.0;
  const double alive_bonus = alive ? alive_.bonus : -1.0;

  const double progress = -(in.real->walk_target_dist - in.real->walk_target_dist_prev) / dt_;

  double elec = 0.0, stall = 0.0;
  int at_limit = 0;
  for (int i = 0; i < num_motors_; ++i) {
    const double a = in.action[i];  // unclipped, as PyBullet
    const double joint_speed = s[joints + 2 * i + 1];
    elec += std::abs(a * joint_speed);
    stall += a * a;
    at_limit += std::abs(s[joints + 2 * i]) > 0.99;
  }
  const double electricity = params_.electricity_cost * elec / num_motors_ +
                             params_.stall_torque_cost * stall / num_motors_;
  TaskOutput out;
  out.reward = alive_bonus + progress + electricity - 0.1 * at_limit;
  out.terminated = alive_bonus < 0.0;
  return out;
}

// ------------------------------------------------------------------------------------------
std::shared_ptr<const Task> make_task(const RobotModel& robot, const StateLayout& layout,
                                      double dt, const TaskOptions& options) {
  switch (options.name) {
    case TaskName::kWalk: return std::make_shared<WalkTask>(robot, layout, dt, options.walk);
    case TaskName::kJump: return std::make_shared<JumpTask>(layout, dt, options.jump);
    case TaskName::kPybullet: return std::make_shared<PybulletTask>(robot, layout, dt, options.pybullet);
  }
  throw ConfigError("task.name: expected one of walk, jump, pybullet; found the value " +
                    std::to_string(static_cast<int>(options.name)) + " outside the enum");
}

}  // namespace selfmodel
