// Self-model benchmarks: batched prediction throughput (imagined steps/s) for an Ant-size
// model, the fit wall time at |D| = 1000 on real Ant random-motion data (single thread), and
// fits at |D| = 10k on 1 and 2 threads (set_fit_threads; wall time, the same bytes).
//   ./build/bench/bench_model
//   ./build/bench/bench_model --benchmark_filter=BM_FitThreads
#include <benchmark/benchmark.h>

#include <map>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/fit_threads.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

namespace {

// Ant: 8 motors → state 2·8+5 = 21, action 8.
constexpr int kState = 21, kAction = 8;

Dataset random_dataset(int n, std::uint64_t seed) {
  Rng rng(seed);
  Dataset d;
  d.robot = "bench";
  d.layout_signature = "bench";
  for (int i = 0; i < kState; ++i) d.state_names.push_back("s" + std::to_string(i));
  for (int i = 0; i < kAction; ++i) d.action_names.push_back("a" + std::to_string(i));
  d.control_dt = 0.0165;
  d.states.resize(kState, n);
  d.actions.resize(kAction, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < kState; ++i) d.states(i, j) = rng.normal();
    for (int i = 0; i < kAction; ++i) d.actions(i, j) = rng.uniform(-1, 1);
  }
  d.next_states = d.states * 0.9;
  d.terminated.assign(static_cast<std::size_t>(n), 0);
  for (int b = 0; b < n; b += 100) d.episode_begin.push_back(b);
  d.episode_begin.push_back(n);
  return d;
}

const SelfModel& ant_size_model(int k) {
  static std::map<int, SelfModel> cache;
  auto it = cache.find(k);
  if (it == cache.end()) {
    SelfModelOptions o;
    o.hidden = {256, 256};
    o.ensemble = k;
    o.max_epochs = 1;  // weights do not change the cost; one epoch gives the right shapes
    it = cache.emplace(k, fit_self_model(random_dataset(1000, 1), o, 0)).first;
  }
  return it->second;
}

void BM_Predict(benchmark::State& state, PredictMode mode, int k) {
  const SelfModel& m = ant_size_model(k);
  const int b = static_cast<int>(state.range(0));
  Rng rng(3);
  Eigen::MatrixXd s(kState, b), a(kAction, b), next(kState, b);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < kState; ++i) s(i, j) = rng.normal();
    for (int i = 0; i < kAction; ++i) a(i, j) = rng.uniform(-1, 1);
  }
  PredictWorkspace ws;
  m.prepare(ws, b);
  for (auto _ : state) {
    m.predict(s, a, next, ws, mode, 0, &rng);
    benchmark::DoNotOptimize(next.data());
  }
  state.SetItemsProcessed(state.iterations() * b);  // imagined environment steps
}

// The bare network pass of one member on the same batch: what predict() adds is the difference.
void BM_MemberForwardOnly(benchmark::State& state) {
  const Mlp<float>& net = ant_size_model(1).member(0);
  const int b = static_cast<int>(state.range(0));
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(kState + kAction, b);
  MlpWorkspace<float> ws(net.spec(), b);
  for (auto _ : state) {
    auto y = net.forward(x, ws);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * b);
}

// Real Ant random-motion transitions (seed 0), collected once per size.
const Dataset& ant_random_motion(std::int64_t steps) {
  static std::map<std::int64_t, Dataset> cache;
  auto it = cache.find(steps);
  if (it == cache.end()) {
    CollectOptions c;
    c.steps = steps;
    it = cache.emplace(steps, collect_random_motion(load_robot("ant"), c, 0)).first;
  }
  return it->second;
}

void BM_Fit1000Ant(benchmark::State& state) {
  const Dataset& data = ant_random_motion(1000);
  SelfModelOptions o;
  o.ensemble = static_cast<int>(state.range(0));
  for (auto _ : state) {
    SelfModel m = fit_self_model(data, o, 0);
    benchmark::DoNotOptimize(&m);
  }
}

// Three epochs of a K = 5 fit of 256-256 members on 10k real Ant random-motion transitions:
// one-step (arg 0) or the transfer configuration's multi-step loss (arg 1: horizon 10, decay
// 0.9, selection on the 25-step open-loop error), on `threads` threads (arg 2).
void BM_FitThreads(benchmark::State& state) {
  const Dataset& data = ant_random_motion(10000);
  SelfModelOptions o;
  o.max_epochs = 3;
  o.patience = 100;
  if (state.range(0) == 1) {
    o.rollout_loss.horizon = 10;
    o.rollout_loss.decay = 0.9;
    o.rollout_loss.warm_start_selection = WarmStartSelection::kOneStep;
    o.selection_horizon = 25;
    o.grad_clip = 10.0;
  }
  set_fit_threads(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    SelfModel m = fit_self_model(data, o, 0);
    benchmark::DoNotOptimize(&m);
  }
  set_fit_threads(1);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Predict, member_K1, PredictMode::kMember, 1)->Arg(64)->Arg(256)->UseRealTime();
BENCHMARK_CAPTURE(BM_Predict, random_member_K5, PredictMode::kRandomMember, 5)->Arg(64)->Arg(256)->UseRealTime();
BENCHMARK_CAPTURE(BM_Predict, mean_K5, PredictMode::kMean, 5)->Arg(64)->UseRealTime();
BENCHMARK(BM_MemberForwardOnly)->Arg(64)->UseRealTime();
BENCHMARK(BM_Fit1000Ant)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

BENCHMARK(BM_FitThreads)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"multi_step", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

BENCHMARK_MAIN();
