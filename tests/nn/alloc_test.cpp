// Verifies that Mlp::forward/backward, the loss, Adam, clipping and the normaliser do not
// touch the heap once the workspace is sized. malloc/calloc/realloc are interposed for the
// whole process (the executable's definitions win over libc's for libselfmodel.so too), so
// both operator new and Eigen's aligned_malloc (which calls std::malloc) are counted.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

#include "support/malloc_counter.hpp"

using selfmodel::test_support::g_allocs;
using selfmodel::test_support::g_counting;

using namespace selfmodel;

namespace {

template <typename Scalar>
long count_training_step_allocs(const MlpSpec& spec, Eigen::Index batch) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Rng rng(1);
  Mlp<Scalar> net(spec, rng);
  MlpWorkspace<Scalar> ws(spec, batch);
  Adam<Scalar> adam(net.num_params());
  RunningMeanStd norm(spec.input_dim(), 1e-8, 5.0);
  Mat X = Mat::Random(spec.input_dim(), batch), Xn(spec.input_dim(), batch);
  Mat T = Mat::Random(spec.output_dim(), batch), dY(spec.output_dim(), batch);
  Mat dX(spec.input_dim(), batch), dXraw(spec.input_dim(), batch);
  Vec grad = Vec::Zero(net.num_params());
  Vec w = Vec::Ones(batch);
  g_allocs = 0;
  g_counting = true;
  for (int it = 0; it < 3; ++it) {
    norm.update(X);
    norm.normalize(X, Xn);
    const auto Y = net.forward(Xn, ws);
    mse_loss(Y, T, dY);
    mse_loss(Y, T, w, dY);
    grad.setZero();
    net.backward(ws, dY, grad, dX);
    norm.backward(X, dX, dXraw);
    clip_grad_norm(1.0, grad);
    adam.step(net.params(), grad);
    net.forward(Xn.leftCols(1), ws);  // a smaller batch reuses the same buffers
    net.backward_input(ws, dY.leftCols(1), dX.leftCols(1));
  }
  g_counting = false;
  return g_allocs.load();
}

}  // namespace

TEST(Allocation, CounterSeesAllocations) {
  g_allocs = 0;
  g_counting = true;
  Eigen::MatrixXf m(300, 300);  // Eigen's aligned_malloc → malloc
  int* volatile p = new int[10];  // volatile: the new/delete pair must not be elided
  g_counting = false;
  delete[] p;
  EXPECT_GE(g_allocs.load(), 2);
  EXPECT_EQ(m.size(), 90000);
}

TEST(Allocation, TrainingStepIsAllocationFree) {
  EXPECT_EQ(count_training_step_allocs<float>(MlpSpec({50, 256, 256, 40}, Activation::kRelu), 256), 0);
  EXPECT_EQ(count_training_step_allocs<float>(MlpSpec({28, 64, 64, 8}, Activation::kTanh), 256), 0);
  EXPECT_EQ(count_training_step_allocs<double>(MlpSpec({7, 300, 5}, Activation::kSilu), 1000), 0);
  EXPECT_EQ(count_training_step_allocs<float>(MlpSpec({3, 2}, Activation::kIdentity), 1), 0);
}
