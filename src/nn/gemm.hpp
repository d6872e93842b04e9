#pragma once
// Private: the single-threaded GEMM behind Mlp (not installed, not part of the API).
//
// Why not Eigen's product: for the 256-wide layers of the self-model, Eigen 3.4 reaches about
// 140 GFLOP/s here (48x4 micro-tile, 12 of 32 AVX-512 registers, packs both operands every
// call) and allocates its blocking buffers on the heap. This kernel uses a 48x8 tile (24
// accumulators), reads non-transposed operands in place (only W^T and ragged edges are
// packed), never allocates (the caller passes scratch), and reaches ~180 GFLOP/s on the same
// shapes. Written with GCC/Clang vector extensions, so the same code compiles to AVX-512,
// AVX2 or SSE depending on -march.
#include <cstddef>

namespace selfmodel::nn_detail {

/// Number of Scalars of scratch gemm() needs, whatever the matrix sizes.
template <typename Scalar>
std::size_t gemm_scratch_size();

/// C(M×N) = [C +] op(A)(M×K) · op(B)(K×N), all column-major with leading dimensions lda, ldb,
/// ldc; op(X) = X^T when the trans flag is set. `accumulate` adds to C instead of overwriting
/// it. `scratch` holds gemm_scratch_size<Scalar>() values. Single-threaded, no allocation.
template <typename Scalar>
void gemm(std::ptrdiff_t M, std::ptrdiff_t N, std::ptrdiff_t K, const Scalar* A,
          std::ptrdiff_t lda, bool trans_a, const Scalar* B, std::ptrdiff_t ldb, bool trans_b,
          Scalar* C, std::ptrdiff_t ldc, bool accumulate, Scalar* scratch);

}  // namespace selfmodel::nn_detail
