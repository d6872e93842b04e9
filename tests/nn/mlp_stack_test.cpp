// MlpStack: every member's output is its own Mlp::forward, bit for bit.
#include "selfmodel/nn/mlp_stack.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"

namespace {

using namespace selfmodel;

template <typename S>
void check(const MlpSpec& spec, int k_count) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  Rng rng(17);
  std::vector<Mlp<S>> nets;
  for (int k = 0; k < k_count; ++k) nets.emplace_back(spec, rng);
  const MlpStack<S> stack(nets);
  ASSERT_EQ(stack.size(), k_count);
  MlpStackWorkspace<S> ws;
  MlpWorkspace<S> mws;
  for (Eigen::Index n : {1, 3, 16, 70, 5}) {  // growing, then a smaller batch in the same workspace
    Mat X(spec.input_dim(), n);
    for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = static_cast<S>(rng.normal() * 2);
    const Mat all = stack.forward(X, ws);
    ASSERT_EQ(all.rows(), k_count * spec.output_dim());
    ASSERT_EQ(all.cols(), n);
    for (int k = 0; k < k_count; ++k) {
      const Mat one = nets[static_cast<std::size_t>(k)].forward(X, mws);
      const Mat block = all.middleRows(k * spec.output_dim(), spec.output_dim());
      ASSERT_EQ(0, std::memcmp(one.data(), block.data(), sizeof(S) * static_cast<std::size_t>(one.size())))
          << spec.to_string() << " member " << k << " batch " << n;
    }
  }
}

TEST(MlpStack, EachMemberEqualsItsOwnForward) {
  check<float>(MlpSpec({29, 256, 256, 21}, Activation::kSilu), 5);
  check<float>(MlpSpec({14, 37, 20, 11}, Activation::kSilu), 3);  // widths that are not whole vectors
  check<float>(MlpSpec({7, 32, 32, 14}, Activation::kRelu), 2);
  check<double>(MlpSpec({28, 64, 64, 8}, Activation::kTanh), 4);
  check<float>(MlpSpec({5, 3}, Activation::kTanh), 3);  // one layer
  check<float>(MlpSpec({9, 16, 4}, Activation::kTanh), 1);
}

TEST(MlpStack, RejectsMixedSpecsAndBadInput) {
  Rng rng(1);
  std::vector<Mlp<float>> nets{Mlp<float>(MlpSpec({4, 8, 2}), rng), Mlp<float>(MlpSpec({4, 9, 2}), rng)};
  EXPECT_THROW(MlpStack<float>{nets}, ConfigError);
  EXPECT_THROW(MlpStack<float>{std::vector<Mlp<float>>{}}, ConfigError);
  nets.pop_back();
  const MlpStack<float> stack(nets);
  MlpStackWorkspace<float> ws;
  EXPECT_THROW(stack.forward(Eigen::MatrixXf::Zero(5, 3), ws), ConfigError);
  const MlpStack<float> empty;
  EXPECT_THROW(empty.forward(Eigen::MatrixXf::Zero(4, 3), ws), ConfigError);
}

}  // namespace
