// The multi-step (rollout) loss with backpropagation through time, and the held-out open-loop
// error that selects members (src/model/rollout_loss.hpp).
#include <algorithm>
#include <cmath>

#include "model/rollout_loss.hpp"

namespace selfmodel::rollout {

using Eigen::Index;

template <typename T>
Normalisers<T> Normalisers<T>::from(const RunningMeanStd& input, const RunningMeanStd& target, int state_dim) {
  Normalisers n;
  const Eigen::VectorXd in_std = input.stddev(), dy_std = target.stddev();
  n.state_mean = input.mean().head(state_dim).cast<T>();
  n.state_inv_std = in_std.head(state_dim).cwiseInverse().cast<T>();
  n.delta_mean = target.mean().cast<T>();
  n.delta_std = dy_std.cast<T>();
  n.delta_inv_std = dy_std.cwiseInverse().cast<T>();
  return n;
}

template <typename T>
RolloutData<T> make_rollout_data(const Dataset& d, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& inputs) {
  RolloutData<T> r;
  r.states = d.states.cast<T>();
  r.next_states = d.next_states.cast<T>();
  r.inputs = inputs;
  r.remaining.resize(static_cast<std::size_t>(d.num_transitions()));
  for (int e = 0; e < d.num_episodes(); ++e) {
    const std::int64_t end = d.episode_begin[static_cast<std::size_t>(e) + 1];
    for (std::int64_t i = d.episode_begin[static_cast<std::size_t>(e)]; i < end; ++i)
      r.remaining[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(end - i);
  }
  return r;
}

template <typename T>
RolloutWorkspace<T>::RolloutWorkspace(const MlpSpec& spec, int state_dim_, int horizon_, Index max_batch_)
    : horizon(horizon_), state_dim(state_dim_), max_batch(max_batch_) {
  for (int h = 0; h < horizon; ++h) ws.emplace_back(spec, max_batch);
  s_hat.assign(static_cast<std::size_t>(horizon) + 1, Matrix(state_dim, max_batch));
  err.assign(static_cast<std::size_t>(horizon), Matrix(state_dim, max_batch));
  x.resize(spec.input_dim(), max_batch);
  dx.resize(spec.input_dim(), max_batch);
  g.resize(state_dim, max_batch);
  dy.resize(state_dim, max_batch);
}

namespace {

// Unrolls `horizon` steps of the windows starting at starts[0..batch): fills ws.s_hat and ws.err
// (errors zeroed where masked; a masked window's state is reset to the real one so that every
// value stays finite) and returns Σ_h w_h ‖err_h‖² with w_h = decay^h (h from 0) and the number
// of unmasked (window, step) pairs in `valid`.
template <typename T>
double unroll(const Mlp<T>& net, const RolloutData<T>& data, const Normalisers<T>& norm, const std::int64_t* starts,
              Index batch, int horizon, double decay, double input_noise, Rng* rng, RolloutWorkspace<T>& ws,
              double* valid) {
  const int s = ws.state_dim;
  double weighted = 0.0, w = 1.0, count = 0.0;
  for (Index b = 0; b < batch; ++b) ws.s_hat[0].col(b) = data.states.col(starts[b]);
  for (int h = 0; h < horizon; ++h) {
    auto X = ws.x.leftCols(batch);
    for (Index b = 0; b < batch; ++b) {
      const std::int64_t t = starts[b];
      const std::int64_t i = t + std::min<std::int64_t>(h, data.remaining[static_cast<std::size_t>(t)] - 1);
      if (h == 0) {
        X.col(b) = data.inputs.col(t);
      } else {
        X.col(b).head(s) = (ws.s_hat[static_cast<std::size_t>(h)].col(b) - norm.state_mean).cwiseProduct(norm.state_inv_std);
        X.col(b).tail(X.rows() - s) = data.inputs.col(i).tail(X.rows() - s);
      }
    }
    if (input_noise > 0)
      for (Index j = 0; j < batch; ++j)
        for (Index r = 0; r < X.rows(); ++r) X(r, j) += static_cast<T>(input_noise * rng->normal());
    const auto Y = net.forward(X, ws.ws[static_cast<std::size_t>(h)]);
    auto next = ws.s_hat[static_cast<std::size_t>(h) + 1].leftCols(batch);
    auto e = ws.err[static_cast<std::size_t>(h)].leftCols(batch);
    for (Index b = 0; b < batch; ++b) {
      const std::int64_t t = starts[b];
      const bool live = h < data.remaining[static_cast<std::size_t>(t)];
      const std::int64_t i = t + (live ? h : data.remaining[static_cast<std::size_t>(t)] - 1);
      if (live) {
        next.col(b) = ws.s_hat[static_cast<std::size_t>(h)].col(b) + norm.delta_mean + norm.delta_std.cwiseProduct(Y.col(b));
        e.col(b) = (next.col(b) - data.next_states.col(i)).cwiseProduct(norm.delta_inv_std);
        count += 1.0;
      } else {
        next.col(b) = data.next_states.col(i);
        e.col(b).setZero();
      }
    }
    weighted += w * static_cast<double>(e.squaredNorm());
    w *= decay;
  }
  if (valid) *valid = count;
  return weighted;
}

}  // namespace

template <typename T>
double rollout_loss(const Mlp<T>& net, const RolloutData<T>& data, const Normalisers<T>& norm,
                    const std::int64_t* starts, Index batch, int horizon, double decay, double input_noise, Rng* rng,
                    RolloutWorkspace<T>& ws, Eigen::Ref<Eigen::Matrix<T, Eigen::Dynamic, 1>> grad) {
  const int s = ws.state_dim;
  double wsum = 0.0;
  for (int h = 0; h < horizon; ++h) wsum += std::pow(decay, h);
  const double scale = 1.0 / (static_cast<double>(s) * static_cast<double>(batch) * wsum);
  const double loss = unroll(net, data, norm, starts, batch, horizon, decay, input_noise, rng, ws, nullptr) * scale;
  // Backward through time: g = dL/dŝ_{h+1} on entry to step h (its own error term added first).
  auto G = ws.g.leftCols(batch);
  G.setZero();
  for (int h = horizon - 1; h >= 0; --h) {
    const double w = std::pow(decay, h);
    G += (static_cast<T>(2.0 * w * scale) * ws.err[static_cast<std::size_t>(h)].leftCols(batch)).cwiseProduct(
        norm.delta_inv_std.replicate(1, batch));
    auto dY = ws.dy.leftCols(batch);
    dY = G.cwiseProduct(norm.delta_std.replicate(1, batch));
    auto& step_ws = ws.ws[static_cast<std::size_t>(h)];
    if (h == 0) {
      net.backward(step_ws, dY, grad);  // ŝ_0 is the real state: no gradient beyond
    } else {
      auto dX = ws.dx.leftCols(batch);
      net.backward(step_ws, dY, grad, dX);
      G += dX.topRows(s).cwiseProduct(norm.state_inv_std.replicate(1, batch));  // ŝ_h's carry stays in G
    }
  }
  return loss;
}

template <typename T>
double open_loop_error(const Mlp<T>& net, const RolloutData<T>& data, const Normalisers<T>& norm, int horizon,
                       int stride, RolloutWorkspace<T>& ws) {
  const Index n = data.size();
  std::vector<std::int64_t> starts(static_cast<std::size_t>(ws.max_batch));
  double sum = 0.0, count = 0.0;
  for (Index at = 0; at < n;) {
    Index b = 0;
    for (; b < ws.max_batch && at < n; ++b, at += stride) starts[static_cast<std::size_t>(b)] = at;
    double valid = 0.0;
    sum += unroll(net, data, norm, starts.data(), b, horizon, 1.0, 0.0, nullptr, ws, &valid);
    count += valid;
  }
  return count > 0 ? sum / (count * ws.state_dim) : 0.0;
}

#define SELFMODEL_ROLLOUT_INSTANTIATE(T)                                                                        \
  template struct Normalisers<T>;                                                                               \
  template RolloutData<T> make_rollout_data<T>(const Dataset&, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&); \
  template struct RolloutWorkspace<T>;                                                                          \
  template double rollout_loss<T>(const Mlp<T>&, const RolloutData<T>&, const Normalisers<T>&, const std::int64_t*, \
                                  Index, int, double, double, Rng*, RolloutWorkspace<T>&,                       \
                                  Eigen::Ref<Eigen::Matrix<T, Eigen::Dynamic, 1>>);                               \
  template double open_loop_error<T>(const Mlp<T>&, const RolloutData<T>&, const Normalisers<T>&, int, int,      \
                                     RolloutWorkspace<T>&);
SELFMODEL_ROLLOUT_INSTANTIATE(float)
SELFMODEL_ROLLOUT_INSTANTIATE(double)
#undef SELFMODEL_ROLLOUT_INSTANTIATE

}  // namespace selfmodel::rollout
