// Where the time of an imagined-PPO run goes, and how close each part runs to the core's
// measured FMA peak (docs/benchmarks.md, "where the time goes"). The run is BM_DynaPpo's
// (bench_dyna.cpp: Ant-sized K = 5 self-model 29-256-256-21 SiLU float, 16 imagined envs x 128
// steps, CleanRL's 10 epochs x 32 minibatches over 28-64-64-8 / 28-64-64-1 tanh; G = 1 turns on
// the guards, every member predicting every column). Per part: its share of the wall time, its
// arithmetic rate (the GEMM FLOPs of the part divided by the part's time) and that rate as a
// fraction of the peak of the precision it runs in (float for the model and the float update,
// double for the rollout's policy inference), measured in the same process at the vector width
// of the kernels in use (512-bit with AVX-512, else 256-bit). CPU-time based where the
// machine is shared: the part timers are wall clocks, so run it on a quiet core or compare
// ratios of runs made side by side. With 2 update threads the update's rate is that of two
// cores against one core's peak.
//   bench_shares --benchmark_filter=BM_ImaginedPpoShares
#include <benchmark/benchmark.h>

#include <vector>

#include "ant_dyna_fixture.hpp"
#include "peak_fma.hpp"
#include "selfmodel/core/cpu_check.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/rl/ppo_threads.hpp"  // THREADS

using namespace selfmodel;
using selfmodel_bench::ant;
using selfmodel_bench::AntModel;

namespace {

// 2 · Σ_l in_l · out_l: the multiply-adds of one column's forward pass.
double forward_flops(const std::vector<int>& sizes) {
  double f = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) f += 2.0 * sizes[l] * sizes[l + 1];
  return f;
}
// Backward: dW for every layer, dX for every layer but the first.
double backward_flops(const std::vector<int>& sizes) {
  double f = forward_flops(sizes);
  if (sizes.size() >= 2) f += forward_flops(sizes) - 2.0 * sizes[0] * sizes[1];
  return f;
}

void BM_ImaginedPpoShares(benchmark::State& state) {
  const AntModel& a = ant();
  const bool guards = state.range(1) != 0;
  DynaOptions d;
  d.model_env.num_envs = static_cast<int>(state.range(0));
  d.ppo.num_steps = 2048 / d.model_env.num_envs;
  selfmodel_bench::guard(d.model_env, guards);
  ModelVecEnv env(a.model, a.task, model_env_data(a.data, 0, *a.model), d.model_env);
  set_ppo_update_threads(static_cast<int>(state.range(2)));  // THREADS
  const PpoOptions& o = d.ppo;
  const selfmodel_bench::PpoTimes t = selfmodel_bench::timed_imagined_ppo(state, env, o);
  const double env_s = t.env_s, inf_s = t.inf_s, upd_s = t.upd_s, wall = t.wall;
  set_ppo_update_threads(1);  // THREADS
  const double steps = static_cast<double>(t.steps_per_iteration) * static_cast<double>(state.iterations());
  const int obs = env.obs_dim(), act = env.action_dim();
  const std::vector<int> actor{obs, 64, 64, act}, critic{obs, 64, 64, 1};
  const double members = guards ? a.model->ensemble_size() : 1;
  const double model_flops = steps * members * forward_flops(a.model->spec().sizes);
  const double infer_flops = steps * (forward_flops(actor) + forward_flops(critic));
  const double update_flops = steps * o.epochs *
                              (forward_flops(actor) + backward_flops(actor) + forward_flops(critic) + backward_flops(critic));
  const bool wide = missing_cpu_features("x86-64-v4").empty() && std::getenv("SELFMODEL_KERNELS") == nullptr;
  const double peak_f = wide ? selfmodel_bench::measured_peak_gflops<float, 64>()
                             : selfmodel_bench::measured_peak_gflops<float, 32>();
  const double peak_d = wide ? selfmodel_bench::measured_peak_gflops<double, 64>()
                             : selfmodel_bench::measured_peak_gflops<double, 32>();
  const double peak_upd = o.update_precision == PpoPrecision::kFloat ? peak_f : peak_d;
  state.counters["s_per_1M"] = wall / steps * 1e6;
  state.counters["env"] = env_s / wall;
  state.counters["infer"] = inf_s / wall;
  state.counters["update"] = upd_s / wall;
  state.counters["env_GF"] = model_flops / env_s * 1e-9;
  state.counters["infer_GF"] = infer_flops / inf_s * 1e-9;
  state.counters["upd_GF"] = update_flops / upd_s * 1e-9;
  state.counters["env_peak"] = model_flops / env_s * 1e-9 / peak_f;
  state.counters["infer_peak"] = infer_flops / inf_s * 1e-9 / peak_d;
  state.counters["upd_peak"] = update_flops / upd_s * 1e-9 / peak_upd;
  state.counters["peak_f_GF"] = peak_f;
  state.counters["peak_d_GF"] = peak_d;
}
// Arguments: imagined envs, guards (0/1), PPO update threads (set_ppo_update_threads).
BENCHMARK(BM_ImaginedPpoShares)->Args({16, 0, 1})->Args({16, 1, 1})->Args({16, 0, 2})->Args({16, 1, 2})->Unit(benchmark::kSecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
