// The core's fused-multiply-add peak (docs/benchmarks.md, "where the time goes"): 12
// independent FMA chains in registers, float and double, 256- and 512-bit vectors. The
// 512-bit rows run only on CPUs with AVX-512 (skipped with a message otherwise).
//   bench_peak --benchmark_filter=BM_PeakFma
#include <benchmark/benchmark.h>

#include "peak_fma.hpp"
#include "selfmodel/core/cpu_check.hpp"

namespace {

template <typename S, int Bytes>
void BM_PeakFma(benchmark::State& state) {
  if (Bytes == 64 && !selfmodel::missing_cpu_features("x86-64-v4").empty()) {
    state.SkipWithError("this CPU has no AVX-512");
    return;
  }
  constexpr std::int64_t kIters = 10'000'000;
  for (auto _ : state) benchmark::DoNotOptimize(selfmodel_bench::FmaPeak<S, Bytes>::run(kIters));
  state.counters["FLOP"] = benchmark::Counter(selfmodel_bench::FmaPeak<S, Bytes>::flops(kIters),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PeakFma<float, 32>)->Name("BM_PeakFma/float/256");
BENCHMARK(BM_PeakFma<float, 64>)->Name("BM_PeakFma/float/512");
BENCHMARK(BM_PeakFma<double, 32>)->Name("BM_PeakFma/double/256");
BENCHMARK(BM_PeakFma<double, 64>)->Name("BM_PeakFma/double/512");

}  // namespace

BENCHMARK_MAIN();
