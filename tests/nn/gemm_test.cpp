#include "nn/gemm.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <vector>

#include "nn/kernels.hpp"
#include "selfmodel/core/cpu_check.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"

namespace {

template <typename S>
void check(int M, int N, int K, bool ta, bool tb, bool acc) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  // Leading dimensions larger than the rows, to test ld handling.
  Mat Abuf = Mat::Random((ta ? K : M) + 3, ta ? M : K);
  Mat Bbuf = Mat::Random((tb ? N : K) + 2, tb ? K : N);
  Mat Cbuf = Mat::Random(M + 5, N);
  const Mat A = Abuf.topRows(ta ? K : M), B = Bbuf.topRows(tb ? N : K);
  Mat expect = (ta ? Mat(A.transpose()) : A) * (tb ? Mat(B.transpose()) : B);
  if (acc) expect += Cbuf.topRows(M);
  std::vector<S> scratch(selfmodel::nn_detail::gemm_scratch_size<S>());
  selfmodel::nn_detail::gemm<S>(M, N, K, Abuf.data(), Abuf.rows(), ta, Bbuf.data(), Bbuf.rows(),
                                tb, Cbuf.data(), Cbuf.rows(), acc, scratch.data());
  const double err = (Cbuf.topRows(M) - expect).cwiseAbs().maxCoeff();
  EXPECT_LT(err, (sizeof(S) == 4 ? 1e-5 : 1e-12) * K)
      << "M=" << M << " N=" << N << " K=" << K << " ta=" << ta << " tb=" << tb << " acc=" << acc;
}

TEST(Gemm, MatchesEigenOnAllLayoutsAndEdges) {
  const int shapes[][3] = {{1, 1, 1},    {5, 3, 7},     {16, 8, 16},  {40, 256, 256},
                           {48, 8, 300}, {64, 257, 28}, {65, 9, 513}, {200, 17, 40},
                           {256, 256, 50}, {33, 1024, 3}};
  for (auto& s : shapes)
    for (int ta = 0; ta < 2; ++ta)
      for (int tb = 0; tb < 2; ++tb)
        for (int acc = 0; acc < 2; ++acc) {
          check<float>(s[0], s[1], s[2], ta, tb, acc);
          check<double>(s[0], s[1], s[2], ta, tb, acc);
        }
}

TEST(Gemm, ZeroDepthClearsOrKeeps) {
  std::vector<float> scratch(selfmodel::nn_detail::gemm_scratch_size<float>());
  std::vector<float> C(6, 3.0f);
  selfmodel::nn_detail::gemm<float>(2, 3, 0, nullptr, 2, false, nullptr, 1, false, C.data(), 2,
                                    true, scratch.data());
  EXPECT_EQ(C[0], 3.0f);
  selfmodel::nn_detail::gemm<float>(2, 3, 0, nullptr, 2, false, nullptr, 1, false, C.data(), 2,
                                    false, scratch.data());
  EXPECT_EQ(C[5], 0.0f);
}

}  // namespace

namespace {

using selfmodel::nn_detail::KernelIsa;

// Restores the kernel set that was active when the test started.
struct KernelIsaGuard {
  KernelIsa saved = selfmodel::nn_detail::active_kernel_isa();
  ~KernelIsaGuard() { selfmodel::nn_detail::set_kernel_isa(saved); }
};

template <typename S>
void expect_same_bits(int M, int N, int K, bool ta, bool tb, bool acc) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  const Mat A = Mat::Random((ta ? K : M) + 1, ta ? M : K);
  const Mat B = Mat::Random((tb ? N : K) + 2, tb ? K : N);
  const Mat C0 = Mat::Random(M + 3, N);
  std::vector<S> scratch(selfmodel::nn_detail::gemm_scratch_size<S>());
  Mat out[2];
  for (int v = 0; v < 2; ++v) {
    selfmodel::nn_detail::set_kernel_isa(v == 0 ? KernelIsa::kBaseline : KernelIsa::kAvx512);
    out[v] = C0;
    selfmodel::nn_detail::gemm<S>(M, N, K, A.data(), A.rows(), ta, B.data(), B.rows(), tb, out[v].data(),
                                  out[v].rows(), acc, scratch.data());
  }
  ASSERT_EQ(0, std::memcmp(out[0].data(), out[1].data(), sizeof(S) * static_cast<std::size_t>(out[0].size())))
      << "M=" << M << " N=" << N << " K=" << K << " ta=" << ta << " tb=" << tb << " acc=" << acc;
}

TEST(GemmDispatch, ChoosesAvx512WhereTheCpuHasIt) {
  const bool has = selfmodel::missing_cpu_features("x86-64-v4").empty() &&
                   selfmodel::nn_detail::kernels_avx512() != nullptr;
  EXPECT_EQ(selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512), has);
  if (std::getenv("SELFMODEL_KERNELS") == nullptr) {
    EXPECT_EQ(selfmodel::nn_detail::active_kernel_isa(), has ? KernelIsa::kAvx512 : KernelIsa::kBaseline);
  }
  EXPECT_TRUE(selfmodel::nn_detail::kernel_isa_available(KernelIsa::kBaseline));
}

TEST(GemmDispatch, Avx512AndBaselineGiveTheSameBits) {
  if (!selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512))
    GTEST_SKIP() << "this CPU (or build) has no AVX-512 kernels to compare with the baseline";
  KernelIsaGuard guard;
  // Shapes around every tile edge of both variants (4/8 columns, 8/16/24/48 rows, kKc = 256)
  // and the layer shapes of the policy (64), the self-model (256) and the narrow path.
  const int sizes[] = {1, 3, 4, 5, 7, 8, 9, 15, 16, 17, 24, 31, 33, 47, 48, 49, 64, 65, 96, 191, 193, 256, 257, 300};
  selfmodel::Rng rng(7);
  for (int t = 0; t < 400; ++t) {
    const int M = sizes[rng.uniform_int(std::size(sizes))], N = sizes[rng.uniform_int(std::size(sizes))];
    const int K = sizes[rng.uniform_int(std::size(sizes))];
    const bool ta = rng.uniform_int(2) != 0, tb = rng.uniform_int(2) != 0, acc = rng.uniform_int(2) != 0;
    expect_same_bits<float>(M, N, K, ta, tb, acc);
    expect_same_bits<double>(M, N, K, ta, tb, acc);
    if (HasFatalFailure()) return;
  }
  expect_same_bits<float>(256, 16, 256, false, false, false);
  expect_same_bits<double>(64, 2048, 64, false, true, true);
}

TEST(GemmDispatch, BadVariantIsRejected) {
  KernelIsaGuard guard;
  if (!selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512)) {
    EXPECT_THROW(selfmodel::nn_detail::set_kernel_isa(KernelIsa::kAvx512), selfmodel::ConfigError);
  } else {
    EXPECT_NO_THROW(selfmodel::nn_detail::set_kernel_isa(KernelIsa::kAvx512));
  }
  EXPECT_STREQ(selfmodel::nn_detail::kernel_isa_name(KernelIsa::kAvx512), "avx512");
}

}  // namespace

namespace {

// The documented per-element order (nn/gemm.hpp, gemm_kernels.hpp): C's start value (0 without
// accumulate), then one fused multiply-add per k in increasing k. Every tile shape, packing
// path and instruction set must give exactly these bits.
template <typename S>
void expect_fma_order(int M, int N, int K, bool ta, bool tb, bool acc, int ldc_pad = 3) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  const Mat A = Mat::Random((ta ? K : M) + 1, ta ? M : K);
  const Mat B = Mat::Random((tb ? N : K) + 2, tb ? K : N);
  const Mat C0 = Mat::Random(M + ldc_pad, N);  // ldc_pad = 0: C contiguous (ldc = M)
  Mat expect = C0;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < M; ++i) {
      S c = acc ? C0(i, j) : S(0);
      for (int k = 0; k < K; ++k) c = std::fma(ta ? A(k, i) : A(i, k), tb ? B(j, k) : B(k, j), c);
      expect(i, j) = c;
    }
  std::vector<S> scratch(selfmodel::nn_detail::gemm_scratch_size<S>());
  Mat out = C0;
  selfmodel::nn_detail::gemm<S>(M, N, K, A.data(), A.rows(), ta, B.data(), B.rows(), tb, out.data(),
                                out.rows(), acc, scratch.data());
  ASSERT_EQ(0, std::memcmp(out.data(), expect.data(), sizeof(S) * static_cast<std::size_t>(out.size())))
      << selfmodel::nn_detail::kernel_isa_name(selfmodel::nn_detail::active_kernel_isa()) << " M=" << M
      << " N=" << N << " K=" << K << " ta=" << ta << " tb=" << tb << " acc=" << acc
      << " ldc=" << M + ldc_pad;
}

TEST(GemmOrder, EveryVariantMatchesTheScalarFmaOrderBitForBit) {
  KernelIsaGuard guard;
  // The PPO nets' shapes (28-64-64-8 / -1, 64-column minibatches), the self-model's (29-256-
  // 256-21) and the edges of every panel height (4 vectors split 2 + 2), the transposed pack's
  // blocks (8 / 16 lanes) and kKc = 256.
  const int sizes[] = {1, 2, 3, 5, 8, 9, 16, 17, 21, 28, 29, 31, 32, 33, 48, 63, 64, 65, 80, 97, 128, 256, 257};
  for (KernelIsa isa : {KernelIsa::kBaseline, KernelIsa::kAvx512}) {
    if (!selfmodel::nn_detail::kernel_isa_available(isa)) continue;
    selfmodel::nn_detail::set_kernel_isa(isa);
    selfmodel::Rng rng(11);
    for (int t = 0; t < 300; ++t) {
      const int M = sizes[rng.uniform_int(std::size(sizes))], N = sizes[rng.uniform_int(std::size(sizes))];
      const int K = sizes[rng.uniform_int(std::size(sizes))];
      const bool ta = rng.uniform_int(2) != 0, tb = rng.uniform_int(2) != 0, acc = rng.uniform_int(2) != 0;
      expect_fma_order<float>(M, N, K, ta, tb, acc);
      expect_fma_order<double>(M, N, K, ta, tb, acc);
      if (HasFatalFailure()) return;
    }
    for (bool ta : {false, true})
      for (bool tb : {false, true}) {
        for (int M : {1, 8, 64}) {
          expect_fma_order<float>(M, 64, 64, ta, tb, false);
          expect_fma_order<float>(M, 64, 64, ta, tb, true);
          expect_fma_order<float>(64, M, 64, ta, tb, true);
          expect_fma_order<float>(64, 64, M, ta, tb, false);
        }
        expect_fma_order<float>(64, 28, 64, ta, tb, true);
        // A value head (M = 1, ldc = 1) runs as its transpose.
        for (int N : {1, 2, 5, 17, 64})
          for (int K : {1, 28, 64, 300})
            for (bool acc : {false, true}) {
              expect_fma_order<float>(1, N, K, ta, tb, acc, 0);
              expect_fma_order<double>(1, N, K, ta, tb, acc, 0);
            }
      }
  }
}

}  // namespace

namespace {

// The bias-gradient kernel against the column loop it replaced (gb += each column of d, in
// column order), bit for bit, on every variant and on row counts around every block width.
template <typename S>
void expect_row_sums(int rows, int n) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  const Mat d = Mat::Random(rows, n);
  const Mat g0 = Mat::Random(rows, 1);
  Mat expect = g0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < rows; ++i) expect(i, 0) += d(i, j);
  Mat got = g0;
  if constexpr (sizeof(S) == 4)
    selfmodel::nn_detail::active_kernels().row_sums_f(rows, n, d.data(), got.data());
  else
    selfmodel::nn_detail::active_kernels().row_sums_d(rows, n, d.data(), got.data());
  ASSERT_EQ(0, std::memcmp(got.data(), expect.data(), sizeof(S) * static_cast<std::size_t>(rows)))
      << selfmodel::nn_detail::kernel_isa_name(selfmodel::nn_detail::active_kernel_isa())
      << " rows=" << rows << " n=" << n;
}

TEST(RowSums, EveryVariantMatchesTheColumnLoopBitForBit) {
  KernelIsaGuard guard;
  for (KernelIsa isa : {KernelIsa::kBaseline, KernelIsa::kAvx512}) {
    if (!selfmodel::nn_detail::kernel_isa_available(isa)) continue;
    selfmodel::nn_detail::set_kernel_isa(isa);
    for (int rows = 1; rows <= 70; ++rows)
      for (int n : {1, 3, 64}) {
        expect_row_sums<float>(rows, n);
        expect_row_sums<double>(rows, n);
        if (HasFatalFailure()) return;
      }
    expect_row_sums<float>(256, 2048);
  }
}

}  // namespace
