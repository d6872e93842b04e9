#include "selfmodel/nn/loss.hpp"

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

}  // namespace selfmodel
