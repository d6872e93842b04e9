// The nn kernels compiled for x86-64-v4 (AVX-512; CMakeLists.txt sets -march for this file on
// x86-64). Only reached after active_kernel_isa() has checked the CPU. Nothing outside the
// isa_avx512 namespace is defined here except kernels_avx512(), which is plain x86-64 code:
// a static table of function addresses.
#include "nn/kernels.hpp"

#if defined(__AVX512F__)
#define SELFMODEL_KERNEL_ISA isa_avx512
#include "nn/gemm_kernels.hpp"
#include "nn/activation_kernels.hpp"
#endif

namespace selfmodel::nn_detail {

const KernelTable* kernels_avx512() {
#if defined(__AVX512F__)
  static const KernelTable table{"avx512", isa_avx512::gemm_scratch_f, isa_avx512::gemm_scratch_d,
                                 isa_avx512::gemm_f, isa_avx512::gemm_d,
                                 isa_avx512::act_forward_f, isa_avx512::act_forward_d,
                                 isa_avx512::act_backward_f, isa_avx512::act_backward_d,
                                 isa_avx512::bias_forward_f, isa_avx512::bias_forward_d,
                                 isa_avx512::row_sums_f, isa_avx512::row_sums_d};
  return &table;
#else
  return nullptr;
#endif
}

}  // namespace selfmodel::nn_detail
