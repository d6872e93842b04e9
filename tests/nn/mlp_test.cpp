
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"
#include "selfmodel/nn/serialize.hpp"
#include "nn/grad_check.hpp"

using namespace selfmodel;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::MatrixXf;
using Eigen::VectorXd;
using selfmodel::test::random_matrix;
using selfmodel::test::rel_err;

namespace {


double act_ref(Activation a, double z) {
  switch (a) {
    case Activation::kIdentity: return z;
    case Activation::kTanh: return std::tanh(z);
    case Activation::kRelu: return z > 0 ? z : 0;
    case Activation::kSilu: return z / (1 + std::exp(-z));
  }
  return 0;
}

// Straightforward reference forward (Eigen products, scalar activations); also returns the
// smallest |pre-activation| of ReLU layers so gradient checks can stay away from kinks.
MatrixXd reference_forward(const Mlp<double>& net, const MatrixXd& X, double* min_relu_z = nullptr) {
  MatrixXd a = X;
  double mz = 1e300;
  for (int l = 0; l < net.spec().num_layers(); ++l) {
    MatrixXd z = net.weight(l) * a;
    z.colwise() += VectorXd(net.bias(l));
    const Activation act = net.spec().activation(l);
    if (act == Activation::kRelu) mz = std::min(mz, z.cwiseAbs().minCoeff());
    a = z.unaryExpr([act](double v) { return act_ref(act, v); });
  }
  if (min_relu_z) *min_relu_z = mz;
  return a;
}


double loss_of(const Mlp<double>& net, const MatrixXd& X, const MatrixXd& T) {
  MatrixXd Y = reference_forward(net, X);
  return (Y - T).squaredNorm() / static_cast<double>(Y.size());
}

struct Case {
  std::vector<int> sizes;
  Activation hidden;
  Activation output;
  Index batch;
};

std::vector<Case> grad_cases() {
  std::vector<Case> cs;
  for (Activation a : {Activation::kIdentity, Activation::kTanh, Activation::kRelu,
                       Activation::kSilu}) {
    cs.push_back({{3, 2}, a, Activation::kIdentity, 4});
    cs.push_back({{5, 7, 3}, a, Activation::kIdentity, 9});
    cs.push_back({{4, 17, 9, 2}, a, a, 6});
    cs.push_back({{6, 33, 20, 18, 5}, a, Activation::kTanh, 11});
  }
  return cs;
}

}  // namespace

TEST(MlpSpec, ValidatesAndCounts) {
  EXPECT_THROW(MlpSpec({3}).validate(), ConfigError);
  EXPECT_THROW(MlpSpec({3, 0, 2}).validate(), ConfigError);
  MlpSpec s({50, 256, 256, 40}, Activation::kRelu);
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.num_params(), 50 * 256 + 256 + 256 * 256 + 256 + 256 * 40 + 40);
  EXPECT_EQ(s.weight_offset(1), 50 * 256 + 256);
  EXPECT_EQ(s.bias_offset(0), 50 * 256);
  EXPECT_EQ(s.to_string(), "50-256-256-40 relu/identity");
  EXPECT_EQ(parse_activation("silu"), Activation::kSilu);
  EXPECT_THROW(parse_activation("gelu"), ConfigError);
}

TEST(Mlp, ForwardMatchesReferenceFloatAndDouble) {
  Rng rng(1);
  const std::vector<std::vector<int>> shapes = {{1, 1}, {7, 40, 3}, {50, 65, 256, 40}, {28, 64, 64, 8}};
  for (const auto& sizes : shapes)
    for (Activation a : {Activation::kTanh, Activation::kRelu, Activation::kSilu})
      for (Index n : {1, 3, 9, 256, 300}) {
        Mlp<double> net(MlpSpec(sizes, a), rng);
        const MatrixXd X = random_matrix(rng, sizes.front(), n);
        MlpWorkspace<double> ws(net.spec(), n);
        const MatrixXd Y = net.forward(X, ws);
        const MatrixXd R = reference_forward(net, X);
        EXPECT_LT((Y - R).cwiseAbs().maxCoeff(), 1e-12) << net.spec().to_string() << " n=" << n;
        Mlp<float> netf = net.cast<float>();
        MlpWorkspace<float> wsf(netf.spec(), n);
        const MatrixXf Yf = netf.forward(X.cast<float>(), wsf);
        EXPECT_LT((Yf.cast<double>() - R).cwiseAbs().maxCoeff(), 1e-4) << net.spec().to_string();
      }
}

TEST(Mlp, ForwardAcceptsColumnBlocksWithoutCopy) {
  Rng rng(2);
  Mlp<double> net(MlpSpec({4, 8, 2}), rng);
  const MatrixXd X = random_matrix(rng, 4, 20);
  MlpWorkspace<double> ws(net.spec(), 5);
  const MatrixXd Y = net.forward(X.middleCols(7, 5), ws);
  EXPECT_LT((Y - reference_forward(net, X.middleCols(7, 5))).norm(), 1e-12);
  EXPECT_THROW(net.forward(MatrixXd::Zero(3, 2), ws), std::invalid_argument);
}

// Central differences in double: relative error of the full gradient vector <= 1e-6.
TEST(Mlp, GradientCheckParametersAndInput) {
  Rng rng(3);
  for (const Case& c : grad_cases()) {
    Mlp<double> net(MlpSpec(c.sizes, c.hidden, c.output), rng);
    MatrixXd X;
    double min_z = 0;
    for (int tries = 0; tries < 50 && min_z < 1e-3; ++tries) {  // keep ReLU away from its kink
      X = random_matrix(rng, c.sizes.front(), c.batch);
      reference_forward(net, X, &min_z);
    }
    ASSERT_GE(min_z, 1e-3);
    const MatrixXd T = random_matrix(rng, c.sizes.back(), c.batch);
    MlpWorkspace<double> ws(net.spec(), c.batch);
    const MatrixXd Y = net.forward(X, ws);
    MatrixXd dY(Y.rows(), Y.cols());
    const double L = mse_loss(Y, T, dY);
    EXPECT_NEAR(L, loss_of(net, X, T), 1e-12);
    VectorXd grad = VectorXd::Zero(net.num_params());
    MatrixXd dX(X.rows(), X.cols());
    net.backward(ws, dY, grad, dX);

    const double h = 1e-6;
    VectorXd num(net.num_params());
    for (Index i = 0; i < net.num_params(); ++i) {
      const double p = net.params()[i];
      net.params()[i] = p + h;
      const double lp = loss_of(net, X, T);
      net.params()[i] = p - h;
      const double lm = loss_of(net, X, T);
      net.params()[i] = p;
      num[i] = (lp - lm) / (2 * h);
    }
    EXPECT_LE(rel_err(grad, num), 1e-6) << net.spec().to_string();
    MatrixXd numx(X.rows(), X.cols());
    for (Index i = 0; i < X.size(); ++i) {
      MatrixXd Xp = X, Xm = X;
      Xp.data()[i] += h;
      Xm.data()[i] -= h;
      numx.data()[i] = (loss_of(net, Xp, T) - loss_of(net, Xm, T)) / (2 * h);
    }
    EXPECT_LE(rel_err(dX.reshaped(), numx.reshaped()), 1e-6) << net.spec().to_string();
    // backward_input gives the same dX without touching a gradient.
    MatrixXd dX2(X.rows(), X.cols());
    net.forward(X, ws);
    net.backward_input(ws, dY, dX2);
    EXPECT_LT((dX2 - dX).norm(), 1e-12);
  }
}

TEST(Mlp, WeightedLossGradientCheck) {
  Rng rng(4);
  Mlp<double> net(MlpSpec({3, 10, 2}, Activation::kSilu), rng);
  const MatrixXd X = random_matrix(rng, 3, 7), T = random_matrix(rng, 2, 7);
  VectorXd w(7);
  for (Index j = 0; j < 7; ++j) w[j] = rng.uniform(0, 2);
  auto loss = [&](const Mlp<double>& m) {
    const MatrixXd R = reference_forward(m, X) - T;
    return (R.array().square().rowwise() * w.transpose().array()).sum() / 14.0;
  };
  MlpWorkspace<double> ws(net.spec(), 7);
  const MatrixXd Y = net.forward(X, ws);
  MatrixXd dY(2, 7);
  EXPECT_NEAR(mse_loss(Y, T, w, dY), loss(net), 1e-12);
  VectorXd grad = VectorXd::Zero(net.num_params());
  net.backward(ws, dY, grad);
  VectorXd num(net.num_params());
  for (Index i = 0; i < num.size(); ++i) {
    const double p = net.params()[i];
    net.params()[i] = p + 1e-6;
    const double lp = loss(net);
    net.params()[i] = p - 1e-6;
    const double lm = loss(net);
    net.params()[i] = p;
    num[i] = (lp - lm) / 2e-6;
  }
  EXPECT_LE(rel_err(grad, num), 1e-6);
}

// normaliser → MLP → loss, gradient w.r.t. the raw input, through RunningMeanStd::backward.
TEST(Mlp, GradientCheckThroughNormaliser) {
  Rng rng(5);
  const Index n = 8;
  RunningMeanStd norm(4, 1e-8, 5.0);
  MatrixXd data = random_matrix(rng, 4, 100, 3.0);
  data.row(2).setConstant(1.5);  // a constant channel: var 0, guarded by eps
  data.row(1).array() += 10.0;
  norm.update(data);
  Mlp<double> net(MlpSpec({4, 12, 3}, Activation::kTanh), rng);
  MatrixXd X = random_matrix(rng, 4, n, 3.0);
  X.row(1).array() += 10.0;
  X.row(2).setConstant(1.5);
  const MatrixXd T = random_matrix(rng, 3, n);
  auto loss = [&](const MatrixXd& Xr) {
    MatrixXd Xn(4, Xr.cols());
    norm.normalize(Xr, Xn);
    return loss_of(net, Xn, T);
  };
  MatrixXd Xn(4, n);
  norm.normalize(X, Xn);
  ASSERT_TRUE(Xn.allFinite());
  MlpWorkspace<double> ws(net.spec(), n);
  const MatrixXd Y = net.forward(Xn, ws);
  MatrixXd dY(3, n), dXn(4, n), dX(4, n);
  mse_loss(Y, T, dY);
  net.backward_input(ws, dY, dXn);
  norm.backward(X, dXn, dX);
  MatrixXd num(4, n);
  for (Index i = 0; i < X.size(); ++i) {
    if (i % 4 == 2) {  // constant channel: divisor √eps = 1e-4, use a step well inside
      MatrixXd Xp = X, Xm = X;
      Xp.data()[i] += 1e-9;
      Xm.data()[i] -= 1e-9;
      num.data()[i] = (loss(Xp) - loss(Xm)) / 2e-9;
      continue;
    }
    MatrixXd Xp = X, Xm = X;
    Xp.data()[i] += 1e-6;
    Xm.data()[i] -= 1e-6;
    num.data()[i] = (loss(Xp) - loss(Xm)) / 2e-6;
  }
  // Compare the non-constant channels at 1e-6; the constant channel (scaled by 1e4) looser.
  for (int r : {0, 1, 3})
    EXPECT_LE(rel_err(dX.row(r).transpose(), num.row(r).transpose()), 1e-6) << "row " << r;
  EXPECT_LE(rel_err(dX.row(2).transpose(), num.row(2).transpose()), 1e-4);
}

TEST(Mlp, BackwardAccumulates) {
  Rng rng(6);
  Mlp<float> net(MlpSpec({5, 16, 3}, Activation::kRelu), rng);
  MlpWorkspace<float> ws(net.spec(), 10);
  const MatrixXf X = random_matrix(rng, 5, 10).cast<float>();
  const MatrixXf dY = random_matrix(rng, 3, 10).cast<float>();
  net.forward(X, ws);
  Eigen::VectorXf g1 = Eigen::VectorXf::Zero(net.num_params()), g2 = g1;
  net.backward(ws, dY, g1);
  net.backward(ws, dY, g2);
  net.backward(ws, dY, g2);
  EXPECT_LT((g2 - 2 * g1).norm(), 1e-5 * g1.norm());
}

TEST(Mlp, DefaultInitBoundsAndOrthogonalInit) {
  Rng rng(7);
  Mlp<double> net(MlpSpec({16, 64, 4}), rng);
  EXPECT_LE(net.weight(0).cwiseAbs().maxCoeff(), 0.25);
  EXPECT_GT(net.weight(0).cwiseAbs().maxCoeff(), 0.2);
  EXPECT_LE(net.bias(1).cwiseAbs().maxCoeff(), 1 / 8.0);
  net.init_orthogonal(rng, {std::sqrt(2.0), 0.01});
  const MatrixXd W0 = net.weight(0);  // 64 x 16: orthonormal columns
  EXPECT_LT((W0.transpose() * W0 - 2.0 * MatrixXd::Identity(16, 16)).norm(), 1e-12);
  const MatrixXd W1 = net.weight(1);  // 4 x 64: orthonormal rows
  EXPECT_LT((W1 * W1.transpose() - 1e-4 * MatrixXd::Identity(4, 4)).norm(), 1e-14);
  EXPECT_EQ(net.bias(0).norm(), 0.0);
  EXPECT_THROW(net.init_orthogonal(rng, {1.0}), ConfigError);
}

TEST(Mlp, SameSeedByteIdenticalDifferentSeedDiffers) {
  for (MlpInit init : {MlpInit::kDefault, MlpInit::kOrthogonal}) {
    auto make = [&](std::uint64_t seed) {
      Mlp<float> net(MlpSpec({6, 32, 32, 3}, Activation::kTanh));
      Rng rng = Rng(seed).derive("model");
      net.init(init, rng, {1.4, 1.4, 1.0});
      return serialize_mlp(net);
    };
    EXPECT_EQ(make(11), make(11));
    EXPECT_NE(make(11), make(12));
  }
}

// The sanity rung: a 1-32-32-1 tanh net learns sin on [-π, π] with Adam (float, batch 64).
TEST(Mlp, LearnsSine) {
  Rng rng(8);
  Mlp<float> net(MlpSpec({1, 32, 32, 1}, Activation::kTanh), rng);
  Adam<float> adam(net.num_params(), AdamOptions{3e-3, 0.9, 0.999, 1e-8, 0.0});
  MlpWorkspace<float> ws(net.spec(), 64);
  MatrixXf X(1, 64), T(1, 64), dY(1, 64);
  Eigen::VectorXf grad(net.num_params());
  for (int step = 0; step < 3000; ++step) {
    for (Index j = 0; j < 64; ++j) {
      X(0, j) = static_cast<float>(rng.uniform(-M_PI, M_PI));
      T(0, j) = std::sin(X(0, j));
    }
    const auto Y = net.forward(X, ws);
    mse_loss(Y, T, dY);
    grad.setZero();
    net.backward(ws, dY, grad);
    adam.step(net.params(), grad);
  }
  MatrixXf Xt(1, 200), Tt(1, 200);
  for (Index j = 0; j < 200; ++j) {
    Xt(0, j) = static_cast<float>(-M_PI + 2 * M_PI * j / 199.0);
    Tt(0, j) = std::sin(Xt(0, j));
  }
  EXPECT_LT(mse_value(net.predict(Xt), Tt), 2e-3);
}
