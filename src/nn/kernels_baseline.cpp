// The nn kernels compiled for the library's own -march (x86-64-v3 by default).
#include "nn/kernels.hpp"

#define SELFMODEL_KERNEL_ISA isa_baseline
#include "nn/gemm_kernels.hpp"
#include "nn/activation_kernels.hpp"

namespace selfmodel::nn_detail {

const KernelTable* kernels_baseline() {
  static const KernelTable table{"baseline", isa_baseline::gemm_scratch_f, isa_baseline::gemm_scratch_d,
                                 isa_baseline::gemm_f, isa_baseline::gemm_d,
                                 isa_baseline::act_forward_f, isa_baseline::act_forward_d,
                                 isa_baseline::act_backward_f, isa_baseline::act_backward_d,
                                 isa_baseline::bias_forward_f, isa_baseline::bias_forward_d,
                                 isa_baseline::row_sums_f, isa_baseline::row_sums_d};
  return &table;
}

}  // namespace selfmodel::nn_detail
