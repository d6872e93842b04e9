
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <random>

#include "selfmodel/core/error.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"

using namespace selfmodel;
using Eigen::VectorXd;
using Eigen::VectorXf;

// Hand-computed: two steps of AdamW on p = [1, -2], g1 = [0.5, -1], g2 = [-0.2, 0.4] with
// lr 0.1, β1 0.9, β2 0.999, eps 1e-8, wd 0.01, following the update written in adam.hpp.
TEST(Adam, MatchesHandComputedStepsWithWeightDecayAndBiasCorrection) {
  AdamOptions o;
  o.lr = 0.1;
  o.weight_decay = 0.01;
  Adam<double> adam(2, o);
  VectorXd p(2);
  p << 1.0, -2.0;
  VectorXd g1(2), g2(2);
  g1 << 0.5, -1.0;
  g2 << -0.2, 0.4;
  // Reference, written out per coordinate.
  double ref[2] = {1.0, -2.0}, m[2] = {0, 0}, v[2] = {0, 0};
  const double* gs[2] = {g1.data(), g2.data()};
  for (int t = 1; t <= 2; ++t) {
    adam.step(p, t == 1 ? g1 : g2);
    for (int i = 0; i < 2; ++i) {
      const double g = gs[t - 1][i];
      ref[i] -= 0.1 * 0.01 * ref[i];
      m[i] = 0.9 * m[i] + 0.1 * g;
      v[i] = 0.999 * v[i] + 0.001 * g * g;
      const double mhat = m[i] / (1 - std::pow(0.9, t)), vhat = v[i] / (1 - std::pow(0.999, t));
      ref[i] -= 0.1 * mhat / (std::sqrt(vhat) + 1e-8);
    }
    EXPECT_NEAR(p[0], ref[0], 1e-12);
    EXPECT_NEAR(p[1], ref[1], 1e-12);
  }
  // Bias correction makes the first step ≈ lr·sign(g) (minus decay): 1 - 0.001 - 0.1.
  Adam<double> fresh(1, o);
  VectorXd q(1), g(1);
  q << 1.0;
  g << 123.0;
  fresh.step(q, g);
  EXPECT_NEAR(q[0], 1.0 - 0.001 - 0.1, 1e-9);
  EXPECT_EQ(fresh.steps(), 1);
}

TEST(Adam, SetLrResetAndValidation) {
  Adam<float> adam(3);
  adam.set_lr(0.5);
  EXPECT_EQ(adam.lr(), 0.5);
  VectorXf p = VectorXf::Ones(3), g = VectorXf::Ones(3);
  adam.step(p, g);
  EXPECT_NEAR(p[0], 0.5f, 1e-6f);
  adam.reset();
  EXPECT_EQ(adam.steps(), 0);
  EXPECT_EQ(adam.m().norm(), 0.0f);
  EXPECT_THROW(adam.set_lr(-1), ConfigError);
  AdamOptions bad;
  bad.beta2 = 1.0;
  EXPECT_THROW(Adam<float>(2, bad), ConfigError);
  VectorXf wrong(2);
  EXPECT_THROW(adam.step(p, wrong), std::invalid_argument);
}

TEST(ClipGradNorm, GlobalOverSeveralVectors) {
  VectorXf a(2);
  a << 3.0f, 0.0f;
  VectorXd b(1);
  b << 4.0;
  const double norm = clip_grad_norm(1.0, a, b);
  EXPECT_DOUBLE_EQ(norm, 5.0);
  const double scale = 1.0 / (5.0 + 1e-6);
  EXPECT_NEAR(a[0], 3.0 * scale, 1e-6);
  EXPECT_NEAR(b[0], 4.0 * scale, 1e-12);
  EXPECT_NEAR(global_grad_norm(a, b), 1.0, 1e-6);
  // Below the threshold: untouched.
  VectorXd c(2);
  c << 0.3, 0.4;
  EXPECT_DOUBLE_EQ(clip_grad_norm(1.0, c), 0.5);
  EXPECT_EQ(c[1], 0.4);
  // Non-finite: reported, left alone.
  c[0] = NAN;
  EXPECT_TRUE(std::isnan(clip_grad_norm(1.0, c)));
  EXPECT_EQ(c[1], 0.4);
  // Segments of a larger vector work too.
  VectorXd d = VectorXd::Constant(4, 2.0);
  clip_grad_norm(1.0, d.head(2));
  EXPECT_NEAR(d.head(2).norm(), 1.0, 1e-6);
  EXPECT_EQ(d[3], 2.0);
}

// clip_grad_norm_if_over must leave exactly the gradients clip_grad_norm leaves, on both sides
// of the threshold and at it (the unordered bound decides only far below max_norm).
TEST(ClipGradNorm, IfOverGivesClipGradNormsBitsBelowAtAndAbove) {
  std::mt19937 gen(7);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  int scaled = 0, untouched = 0;
  for (const int n : {1, 7, 8, 9, 1000, 72459}) {
    VectorXf base(n);
    for (int i = 0; i < n; ++i) base[i] = normal(gen) * 1e-2f;
    VectorXd tail(3);
    tail << 0.01, -0.02, 0.03;
    const double norm = global_grad_norm(base, tail);
    // Far below, just below, exactly at, just above, far above; the exact norm of (base, tail).
    for (const double max_norm : {10.0 * norm, norm * (1 + 1e-9), norm, norm * (1 - 1e-9), 0.1 * norm}) {
      VectorXf a = base, b = base;
      VectorXd ta = tail, tb = tail;
      clip_grad_norm(max_norm, a, ta);
      const bool did = clip_grad_norm_if_over(max_norm, b, tb);
      ASSERT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * n), 0) << "n " << n << " max_norm/norm " << max_norm / norm;
      ASSERT_EQ(std::memcmp(ta.data(), tb.data(), sizeof(double) * 3), 0);
      EXPECT_EQ(did, norm > max_norm);
      (did ? scaled : untouched) += 1;
    }
  }
  EXPECT_GT(scaled, 0);
  EXPECT_GT(untouched, 0);
  // Non-finite gradients are left alone, as clip_grad_norm leaves them.
  VectorXf c = VectorXf::Constant(16, 1.0f);
  c[3] = NAN;
  EXPECT_FALSE(clip_grad_norm_if_over(1.0, c));
  EXPECT_EQ(c[0], 1.0f);
}

TEST(MseLoss, ValueAndGradient) {
  Eigen::MatrixXd Y(2, 2), T(2, 2), dY(2, 2);
  Y << 1, 2, 3, 4;
  T << 0, 2, 5, 4;
  EXPECT_DOUBLE_EQ(mse_loss(Y, T, dY), (1.0 + 4.0) / 4.0);
  EXPECT_DOUBLE_EQ(dY(0, 0), 2.0 * 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(dY(1, 0), 2.0 * -2.0 / 4.0);
  EXPECT_DOUBLE_EQ(mse_value(Y, T), 1.25);
  Eigen::VectorXd w(2);
  w << 2.0, 0.0;
  EXPECT_DOUBLE_EQ(mse_loss(Y, T, w, dY), 2.0 * 5.0 / 4.0);
  EXPECT_DOUBLE_EQ(dY(0, 0), 2.0 * 2.0 * 1.0 / 4.0);
  EXPECT_THROW(mse_loss(Y, Eigen::MatrixXd(3, 2), dY), std::invalid_argument);
}
