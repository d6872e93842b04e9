#pragma once
// Private: the single-threaded GEMM (and, in nn/kernels.hpp, the activations) behind Mlp, not
// installed, not part of the API. The kernels are compiled once per instruction set
// (src/nn/gemm_kernels.hpp, kernels_<isa>.cpp) and chosen at run time: AVX-512 where the CPU
// has it, the library's baseline (x86-64-v3: AVX2 + FMA) otherwise. Both give the same bits.
#include <cstddef>

namespace selfmodel::nn_detail {

/// Number of Scalars of scratch gemm() needs, whatever the matrix sizes and kernel set.
template <typename Scalar>
std::size_t gemm_scratch_size();

/// C(M×N) = [C +] op(A)(M×K) · op(B)(K×N), all column-major with leading dimensions lda, ldb,
/// ldc; op(X) = X^T when the trans flag is set. `accumulate` adds to C instead of overwriting
/// it. `scratch` holds gemm_scratch_size<Scalar>() values. Single-threaded, no allocation.
/// Runs the active kernel set (active_kernel_isa()).
template <typename Scalar>
void gemm(std::ptrdiff_t M, std::ptrdiff_t N, std::ptrdiff_t K, const Scalar* A,
          std::ptrdiff_t lda, bool trans_a, const Scalar* B, std::ptrdiff_t ldb, bool trans_b,
          Scalar* C, std::ptrdiff_t ldc, bool accumulate, Scalar* scratch);

}  // namespace selfmodel::nn_detail
