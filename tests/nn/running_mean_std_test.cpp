
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

using namespace selfmodel;
using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(RunningMeanStd, MatchesTwoPassOverUnevenBatches) {
  Rng rng(1);
  MatrixXd all(3, 1000);
  for (Eigen::Index j = 0; j < all.cols(); ++j)
    for (int i = 0; i < 3; ++i) all(i, j) = 1e3 * (i + 1) + (i + 1) * rng.normal();
  RunningMeanStd rms(3);
  Eigen::Index pos = 0;
  for (Eigen::Index sz : {1, 7, 100, 0, 392, 500}) {
    rms.update(all.middleCols(pos, sz));
    pos += sz;
  }
  ASSERT_EQ(pos, 1000);
  const VectorXd mean = all.rowwise().mean();
  const VectorXd var = (all.colwise() - mean).array().square().rowwise().mean();
  EXPECT_LT((rms.mean() - mean).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(((rms.var() - var).array() / var.array()).abs().maxCoeff(), 1e-9);
  EXPECT_EQ(rms.count(), 1000.0);
  // Float batches update the same way.
  RunningMeanStd rf(3);
  rf.update(all.cast<float>());
  EXPECT_LT((rf.mean() - mean).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(RunningMeanStd, ConstantChannelIsFiniteAndClipWorks) {
  RunningMeanStd rms(2, 1e-8, 3.0);
  MatrixXd X(2, 4);
  X << 5, 5, 5, 5, 0, 1, 2, 3;
  rms.update(X);
  EXPECT_EQ(rms.var()[0], 0.0);
  MatrixXd Y(2, 4);
  rms.normalize(X, Y);
  EXPECT_TRUE(Y.allFinite());
  EXPECT_EQ(Y(0, 0), 0.0);
  MatrixXd Z(2, 1);
  Z << 5.001, 100.0;
  MatrixXd Zn(2, 1);
  rms.normalize(Z, Zn);
  EXPECT_EQ(Zn(0, 0), 3.0);  // 0.001 / 1e-4 = 10, clipped
  EXPECT_EQ(Zn(1, 0), 3.0);
  MatrixXd dY = MatrixXd::Ones(2, 4), dX(2, 4);
  rms.backward(X, dY, dX);
  EXPECT_NEAR(dX(0, 0), 1e4, 1e-6);
  EXPECT_NEAR(dX(1, 0), 1.0 / std::sqrt(1.25 + 1e-8), 1e-12);
  MatrixXd dZ(2, 1);
  rms.backward(Z, MatrixXd::Ones(2, 1), dZ);
  EXPECT_EQ(dZ(0, 0), 0.0);  // clipped: no gradient
  // denormalize inverts normalize where not clipped.
  MatrixXd back(2, 4);
  RunningMeanStd noclip(2);
  noclip.update(X);
  noclip.normalize(X, Y);
  noclip.denormalize(Y, back);
  EXPECT_LT((back - X).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RunningMeanStd, FrozenIgnoresUpdatesAndRoundTrips) {
  RunningMeanStd rms(2, 1e-6, 5.0);
  MatrixXd X = MatrixXd::Random(2, 10);
  rms.update(X);
  rms.set_frozen(true);
  const VectorXd m = rms.mean();
  rms.update(MatrixXd::Constant(2, 5, 100.0));
  EXPECT_EQ(rms.mean(), m);
  BinaryWriter w;
  rms.write(w);
  BinaryReader r(w.data(), "<test>");
  const RunningMeanStd back = RunningMeanStd::read(r);
  EXPECT_TRUE(back == rms);
  EXPECT_TRUE(back.frozen());
  BinaryReader shortr(std::string_view(w.data()).substr(0, 20), "<short>");
  EXPECT_THROW(RunningMeanStd::read(shortr), FormatError);
  EXPECT_THROW(RunningMeanStd(2, 0.0), ConfigError);
}
