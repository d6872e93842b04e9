// Hand-written statistics (no external statistics library): see stats.hpp.
#include "selfmodel/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace selfmodel {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

void check_level(double level, const char* fn) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument(std::string(fn) + ": expected a confidence level in (0, 1), got " +
                                std::to_string(level));
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// Continued fraction for I_x(a, b) (without the front factor), evaluated with the modified
/// Lentz method. Terms: d_{2m} = m(b-m)x / ((a+2m-1)(a+2m)),
/// d_{2m+1} = -(a+m)(a+b+m)x / ((a+2m)(a+2m+1)). Converges fast for x < (a+1)/(a+b+2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-16;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step.
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step.
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < eps) break;
  }
  return h;
}

/// P(T > t) for t >= 0: 0.5 · I_{df/(df+t²)}(df/2, 1/2). Computed directly (not as 1 - cdf)
/// so that tiny tail probabilities keep their relative precision.
double t_upper_tail(double t, double df) {
  const double x = df / (df + t * t);
  return 0.5 * incomplete_beta(0.5 * df, 0.5, x);
}

double t_pdf(double t, double df) {
  const double lc = log_gamma(0.5 * (df + 1.0)) - log_gamma(0.5 * df) - 0.5 * std::log(df * kPi);
  return std::exp(lc - 0.5 * (df + 1.0) * std::log1p(t * t / df));
}

double two_sided_p(double t, double df) {
  if (std::isnan(t) || !(df > 0)) return kNaN;
  if (std::isinf(t)) return 0.0;
  return std::min(1.0, 2.0 * t_upper_tail(std::fabs(t), df));
}

}  // namespace

double mean(const std::vector<double>& xs) {
  if (xs.empty()) return kNaN;
  double s = 0;
  for (double x : xs) s += x;
  return s / static_cast<double>(xs.size());
}

double sample_variance(const std::vector<double>& xs) {
  if (xs.size() < 2) return kNaN;
  const double m = mean(xs);  // two-pass: numerically stable for large offsets
  double ss = 0;
  for (double x : xs) ss += (x - m) * (x - m);
  return ss / static_cast<double>(xs.size() - 1);
}

double sample_stddev(const std::vector<double>& xs) { return std::sqrt(sample_variance(xs)); }

double standard_error(const std::vector<double>& xs) {
  return sample_stddev(xs) / std::sqrt(static_cast<double>(xs.size()));
}

double quantile(std::vector<double> xs, double p) {
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument("quantile: expected p in [0, 1], got " + std::to_string(p));
  if (xs.empty()) return kNaN;
  std::sort(xs.begin(), xs.end());
  const double h = p * static_cast<double>(xs.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= xs.size()) return xs.back();
  return xs[i] + (h - static_cast<double>(i)) * (xs[i + 1] - xs[i]);
}

double median(const std::vector<double>& xs) { return quantile(xs, 0.5); }

double log_gamma(double x) {
  if (!(x > 0)) {
    if (std::isnan(x)) return kNaN;
    throw std::invalid_argument("log_gamma: expected x > 0, got " + std::to_string(x));
  }
  if (x < 0.5) {
    // Reflection keeps the Lanczos sum in its accurate region.
    return std::log(kPi / std::sin(kPi * x)) - log_gamma(1.0 - x);
  }
  // Lanczos approximation with g = 7, n = 9.
  static const double c[9] = {0.99999999999980993,     676.5203681218851,
                              -1259.1392167224028,     771.32342877765313,
                              -176.61502916214059,     12.507343278686905,
                              -0.13857109526572012,    9.9843695780195716e-6,
                              1.5056327351493116e-7};
  const double z = x - 1.0;
  double sum = c[0];
  for (int i = 1; i < 9; ++i) sum += c[i] / (z + i);
  const double t = z + 7.5;
  return 0.5 * std::log(2.0 * kPi) + (z + 0.5) * std::log(t) - t + std::log(sum);
}

double incomplete_beta(double a, double b, double x) {
  if (!(a > 0) || !(b > 0))
    throw std::invalid_argument("incomplete_beta: expected a > 0 and b > 0");
  if (std::isnan(x)) return kNaN;
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = log_gamma(a + b) - log_gamma(a) - log_gamma(b) + a * std::log(x) +
                           b * std::log1p(-x);
  const double front = std::exp(log_front);
  // Use the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) where the fraction converges faster.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("student_t_cdf: expected df > 0");
  if (std::isnan(t)) return kNaN;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = t_upper_tail(std::fabs(t), df);
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(df > 0)) throw std::invalid_argument("student_t_quantile: expected df > 0");
  if (std::isnan(p) || p < 0.0 || p > 1.0)
    throw std::invalid_argument("student_t_quantile: expected p in [0, 1], got " +
                                std::to_string(p));
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  if (p == 0.5) return 0.0;
  // Solve P(T > t) = q for t > 0 on the upper tail, then apply the sign by symmetry.
  const double q = p > 0.5 ? 1.0 - p : p;
  double lo = 0.0, hi = 1.0;
  while (t_upper_tail(hi, df) > q) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) break;
  }
  // Newton's method on the tail, safeguarded by bisection inside [lo, hi].
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 300; ++it) {
    const double f = t_upper_tail(t, df) - q;  // decreasing in t
    if (f > 0) lo = t; else hi = t;
    const double slope = -t_pdf(t, df);
    double next = slope != 0 ? t - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - t) <= 1e-15 * std::max(1.0, std::fabs(t))) {
      t = next;
      break;
    }
    t = next;
  }
  return p > 0.5 ? t : -t;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

ConfidenceInterval t_confidence_interval(const std::vector<double>& xs, double level) {
  check_level(level, "t_confidence_interval");
  ConfidenceInterval ci;
  ci.level = level;
  ci.estimate = mean(xs);
  if (xs.size() < 2 || !all_finite(xs)) {
    ci.lo = ci.hi = kNaN;
    if (!all_finite(xs)) ci.estimate = kNaN;
    return ci;
  }
  const double half = student_t_quantile(0.5 * (1.0 + level), static_cast<double>(xs.size() - 1)) *
                      standard_error(xs);
  ci.lo = ci.estimate - half;
  ci.hi = ci.estimate + half;
  return ci;
}

void for_each_bootstrap_resample(std::size_t n, Rng& rng, int resamples,
                                 const std::function<void(const std::vector<std::size_t>&)>& visit) {
  if (resamples < 1) throw std::invalid_argument("for_each_bootstrap_resample: expected resamples >= 1");
  std::vector<std::size_t> idx(n);
  for (int r = 0; r < resamples && n > 0; ++r) {
    for (auto& i : idx) i = static_cast<std::size_t>(rng.uniform_int(n));
    visit(idx);
  }
}

ConfidenceInterval bootstrap_ci(std::size_t n,
                                const std::function<double(const std::vector<std::size_t>&)>& statistic,
                                Rng& rng, int resamples, double level) {
  check_level(level, "bootstrap_ci");
  if (resamples < 1) throw std::invalid_argument("bootstrap_ci: expected resamples >= 1");
  ConfidenceInterval ci;
  ci.level = level;
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  ci.estimate = n > 0 ? statistic(idx) : kNaN;
  std::vector<double> reps;
  reps.reserve(static_cast<std::size_t>(resamples));
  for_each_bootstrap_resample(n, rng, resamples, [&](const std::vector<std::size_t>& resample) {
    const double s = statistic(resample);
    if (std::isfinite(s)) reps.push_back(s);
  });
  if (reps.size() < 2) {
    ci.lo = ci.hi = kNaN;
    return ci;
  }
  const double alpha = 1.0 - level;
  ci.lo = quantile(reps, 0.5 * alpha);
  ci.hi = quantile(reps, 1.0 - 0.5 * alpha);
  return ci;
}

ConfidenceInterval bootstrap_ci(const std::vector<double>& xs,
                                const std::function<double(const std::vector<double>&)>& statistic,
                                Rng& rng, int resamples, double level) {
  std::vector<double> sample(xs.size());
  return bootstrap_ci(
      xs.size(),
      [&](const std::vector<std::size_t>& idx) {
        for (std::size_t i = 0; i < idx.size(); ++i) sample[i] = xs[idx[i]];
        return statistic(sample);
      },
      rng, resamples, level);
}

TTestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  TTestResult r;
  r.mean_difference = mean(a) - mean(b);
  if (a.size() < 2 || b.size() < 2) {
    r.t = r.df = r.p_value = kNaN;
    return r;
  }
  const double va = sample_variance(a) / static_cast<double>(a.size());
  const double vb = sample_variance(b) / static_cast<double>(b.size());
  const double se2 = va + vb;
  if (!(se2 > 0) || !std::isfinite(se2)) {
    r.t = r.df = r.p_value = kNaN;
    return r;
  }
  r.t = r.mean_difference / std::sqrt(se2);
  r.df = se2 * se2 / (va * va / static_cast<double>(a.size() - 1) +
                      vb * vb / static_cast<double>(b.size() - 1));
  r.p_value = two_sided_p(r.t, r.df);
  return r;
}

LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("linear_fit: expected x and y of equal size, got " +
                                std::to_string(x.size()) + " and " + std::to_string(y.size()));
  LinearFit f;
  f.n = x.size();
  const auto set_all_nan = [&] {
    f.intercept = f.slope = f.r_squared = f.slope_stderr = f.intercept_stderr = kNaN;
    f.residual_stderr = f.t_statistic = f.p_value = kNaN;
  };
  if (f.n < 2 || !all_finite(x) || !all_finite(y)) {
    set_all_nan();
    return f;
  }
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0)) {
    set_all_nan();
    return f;
  }
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double sse = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = y[i] - (f.intercept + f.slope * x[i]);
    sse += r * r;
  }
  f.r_squared = syy > 0 ? 1.0 - sse / syy : kNaN;
  if (f.n < 3) {
    f.slope_stderr = f.intercept_stderr = f.residual_stderr = f.t_statistic = f.p_value = kNaN;
    return f;
  }
  const double dof = static_cast<double>(f.n - 2);
  f.residual_stderr = std::sqrt(sse / dof);
  f.slope_stderr = f.residual_stderr / std::sqrt(sxx);
  f.intercept_stderr =
      f.residual_stderr * std::sqrt(1.0 / static_cast<double>(f.n) + mx * mx / sxx);
  if (f.slope_stderr > 0) {
    f.t_statistic = f.slope / f.slope_stderr;
  } else {
    f.t_statistic = f.slope == 0 ? kNaN : std::copysign(kInf, f.slope);
  }
  f.p_value = two_sided_p(f.t_statistic, dof);
  return f;
}

}  // namespace selfmodel
