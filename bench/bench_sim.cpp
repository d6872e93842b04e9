// BM_Step: control steps per second per robot, single thread, including reading the full
// observation state (motor positions and velocities, torso position/orientation/Euler/velocity,
// foot contacts, parts mean) after every step. PyBullet's env.step rates (spec) for comparison:
// Hopper 5.3k, Walker2D 3.45k, HalfCheetah 3.28k, Ant 2.47k, Humanoid 1.65k steps/s; Laikago
// (the reference's robots/laikago README, its own loop with state reads) 4.96k-5.15k steps/s.
// BM_VecEnv/threads/worlds: BulletVecEnv with 8 (or 16) worlds (walk task, observations, resets
// included), stepped by 1 or 2 threads; steps_per_s counts env steps (worlds per iteration) per
// wall-clock second.
#include <benchmark/benchmark.h>

#include <cmath>

#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;

static void BM_Step(benchmark::State& state, const char* robot) {
  auto model = load_robot(robot);
  World w(model);
  Rng rng(1);
  w.reset(ResetMode::kNoisy, rng);
  const int m = model->num_motors();
  Eigen::VectorXd a(m), q(m), qd(m), c(model->num_feet());
  double sink = 0;
  int t = 0;
  for (auto _ : state) {
    for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1, 1);
    w.step(a);
    w.motor_positions(q);
    w.motor_velocities(qd);
    w.foot_contacts(c);
    const auto p = w.torso_position();
    const auto rpy = w.torso_rpy();
    const auto v = w.torso_linear_velocity();
    const auto xy = w.parts_mean_xy();
    sink += p[2] + rpy[1] + v[0] + xy[0] + q[0] + qd[0] + (c.size() ? c[0] : 0.0);
    if (++t >= 1000 || !w.numerically_ok()) {  // episodes of at most 1000 steps (reset not timed)
      state.PauseTiming();
      w.reset(ResetMode::kNoisy, rng);
      t = 0;
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(sink);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Step, hopper, "hopper");
BENCHMARK_CAPTURE(BM_Step, walker2d, "walker2d");
BENCHMARK_CAPTURE(BM_Step, half_cheetah, "half_cheetah");
BENCHMARK_CAPTURE(BM_Step, ant, "ant");
BENCHMARK_CAPTURE(BM_Step, humanoid, "humanoid");
BENCHMARK_CAPTURE(BM_Step, quadruped12, "quadruped12");
BENCHMARK_CAPTURE(BM_Step, laikago, "laikago");

static void BM_VecEnv(benchmark::State& state, const char* robot) {
  auto model = load_robot(robot);
  BulletEnvOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.num_envs = static_cast<int>(state.range(1));
  const StateLayout layout(*model, o.state);
  BulletVecEnv env(model, o, make_task(*model, layout, o.physics.control_dt, TaskOptions{}));
  Eigen::MatrixXd obs(env.obs_dim(), o.num_envs), act(env.action_dim(), o.num_envs);
  env.reset(1, obs);
  Rng rng(2);
  VecStep out;
  for (auto _ : state) {
    for (Eigen::Index k = 0; k < act.size(); ++k) act.data()[k] = rng.uniform(-1.0, 1.0);
    env.step(act, out);
    benchmark::DoNotOptimize(out.obs.data());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * o.num_envs, benchmark::Counter::kIsRate);
}

static void vec_env_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "worlds"})->Args({1, 8})->Args({2, 8})->Args({1, 16})->Args({2, 16})->UseRealTime();
}
BENCHMARK_CAPTURE(BM_VecEnv, hopper, "hopper")->Apply(vec_env_args);
BENCHMARK_CAPTURE(BM_VecEnv, ant, "ant")->Apply(vec_env_args);
BENCHMARK_CAPTURE(BM_VecEnv, humanoid, "humanoid")->Apply(vec_env_args);

BENCHMARK_MAIN();
