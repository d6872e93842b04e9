// PPO throughput (docs/benchmarks.md, "rl"):
//  * BM_PpoUpdate/<precision>: the optimisation half of one update at Ant sizes (obs 28, 8
//    actions, 2×64 tanh actor and critic; arg 0 = float nets, the default, 1 = double), batch 2048 = CleanRL's 1 env × 2048 steps, 32 minibatches,
//    10 epochs. Counters: "samples/s" = collected samples per second of update time (batch /
//    time of all 10 epochs) and "sample-epochs/s" = samples × epochs / time.
//  * BM_PpoTrainAnt: end-to-end train_ppo on the real Ant (pybullet task, 1 env, 1 thread),
//    3 updates of 2048 steps. Counters: env steps/s and the learner's share of wall time
//    (rollout inference + update) / wall.
#include <benchmark/benchmark.h>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "rl/ppo_internal.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"
#include "support/synthetic_rollout.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

namespace {

void BM_PpoUpdate(benchmark::State& state) {
  const int obs_dim = 28, act_dim = 8, T = 2048, N = 1;
  PpoOptions o;
  o.update_precision = state.range(0) == 0 ? PpoPrecision::kFloat : PpoPrecision::kDouble;
  Rng rng(1);
  GaussianPolicy policy(obs_dim, act_dim, o.policy, rng);
  RolloutBuffer buf(obs_dim, act_dim, N, T);
  Rng data(2);
  test_support::fill_synthetic_rollout(policy, buf, data, 0.001, o);
  PpoOptimizer opt(policy, o);
  PpoUpdateScratch scratch;
  Rng mb(3);
  GaussianPolicy p = policy;
  PpoOptimizer op = opt;
  for (auto _ : state) {
    // Restart from the same weights and Adam state each time so the work does not drift
    // (assignments of equal-sized vectors: no allocation, and none of the policy's inference
    // scratch is copied).
    p.actor().params() = policy.actor().params();
    p.critic().params() = policy.critic().params();
    p.log_std() = policy.log_std();
    op = opt;
    benchmark::DoNotOptimize(ppo_update(p, buf, o, op, mb, scratch).approx_kl);
  }
  state.SetLabel(state.range(0) == 0 ? "float" : "double");
  state.counters["samples/s"] = benchmark::Counter(T * N, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["sample-epochs/s"] =
      benchmark::Counter(T * N * o.epochs, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PpoTrainAnt(benchmark::State& state) {
  auto robot = load_robot("ant");
  BulletEnvOptions eo;
  eo.state.kind = StateKind::kPybullet;
  const StateLayout layout(*robot, eo.state);
  TaskOptions to;
  to.name = TaskName::kPybullet;
  BulletVecEnv env(robot, eo, make_task(*robot, layout, eo.physics.control_dt, to));
  PpoOptions o;
  o.total_steps = 3 * 2048;
  double steps = 0, wall = 0, learner = 0, envt = 0;
  for (auto _ : state) {
    const PpoResult r = train_ppo(env, o, 1);
    steps += static_cast<double>(r.summary.env_steps);
    wall += r.summary.wall_s;
    learner += r.summary.inference_s + r.summary.update_s;
    envt += r.summary.env_s;
  }
  state.counters["steps/s"] = steps / wall;
  state.counters["learner_share"] = learner / wall;
  state.counters["env_share"] = envt / wall;
}

}  // namespace

BENCHMARK(BM_PpoUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PpoTrainAnt)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_MAIN();
