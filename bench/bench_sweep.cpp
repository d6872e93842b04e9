// Cost of one sweep cell per robot (docs/benchmarks.md "sweep"): run_cell of the self-model arm
// (collect |D| = 1000, K = 5 fit, Dyna with a reduced imagined budget, 10 real episodes), the
// model-free arm (PPO on 1000 real steps) and the random arm. The self-model figure scales
// linearly in the imagined budget beyond a fixed cost; the 50k and 200k rows give both.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "selfmodel/experiment/sweep.hpp"

namespace {

namespace fs = std::filesystem;

const char* const kRobots[] = {"hopper", "walker2d", "half_cheetah", "ant", "quadruped12", "humanoid"};

void run_one(benchmark::State& state, const char* arm, std::int64_t imagined) {
  using namespace selfmodel;
  SweepConfig c = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/ci.yaml");
  c.robots = {kRobots[state.range(0)]};
  c.seeds = 1;
  c.arms = {arm};
  c.dyna.ppo.total_steps = imagined;
  const auto cells = enumerate_cells(c);
  const fs::path out = fs::temp_directory_path() / "selfmodel_bench_sweep";
  for (auto _ : state) {
    fs::remove_all(out);
    run_cell(c, cells.at(0), out);
  }
  state.SetLabel(c.robots[0]);
}

void BM_SelfModelCell50k(benchmark::State& s) { run_one(s, "self_model", 51200); }
void BM_SelfModelCell200k(benchmark::State& s) { run_one(s, "self_model", 204800); }
void BM_ModelFreeCell(benchmark::State& s) { run_one(s, "model_free", 2048); }
void BM_RandomCell(benchmark::State& s) { run_one(s, "random", 2048); }

}  // namespace

BENCHMARK(BM_SelfModelCell50k)->DenseRange(0, 5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SelfModelCell200k)->DenseRange(0, 5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_ModelFreeCell)->DenseRange(0, 5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RandomCell)->DenseRange(0, 5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
