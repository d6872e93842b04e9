#include "selfmodel/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace selfmodel;

TEST(Stats, Descriptive) {
  const std::vector<double> xs{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(xs), 5.0);
  EXPECT_NEAR(sample_variance(xs), 32.0 / 7.0, 1e-14);
  EXPECT_NEAR(sample_stddev(xs), std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_NEAR(standard_error(xs), std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-14);
  EXPECT_DOUBLE_EQ(median(xs), 4.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.25), 1.75);  // numpy.quantile default
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 1.0), 3.0);
  EXPECT_TRUE(std::isnan(mean({})));
  EXPECT_TRUE(std::isnan(sample_stddev({1.0})));
  EXPECT_TRUE(std::isnan(standard_error({1.0})));
  EXPECT_THROW(quantile({1.0}, 1.5), std::invalid_argument);
}

TEST(Stats, LogGamma) {
  EXPECT_NEAR(log_gamma(1.0), 0.0, 1e-14);
  EXPECT_NEAR(log_gamma(0.5), 0.5 * std::log(M_PI), 1e-14);
  EXPECT_NEAR(log_gamma(10.0), std::log(362880.0), 1e-12);
  EXPECT_NEAR(log_gamma(0.1), 2.252712651734206, 1e-13);
  EXPECT_NEAR(log_gamma(171.5), std::lgamma(171.5), 1e-9);
}

TEST(Stats, IncompleteBetaClosedForms) {
  for (double x : {0.01, 0.2, 0.5, 0.77, 0.999}) {
    EXPECT_NEAR(incomplete_beta(3.5, 1.0, x), std::pow(x, 3.5), 1e-14);
    EXPECT_NEAR(incomplete_beta(1.0, 2.5, x), 1.0 - std::pow(1.0 - x, 2.5), 1e-14);
    EXPECT_NEAR(incomplete_beta(2.0, 3.0, x) + incomplete_beta(3.0, 2.0, 1.0 - x), 1.0, 1e-14);
  }
  EXPECT_NEAR(incomplete_beta(7.0, 7.0, 0.5), 0.5, 1e-14);
  EXPECT_NEAR(incomplete_beta(200.0, 200.0, 0.5), 0.5, 1e-12);
  EXPECT_EQ(incomplete_beta(2.0, 2.0, 0.0), 0.0);
  EXPECT_EQ(incomplete_beta(2.0, 2.0, 1.0), 1.0);
  EXPECT_THROW(incomplete_beta(0.0, 1.0, 0.5), std::invalid_argument);
}

TEST(Stats, StudentTCdfClosedForms) {
  for (double t : {-30.0, -2.0, -0.3, 0.0, 0.7, 1.5, 4.0, 100.0}) {
    // df = 1 is the Cauchy distribution; df = 2 has F(t) = 1/2 + t / (2 sqrt(2 + t²)).
    EXPECT_NEAR(student_t_cdf(t, 1.0), 0.5 + std::atan(t) / M_PI, 1e-14) << t;
    EXPECT_NEAR(student_t_cdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-14) << t;
  }
  // Known table values.
  EXPECT_NEAR(student_t_cdf(2.2621571628, 9.0), 0.975, 1e-10);
  EXPECT_NEAR(student_t_cdf(-1.8124611228, 10.0), 0.05, 1e-10);
  // Large df approaches the normal distribution.
  EXPECT_NEAR(student_t_cdf(1.96, 1e7), normal_cdf(1.96), 1e-7);
  EXPECT_NEAR(normal_cdf(1.96), 0.9750021048517795, 1e-15);
  EXPECT_EQ(student_t_cdf(INFINITY, 3.0), 1.0);
  EXPECT_THROW(student_t_cdf(1.0, 0.0), std::invalid_argument);
}

TEST(Stats, StudentTQuantileKnownValues) {
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2621571628, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047362, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3026527297, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.95, 10), 1.8124611228, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.995, 30), 2.7499956536, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 100), 1.9839715185, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.2621571628, 1e-9);
  EXPECT_EQ(student_t_quantile(0.5, 4), 0.0);
  EXPECT_EQ(student_t_quantile(1.0, 4), INFINITY);
  EXPECT_THROW(student_t_quantile(1.5, 4), std::invalid_argument);
}

TEST(Stats, StudentTQuantileInvertsCdf) {
  for (double df : {0.5, 1.0, 2.5, 7.0, 30.0, 1000.0})
    for (double p : {1e-12, 1e-6, 0.01, 0.2, 0.6, 0.9, 0.999999}) {
      const double t = student_t_quantile(p, df);
      const double back = p < 0.5 ? student_t_cdf(t, df) : 1.0 - student_t_cdf(-t, df);
      EXPECT_NEAR(back / p, 1.0, 1e-9) << "df " << df << " p " << p;
    }
}

TEST(Stats, TConfidenceInterval) {
  // 10 values 1..10: mean 5.5, sd = sqrt(55/6), se = sd / sqrt(10); t_{0.975,9} = 2.2621571628.
  std::vector<double> xs;
  for (int i = 1; i <= 10; ++i) xs.push_back(i);
  const auto ci = t_confidence_interval(xs, 0.95);
  const double half = 2.2621571628 * std::sqrt(55.0 / 6.0) / std::sqrt(10.0);
  EXPECT_DOUBLE_EQ(ci.estimate, 5.5);
  EXPECT_NEAR(ci.lo, 5.5 - half, 1e-9);
  EXPECT_NEAR(ci.hi, 5.5 + half, 1e-9);
  const auto one = t_confidence_interval({3.0});
  EXPECT_EQ(one.estimate, 3.0);
  EXPECT_TRUE(std::isnan(one.lo) && std::isnan(one.hi));
  EXPECT_THROW(t_confidence_interval(xs, 1.0), std::invalid_argument);
}

TEST(Stats, OlsAnscombeQuartetI) {
  // Anscombe (1973), data set I. Published fit: y = 3.0001 + 0.5001 x, R² = 0.6665,
  // slope SE 0.1179, t = 4.241, p = 0.00217 (9 residual degrees of freedom).
  const std::vector<double> x{10, 8, 13, 9, 11, 14, 6, 4, 12, 7, 5};
  const std::vector<double> y{8.04, 6.95, 7.58, 8.81, 8.33, 9.96, 7.24, 4.26, 10.84, 4.82, 5.68};
  const LinearFit f = linear_fit(x, y);
  EXPECT_EQ(f.n, 11u);
  EXPECT_NEAR(f.intercept, 3.0001, 5e-5);
  EXPECT_NEAR(f.slope, 0.5001, 5e-5);
  EXPECT_NEAR(f.r_squared, 0.6665, 5e-5);
  EXPECT_NEAR(f.slope_stderr, 0.1179, 5e-5);
  EXPECT_NEAR(f.intercept_stderr, 1.1247, 5e-5);
  EXPECT_NEAR(f.t_statistic, 4.241, 5e-4);
  EXPECT_NEAR(f.p_value, 0.00217, 5e-6);
  EXPECT_NEAR(f.residual_stderr, 1.237, 5e-4);
}

TEST(Stats, OlsDegenerateCases) {
  const LinearFit perfect = linear_fit({1, 2, 3, 4}, {5, 8, 11, 14});
  EXPECT_NEAR(perfect.slope, 3.0, 1e-12);
  EXPECT_NEAR(perfect.intercept, 2.0, 1e-12);
  EXPECT_NEAR(perfect.r_squared, 1.0, 1e-12);
  EXPECT_LT(perfect.p_value, 1e-10);
  const LinearFit two = linear_fit({1, 2}, {1, 3});
  EXPECT_NEAR(two.slope, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(two.p_value) && std::isnan(two.slope_stderr));
  const LinearFit flat_x = linear_fit({2, 2, 2}, {1, 2, 3});
  EXPECT_TRUE(std::isnan(flat_x.slope) && std::isnan(flat_x.r_squared));
  const LinearFit flat_y = linear_fit({1, 2, 3}, {4, 4, 4});
  EXPECT_EQ(flat_y.slope, 0.0);
  EXPECT_TRUE(std::isnan(flat_y.r_squared));
  const LinearFit with_nan = linear_fit({1, 2, 3}, {1, NAN, 3});
  EXPECT_TRUE(std::isnan(with_nan.slope) && std::isnan(with_nan.p_value));
  EXPECT_TRUE(std::isnan(linear_fit({1}, {1}).slope));
  EXPECT_THROW(linear_fit({1, 2}, {1}), std::invalid_argument);
}

TEST(Stats, WelchTTest) {
  // Symmetric case: equal sizes and variances reduce to Student's t with 2n - 2 dof.
  const std::vector<double> a{1, 2, 3, 4, 5}, b{3, 4, 5, 6, 7};
  const TTestResult r = welch_t_test(a, b);
  EXPECT_DOUBLE_EQ(r.mean_difference, -2.0);
  EXPECT_NEAR(r.t, -2.0, 1e-12);  // se = sqrt(2.5/5 + 2.5/5) = 1
  EXPECT_NEAR(r.df, 8.0, 1e-12);
  EXPECT_NEAR(r.p_value, 2.0 * student_t_cdf(-2.0, 8.0), 1e-14);
  EXPECT_NEAR(r.p_value, 0.0805, 5e-4);
  EXPECT_TRUE(std::isnan(welch_t_test({1.0}, b).p_value));
}

TEST(Stats, BootstrapIsDeterministicPerSeedAndSensible) {
  Rng data(1);
  std::vector<double> xs;
  for (int i = 0; i < 200; ++i) xs.push_back(data.normal());
  const auto stat = [](const std::vector<double>& v) { return mean(v); };
  Rng r1(42), r2(42), r3(43);
  const auto a = bootstrap_ci(xs, stat, r1, 1000);
  const auto b = bootstrap_ci(xs, stat, r2, 1000);
  const auto c = bootstrap_ci(xs, stat, r3, 1000);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_DOUBLE_EQ(a.estimate, mean(xs));
  EXPECT_LT(a.lo, a.estimate);
  EXPECT_GT(a.hi, a.estimate);
  // Width close to the normal-theory 2 · 1.96 · se.
  const double expected = 2 * 1.96 * standard_error(xs);
  EXPECT_NEAR((a.hi - a.lo) / expected, 1.0, 0.15);
}

TEST(Stats, BootstrapOfPairedStatisticDropsNonFinite) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6}, y{1.1, 1.9, 3.2, 3.9, 5.1, 6.0};
  Rng rng(5);
  const auto ci = bootstrap_ci(
      x.size(),
      [&](const std::vector<std::size_t>& idx) {
        std::vector<double> xs, ys;
        for (auto i : idx) {
          xs.push_back(x[i]);
          ys.push_back(y[i]);
        }
        return linear_fit(xs, ys).slope;  // NaN when a resample repeats one x only
      },
      rng, 500);
  EXPECT_NEAR(ci.estimate, linear_fit(x, y).slope, 1e-15);
  EXPECT_LT(ci.lo, ci.estimate);
  EXPECT_GT(ci.hi, ci.estimate);
  EXPECT_TRUE(std::isfinite(ci.lo) && std::isfinite(ci.hi));
}

TEST(Stats, ForEachBootstrapResampleReplaysBootstrapCi) {
  // The resamples are those bootstrap_ci draws: the same statistic over them gives its interval,
  // and the stream ends in the same state (what the sweep's fitted-line band relies on).
  const std::vector<double> xs{0.3, -1.2, 2.5, 0.7, 1.1};
  const auto stat = [&](const std::vector<std::size_t>& idx) {
    double s = 0;
    for (auto i : idx) s += xs[i];
    return s / static_cast<double>(idx.size());
  };
  Rng a(9), b(9);
  const ConfidenceInterval ci = bootstrap_ci(xs.size(), stat, a, 300);
  std::vector<double> reps;
  for_each_bootstrap_resample(xs.size(), b, 300, [&](const std::vector<std::size_t>& idx) {
    EXPECT_EQ(idx.size(), xs.size());
    reps.push_back(stat(idx));
  });
  ASSERT_EQ(reps.size(), 300u);
  EXPECT_EQ(quantile(reps, 0.5 * (1 - 0.95)), ci.lo);  // (bootstrap_ci's arithmetic, to the last bit)
  EXPECT_EQ(quantile(reps, 1 - 0.5 * (1 - 0.95)), ci.hi);
  EXPECT_EQ(a.next_u64(), b.next_u64());
  int calls = 0;
  for_each_bootstrap_resample(0, b, 10, [&](const std::vector<std::size_t>&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(for_each_bootstrap_resample(3, b, 0, [](const std::vector<std::size_t>&) {}), std::invalid_argument);
}
