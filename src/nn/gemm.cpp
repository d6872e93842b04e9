// The run-time choice of the nn kernels' instruction set (nn/kernels.hpp) and gemm()'s dispatch.
#include "nn/gemm.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>

#include "nn/kernels.hpp"
#include "selfmodel/core/cpu_check.hpp"
#include "selfmodel/core/error.hpp"

namespace selfmodel::nn_detail {
namespace {

const KernelTable* table_of(KernelIsa isa) {
  return isa == KernelIsa::kAvx512 ? kernels_avx512() : kernels_baseline();
}

KernelIsa choose_at_start() {
  const char* env = std::getenv("SELFMODEL_KERNELS");
  const std::string want = env ? env : "auto";
  if (want == "auto" || want.empty())
    return kernel_isa_available(KernelIsa::kAvx512) ? KernelIsa::kAvx512 : KernelIsa::kBaseline;
  for (KernelIsa isa : {KernelIsa::kBaseline, KernelIsa::kAvx512}) {
    if (want != kernel_isa_name(isa)) continue;
    if (!kernel_isa_available(isa))
      throw ConfigError("SELFMODEL_KERNELS=" + want + ": this " +
                        (table_of(isa) ? "CPU cannot run it" : "build has no such kernels"));
    return isa;
  }
  throw ConfigError("SELFMODEL_KERNELS: expected auto, baseline or avx512, found '" + want + "'");
}

std::atomic<const KernelTable*>& active_slot() {
  static std::atomic<const KernelTable*> slot{table_of(choose_at_start())};
  return slot;
}

}  // namespace

const char* kernel_isa_name(KernelIsa isa) { return isa == KernelIsa::kAvx512 ? "avx512" : "baseline"; }

bool kernel_isa_available(KernelIsa isa) {
  if (table_of(isa) == nullptr) return false;
  return isa == KernelIsa::kBaseline || missing_cpu_features("x86-64-v4").empty();
}

KernelIsa active_kernel_isa() {
  return active_kernels().gemm_f == kernels_baseline()->gemm_f ? KernelIsa::kBaseline : KernelIsa::kAvx512;
}

void set_kernel_isa(KernelIsa isa) {
  if (!kernel_isa_available(isa))
    throw ConfigError(std::string("set_kernel_isa: the ") + kernel_isa_name(isa) +
                      " kernels are not available on this build or CPU");
  active_slot().store(table_of(isa), std::memory_order_relaxed);
}

const KernelTable& active_kernels() { return *active_slot().load(std::memory_order_relaxed); }

namespace {
std::size_t scratch_of(const KernelTable& t, float*) { return t.gemm_scratch_f(); }
std::size_t scratch_of(const KernelTable& t, double*) { return t.gemm_scratch_d(); }
auto gemm_of(const KernelTable& t, float*) { return t.gemm_f; }
auto gemm_of(const KernelTable& t, double*) { return t.gemm_d; }
}  // namespace

template <typename Scalar>
std::size_t gemm_scratch_size() {
  // The largest of the variants', so that a workspace stays valid when the variant changes.
  std::size_t n = scratch_of(*kernels_baseline(), static_cast<Scalar*>(nullptr));
  if (const KernelTable* t = kernels_avx512()) n = std::max(n, scratch_of(*t, static_cast<Scalar*>(nullptr)));
  return n;
}

template <typename S>
void gemm(std::ptrdiff_t M, std::ptrdiff_t N, std::ptrdiff_t K, const S* A, std::ptrdiff_t lda, bool ta,
          const S* B, std::ptrdiff_t ldb, bool tb, S* C, std::ptrdiff_t ldc, bool accumulate, S* scratch) {
  gemm_of(active_kernels(), C)(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
}

template std::size_t gemm_scratch_size<float>();
template std::size_t gemm_scratch_size<double>();
template void gemm<float>(std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t, const float*, std::ptrdiff_t, bool,
                          const float*, std::ptrdiff_t, bool, float*, std::ptrdiff_t, bool, float*);
template void gemm<double>(std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t, const double*, std::ptrdiff_t, bool,
                           const double*, std::ptrdiff_t, bool, double*, std::ptrdiff_t, bool, double*);

}  // namespace selfmodel::nn_detail
