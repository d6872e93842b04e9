#pragma once
/// @file
/// Losses on features × batch matrices, returning the value and the gradient w.r.t. the
/// prediction (ready to pass to Mlp::backward as dY).
#include <Eigen/Core>

namespace selfmodel {

/// Mean squared error L = 1/(m·n) Σ_ij (Y_ij − T_ij)² over an m × n prediction Y and target T.
/// Writes dL/dY = 2 (Y − T) / (m·n) into dY (m × n; may alias Y). Returns L (accumulated in
/// double). std::invalid_argument on a shape mismatch.
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                Eigen::Ref<Eigen::MatrixXf> dY);
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                Eigen::Ref<Eigen::MatrixXd> dY);

/// Per-sample weighted MSE L = 1/(m·n) Σ_j w_j Σ_i (Y_ij − T_ij)² (w: n, e.g. 0/1 masks or
/// importance weights; w ≡ 1 gives mse_loss). Writes dL/dY = 2 w_j (Y − T)_·j / (m·n).
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                const Eigen::Ref<const Eigen::VectorXf>& w, Eigen::Ref<Eigen::MatrixXf> dY);
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::MatrixXd> dY);

/// The MSE value only (no gradient), 1/(m·n) Σ (Y − T)².
double mse_value(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T);
double mse_value(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T);

}  // namespace selfmodel
