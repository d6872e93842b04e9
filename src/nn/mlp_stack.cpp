#include "selfmodel/nn/mlp_stack.hpp"

#include <algorithm>
#include <string>

#include "nn/gemm.hpp"
#include "nn/kernels.hpp"
#include "selfmodel/core/error.hpp"

namespace selfmodel {

using Eigen::Index;

namespace {
// z += b (per row) then a := act(z), over rows × n contiguous values.
void bias_activate(Activation act, Index rows, Index n, const float* b, float* z, float* a) {
  nn_detail::active_kernels().bias_forward_f(static_cast<int>(act), rows, n, b, z, a);
}
void bias_activate(Activation act, Index rows, Index n, const double* b, double* z, double* a) {
  nn_detail::active_kernels().bias_forward_d(static_cast<int>(act), rows, n, b, z, a);
}
}  // namespace

template <typename Scalar>
MlpStack<Scalar>::MlpStack(const std::vector<Mlp<Scalar>>& members) {
  if (members.empty()) throw ConfigError("MlpStack: expected at least one network, got none");
  spec_ = members.front().spec();
  for (std::size_t k = 1; k < members.size(); ++k)
    if (members[k].spec() != spec_)
      throw ConfigError("MlpStack: network " + std::to_string(k) + " is " + members[k].spec().to_string() +
                        ", expected " + spec_.to_string() + " as network 0");
  k_ = static_cast<int>(members.size());
  members_ = members;
  const Index h = spec_.sizes[1], in = spec_.sizes[0];
  w0_.resize(k_ * h, in);
  for (int k = 0; k < k_; ++k) w0_.middleRows(k * h, h) = members[static_cast<std::size_t>(k)].weight(0);
  // Layer l's rows are member-major (member k in rows k·out … (k+1)·out − 1), so the stacked
  // biases let one pass add them and apply the activation.
  b_.resize(static_cast<std::size_t>(spec_.num_layers()));
  for (int l = 0; l < spec_.num_layers(); ++l) {
    const Index out = spec_.sizes[static_cast<std::size_t>(l) + 1];
    auto& b = b_[static_cast<std::size_t>(l)];
    b.resize(k_ * out);
    for (int k = 0; k < k_; ++k) b.segment(k * out, out) = members[static_cast<std::size_t>(k)].bias(l);
  }
}

template <typename Scalar>
void MlpStack<Scalar>::prepare(MlpStackWorkspace<Scalar>& ws, Index n) const {
  // Compared in place: the steady state (same stack, batch that fits) must not allocate.
  const bool same = ws.layout_.size() == spec_.sizes.size() + 1 && ws.layout_[0] == k_ &&
                    std::equal(spec_.sizes.begin(), spec_.sizes.end(), ws.layout_.begin() + 1);
  if (same && n <= ws.max_batch_) return;
  std::vector<int> layout{k_};
  layout.insert(layout.end(), spec_.sizes.begin(), spec_.sizes.end());
  const Index batch = std::max(n, same ? ws.max_batch_ : Index{0});
  auto round = [](Index v) { return (v + 15) / 16 * 16; };  // 64-byte aligned regions
  const int L = spec_.num_layers();
  ws.z_off_.assign(static_cast<std::size_t>(L), 0);
  ws.a_off_.assign(static_cast<std::size_t>(L), 0);
  Index off = 0;
  for (int l = 0; l < L; ++l) {
    const Index rows = static_cast<Index>(k_) * spec_.sizes[l + 1];
    ws.z_off_[static_cast<std::size_t>(l)] = off;
    off += round(rows * batch);
    if (spec_.activation(l) == Activation::kIdentity) {
      ws.a_off_[static_cast<std::size_t>(l)] = ws.z_off_[static_cast<std::size_t>(l)];
    } else {
      ws.a_off_[static_cast<std::size_t>(l)] = off;
      off += round(rows * batch);
    }
  }
  ws.scratch_off_ = off;
  off += round(static_cast<Index>(nn_detail::gemm_scratch_size<Scalar>()));
  ws.buf_.setZero(off);
  ws.layout_ = std::move(layout);
  ws.max_batch_ = batch;
}

template <typename Scalar>
typename MlpStack<Scalar>::ConstMatrixMap MlpStack<Scalar>::forward(const ConstMatrixRef& X,
                                                                    MlpStackWorkspace<Scalar>& ws) const {
  const Index n = X.cols();
  if (k_ == 0) throw ConfigError("MlpStack::forward: the stack is empty");
  if (X.rows() != spec_.input_dim() || n < 1)
    throw ConfigError("MlpStack::forward: expected input " + std::to_string(spec_.input_dim()) + " x n (n >= 1) for " +
                      spec_.to_string() + ", got " + std::to_string(X.rows()) + " x " + std::to_string(n));
  prepare(ws, n);
  Scalar* buf = ws.buf_.data();
  Scalar* scratch = buf + ws.scratch_off_;
  const int L = spec_.num_layers();
  // Layer 0: every member reads the same X, so one (K·h1) × in product.
  {
    const Index rows = w0_.rows();
    Scalar* z = buf + ws.z_off_[0];
    nn_detail::gemm<Scalar>(rows, n, X.rows(), w0_.data(), rows, false, X.data(), X.outerStride(), false, z, rows,
                            false, scratch);
    bias_activate(spec_.activation(0), rows, n, b_[0].data(), z, buf + ws.a_off_[0]);
  }
  // Later layers: member k's rows of the previous layer (leading dimension K·width) times its
  // own weights, into its rows of this layer.
  for (int l = 1; l < L; ++l) {
    const Index in = spec_.sizes[l], out = spec_.sizes[l + 1];
    const Index ld_in = k_ * in, ld_out = k_ * out;
    const Scalar* prev = buf + ws.a_off_[static_cast<std::size_t>(l) - 1];
    Scalar* z = buf + ws.z_off_[static_cast<std::size_t>(l)];
    for (int k = 0; k < k_; ++k) {
      const Mlp<Scalar>& m = members_[static_cast<std::size_t>(k)];
      nn_detail::gemm<Scalar>(out, n, in, m.weight(l).data(), out, false, prev + k * in, ld_in, false, z + k * out,
                              ld_out, false, scratch);
    }
    bias_activate(spec_.activation(l), ld_out, n, b_[static_cast<std::size_t>(l)].data(), z,
                  buf + ws.a_off_[static_cast<std::size_t>(l)]);
  }
  return ConstMatrixMap(buf + ws.a_off_[static_cast<std::size_t>(L) - 1], static_cast<Index>(k_) * spec_.output_dim(), n);
}

template class MlpStackWorkspace<float>;
template class MlpStackWorkspace<double>;
template class MlpStack<float>;
template class MlpStack<double>;

}  // namespace selfmodel
