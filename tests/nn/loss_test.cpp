// Gaussian NLL with soft-bounded learned log-variance: values against hand computation and
// finite-difference gradient checks w.r.t. the mean, the raw log-variance, both bounds and
// (through an MLP with a mean and a log-variance head) the network parameters.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "nn/grad_check.hpp"

using namespace selfmodel;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::MatrixXf;
using Eigen::VectorXd;
using Eigen::VectorXf;
using selfmodel::test::numeric_grad;
using selfmodel::test::random_matrix;
using selfmodel::test::rel_err;

namespace {

double softplus_ref(double x) { return std::log(1.0 + std::exp(x)); }

// The loss written out directly from its definition (naive softplus; fine for |x| < 30).
double nll_ref(const MatrixXd& M, const MatrixXd& R, const MatrixXd& T, const VectorXd& hi,
               const VectorXd& lo, double penalty) {
  double sum = 0.0;
  for (Index j = 0; j < M.cols(); ++j)
    for (Index i = 0; i < M.rows(); ++i) {
      const double v = hi[i] - softplus_ref(hi[i] - R(i, j));
      const double lv = lo[i] + softplus_ref(v - lo[i]);
      const double e = T(i, j) - M(i, j);
      sum += 0.5 * (e * e * std::exp(-lv) + lv + std::log(2.0 * M_PI));
    }
  return sum / static_cast<double>(M.size()) + penalty * (hi.sum() - lo.sum());
}

}  // namespace

TEST(SoftBoundedLogvar, StaysInsideTheBoundsAndIsNearlyTheIdentityBetweenThem) {
  VectorXd hi(1), lo(1);
  hi << 0.5;
  lo << -10.0;
  MatrixXd raw(1, 7), lv(1, 7);
  raw << -100.0, -12.0, -10.0, -4.0, 0.0, 0.5, 50.0;
  soft_bounded_logvar(raw, hi, lo, lv);
  // The clamp is soft: the outer softplus lifts the upper limit by log1p(e^−(hi − lo)).
  const double leak = std::log1p(std::exp(-10.5));
  for (Index j = 0; j < raw.cols(); ++j) {
    EXPECT_GE(lv(0, j), lo[0]) << raw(0, j);
    EXPECT_LE(lv(0, j), hi[0] + leak + 1e-12) << raw(0, j);
    if (j > 0) {
      EXPECT_GT(lv(0, j), lv(0, j - 1));  // monotone
    }
  }
  // Hand value: raw −4 lies far from both bounds, v = 0.5 − softplus(4.5) ≈ −4.011.
  const double v = 0.5 - softplus_ref(4.5);
  EXPECT_NEAR(lv(0, 3), -10.0 + softplus_ref(v + 10.0), 1e-12);
  EXPECT_NEAR(lv(0, 3), -4.0, 0.02);
  EXPECT_NEAR(lv(0, 6), 0.5 + leak, 1e-12);  // saturates at the upper bound
  EXPECT_NEAR(lv(0, 0), -10.0, 1e-12);       // and at the lower one
  // In place and in float.
  MatrixXf rf = raw.cast<float>(), lf(1, 7);
  soft_bounded_logvar(rf, hi.cast<float>(), lo.cast<float>(), lf);
  EXPECT_LT((lf.cast<double>() - lv).cwiseAbs().maxCoeff(), 1e-5);
  soft_bounded_logvar(raw, hi, lo, raw);
  EXPECT_EQ(raw, lv);
}

TEST(GaussianNll, ValueMatchesTheDefinition) {
  // One value: y = 1, μ = 0, raw = 0 with wide bounds: logvar ≈ 0 so L ≈ ½(1 + 0 + log 2π).
  MatrixXd M = MatrixXd::Zero(1, 1), R = MatrixXd::Zero(1, 1), T = MatrixXd::Ones(1, 1);
  VectorXd hi = VectorXd::Constant(1, 30.0), lo = VectorXd::Constant(1, -30.0);
  EXPECT_NEAR(gaussian_nll_value(M, R, T, hi, lo), 0.5 * (1.0 + std::log(2.0 * M_PI)), 1e-9);
  Rng rng(5);
  const Index m = 4, n = 9;
  M = random_matrix(rng, m, n);
  R = random_matrix(rng, m, n, 3.0);
  T = random_matrix(rng, m, n);
  hi = VectorXd::Constant(m, 0.5);
  lo = VectorXd::Constant(m, -10.0);
  MatrixXd dM(m, n), dR(m, n);
  VectorXd dhi(m), dlo(m);
  EXPECT_NEAR(gaussian_nll_loss(M, R, T, hi, lo, 0.01, dM, dR, dhi, dlo),
              nll_ref(M, R, T, hi, lo, 0.01), 1e-12);
  EXPECT_NEAR(gaussian_nll_value(M, R, T, hi, lo), nll_ref(M, R, T, hi, lo, 0.0), 1e-12);
  EXPECT_THROW(gaussian_nll_value(M, R.leftCols(3), T, hi, lo), std::invalid_argument);
  EXPECT_THROW(gaussian_nll_value(M, R, T, hi.head(2), lo), std::invalid_argument);
  EXPECT_THROW(gaussian_nll_loss(M, R, T, hi, lo, 0.01, dM.leftCols(2), dR, dhi, dlo),
               std::invalid_argument);
}

TEST(GaussianNll, GradientCheckMeanRawLogvarAndBounds) {
  Rng rng(7);
  const Index m = 3, n = 8;
  MatrixXd M = random_matrix(rng, m, n), T = random_matrix(rng, m, n);
  // Raw log-variances spread from below the lower to above the upper bound, so every branch of
  // both softplus clamps is exercised.
  // (Bounds kept within a few nats so that the loss stays O(10) and the central differences
  // are not dominated by round-off.)
  MatrixXd R = random_matrix(rng, m, n, 2.0);
  R(0, 0) = -4.5;
  R(1, 1) = 1.5;
  R(2, 2) = -6.0;
  MatrixXd hi(m, 1), lo(m, 1);
  hi << 0.5, 1.0, -0.3;
  lo << -3.0, -2.0, -4.0;
  MatrixXd dM(m, n), dR(m, n);
  VectorXd dhi(m), dlo(m);
  const double pen = 0.01;
  gaussian_nll_loss(M, R, T, hi.col(0), lo.col(0), pen, dM, dR, dhi, dlo);
  auto loss = [&] {
    MatrixXd a(m, n), b(m, n);
    VectorXd c(m), d(m);
    return gaussian_nll_loss(M, R, T, hi.col(0), lo.col(0), pen, a, b, c, d);
  };
  EXPECT_LE(rel_err(dM.reshaped(), numeric_grad(M, loss)), 1e-6);
  EXPECT_LE(rel_err(dR.reshaped(), numeric_grad(R, loss)), 1e-6);
  EXPECT_LE(rel_err(dhi, numeric_grad(hi, loss)), 1e-6);
  EXPECT_LE(rel_err(dlo, numeric_grad(lo, loss)), 1e-6);
  // The float version gives the same gradients to float precision.
  MatrixXf dMf(m, n), dRf(m, n);
  VectorXf dhif(m), dlof(m);
  const double lf = gaussian_nll_loss(M.cast<float>(), R.cast<float>(), T.cast<float>(),
                                      hi.col(0).cast<float>(), lo.col(0).cast<float>(), pen, dMf,
                                      dRf, dhif, dlof);
  EXPECT_NEAR(lf, loss(), 1e-6 * std::abs(loss()));
  EXPECT_LE(rel_err(dMf.cast<double>().reshaped(), dM.reshaped()), 1e-5);
  EXPECT_LE(rel_err(dRf.cast<double>().reshaped(), dR.reshaped()), 1e-5);
  EXPECT_LE(rel_err(dhif.cast<double>(), dhi), 1e-5);
}

TEST(GaussianNll, GradientCheckThroughAnMlpWithMeanAndLogvarHeads) {
  Rng rng(11);
  const int s = 3;
  const Index n = 10;
  Mlp<double> net(MlpSpec({5, 12, 2 * s}, Activation::kSilu), rng);
  const MatrixXd X = random_matrix(rng, 5, n), T = random_matrix(rng, s, n);
  const VectorXd hi = VectorXd::Constant(s, 0.5), lo = VectorXd::Constant(s, -10.0);
  MlpWorkspace<double> ws(net.spec(), n);
  auto loss = [&] {
    const MatrixXd Y = net.predict(X);
    MatrixXd a(s, n), b(s, n);
    VectorXd c(s), d(s);
    return gaussian_nll_loss(Y.topRows(s), Y.bottomRows(s), T, hi, lo, 0.01, a, b, c, d);
  };
  const auto Y = net.forward(X, ws);
  MatrixXd dY(2 * s, n);
  VectorXd dhi(s), dlo(s);
  gaussian_nll_loss(Y.topRows(s), Y.bottomRows(s), T, hi, lo, 0.01, dY.topRows(s),
                    dY.bottomRows(s), dhi, dlo);
  VectorXd grad = VectorXd::Zero(net.num_params());
  net.backward(ws, dY, grad);
  EXPECT_LE(rel_err(grad, numeric_grad(net.params(), loss)), 1e-6);
}

TEST(GaussianNll, MinimisedByTheTrueMeanAndVariance) {
  // For fixed targets, the NLL over a constant (μ, logvar) is smallest at the sample mean and
  // the log of the sample variance (wide bounds so the clamp does not bite).
  Rng rng(3);
  const Index n = 2000;
  MatrixXd T(1, n);
  for (Index j = 0; j < n; ++j) T(0, j) = 2.0 + 0.3 * rng.normal();
  const double mu = T.mean(), var = (T.array() - mu).square().mean();
  const VectorXd hi = VectorXd::Constant(1, 30.0), lo = VectorXd::Constant(1, -30.0);
  auto at = [&](double m, double lv) {
    // raw such that the soft-bounded logvar is lv (the clamp is the identity to 1e-12 here)
    return gaussian_nll_value(MatrixXd::Constant(1, n, m), MatrixXd::Constant(1, n, lv), T, hi,
                              lo);
  };
  const double best = at(mu, std::log(var));
  for (double dm : {-0.05, 0.05})
    EXPECT_GT(at(mu + dm, std::log(var)), best);
  for (double dl : {-0.1, 0.1}) EXPECT_GT(at(mu, std::log(var) + dl), best);
  EXPECT_NEAR(best, 0.5 * (1.0 + std::log(2.0 * M_PI * var)), 1e-9);
}
