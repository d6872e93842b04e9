#include "nn/gemm.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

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
