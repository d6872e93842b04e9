#pragma once
/// @file
/// Statistics for experiment reports: descriptive statistics, Student-t distribution, t and
/// bootstrap confidence intervals, Welch's t-test and ordinary least squares with inference.
/// Everything is hand-written here (log-gamma by Lanczos, the regularized incomplete beta by its
/// continued fraction) so results do not depend on an external statistics library.
///
/// Degenerate inputs: statistics that are undefined for the given data return NaN, as
/// documented per function (e.g. the sample standard deviation of one value). Non-finite input
/// values propagate to NaN results. Mismatched sizes or invalid parameters (level outside
/// (0, 1), df <= 0) throw std::invalid_argument.
#include <cstddef>
#include <functional>
#include <vector>

#include "selfmodel/core/rng.hpp"

namespace selfmodel {

/// Arithmetic mean; NaN for an empty input.
double mean(const std::vector<double>& xs);
/// Sample variance (divides by n - 1); NaN for n < 2.
double sample_variance(const std::vector<double>& xs);
/// Sample standard deviation (n - 1 denominator); NaN for n < 2.
double sample_stddev(const std::vector<double>& xs);
/// Standard error of the mean, stddev / sqrt(n); NaN for n < 2.
double standard_error(const std::vector<double>& xs);
/// The p-quantile, p in [0, 1], by linear interpolation between order statistics (the
/// "type 7" definition of R and numpy's default); NaN for an empty input.
double quantile(std::vector<double> xs, double p);
/// The median (quantile 0.5).
double median(const std::vector<double>& xs);

/// Natural log of the gamma function for x > 0 (Lanczos approximation, ~1e-15 relative).
double log_gamma(double x);
/// Regularized incomplete beta I_x(a, b) for a, b > 0, x in [0, 1] (continued fraction,
/// ~1e-14 absolute).
double incomplete_beta(double a, double b, double x);
/// P(T <= t) for Student's t with `df` > 0 degrees of freedom (non-integer df allowed).
double student_t_cdf(double t, double df);
/// The t with P(T <= t) = p, for p in (0, 1) (0 → -inf, 1 → +inf), df > 0.
double student_t_quantile(double p, double df);
/// Standard normal CDF.
double normal_cdf(double z);

/// A point estimate with a two-sided confidence interval at `level` (e.g. 0.95).
struct ConfidenceInterval {
  double estimate = 0;
  double lo = 0;
  double hi = 0;
  double level = 0.95;
};

/// mean ± t_{(1+level)/2, n-1} · standard_error. For n < 2 the bounds are NaN.
ConfidenceInterval t_confidence_interval(const std::vector<double>& xs, double level = 0.95);

/// Percentile bootstrap CI of any statistic of n paired observations: `statistic` receives the
/// indices (size n, drawn with replacement from [0, n)) of one resample. Replicates whose
/// statistic is non-finite are dropped; with fewer than 2 finite replicates the bounds are NaN.
/// The estimate is the statistic of the identity resample 0..n-1. Deterministic given `rng`'s
/// state (which it advances).
ConfidenceInterval bootstrap_ci(std::size_t n,
                                const std::function<double(const std::vector<std::size_t>&)>& statistic,
                                Rng& rng, int resamples = 2000, double level = 0.95);
/// The resamples bootstrap_ci(n, statistic, rng, resamples) draws, in the same order and from
/// the same stream: `visit` receives each of the `resamples` index vectors (size n, drawn with
/// replacement from [0, n); none if n == 0), so that further statistics can be computed on the
/// very replicates of a bootstrap CI (e.g. a regression line's band beside its slope's CI).
/// Advances `rng` exactly as bootstrap_ci does. std::invalid_argument if resamples < 1.
void for_each_bootstrap_resample(std::size_t n, Rng& rng, int resamples,
                                 const std::function<void(const std::vector<std::size_t>&)>& visit);
/// Percentile bootstrap CI of `statistic` over resamples of `xs`.
ConfidenceInterval bootstrap_ci(const std::vector<double>& xs,
                                const std::function<double(const std::vector<double>&)>& statistic,
                                Rng& rng, int resamples = 2000, double level = 0.95);

/// Result of Welch's unequal-variance two-sample t-test.
struct TTestResult {
  double mean_difference = 0;  ///< mean(a) - mean(b)
  double t = 0;                ///< t statistic
  double df = 0;               ///< Welch–Satterthwaite degrees of freedom
  double p_value = 0;          ///< two-sided
};
/// Welch's t-test of mean(a) == mean(b). NaN fields if either sample has n < 2 or both
/// variances are zero.
TTestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

/// Ordinary least squares fit y = intercept + slope · x with classical inference.
struct LinearFit {
  double intercept = 0;
  double slope = 0;
  double r_squared = 0;          ///< 1 - SSE/SST; NaN if y is constant
  double slope_stderr = 0;       ///< standard error of the slope (n - 2 dof)
  double intercept_stderr = 0;
  double residual_stderr = 0;    ///< sqrt(SSE / (n - 2))
  double t_statistic = 0;        ///< slope / slope_stderr
  double p_value = 0;            ///< two-sided p-value of slope == 0 (t with n - 2 dof)
  std::size_t n = 0;
};
/// Fits y on x (equal sizes, else std::invalid_argument). Degenerate cases: n < 2 or zero
/// variance of x → every estimate NaN; n == 2 → slope/intercept/R² but NaN standard errors,
/// t and p; any non-finite input → every estimate NaN. A perfect fit gives stderr 0, p 0.
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace selfmodel
