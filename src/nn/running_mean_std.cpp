#include "selfmodel/nn/running_mean_std.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"

namespace selfmodel {

using Eigen::Index;

RunningMeanStd::RunningMeanStd(Index dim, double eps, double clip) : eps_(eps), clip_(clip) {
  if (dim < 0) throw ConfigError("RunningMeanStd: dim must be >= 0, got " + std::to_string(dim));
  if (!(eps > 0.0) || !std::isfinite(eps))
    throw ConfigError("RunningMeanStd: eps must be finite and > 0, got " + std::to_string(eps));
  if (!(clip >= 0.0))
    throw ConfigError("RunningMeanStd: clip must be >= 0 (0 disables), got " +
                      std::to_string(clip));
  mean_.setZero(dim);
  var_.setOnes(dim);
  batch_mean_.setZero(dim);
  batch_m2_.setZero(dim);
  refresh();
}

void RunningMeanStd::refresh() { inv_std_ = (var_.array() + eps_).rsqrt().matrix(); }

template <typename M>
void RunningMeanStd::update_impl(const M& X) {
  if (X.rows() != dim())
    throw std::invalid_argument("RunningMeanStd::update: expected " + std::to_string(dim()) +
                                " rows, got " + std::to_string(X.rows()));
  const Index n = X.cols();
  if (frozen_ || n == 0) return;
  // Two passes over the batch (mean, then M2) in double, then Chan's combination.
  batch_mean_.setZero();
  for (Index j = 0; j < n; ++j) batch_mean_ += X.col(j).template cast<double>();
  batch_mean_ /= static_cast<double>(n);
  batch_m2_.setZero();
  for (Index j = 0; j < n; ++j)
    batch_m2_.array() += (X.col(j).template cast<double>() - batch_mean_).array().square();
  const double nb = static_cast<double>(n);
  const double tot = count_ + nb;
  for (Index i = 0; i < dim(); ++i) {
    const double delta = batch_mean_[i] - mean_[i];
    const double m2 = var_[i] * count_ + batch_m2_[i] + delta * delta * count_ * nb / tot;
    mean_[i] += delta * nb / tot;
    var_[i] = m2 / tot;
  }
  count_ = tot;
  refresh();  // in place: same size, no allocation
}

void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXd>& X) { update_impl(X); }
void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXf>& X) { update_impl(X); }

void RunningMeanStd::set_stats(const Eigen::Ref<const Eigen::VectorXd>& mean,
                               const Eigen::Ref<const Eigen::VectorXd>& var, double count) {
  if (mean.size() != dim() || var.size() != dim() || !(count >= 0.0) || !(var.array() >= 0.0).all())
    throw std::invalid_argument("RunningMeanStd::set_stats: expected mean and var of size " +
                                std::to_string(dim()) + ", var >= 0 and count >= 0");
  mean_ = mean;
  var_ = var;
  count_ = count;
  refresh();
}

namespace {

template <typename S>
void check_shape(const char* fn, Index dim, Index r1, Index c1, Index r2, Index c2) {
  if (r1 != dim || r2 != dim || c1 != c2)
    throw std::invalid_argument(std::string("RunningMeanStd::") + fn + ": expected " +
                                std::to_string(dim) + " x n inputs and outputs, got " +
                                std::to_string(r1) + " x " + std::to_string(c1) + " and " +
                                std::to_string(r2) + " x " + std::to_string(c2));
}

template <typename S, typename MI, typename MO>
void normalize_impl(const Eigen::VectorXd& mean, const Eigen::VectorXd& inv_std, double clip,
                    const MI& X, MO& Y) {
  check_shape<S>("normalize", mean.size(), X.rows(), X.cols(), Y.rows(), Y.cols());
  const double lo = clip > 0 ? -clip : -HUGE_VAL, hi = clip > 0 ? clip : HUGE_VAL;
  for (Index j = 0; j < X.cols(); ++j)
    for (Index i = 0; i < X.rows(); ++i) {
      const double y = (static_cast<double>(X(i, j)) - mean[i]) * inv_std[i];
      Y(i, j) = static_cast<S>(std::min(hi, std::max(lo, y)));
    }
}

template <typename S, typename MI, typename MO>
void denormalize_impl(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double eps,
                      const MI& Y, MO& X) {
  check_shape<S>("denormalize", mean.size(), Y.rows(), Y.cols(), X.rows(), X.cols());
  for (Index j = 0; j < Y.cols(); ++j)
    for (Index i = 0; i < Y.rows(); ++i)
      X(i, j) = static_cast<S>(static_cast<double>(Y(i, j)) * std::sqrt(var[i] + eps) + mean[i]);
}

template <typename S, typename MI, typename MO>
void backward_impl(const Eigen::VectorXd& mean, const Eigen::VectorXd& inv_std, double clip,
                   const MI& X, const MI& dY, MO& dX) {
  check_shape<S>("backward", mean.size(), X.rows(), X.cols(), dY.rows(), dY.cols());
  check_shape<S>("backward", mean.size(), dY.rows(), dY.cols(), dX.rows(), dX.cols());
  for (Index j = 0; j < X.cols(); ++j)
    for (Index i = 0; i < X.rows(); ++i) {
      const double y = (static_cast<double>(X(i, j)) - mean[i]) * inv_std[i];
      const bool clipped = clip > 0 && std::abs(y) >= clip;
      dX(i, j) = clipped ? S(0) : static_cast<S>(static_cast<double>(dY(i, j)) * inv_std[i]);
    }
}

}  // namespace

void RunningMeanStd::normalize(const Eigen::Ref<const Eigen::MatrixXf>& X,
                               Eigen::Ref<Eigen::MatrixXf> Y) const {
  normalize_impl<float>(mean_, inv_std_, clip_, X, Y);
}
void RunningMeanStd::normalize(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               Eigen::Ref<Eigen::MatrixXd> Y) const {
  normalize_impl<double>(mean_, inv_std_, clip_, X, Y);
}
void RunningMeanStd::denormalize(const Eigen::Ref<const Eigen::MatrixXf>& Y,
                                 Eigen::Ref<Eigen::MatrixXf> X) const {
  denormalize_impl<float>(mean_, var_, eps_, Y, X);
}
void RunningMeanStd::denormalize(const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                 Eigen::Ref<Eigen::MatrixXd> X) const {
  denormalize_impl<double>(mean_, var_, eps_, Y, X);
}
void RunningMeanStd::backward(const Eigen::Ref<const Eigen::MatrixXf>& X,
                              const Eigen::Ref<const Eigen::MatrixXf>& dY,
                              Eigen::Ref<Eigen::MatrixXf> dX) const {
  backward_impl<float>(mean_, inv_std_, clip_, X, dY, dX);
}
void RunningMeanStd::backward(const Eigen::Ref<const Eigen::MatrixXd>& X,
                              const Eigen::Ref<const Eigen::MatrixXd>& dY,
                              Eigen::Ref<Eigen::MatrixXd> dX) const {
  backward_impl<double>(mean_, inv_std_, clip_, X, dY, dX);
}

void RunningMeanStd::write(BinaryWriter& w) const {
  w.u64(static_cast<std::uint64_t>(dim()));
  w.f64(count_);
  w.f64(eps_);
  w.f64(clip_);
  w.u8(frozen_ ? 1 : 0);
  w.f64_array(mean_.data(), static_cast<std::size_t>(dim()));
  w.f64_array(var_.data(), static_cast<std::size_t>(dim()));
}

RunningMeanStd RunningMeanStd::read(BinaryReader& r) {
  const std::uint64_t dim = r.u64("normaliser dimension");
  if (dim > (1u << 24)) r.fail("implausible normaliser dimension " + std::to_string(dim));
  const double count = r.f64("normaliser count");
  const double eps = r.f64("normaliser eps");
  const double clip = r.f64("normaliser clip");
  const std::uint8_t frozen = r.u8("normaliser frozen flag");
  if (!(eps > 0.0) || !(clip >= 0.0) || !(count >= 0.0) || frozen > 1)
    r.fail("invalid normaliser header (eps " + std::to_string(eps) + ", clip " +
           std::to_string(clip) + ", count " + std::to_string(count) + ")");
  RunningMeanStd out(static_cast<Index>(dim), eps, clip);
  r.f64_array(out.mean_.data(), dim, "normaliser mean");
  r.f64_array(out.var_.data(), dim, "normaliser variance");
  if (!(out.var_.array() >= 0.0).all()) r.fail("negative variance in normaliser");
  out.count_ = count;
  out.frozen_ = frozen != 0;
  out.refresh();
  return out;
}

}  // namespace selfmodel
