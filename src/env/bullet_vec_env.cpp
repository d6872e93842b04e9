#include "selfmodel/env/bullet_vec_env.hpp"

#include <cmath>
#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_observer.hpp"
#include "shard_pool.hpp"

namespace selfmodel {

void BulletEnvOptions::validate() const {
  if (num_envs < 1)
    throw ConfigError("env.num_envs: expected an integer >= 1, found " + std::to_string(num_envs));
  validate_worlds("env");
}

// Everything one environment owns, allocated by the thread that steps it (so its memory comes
// from that thread's malloc arena and never shares a cache line with another thread's envs).
struct alignas(64) EnvSlot {
  World world;
  StateObserver observer;
  ObserverMemory obs_memory;
  TaskMemory task_memory;
  Rng rng{0};
  RealInfo real;
  double episode_return = 0.0;
  int episode_length = 0;
  EnvSlot(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& physics, const StateLayout& layout)
      : world(robot, physics), observer(*robot, layout) {}
};

struct BulletVecEnv::Impl {
  std::shared_ptr<const RobotModel> robot;
  BulletEnvOptions options;
  std::shared_ptr<const Task> task;
  StateLayout layout;
  std::vector<std::unique_ptr<EnvSlot>> envs;
  ShardPool pool;
  Eigen::MatrixXd obs;  // current observation of every env (dim × N)
  std::int64_t total_steps = 0;

  Impl(std::shared_ptr<const RobotModel> r, const BulletEnvOptions& o, std::shared_ptr<const Task> t)
      : robot(std::move(r)), options(o), task(std::move(t)), layout(*robot, o.state),
        envs(static_cast<std::size_t>(o.num_envs)), pool(o.threads, o.num_envs) {}

  void fill_real(EnvSlot& e) {
    e.real.torso_z = e.world.torso_position()[2];
    if (task->requires_real_info()) {
      e.real.walk_target_dist_prev = e.real.walk_target_dist;
      e.real.walk_target_dist = StateObserver::walk_target_distance(e.world);
    }
  }

  // Resets env i and writes its first observation into `out`.
  void reset_one(int i, Eigen::Ref<Eigen::VectorXd> out) {
    EnvSlot& e = *envs[static_cast<std::size_t>(i)];
    e.world.reset(options.reset_mode, e.rng);
    e.observer.begin_episode(e.world, e.obs_memory);
    e.observer.observe(e.world, e.obs_memory, out);
    fill_real(e);
    e.real.walk_target_dist_prev = e.real.walk_target_dist;
    task->begin_episode(out.data(), &e.real, e.task_memory);
    e.episode_return = 0.0;
    e.episode_length = 0;
  }

  void step_one(int i, const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) {
    EnvSlot& e = *envs[static_cast<std::size_t>(i)];
    World& w = e.world;
    w.step(actions.col(i));
    auto next = out.obs.col(i);
    bool failed = !w.numerically_ok();
    double reward = 0.0;
    bool terminated = false;
    if (!failed) {
      e.observer.observe(w, e.obs_memory, next);
      failed = !next.allFinite();
    }
    if (!failed) {
      fill_real(e);
      TaskInput in;
      in.state = obs.col(i).data();
      in.action = actions.col(i).data();
      in.next_state = next.data();
      in.action_dim = static_cast<int>(actions.rows());
      in.real = &e.real;
      const TaskOutput t = task->evaluate(in, e.task_memory);
      reward = t.reward;
      terminated = t.terminated;
    } else {
      // The state is no longer meaningful: end the episode, report the last valid state.
      next = obs.col(i);
    }
    if (out.record(i, reward, terminated, failed, task->max_episode_steps(), e.episode_return,
                   e.episode_length))
      reset_one(i, next);
  }
};

BulletVecEnv::BulletVecEnv(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& options,
                           std::shared_ptr<const Task> task) {
  // Null pointers are the caller's mistake, not bad user input.
  if (!robot) throw std::invalid_argument("BulletVecEnv: robot is null");
  if (!task) throw std::invalid_argument("BulletVecEnv: task is null");
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(robot), options, std::move(task));
  Impl& d = *impl_;
  if (d.task->layout().signature() != d.layout.signature())
    throw ConfigError("BulletVecEnv: the task was built for state layout '" +
                      d.task->layout().signature() + "' but the env emits '" +
                      d.layout.signature() + "'");
  // Each env is built by the thread that owns it (no stealing here: ownership is the point).
  d.pool.run(
      [&d](int i) {
        d.envs[static_cast<std::size_t>(i)] =
            std::make_unique<EnvSlot>(d.robot, d.options.physics, d.layout);
      },
      /*steal=*/false);
  d.obs.setZero(d.layout.dim(), options.num_envs);
}

BulletVecEnv::~BulletVecEnv() = default;

int BulletVecEnv::num_envs() const { return impl_->options.num_envs; }
int BulletVecEnv::obs_dim() const { return impl_->layout.dim(); }
int BulletVecEnv::action_dim() const { return impl_->robot->num_motors(); }
const StateLayout& BulletVecEnv::layout() const { return impl_->layout; }
double BulletVecEnv::control_dt() const { return impl_->options.physics.control_dt; }
const World& BulletVecEnv::world(int i) const {
  return impl_->envs.at(static_cast<std::size_t>(i))->world;
}
std::int64_t BulletVecEnv::total_steps() const { return impl_->total_steps; }

void BulletVecEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) {
  Impl& d = *impl_;
  const int n = num_envs();
  if (obs.rows() != d.layout.dim() || obs.cols() != n)
    throw ConfigError("BulletVecEnv::reset: obs must be " + std::to_string(d.layout.dim()) + " x " +
                      std::to_string(n) + ", got " + std::to_string(obs.rows()) + " x " +
                      std::to_string(obs.cols()));
  const Rng root = Rng(seed).derive("env");
  for (int i = 0; i < n; ++i) d.envs[static_cast<std::size_t>(i)]->rng = root.derive(static_cast<std::uint64_t>(i));
  d.pool.run([&d](int i) { d.reset_one(i, d.obs.col(i)); });
  obs = d.obs;
}

void BulletVecEnv::step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) {
  Impl& d = *impl_;
  const int n = num_envs();
  if (actions.rows() != action_dim() || actions.cols() != n)
    throw ConfigError("BulletVecEnv::step: actions must be " + std::to_string(action_dim()) + " x " +
                      std::to_string(n) + ", got " + std::to_string(actions.rows()) + " x " +
                      std::to_string(actions.cols()));
  out.resize(d.layout.dim(), n);
  // Each thread steps its own shard of worlds, then helps with the other's (shard_pool.hpp).
  d.pool.run([&](int i) { d.step_one(i, actions, out); });
  d.obs = out.obs;
  d.total_steps += n;
}

}  // namespace selfmodel
