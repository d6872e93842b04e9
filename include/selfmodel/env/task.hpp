#pragma once
/// @file
/// Tasks compute reward and termination from state vectors, separately from the robot, so that
/// the same task object scores the real env, the imagined (self-model) env and the evaluation.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "selfmodel/env/state_layout.hpp"

namespace selfmodel {

/// Quantities only a real (simulated) environment knows; absent (nullptr) inside the self-model.
struct RealInfo {
  double torso_z = 0.0;            ///< torso COM height (m)
  double walk_target_dist = 0.0;   ///< PyBullet's distance to the target (m), after the step
  double walk_target_dist_prev = 0.0;  ///< the same before the step
};

/// Small per-environment scratch a task keeps across the steps of an episode.
struct TaskMemory {
  std::array<double, 4> v{};  ///< meaning is task-specific (e.g. integrated height)
  int steps = 0;              ///< steps taken in this episode
};

/// What a task sees of one transition (s, a, s'). Pointers to layout.dim() / action-dim values.
struct TaskInput {
  const double* state = nullptr;
  const double* action = nullptr;
  const double* next_state = nullptr;
  int action_dim = 0;
  const RealInfo* real = nullptr;  ///< nullptr inside the self-model
};

/// Reward and termination of one transition.
struct TaskOutput {
  double reward = 0.0;
  bool terminated = false;  ///< the episode ends by the task's rule (no value bootstrap)
};

/// Reward and termination rule over a StateLayout.
class Task {
 public:
  virtual ~Task() = default;
  /// Short name ("walk", "jump", "pybullet").
  virtual std::string name() const = 0;
  /// Episode length: reaching it truncates the episode (PPO bootstraps the value).
  virtual int max_episode_steps() const = 0;
  /// True if the task needs RealInfo (it cannot run inside a self-model).
  virtual bool requires_real_info() const { return false; }
  /// Resets the per-episode memory from the first state of an episode.
  virtual void begin_episode(const double* state, const RealInfo* real, TaskMemory& memory) const;
  /// Scores one transition and updates the memory. Also counts memory.steps.
  virtual TaskOutput evaluate(const TaskInput& in, TaskMemory& memory) const = 0;
  /// Control time step (s) used to turn velocities into distances.
  double dt() const { return dt_; }
  /// The layout of the state vectors this task reads.
  const StateLayout& layout() const { return layout_; }

 protected:
  /// For subclasses: the state layout and the control step `dt` (s).
  Task(const StateLayout& layout, double dt) : layout_(layout), dt_(dt) {}
  StateLayout layout_;
  double dt_;
};

/// Options of the walk task.
struct WalkTaskOptions {
  int episode_steps = 100;        ///< the paper's authors used 100-step episodes
  bool terminate_on_fall = false;  ///< end the episode when the robot's alive rule fails
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("episode_steps", episode_steps, "steps per episode (time limit)", Range::at_least(1));
    v("terminate_on_fall", terminate_on_fall, "end the episode when the robot's alive rule fails");
  }
};

/// Forward locomotion: reward = forward velocity (yaw-aligned frame, m/s) × dt, so a return is
/// metres travelled along the robot's heading. Uses channel "v" (or "v_scaled" / 0.3).
class WalkTask : public Task {
 public:
  /// Walking forward for `robot` with states of `layout` and control step `dt` (s); throws ConfigError if the layout lacks a channel it needs.
  WalkTask(const RobotModel& robot, const StateLayout& layout, double dt,
           const WalkTaskOptions& options = {});
  std::string name() const override { return "walk"; }
  int max_episode_steps() const override { return options_.episode_steps; }
  TaskOutput evaluate(const TaskInput& in, TaskMemory& memory) const override;

 private:
  WalkTaskOptions options_;
  AliveRule alive_;
  int v_offset_ = 0;
  double v_scale_ = 1.0;
  std::optional<int> z_offset_, pitch_offset_;
};

/// Options of the jump task.
struct JumpTaskOptions {
  int episode_steps = 100;
  double target_height = 0.5;  ///< m above the start height at which the episode ends
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("episode_steps", episode_steps, "steps per episode (time limit)", Range::at_least(1));
    v("target_height", target_height, "height above the start (m) that ends the episode",
      Range::positive());
  }
};

/// Vertical locomotion: reward = max(v_z, 0) × dt; the episode terminates once the torso has
/// risen target_height above its start height. The height comes from channel "z" when the layout
/// has one, else from RealInfo in a real env, else (inside a self-model) it is integrated from
/// the predicted v_z: h += v_z × dt.
class JumpTask : public Task {
 public:
  /// Jumping with states of `layout` (needs channel "z") and control step `dt` (s); throws ConfigError otherwise.
  JumpTask(const StateLayout& layout, double dt, const JumpTaskOptions& options = {});
  std::string name() const override { return "jump"; }
  int max_episode_steps() const override { return options_.episode_steps; }
  void begin_episode(const double* state, const RealInfo* real, TaskMemory& memory) const override;
  TaskOutput evaluate(const TaskInput& in, TaskMemory& memory) const override;

 private:
  JumpTaskOptions options_;
  int v_offset_ = 0;
  double v_scale_ = 1.0;
  std::optional<int> z_offset_;
};

/// Options of PyBullet's own locomotion reward.
struct PybulletTaskOptions {
  int episode_steps = 1000;
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("episode_steps", episode_steps, "steps per episode (time limit)", Range::at_least(1));
  }
};

/// PyBullet's WalkerBaseBulletEnv reward and termination (its step()): alive bonus, progress
/// towards the target, electricity and joint-limit costs; ends when alive < 0. Needs the
/// kPybullet state layout and RealInfo (the real env).
class PybulletTask : public Task {
 public:
  /// PyBullet's walker reward for `robot` (pybullet state kind) with control step `dt` (s).
  PybulletTask(const RobotModel& robot, const StateLayout& layout, double dt,
               const PybulletTaskOptions& options = {});
  std::string name() const override { return "pybullet"; }
  int max_episode_steps() const override { return options_.episode_steps; }
  bool requires_real_info() const override { return true; }
  void begin_episode(const double* state, const RealInfo* real, TaskMemory& memory) const override;
  TaskOutput evaluate(const TaskInput& in, TaskMemory& memory) const override;

 private:
  PybulletTaskOptions options_;
  AliveRule alive_;
  PybulletRewardParams params_;
  std::vector<int> forbidden_feet_;  ///< indices into the contacts channel
  int num_motors_ = 0;
};

/// The tasks make_task builds.
enum class TaskName {
  kWalk,      ///< walk: forward locomotion (WalkTask)
  kJump,      ///< jump: vertical locomotion (JumpTask)
  kPybullet,  ///< pybullet: PyBullet's walker reward (PybulletTask; real env only)
};
/// YAML names of the tasks, in this order: walk, jump, pybullet (Task::name() of each).
inline const EnumNames<TaskName>& enum_names(TaskName) {
  static const EnumNames<TaskName> names{
      {TaskName::kWalk, "walk"}, {TaskName::kJump, "jump"}, {TaskName::kPybullet, "pybullet"}};
  return names;
}

/// Task options for make_task: one struct per task, only the named one is used.
struct TaskOptions {
  TaskName name = TaskName::kWalk;  ///< which task (walk, jump or pybullet)
  WalkTaskOptions walk;
  JumpTaskOptions jump;
  PybulletTaskOptions pybullet;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("name", name, "task: walk, jump or pybullet", EnumStyle::kQuoted);
    v.section("walk", walk, "forward locomotion: reward = forward velocity x dt");
    v.section("jump", jump, "vertical locomotion: reward = max(v_z, 0) x dt");
    v.section("pybullet", pybullet, "PyBullet's own locomotion reward");
  }
};

/// Builds the named task for a robot and layout. Throws ConfigError for a name outside the enum
/// or a layout the task cannot use.
std::shared_ptr<const Task> make_task(const RobotModel& robot, const StateLayout& layout,
                                      double dt, const TaskOptions& options);

}  // namespace selfmodel
