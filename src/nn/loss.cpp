#include "selfmodel/nn/loss.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace selfmodel {
namespace {

template <typename M>
void check_same(const M& Y, const M& T, Eigen::Index dr, Eigen::Index dc, const char* what) {
  if (Y.rows() != T.rows() || Y.cols() != T.cols() || dr != Y.rows() || dc != Y.cols())
    throw std::invalid_argument(std::string(what) + ": shape mismatch, prediction " +
                                std::to_string(Y.rows()) + " x " + std::to_string(Y.cols()) +
                                ", target " + std::to_string(T.rows()) + " x " +
                                std::to_string(T.cols()) + ", gradient " + std::to_string(dr) +
                                " x " + std::to_string(dc));
}

template <typename S, typename MC, typename MG>
double mse_impl(const MC& Y, const MC& T, const S* w, MG& dY) {
  check_same(Y, T, dY.rows(), dY.cols(), "mse_loss");
  const Eigen::Index m = Y.rows(), n = Y.cols();
  if (m * n == 0) return 0.0;
  const S scale = static_cast<S>(2.0 / static_cast<double>(m * n));
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const S wj = w ? w[j] : S(1);
    double col = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const S r = Y(i, j) - T(i, j);
      col += static_cast<double>(r) * static_cast<double>(r);
      dY(i, j) = scale * wj * r;
    }
    sum += static_cast<double>(wj) * col;
  }
  return sum / static_cast<double>(m * n);
}

template <typename MC>
double mse_value_impl(const MC& Y, const MC& T) {
  check_same(Y, T, Y.rows(), Y.cols(), "mse_value");
  if (Y.size() == 0) return 0.0;
  return (Y - T).template cast<double>().squaredNorm() / static_cast<double>(Y.size());
}

/// log(1 + e^x) without overflow.
inline double softplus(double x) { return std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x))); }
/// 1 / (1 + e^−x) without overflow.
inline double sigmoid(double x) {
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

/// One value of the soft-bounded log-variance and, if wanted, its partial derivatives with
/// respect to raw, hi and lo.
struct SoftBound {
  double logvar, d_raw, d_hi, d_lo;
};
inline SoftBound soft_bound(double raw, double hi, double lo) {
  const double u = hi - raw;
  const double v = hi - softplus(u);
  const double w = v - lo;
  const double su = sigmoid(u), sw = sigmoid(w);
  return {lo + softplus(w), sw * su, sw * sigmoid(-u), sigmoid(-w)};
}

template <typename MC, typename VC>
void check_gaussian(const MC& M, const MC& raw, const MC& T, const VC& hi, const VC& lo,
                    const char* what) {
  if (M.rows() != raw.rows() || M.cols() != raw.cols() || T.rows() != M.rows() ||
      T.cols() != M.cols() || hi.size() != M.rows() || lo.size() != M.rows())
    throw std::invalid_argument(std::string(what) + ": shape mismatch, mean " +
                                std::to_string(M.rows()) + " x " + std::to_string(M.cols()) +
                                ", raw log-variance " + std::to_string(raw.rows()) + " x " +
                                std::to_string(raw.cols()) + ", target " +
                                std::to_string(T.rows()) + " x " + std::to_string(T.cols()) +
                                ", bounds " + std::to_string(hi.size()) + " and " +
                                std::to_string(lo.size()));
}

template <typename S, typename MC, typename VC, typename MG, typename VG>
double gaussian_nll_impl(const MC& M, const MC& raw, const MC& T, const VC& hi, const VC& lo,
                         double bound_penalty, MG* dM, MG* draw, VG* dhi, VG* dlo) {
  check_gaussian(M, raw, T, hi, lo, dM ? "gaussian_nll_loss" : "gaussian_nll_value");
  const Eigen::Index m = M.rows(), n = M.cols();
  if (dM && (dM->rows() != m || dM->cols() != n || draw->rows() != m || draw->cols() != n ||
             dhi->size() != m || dlo->size() != m))
    throw std::invalid_argument("gaussian_nll_loss: gradient shapes differ from the prediction's");
  if (dM) {
    dhi->setZero();
    dlo->setZero();
  }
  if (m * n == 0) return 0.0;
  const double inv = 1.0 / static_cast<double>(m * n);
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i) {
      const SoftBound b = soft_bound(raw(i, j), hi[i], lo[i]);
      const double r = static_cast<double>(M(i, j)) - static_cast<double>(T(i, j));
      const double inv_var = std::exp(-b.logvar);
      sum += 0.5 * (r * r * inv_var + b.logvar);
      if (!dM) continue;
      const double g_lv = 0.5 * (1.0 - r * r * inv_var) * inv;
      (*dM)(i, j) = static_cast<S>(r * inv_var * inv);
      (*draw)(i, j) = static_cast<S>(g_lv * b.d_raw);
      (*dhi)[i] += static_cast<S>(g_lv * b.d_hi);
      (*dlo)[i] += static_cast<S>(g_lv * b.d_lo);
    }
  double loss = sum * inv + kHalfLog2Pi;
  if (dM) {
    loss += bound_penalty * (static_cast<double>(hi.template cast<double>().sum()) -
                             static_cast<double>(lo.template cast<double>().sum()));
    dhi->array() += static_cast<S>(bound_penalty);
    dlo->array() -= static_cast<S>(bound_penalty);
  }
  return loss;
}

template <typename MC, typename VC, typename MG>
void soft_bounded_logvar_impl(const MC& raw, const VC& hi, const VC& lo, MG& logvar) {
  if (hi.size() != raw.rows() || lo.size() != raw.rows() || logvar.rows() != raw.rows() ||
      logvar.cols() != raw.cols())
    throw std::invalid_argument("soft_bounded_logvar: shape mismatch, raw " +
                                std::to_string(raw.rows()) + " x " + std::to_string(raw.cols()) +
                                ", bounds " + std::to_string(hi.size()) + " and " +
                                std::to_string(lo.size()) + ", output " +
                                std::to_string(logvar.rows()) + " x " +
                                std::to_string(logvar.cols()));
  using S = typename MG::Scalar;
  for (Eigen::Index j = 0; j < raw.cols(); ++j)
    for (Eigen::Index i = 0; i < raw.rows(); ++i)
      logvar(i, j) = static_cast<S>(soft_bound(raw(i, j), hi[i], lo[i]).logvar);
}

}  // namespace

double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                Eigen::Ref<Eigen::MatrixXf> dY) {
  return mse_impl<float>(Y, T, nullptr, dY);
}
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                Eigen::Ref<Eigen::MatrixXd> dY) {
  return mse_impl<double>(Y, T, nullptr, dY);
}
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                const Eigen::Ref<const Eigen::VectorXf>& w, Eigen::Ref<Eigen::MatrixXf> dY) {
  if (w.size() != Y.cols())
    throw std::invalid_argument("mse_loss: expected " + std::to_string(Y.cols()) +
                                " sample weights, got " + std::to_string(w.size()));
  return mse_impl<float>(Y, T, w.data(), dY);
}
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::MatrixXd> dY) {
  if (w.size() != Y.cols())
    throw std::invalid_argument("mse_loss: expected " + std::to_string(Y.cols()) +
                                " sample weights, got " + std::to_string(w.size()));
  return mse_impl<double>(Y, T, w.data(), dY);
}
double mse_value(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T) {
  return mse_value_impl(Y, T);
}
double mse_value(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T) {
  return mse_value_impl(Y, T);
}

void soft_bounded_logvar(const Eigen::Ref<const Eigen::MatrixXf>& raw,
                         const Eigen::Ref<const Eigen::VectorXf>& hi,
                         const Eigen::Ref<const Eigen::VectorXf>& lo, Eigen::Ref<Eigen::MatrixXf> logvar) {
  soft_bounded_logvar_impl(raw, hi, lo, logvar);
}
void soft_bounded_logvar(const Eigen::Ref<const Eigen::MatrixXd>& raw,
                         const Eigen::Ref<const Eigen::VectorXd>& hi,
                         const Eigen::Ref<const Eigen::VectorXd>& lo, Eigen::Ref<Eigen::MatrixXd> logvar) {
  soft_bounded_logvar_impl(raw, hi, lo, logvar);
}

double gaussian_nll_loss(const Eigen::Ref<const Eigen::MatrixXf>& M,
                         const Eigen::Ref<const Eigen::MatrixXf>& raw,
                         const Eigen::Ref<const Eigen::MatrixXf>& T,
                         const Eigen::Ref<const Eigen::VectorXf>& hi,
                         const Eigen::Ref<const Eigen::VectorXf>& lo, double bound_penalty,
                         Eigen::Ref<Eigen::MatrixXf> dM, Eigen::Ref<Eigen::MatrixXf> draw,
                         Eigen::Ref<Eigen::VectorXf> dhi, Eigen::Ref<Eigen::VectorXf> dlo) {
  return gaussian_nll_impl<float>(M, raw, T, hi, lo, bound_penalty, &dM, &draw, &dhi, &dlo);
}
double gaussian_nll_loss(const Eigen::Ref<const Eigen::MatrixXd>& M,
                         const Eigen::Ref<const Eigen::MatrixXd>& raw,
                         const Eigen::Ref<const Eigen::MatrixXd>& T,
                         const Eigen::Ref<const Eigen::VectorXd>& hi,
                         const Eigen::Ref<const Eigen::VectorXd>& lo, double bound_penalty,
                         Eigen::Ref<Eigen::MatrixXd> dM, Eigen::Ref<Eigen::MatrixXd> draw,
                         Eigen::Ref<Eigen::VectorXd> dhi, Eigen::Ref<Eigen::VectorXd> dlo) {
  return gaussian_nll_impl<double>(M, raw, T, hi, lo, bound_penalty, &dM, &draw, &dhi, &dlo);
}
double gaussian_nll_value(const Eigen::Ref<const Eigen::MatrixXf>& M,
                          const Eigen::Ref<const Eigen::MatrixXf>& raw,
                          const Eigen::Ref<const Eigen::MatrixXf>& T,
                          const Eigen::Ref<const Eigen::VectorXf>& hi,
                          const Eigen::Ref<const Eigen::VectorXf>& lo) {
  return gaussian_nll_impl<float, decltype(M), decltype(hi), Eigen::Ref<Eigen::MatrixXf>,
                           Eigen::Ref<Eigen::VectorXf>>(M, raw, T, hi, lo, 0.0, nullptr, nullptr,
                                                        nullptr, nullptr);
}
double gaussian_nll_value(const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const Eigen::Ref<const Eigen::MatrixXd>& raw,
                          const Eigen::Ref<const Eigen::MatrixXd>& T,
                          const Eigen::Ref<const Eigen::VectorXd>& hi,
                          const Eigen::Ref<const Eigen::VectorXd>& lo) {
  return gaussian_nll_impl<double, decltype(M), decltype(hi), Eigen::Ref<Eigen::MatrixXd>,
                           Eigen::Ref<Eigen::VectorXd>>(M, raw, T, hi, lo, 0.0, nullptr, nullptr,
                                                        nullptr, nullptr);
}

}  // namespace selfmodel
