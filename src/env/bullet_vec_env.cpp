#include "selfmodel/env/bullet_vec_env.hpp"

#include <cmath>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"

namespace selfmodel {

void VecStep::resize(int obs_dim, int num_envs) {
  if (obs.rows() == obs_dim && obs.cols() == num_envs) return;
  obs.setZero(obs_dim, num_envs);
  final_obs.setZero(obs_dim, num_envs);
  reward.setZero(num_envs);
  terminated.assign(static_cast<std::size_t>(num_envs), 0);
  truncated.assign(static_cast<std::size_t>(num_envs), 0);
  numerical_failure.assign(static_cast<std::size_t>(num_envs), 0);
  episode_return.setZero(num_envs);
  episode_length.assign(static_cast<std::size_t>(num_envs), 0);
}

void BulletEnvOptions::validate() const {
  if (num_envs < 1)
    throw ConfigError("env.num_envs: expected an integer >= 1, found " + std::to_string(num_envs));
  if (threads < 1)
    throw ConfigError("env.threads: expected an integer >= 1, found " + std::to_string(threads));
  physics.validate();
}

struct BulletVecEnv::Impl {
  std::shared_ptr<const RobotModel> robot;
  BulletEnvOptions options;
  std::shared_ptr<const Task> task;
  StateLayout layout;
  std::vector<World> worlds;
  std::vector<StateObserver> observers;
  std::vector<ObserverMemory> obs_memory;
  std::vector<TaskMemory> task_memory;
  std::vector<Rng> rngs;
  std::vector<RealInfo> real;
  std::vector<double> returns;
  std::vector<int> lengths;
  Eigen::MatrixXd obs;  // current observation of every env (dim × N)
  std::int64_t total_steps = 0;

  Impl(std::shared_ptr<const RobotModel> r, const BulletEnvOptions& o, std::shared_ptr<const Task> t)
      : robot(std::move(r)), options(o), task(std::move(t)), layout(*robot, o.state) {}

  void fill_real(int i) {
    real[i].torso_z = worlds[i].torso_position()[2];
    if (task->requires_real_info()) {
      real[i].walk_target_dist_prev = real[i].walk_target_dist;
      real[i].walk_target_dist = StateObserver::walk_target_distance(worlds[i]);
    }
  }

  // Resets env i and writes its first observation into `out`.
  void reset_one(int i, Eigen::Ref<Eigen::VectorXd> out) {
    worlds[i].reset(options.reset_mode, rngs[i]);
    observers[i].begin_episode(worlds[i], obs_memory[i]);
    observers[i].observe(worlds[i], obs_memory[i], out);
    fill_real(i);
    real[i].walk_target_dist_prev = real[i].walk_target_dist;
    task->begin_episode(out.data(), &real[i], task_memory[i]);
    returns[i] = 0.0;
    lengths[i] = 0;
  }

  void step_one(int i, const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) {
    World& w = worlds[i];
    w.step(actions.col(i));
    auto next = out.obs.col(i);
    bool failed = !w.numerically_ok();
    double reward = 0.0;
    bool terminated = false;
    if (!failed) {
      observers[i].observe(w, obs_memory[i], next);
      failed = !next.allFinite();
    }
    if (!failed) {
      fill_real(i);
      TaskInput in;
      in.state = obs.col(i).data();
      in.action = actions.col(i).data();
      in.next_state = next.data();
      in.action_dim = static_cast<int>(actions.rows());
      in.real = &real[i];
      const TaskOutput t = task->evaluate(in, task_memory[i]);
      reward = t.reward;
      terminated = t.terminated;
    } else {
      // The state is no longer meaningful: end the episode, report the last valid state.
      next = obs.col(i);
      terminated = true;
    }
    returns[i] += reward;
    ++lengths[i];
    const bool truncated = !terminated && lengths[i] >= task->max_episode_steps();
    out.reward[i] = reward;
    out.terminated[i] = terminated;
    out.truncated[i] = truncated;
    out.numerical_failure[i] = failed;
    if (terminated || truncated) {
      out.final_obs.col(i) = next;
      out.episode_return[i] = returns[i];
      out.episode_length[i] = lengths[i];
      reset_one(i, next);
    }
  }
};

BulletVecEnv::BulletVecEnv(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& options,
                           std::shared_ptr<const Task> task) {
  if (!robot) throw ConfigError("BulletVecEnv: robot is null");
  if (!task) throw ConfigError("BulletVecEnv: task is null");
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(robot), options, std::move(task));
  Impl& d = *impl_;
  if (d.task->layout().signature() != d.layout.signature())
    throw ConfigError("BulletVecEnv: the task was built for state layout '" +
                      d.task->layout().signature() + "' but the env emits '" +
                      d.layout.signature() + "'");
  const int n = options.num_envs;
  d.worlds.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    d.worlds.emplace_back(d.robot, options.physics);
    d.observers.emplace_back(*d.robot, d.layout);
  }
  d.obs_memory.resize(static_cast<std::size_t>(n));
  d.task_memory.resize(static_cast<std::size_t>(n));
  d.rngs.assign(static_cast<std::size_t>(n), Rng(0));
  d.real.resize(static_cast<std::size_t>(n));
  d.returns.assign(static_cast<std::size_t>(n), 0.0);
  d.lengths.assign(static_cast<std::size_t>(n), 0);
  d.obs.setZero(d.layout.dim(), n);
}

BulletVecEnv::~BulletVecEnv() = default;

int BulletVecEnv::num_envs() const { return impl_->options.num_envs; }
int BulletVecEnv::obs_dim() const { return impl_->layout.dim(); }
int BulletVecEnv::action_dim() const { return impl_->robot->num_motors(); }
const StateLayout& BulletVecEnv::layout() const { return impl_->layout; }
double BulletVecEnv::control_dt() const { return impl_->options.physics.control_dt; }
const World& BulletVecEnv::world(int i) const { return impl_->worlds.at(static_cast<std::size_t>(i)); }
std::int64_t BulletVecEnv::total_steps() const { return impl_->total_steps; }

void BulletVecEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) {
  Impl& d = *impl_;
  const int n = num_envs();
  if (obs.rows() != d.layout.dim() || obs.cols() != n)
    throw ConfigError("BulletVecEnv::reset: obs must be " + std::to_string(d.layout.dim()) + " x " +
                      std::to_string(n) + ", got " + std::to_string(obs.rows()) + " x " +
                      std::to_string(obs.cols()));
  const Rng root = Rng(seed).derive("env");
  for (int i = 0; i < n; ++i) d.rngs[static_cast<std::size_t>(i)] = root.derive(static_cast<std::uint64_t>(i));
#pragma omp parallel for schedule(static) num_threads(d.options.threads) if (d.options.threads > 1)
  for (int i = 0; i < n; ++i) d.reset_one(i, d.obs.col(i));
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
  // Dynamic: env steps vary (contacts, resets) and the cores are often shared, so a static
  // split leaves one thread waiting for the other. Results do not depend on the assignment.
#pragma omp parallel for schedule(dynamic, 1) num_threads(d.options.threads) if (d.options.threads > 1)
  for (int i = 0; i < n; ++i) d.step_one(i, actions, out);
  d.obs = out.obs;
  d.total_steps += n;
}

}  // namespace selfmodel
