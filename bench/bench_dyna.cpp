// Imagined PPO throughput at Ant sizes (docs/benchmarks.md, "dyna"; issue 6 target: 1M imagined
// PPO steps in <= 15 s on one core). The self-model has fit_self_model's default architecture
// (K = 5 members, 29 -> 256 -> 256 -> 21 SiLU, float), fitted for one epoch on 1000 random-motion
// Ant transitions (the weights do not change the cost); state 21 = 2m + 5, 8 actions; walk task,
// 100-step episodes; random member per env per step; one thread.
//  * BM_DynaPpo/N: train_ppo inside ModelVecEnv with DynaOptions' defaults (N = 16: 16 imagined
//    envs x 128 steps = 2048 per update, 32 minibatches, 10 epochs; N = 64: 64 x 32), 10
//    updates per iteration.
//    Counters: imagined steps/s, "s_per_1M" (seconds per 1M imagined steps), and the shares of
//    wall time in ModelVecEnv::step ("env"), rollout inference ("infer") and the update.
//  * BM_ModelVecEnvStep/N: ModelVecEnv::step alone for N envs (predict, clip, task, resets).
//  * The second argument G: 0 = no guards (every member predicted only for the columns it
//    serves), 1 = the transfer guards (MOReL HALT at 1 x the data's largest disagreement and
//    the max-pairwise uncertainty penalty: every member predicts every column).
#include <benchmark/benchmark.h>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"

#include "ant_dyna_fixture.hpp"

using namespace selfmodel;
using selfmodel_bench::ant;
using selfmodel_bench::AntModel;
using selfmodel_bench::guard;

namespace {

void BM_DynaPpo(benchmark::State& state) {
  const AntModel& a = ant();
  DynaOptions d;
  d.model_env.num_envs = static_cast<int>(state.range(0));
  d.ppo.num_steps = 2048 / d.model_env.num_envs;  // batch 2048 either way
  guard(d.model_env, state.range(1) != 0);
  ModelVecEnv env(a.model, a.task, model_env_data(a.data, 0, *a.model), d.model_env);
  const PpoOptions& o = d.ppo;
  const selfmodel_bench::PpoTimes t = selfmodel_bench::timed_imagined_ppo(state, env, o);
  const double env_s = t.env_s, inf_s = t.inf_s, upd_s = t.upd_s, wall = t.wall;
  const double steps = static_cast<double>(t.steps_per_iteration) * static_cast<double>(state.iterations());
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(t.steps_per_iteration),
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.counters["s_per_1M"] = wall / steps * 1e6;
  state.counters["env"] = env_s / wall;
  state.counters["infer"] = inf_s / wall;
  state.counters["update"] = upd_s / wall;
}
BENCHMARK(BM_DynaPpo)->Args({16, 0})->Args({16, 1})->Args({64, 0})->Args({64, 1})->Unit(benchmark::kSecond)->MinTime(2.0);

void BM_ModelVecEnvStep(benchmark::State& state) {
  const AntModel& a = ant();
  ModelEnvOptions o;
  o.num_envs = static_cast<int>(state.range(0));
  guard(o, state.range(1) != 0);
  ModelVecEnv env(a.model, a.task, model_env_data(a.data, 0, *a.model), o);
  Eigen::MatrixXd obs(env.obs_dim(), o.num_envs), act(env.action_dim(), o.num_envs);
  Rng rng(1);
  for (Eigen::Index k = 0; k < act.size(); ++k) act.data()[k] = rng.uniform(-1.0, 1.0);
  env.reset(0, obs);
  VecStep out;
  for (auto _ : state) {
    env.step(act, out);
    benchmark::DoNotOptimize(out.reward.data());
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(o.num_envs), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ModelVecEnvStep)->Args({1, 0})->Args({1, 1})->Args({16, 0})->Args({16, 1})->Args({64, 0})->Args({64, 1});

}  // namespace

BENCHMARK_MAIN();
