// The rank statistics of the uncertainty metrics against hand-computed values, ties included.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/model/model_metrics.hpp"

using namespace selfmodel;

TEST(RankStatistics, MidranksShareTiedRanks) {
  EXPECT_EQ(midranks({3.0, 1.0, 3.0}), (std::vector<double>{2.5, 1.0, 2.5}));
  EXPECT_EQ(midranks({5.0, 5.0, 5.0, 5.0}), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
  EXPECT_EQ(midranks({0.2, -1.0, 7.0, 0.2, 0.2}), (std::vector<double>{3.0, 1.0, 5.0, 3.0, 3.0}));
  EXPECT_TRUE(midranks({}).empty());
}

TEST(RankStatistics, SpearmanAgainstHandComputedValues) {
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3}, {30, 20, 10}), -1.0);
  // Monotone but nonlinear: ranks only.
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3, 4}, {1, 8, 27, 1000}), 1.0);
  // y has a tie: ranks y = {1, 2, 3.5, 5, 3.5}; Σdx·dy = 8, Σdx² = 10, Σdy² = 9.5.
  EXPECT_NEAR(spearman_correlation({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8.0 / std::sqrt(95.0), 1e-15);
  // No spread or too few values: undefined.
  EXPECT_TRUE(std::isnan(spearman_correlation({1, 1, 1}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(spearman_correlation({1}, {2})));
  EXPECT_THROW(spearman_correlation({1, 2}, {1, 2, 3}), ConfigError);
}

TEST(RankStatistics, RocAucAgainstHandComputedValues) {
  // The classic example: 3 of the 4 positive-negative pairs are ordered correctly.
  EXPECT_DOUBLE_EQ(roc_auc({0.1, 0.4, 0.35, 0.8}, {0, 0, 1, 1}), 0.75);
  // Ties count one half: pairs (2,1) 1, (2,2) ½, (3,1) 1, (3,2) 1 → 3.5 / 4.
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 2, 3}, {0, 1, 0, 1}), 0.875);
  EXPECT_DOUBLE_EQ(roc_auc({4, 4, 4, 4, 4}, {1, 0, 1, 0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3}, {1, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3}, {0, 0, 7}), 1.0);  // any nonzero label is positive
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {1, 1})));
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {0, 0})));
  EXPECT_THROW(roc_auc({1, 2}, {1}), ConfigError);
}
