#include "selfmodel/nn/mlp.hpp"


#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nn/gemm.hpp"
#include "nn/kernels.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"

namespace selfmodel {

using Eigen::Index;

const char* activation_name(Activation a) {
  switch (a) {
    case Activation::kIdentity: return "identity";
    case Activation::kTanh: return "tanh";
    case Activation::kRelu: return "relu";
    case Activation::kSilu: return "silu";
  }
  return "unknown";
}

Activation parse_activation(std::string_view name) {
  for (Activation a : {Activation::kIdentity, Activation::kTanh, Activation::kRelu,
                       Activation::kSilu})
    if (name == activation_name(a)) return a;
  throw ConfigError("unknown activation '" + std::string(name) +
                    "': expected one of identity, tanh, relu, silu");
}

const std::vector<std::pair<Activation, std::string>>& enum_names(Activation) {
  static const std::vector<std::pair<Activation, std::string>> names = [] {
    std::vector<std::pair<Activation, std::string>> n;
    for (Activation a : {Activation::kIdentity, Activation::kTanh, Activation::kRelu, Activation::kSilu})
      n.emplace_back(a, activation_name(a));
    return n;
  }();
  return names;
}

namespace {
bool valid_activation(Activation a) { return static_cast<std::uint8_t>(a) <= 3; }
}  // namespace

void MlpSpec::validate() const {
  if (sizes.size() < 2)
    throw ConfigError("MlpSpec.sizes: expected at least 2 widths (input and output), got " +
                      std::to_string(sizes.size()));
  for (std::size_t i = 0; i < sizes.size(); ++i)
    if (sizes[i] < 1)
      throw ConfigError("MlpSpec.sizes[" + std::to_string(i) + "]: expected a width >= 1, got " +
                        std::to_string(sizes[i]));
  if (!valid_activation(hidden))
    throw ConfigError("MlpSpec.hidden: invalid activation value " +
                      std::to_string(static_cast<int>(hidden)));
  if (!valid_activation(output))
    throw ConfigError("MlpSpec.output: invalid activation value " +
                      std::to_string(static_cast<int>(output)));
  double n = 0;
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i)
    n += (static_cast<double>(sizes[i]) + 1.0) * sizes[i + 1];
  if (n > static_cast<double>(std::numeric_limits<std::int32_t>::max()))
    throw ConfigError("MlpSpec.sizes: " + std::to_string(n) +
                      " parameters exceed the limit of 2^31-1");
}

Index MlpSpec::num_params() const {
  Index n = 0;
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i)
    n += (static_cast<Index>(sizes[i]) + 1) * sizes[i + 1];
  return n;
}

Index MlpSpec::weight_offset(int layer) const {
  Index n = 0;
  for (int i = 0; i < layer; ++i) n += (static_cast<Index>(sizes[i]) + 1) * sizes[i + 1];
  return n;
}

Index MlpSpec::bias_offset(int layer) const {
  return weight_offset(layer) + static_cast<Index>(sizes[layer]) * sizes[layer + 1];
}

std::string MlpSpec::to_string() const {
  std::string s;
  for (std::size_t i = 0; i < sizes.size(); ++i) s += (i ? "-" : "") + std::to_string(sizes[i]);
  return s + " " + activation_name(hidden) + "/" + activation_name(output);
}

// ---------------------------------------------------------------------------------------------
// Workspace

template <typename Scalar>
void MlpWorkspace<Scalar>::resize(const MlpSpec& spec, Index max_batch) {
  spec.validate();
  if (max_batch < 1)
    throw std::invalid_argument("MlpWorkspace::resize: max_batch must be >= 1, got " +
                                std::to_string(max_batch));
  sizes_ = spec.sizes;
  max_batch_ = max_batch;
  batch_ = 0;
  have_forward_ = false;
  const int L = spec.num_layers();
  acts_.resize(L);
  z_off_.resize(L);
  a_off_.resize(L);
  // Each region is rounded up to 16 scalars so that every buffer starts 64-byte aligned.
  auto round = [](Index n) { return (n + 15) / 16 * 16; };
  Index off = 0;
  input_off_ = off;
  off += round(static_cast<Index>(sizes_[0]) * max_batch);
  int max_width = sizes_[0];
  for (int l = 0; l < L; ++l) {
    const Index width = sizes_[l + 1];
    max_width = std::max(max_width, sizes_[l + 1]);
    acts_[l] = spec.activation(l);
    z_off_[l] = off;
    off += round(width * max_batch);
    if (acts_[l] == Activation::kIdentity) {
      a_off_[l] = z_off_[l];  // a == z: no copy, no storage
    } else {
      a_off_[l] = off;
      off += round(width * max_batch);
    }
  }
  for (auto& d : delta_off_) {
    d = off;
    off += round(static_cast<Index>(max_width) * max_batch);
  }
  scratch_off_ = off;
  off += round(static_cast<Index>(nn_detail::gemm_scratch_size<Scalar>()));
  buf_.setZero(off);
}

template <typename Scalar>
bool MlpWorkspace<Scalar>::fits(const MlpSpec& spec) const {
  if (spec.sizes != sizes_) return false;
  for (int l = 0; l < spec.num_layers(); ++l)
    if (acts_[l] != spec.activation(l)) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Mlp

template <typename Scalar>
Mlp<Scalar>::Mlp(MlpSpec spec) : spec_(std::move(spec)) {
  spec_.validate();
  params_.setZero(spec_.num_params());
}

template <typename Scalar>
Mlp<Scalar>::Mlp(MlpSpec spec, Rng& rng) : Mlp(std::move(spec)) {
  init_default(rng);
}

template <typename Scalar>
void Mlp<Scalar>::set_params(const Eigen::Ref<const Vector>& p) {
  if (p.size() != params_.size())
    throw ConfigError("Mlp::set_params: expected " + std::to_string(params_.size()) +
                      " parameters for " + spec_.to_string() + ", got " +
                      std::to_string(p.size()));
  params_ = p;
}

template <typename Scalar>
typename Mlp<Scalar>::MatrixMap Mlp<Scalar>::weight(int l) {
  return MatrixMap(params_.data() + spec_.weight_offset(l), spec_.sizes[l + 1], spec_.sizes[l]);
}
template <typename Scalar>
typename Mlp<Scalar>::ConstMatrixMap Mlp<Scalar>::weight(int l) const {
  return ConstMatrixMap(params_.data() + spec_.weight_offset(l), spec_.sizes[l + 1],
                        spec_.sizes[l]);
}
template <typename Scalar>
typename Mlp<Scalar>::VectorMap Mlp<Scalar>::bias(int l) {
  return VectorMap(params_.data() + spec_.bias_offset(l), spec_.sizes[l + 1]);
}
template <typename Scalar>
typename Mlp<Scalar>::ConstVectorMap Mlp<Scalar>::bias(int l) const {
  return ConstVectorMap(params_.data() + spec_.bias_offset(l), spec_.sizes[l + 1]);
}

template <typename Scalar>
void Mlp<Scalar>::init_default(Rng& rng) {
  for (int l = 0; l < spec_.num_layers(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(spec_.sizes[l]));
    auto W = weight(l);
    for (Index j = 0; j < W.cols(); ++j)
      for (Index i = 0; i < W.rows(); ++i) W(i, j) = static_cast<Scalar>(rng.uniform(-bound, bound));
    auto b = bias(l);
    for (Index i = 0; i < b.size(); ++i) b[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
  }
}

template <typename Scalar>
void Mlp<Scalar>::init_orthogonal(Rng& rng, const std::vector<double>& gains) {
  if (static_cast<int>(gains.size()) != spec_.num_layers())
    throw ConfigError("Mlp::init_orthogonal: expected " + std::to_string(spec_.num_layers()) +
                      " gains (one per layer), got " + std::to_string(gains.size()));
  for (int l = 0; l < spec_.num_layers(); ++l) {
    const Index rows = spec_.sizes[l + 1], cols = spec_.sizes[l];
    // As torch.nn.init.orthogonal_: QR of a Gaussian (tall) matrix, Q's columns sign-fixed by
    // diag(R) so the result is Haar-distributed; transpose for wide W.
    const Index tall = std::max(rows, cols), narrow = std::min(rows, cols);
    Eigen::MatrixXd G(tall, narrow);
    for (Index j = 0; j < narrow; ++j)
      for (Index i = 0; i < tall; ++i) G(i, j) = rng.normal();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(G);
    Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, narrow);
    const Eigen::MatrixXd R = qr.matrixQR().topRows(narrow).template triangularView<Eigen::Upper>();
    for (Index j = 0; j < narrow; ++j)
      if (R(j, j) < 0) Q.col(j) = -Q.col(j);
    if (rows < cols) Q.transposeInPlace();
    weight(l) = (gains[l] * Q).template cast<Scalar>();
    bias(l).setZero();
  }
}

template <typename Scalar>
void Mlp<Scalar>::init(MlpInit scheme, Rng& rng, const std::vector<double>& gains) {
  if (scheme == MlpInit::kOrthogonal)
    init_orthogonal(rng, gains);
  else
    init_default(rng);
}

namespace {

// z += b (per row) then a := act(z), over out × n contiguous values.
void bias_activation(Activation act, Index out, Index n, const float* b, float* z, float* a) {
  nn_detail::active_kernels().bias_forward_f(static_cast<int>(act), out, n, b, z, a);
}
void bias_activation(Activation act, Index out, Index n, const double* b, double* z, double* a) {
  nn_detail::active_kernels().bias_forward_d(static_cast<int>(act), out, n, b, z, a);
}

// delta := g ⊙ act'(z) given z and a = act(z); g and delta may alias.
void activation_backward(Activation act, const float* z, const float* a, const float* g, float* delta,
                         Index n) {
  nn_detail::active_kernels().act_backward_f(static_cast<int>(act), z, a, g, delta, n);
}
void activation_backward(Activation act, const double* z, const double* a, const double* g,
                         double* delta, Index n) {
  nn_detail::active_kernels().act_backward_d(static_cast<int>(act), z, a, g, delta, n);
}

// gb[i] += Σ_j d[i + j·rows] in increasing j (the bias gradient).
void add_row_sums(Index rows, Index n, const float* d, float* gb) {
  nn_detail::active_kernels().row_sums_f(rows, n, d, gb);
}
void add_row_sums(Index rows, Index n, const double* d, double* gb) {
  nn_detail::active_kernels().row_sums_d(rows, n, d, gb);
}

}  // namespace

template <typename Scalar>
typename Mlp<Scalar>::ConstMatrixMap Mlp<Scalar>::forward(const ConstMatrixRef& X,
                                                          MlpWorkspace<Scalar>& ws) const {
  const Index n = X.cols();
  if (X.rows() != spec_.input_dim() || n < 1)
    throw std::invalid_argument("Mlp::forward: expected input " +
                                std::to_string(spec_.input_dim()) + " x n (n >= 1) for " +
                                spec_.to_string() + ", got " + std::to_string(X.rows()) + " x " +
                                std::to_string(n));
  if (!ws.fits(spec_) || n > ws.max_batch()) ws.resize(spec_, std::max(n, ws.max_batch()));
  Scalar* buf = ws.buf_.data();
  Scalar* scratch = buf + ws.scratch_off_;
  Scalar* in = buf + ws.input_off_;
  MatrixMap(in, X.rows(), n) = X;  // kept for dW_0 = δ_0 Xᵀ
  const Scalar* prev = in;
  for (int l = 0; l < spec_.num_layers(); ++l) {
    const Index fan_in = spec_.sizes[l], out = spec_.sizes[l + 1];
    Scalar* z = buf + ws.z_off_[l];
    Scalar* a = buf + ws.a_off_[l];
    const Scalar* W = params_.data() + spec_.weight_offset(l);
    nn_detail::gemm<Scalar>(out, n, fan_in, W, out, false, prev, fan_in, false, z, out, false,
                            scratch);
    bias_activation(spec_.activation(l), out, n, params_.data() + spec_.bias_offset(l), z, a);
    prev = a;
  }
  ws.batch_ = n;
  ws.have_forward_ = true;
  return ConstMatrixMap(prev, spec_.output_dim(), n);
}

template <typename Scalar>
void Mlp<Scalar>::backward_impl(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY, Scalar* grad,
                                Scalar* dX, Index ldx) const {
  const Index n = ws.batch_;
  if (!ws.have_forward_ || !ws.fits(spec_))
    throw std::invalid_argument("Mlp::backward: workspace holds no forward() of " +
                                spec_.to_string());
  if (dY.rows() != spec_.output_dim() || dY.cols() != n)
    throw std::invalid_argument("Mlp::backward: expected dY " + std::to_string(spec_.output_dim()) +
                                " x " + std::to_string(n) + ", got " + std::to_string(dY.rows()) +
                                " x " + std::to_string(dY.cols()));
  Scalar* buf = ws.buf_.data();
  Scalar* scratch = buf + ws.scratch_off_;
  Scalar* delta = buf + ws.delta_off_[0];
  Scalar* other = buf + ws.delta_off_[1];
  const int L = spec_.num_layers();
  MatrixMap(delta, spec_.output_dim(), n) = dY;
  activation_backward(spec_.activation(L - 1), buf + ws.z_off_[L - 1], buf + ws.a_off_[L - 1],
                      delta, delta, spec_.output_dim() * n);
  for (int l = L - 1; l >= 0; --l) {
    const Index fan_in = spec_.sizes[l], out = spec_.sizes[l + 1];
    const Scalar* prev = l == 0 ? buf + ws.input_off_ : buf + ws.a_off_[l - 1];
    const Scalar* W = params_.data() + spec_.weight_offset(l);
    if (grad) {
      // dW_l += δ_l A_{l-1}ᵀ ; db_l += Σ_columns δ_l
      nn_detail::gemm<Scalar>(out, fan_in, n, delta, out, false, prev, fan_in, true,
                              grad + spec_.weight_offset(l), out, true, scratch);
      add_row_sums(out, n, delta, grad + spec_.bias_offset(l));
    }
    if (l > 0) {
      // dA_{l-1} = W_lᵀ δ_l, then δ_{l-1} = dA_{l-1} ⊙ act'(Z_{l-1})
      nn_detail::gemm<Scalar>(fan_in, n, out, W, out, true, delta, out, false, other, fan_in,
                              false, scratch);
      activation_backward(spec_.activation(l - 1), buf + ws.z_off_[l - 1], buf + ws.a_off_[l - 1],
                          other, other, fan_in * n);
      std::swap(delta, other);
    } else if (dX) {
      nn_detail::gemm<Scalar>(fan_in, n, out, W, out, true, delta, out, false, dX, ldx, false,
                              scratch);
    }
  }
}

template <typename Scalar>
void Mlp<Scalar>::backward(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY,
                           Eigen::Ref<Vector> grad) const {
  if (grad.size() != num_params())
    throw std::invalid_argument("Mlp::backward: expected grad of size " +
                                std::to_string(num_params()) + ", got " +
                                std::to_string(grad.size()));
  backward_impl(ws, dY, grad.data(), nullptr, 0);
}

template <typename Scalar>
void Mlp<Scalar>::backward(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY,
                           Eigen::Ref<Vector> grad, MatrixRef dX) const {
  if (grad.size() != num_params())
    throw std::invalid_argument("Mlp::backward: expected grad of size " +
                                std::to_string(num_params()) + ", got " +
                                std::to_string(grad.size()));
  if (dX.rows() != spec_.input_dim() || dX.cols() != ws.batch())
    throw std::invalid_argument("Mlp::backward: expected dX " + std::to_string(spec_.input_dim()) +
                                " x " + std::to_string(ws.batch()) + ", got " +
                                std::to_string(dX.rows()) + " x " + std::to_string(dX.cols()));
  backward_impl(ws, dY, grad.data(), dX.data(), dX.outerStride());
}

template <typename Scalar>
void Mlp<Scalar>::backward_input(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY,
                                 MatrixRef dX) const {
  if (dX.rows() != spec_.input_dim() || dX.cols() != ws.batch())
    throw std::invalid_argument("Mlp::backward_input: expected dX " +
                                std::to_string(spec_.input_dim()) + " x " +
                                std::to_string(ws.batch()) + ", got " + std::to_string(dX.rows()) +
                                " x " + std::to_string(dX.cols()));
  backward_impl(ws, dY, nullptr, dX.data(), dX.outerStride());
}

template <typename Scalar>
typename Mlp<Scalar>::Matrix Mlp<Scalar>::predict(const ConstMatrixRef& X) const {
  MlpWorkspace<Scalar> ws(spec_, std::max<Index>(1, X.cols()));
  return forward(X, ws);
}

template class MlpWorkspace<float>;
template class MlpWorkspace<double>;
template class Mlp<float>;
template class Mlp<double>;

}  // namespace selfmodel
