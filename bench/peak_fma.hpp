#pragma once
// The core's measured fused-multiply-add peak (bench_peak, bench_shares): independent FMA chains
// in registers, no memory traffic, 256- or 512-bit vectors of float or double. Each chain is
// a ← a·m + c with m = 1 − 1e-7, which stays near 1 (no overflow, no subnormals).
#include <time.h>

#include <algorithm>
#include <cstdint>

namespace selfmodel_bench {

template <typename S, int Bytes>
struct FmaPeak;

#define SELFMODEL_FMA_LOOP(S, BYTES, TARGET)                                                     \
  template <>                                                                                    \
  struct FmaPeak<S, BYTES> {                                                                     \
    /* Runs `iters` rounds of 12 chains; returns a value that depends on every chain. */        \
    __attribute__((target(TARGET), noinline)) static double run(std::int64_t iters) {          \
      typedef S V __attribute__((vector_size(BYTES)));                                           \
      const V m = V{} + S(1 - 1e-7), c = V{} + S(1e-7);                                          \
      V a0 = V{} + S(1.0), a1 = a0 + S(0.01), a2 = a0 + S(0.02), a3 = a0 + S(0.03);               \
      V a4 = a0 + S(0.04), a5 = a0 + S(0.05), a6 = a0 + S(0.06), a7 = a0 + S(0.07);               \
      V a8 = a0 + S(0.08), a9 = a0 + S(0.09), a10 = a0 + S(0.10), a11 = a0 + S(0.11);             \
      for (std::int64_t i = 0; i < iters; ++i) {                                                 \
        a0 = a0 * m + c; a1 = a1 * m + c; a2 = a2 * m + c; a3 = a3 * m + c;                      \
        a4 = a4 * m + c; a5 = a5 * m + c; a6 = a6 * m + c; a7 = a7 * m + c;                      \
        a8 = a8 * m + c; a9 = a9 * m + c; a10 = a10 * m + c; a11 = a11 * m + c;                  \
        __asm__ volatile("" : "+x"(a0), "+x"(a1), "+x"(a2), "+x"(a3), "+x"(a4), "+x"(a5));               \
        __asm__ volatile("" : "+x"(a6), "+x"(a7), "+x"(a8), "+x"(a9), "+x"(a10), "+x"(a11));             \
      }                                                                                          \
      const V s = ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7)) + ((a8 + a9) + (a10 + a11)); \
      double out = 0;                                                                            \
      for (int k = 0; k < static_cast<int>(BYTES / sizeof(S)); ++k) out += static_cast<double>(s[k]); \
      return out;                                                                                \
    }                                                                                            \
    /* FLOPs of run(iters): 12 chains × lanes × 2 per FMA. */                                    \
    static double flops(std::int64_t iters) {                                                    \
      return 12.0 * 2.0 * static_cast<double>(BYTES / sizeof(S)) * static_cast<double>(iters);  \
    }                                                                                            \
  };
SELFMODEL_FMA_LOOP(float, 32, "avx2,fma")
SELFMODEL_FMA_LOOP(double, 32, "avx2,fma")
SELFMODEL_FMA_LOOP(float, 64, "avx512f")
SELFMODEL_FMA_LOOP(double, 64, "avx512f")
#undef SELFMODEL_FMA_LOOP

/// Measured peak in GFLOP/s of this thread's core (CPU time, so a loaded machine's preemption
/// does not count): the best of `reps` runs of ~0.05 s each.
template <typename S, int Bytes>
double measured_peak_gflops(int reps = 5) {
  constexpr std::int64_t kIters = 20'000'000;
  double best = 0;
  for (int r = 0; r < reps; ++r) {
    timespec t0{}, t1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
    volatile double sink = FmaPeak<S, Bytes>::run(kIters);
    (void)sink;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
    const double s = static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
    if (s > 0) best = std::max(best, FmaPeak<S, Bytes>::flops(kIters) / s * 1e-9);
  }
  return best;
}

}  // namespace selfmodel_bench
