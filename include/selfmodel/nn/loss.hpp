#pragma once
/// @file
/// Losses on features × batch matrices, returning the value and the gradient w.r.t. the
/// prediction (ready to pass to Mlp::backward as dY): mean squared error and the Gaussian
/// negative log-likelihood of probabilistic self-model members.
#include <Eigen/Core>

namespace selfmodel {

///@{
/// Mean squared error L = 1/(m·n) Σ_ij (Y_ij − T_ij)² over an m × n prediction Y and target T.
/// Writes dL/dY = 2 (Y − T) / (m·n) into dY (m × n; may alias Y). Returns L (accumulated in
/// double). std::invalid_argument on a shape mismatch.
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                Eigen::Ref<Eigen::MatrixXf> dY);
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                Eigen::Ref<Eigen::MatrixXd> dY);
///@}

///@{
/// Per-sample weighted MSE L = 1/(m·n) Σ_j w_j Σ_i (Y_ij − T_ij)² (w: n, e.g. 0/1 masks or
/// importance weights; w ≡ 1 gives mse_loss). Writes dL/dY = 2 w_j (Y − T)_·j / (m·n).
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T,
                const Eigen::Ref<const Eigen::VectorXf>& w, Eigen::Ref<Eigen::MatrixXf> dY);
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T,
                const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::MatrixXd> dY);
///@}

///@{
/// The MSE value only (no gradient), 1/(m·n) Σ (Y − T)².
double mse_value(const Eigen::Ref<const Eigen::MatrixXf>& Y, const Eigen::Ref<const Eigen::MatrixXf>& T);
double mse_value(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& T);
///@}

///@{
/// Soft-bounded log-variance of a Gaussian output head (PETS / mbrl-lib): with learned
/// per-channel bounds hi (max_logvar) and lo (min_logvar),
///   v  = hi − softplus(hi − raw),   logvar = lo + softplus(v − lo),
/// a smooth clamp of `raw` into (lo, hi). raw, logvar: m × n (logvar may alias raw); hi, lo: m.
/// std::invalid_argument on a shape mismatch.
void soft_bounded_logvar(const Eigen::Ref<const Eigen::MatrixXf>& raw,
                         const Eigen::Ref<const Eigen::VectorXf>& hi,
                         const Eigen::Ref<const Eigen::VectorXf>& lo, Eigen::Ref<Eigen::MatrixXf> logvar);
void soft_bounded_logvar(const Eigen::Ref<const Eigen::MatrixXd>& raw,
                         const Eigen::Ref<const Eigen::VectorXd>& hi,
                         const Eigen::Ref<const Eigen::VectorXd>& lo, Eigen::Ref<Eigen::MatrixXd> logvar);
///@}

/// Half of log(2π): the constant of a Gaussian NLL per value.
constexpr double kHalfLog2Pi = 0.91893853320467274178;

///@{
/// Mean Gaussian negative log-likelihood of targets T under N(M, exp(logvar)), logvar the
/// soft-bounded log-variance of `raw` (soft_bounded_logvar), plus a penalty on the bounds:
///   L = 1/(m·n) Σ_ij ½ [(T_ij − M_ij)² e^{−logvar_ij} + logvar_ij + log 2π]
///       + bound_penalty · (Σ_i hi_i − Σ_i lo_i).
/// M, raw, T: m × n; hi, lo: m. Writes dL/dM and dL/draw (m × n) and dL/dhi, dL/dlo (m;
/// overwritten, not added). Returns L (accumulated in double). std::invalid_argument on a shape
/// mismatch. The gradients are exact (finite-difference checked in tests/nn/loss_test.cpp).
double gaussian_nll_loss(const Eigen::Ref<const Eigen::MatrixXf>& M,
                         const Eigen::Ref<const Eigen::MatrixXf>& raw,
                         const Eigen::Ref<const Eigen::MatrixXf>& T,
                         const Eigen::Ref<const Eigen::VectorXf>& hi,
                         const Eigen::Ref<const Eigen::VectorXf>& lo, double bound_penalty,
                         Eigen::Ref<Eigen::MatrixXf> dM, Eigen::Ref<Eigen::MatrixXf> draw,
                         Eigen::Ref<Eigen::VectorXf> dhi, Eigen::Ref<Eigen::VectorXf> dlo);
double gaussian_nll_loss(const Eigen::Ref<const Eigen::MatrixXd>& M,
                         const Eigen::Ref<const Eigen::MatrixXd>& raw,
                         const Eigen::Ref<const Eigen::MatrixXd>& T,
                         const Eigen::Ref<const Eigen::VectorXd>& hi,
                         const Eigen::Ref<const Eigen::VectorXd>& lo, double bound_penalty,
                         Eigen::Ref<Eigen::MatrixXd> dM, Eigen::Ref<Eigen::MatrixXd> draw,
                         Eigen::Ref<Eigen::VectorXd> dhi, Eigen::Ref<Eigen::VectorXd> dlo);
///@}

///@{
/// The mean NLL only (no gradient, no bound penalty): 1/(m·n) Σ ½[(T − M)² e^{−logvar} +
/// logvar + log 2π], logvar = soft_bounded_logvar(raw, hi, lo). In nats per value.
double gaussian_nll_value(const Eigen::Ref<const Eigen::MatrixXf>& M,
                          const Eigen::Ref<const Eigen::MatrixXf>& raw,
                          const Eigen::Ref<const Eigen::MatrixXf>& T,
                          const Eigen::Ref<const Eigen::VectorXf>& hi,
                          const Eigen::Ref<const Eigen::VectorXf>& lo);
double gaussian_nll_value(const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const Eigen::Ref<const Eigen::MatrixXd>& raw,
                          const Eigen::Ref<const Eigen::MatrixXd>& T,
                          const Eigen::Ref<const Eigen::VectorXd>& hi,
                          const Eigen::Ref<const Eigen::VectorXd>& lo);
///@}

}  // namespace selfmodel
