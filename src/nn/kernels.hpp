#pragma once
// Private: the instruction-set variants of the nn kernels and the run-time choice between them.
// Included by the per-instruction-set files, so it includes no Eigen and no C++ library template.
#include <cstddef>

namespace selfmodel::nn_detail {

/// An instruction-set variant of the kernels.
enum class KernelIsa {
  kBaseline,  ///< the library's -march (x86-64-v3 by default: 256-bit AVX2 + FMA)
  kAvx512,    ///< -march=x86-64-v4: 512-bit vectors (x86-64 builds only)
};

/// The entry points of one variant (the GEMM as gemm() in nn/gemm.hpp).
struct KernelTable {
  const char* name;
  std::size_t (*gemm_scratch_f)();
  std::size_t (*gemm_scratch_d)();
  void (*gemm_f)(std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t, const float*, std::ptrdiff_t, bool,
                 const float*, std::ptrdiff_t, bool, float*, std::ptrdiff_t, bool, float*);
  void (*gemm_d)(std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t, const double*, std::ptrdiff_t, bool,
                 const double*, std::ptrdiff_t, bool, double*, std::ptrdiff_t, bool, double*);
  /// a := act(z) over n contiguous values (a may equal z); act is an Activation's value.
  void (*act_forward_f)(int act, const float* z, float* a, std::ptrdiff_t n);
  void (*act_forward_d)(int act, const double* z, double* a, std::ptrdiff_t n);
  /// delta := g ⊙ act'(z) given z and a = act(z); g and delta may alias.
  void (*act_backward_f)(int act, const float* z, const float* a, const float* g, float* delta, std::ptrdiff_t n);
  void (*act_backward_d)(int act, const double* z, const double* a, const double* g, double* delta,
                         std::ptrdiff_t n);
  /// z[i + j·rows] += b[i], then a := act(z) over rows × n contiguous values (a may equal z):
  /// the bias add and act_forward in one pass where rows is a whole number of vectors.
  void (*bias_forward_f)(int act, std::ptrdiff_t rows, std::ptrdiff_t n, const float* b, float* z, float* a);
  void (*bias_forward_d)(int act, std::ptrdiff_t rows, std::ptrdiff_t n, const double* b, double* z, double* a);
  /// gb[i] += Σ_j d[i + j·rows] over j = 0, ..., n − 1 in increasing j (a bias gradient).
  void (*row_sums_f)(std::ptrdiff_t rows, std::ptrdiff_t n, const float* d, float* gb);
  void (*row_sums_d)(std::ptrdiff_t rows, std::ptrdiff_t n, const double* d, double* gb);
};

/// The variants compiled into this library (nullptr: not compiled for this target).
const KernelTable* kernels_baseline();
const KernelTable* kernels_avx512();

/// "baseline" or "avx512".
const char* kernel_isa_name(KernelIsa isa);

/// Whether `isa` is compiled in and this CPU (and OS) can run it.
bool kernel_isa_available(KernelIsa isa);

/// The variant in use. Chosen at the first call: the environment variable SELFMODEL_KERNELS
/// (auto, baseline or avx512; ConfigError for another value or an unavailable variant), else
/// AVX-512 when available, else the baseline.
KernelIsa active_kernel_isa();

/// Switches every later kernel call to `isa` (tests and benchmarks compare the variants);
/// ConfigError when it is not available. Not synchronised with kernels running in other threads.
void set_kernel_isa(KernelIsa isa);

/// The active variant's table.
const KernelTable& active_kernels();

}  // namespace selfmodel::nn_detail
