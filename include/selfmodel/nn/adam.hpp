#pragma once
/// @file
/// Adam/AdamW on flat parameter vectors, and global gradient-norm clipping.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace selfmodel {

/// Adam hyper-parameters (defaults as torch.optim.Adam).
struct AdamOptions {
  double lr = 1e-3;            ///< step size, ≥ 0
  double beta1 = 0.9;          ///< first-moment decay, in [0, 1)
  double beta2 = 0.999;        ///< second-moment decay, in [0, 1)
  double eps = 1e-8;           ///< added to √v̂, > 0
  double weight_decay = 0.0;   ///< decoupled (AdamW): p ← p − lr·wd·p before the Adam step; ≥ 0
  /// Throws ConfigError naming the first out-of-range field.
  void validate() const;
};

/// Adam with bias correction and optional decoupled weight decay, exactly as torch.optim.AdamW
/// (or Adam when weight_decay = 0): with t the step count after increment,
///   p ← p − lr·wd·p;  m ← β1 m + (1−β1) g;  v ← β2 v + (1−β2) g²;
///   p ← p − (lr / (1−β1ᵗ)) · m / (√v / √(1−β2ᵗ) + eps).
/// State (m, v) is kept in Scalar precision; the bias corrections in double.
template <typename Scalar>
class Adam {
 public:
  /// A parameter-sized vector of Scalar.
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// An optimiser for `num_params` parameters (options validated, ConfigError if bad).
  explicit Adam(Eigen::Index num_params = 0, AdamOptions options = {});

  /// One update of `params` (size num_params()) given `grads` (same size). No allocation.
  /// std::invalid_argument on a size mismatch.
  void step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grads);

  /// Sets the learning rate (for annealing); ConfigError if negative.
  void set_lr(double lr);
  /// The current learning rate.
  double lr() const { return options_.lr; }
  /// The options in use (lr reflects set_lr).
  const AdamOptions& options() const { return options_; }
  /// Number of step() calls since construction or reset().
  std::int64_t steps() const { return t_; }
  /// Zeroes m, v and the step count.
  void reset();
  /// Size of the parameter vector this optimiser updates.
  Eigen::Index num_params() const { return m_.size(); }
  /// First and second moment estimates (for checkpoints).
  const Vector& m() const { return m_; }
  /// Second-moment estimate (same size as the parameters).
  const Vector& v() const { return v_; }
  /// Restores a checkpointed state; std::invalid_argument on size mismatch or t < 0.
  void set_state(const Eigen::Ref<const Vector>& m, const Eigen::Ref<const Vector>& v,
                 std::int64_t t);

 private:
  AdamOptions options_;
  Vector m_, v_;
  std::int64_t t_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

namespace nn_detail {
inline double sum_squares() { return 0.0; }
template <typename First, typename... Rest>
double sum_squares(const First& g, const Rest&... rest) {
  return g.template cast<double>().squaredNorm() + sum_squares(rest...);
}
// Σ g_i² in double with eight independent accumulators: a bound for the clip decision, not
// clip_grad_norm's value (that one adds in index order, one long dependency chain).
template <typename G>
double sum_squares_unordered(const G& g) {
  double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const Eigen::Index n = g.size(), n8 = n - n % 8;
  for (Eigen::Index i = 0; i < n8; i += 8)
    for (int k = 0; k < 8; ++k) {
      const double x = static_cast<double>(g.coeff(i + k));
      acc[k] += x * x;
    }
  for (Eigen::Index i = n8; i < n; ++i) {
    const double x = static_cast<double>(g.coeff(i));
    acc[0] += x * x;
  }
  return ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
}
inline double sum_squares_unordered() { return 0.0; }
template <typename First, typename... Rest>
double sum_squares_unordered(const First& g, const Rest&... rest) {
  return sum_squares_unordered(g) + sum_squares_unordered(rest...);
}
inline Eigen::Index total_size() { return 0; }
template <typename First, typename... Rest>
Eigen::Index total_size(const First& g, const Rest&... rest) {
  return g.size() + total_size(rest...);
}
inline void scale_all(double) {}
template <typename First, typename... Rest>
void scale_all(double s, First&& g, Rest&&... rest) {
  using S = typename std::decay_t<First>::Scalar;
  g *= static_cast<S>(s);
  scale_all(s, std::forward<Rest>(rest)...);
}
}  // namespace nn_detail

/// Global L2 norm √(Σ_k ‖g_k‖²) over one or several gradient vectors (any Eigen vectors,
/// float or double, e.g. a policy's and a value function's flat gradients).
template <typename... Grads>
double global_grad_norm(const Grads&... grads) {
  return std::sqrt(nn_detail::sum_squares(grads...));
}

/// Clips one or several gradient vectors jointly, as torch.nn.utils.clip_grad_norm_: if the
/// global norm exceeds max_norm, every vector is scaled by max_norm / (norm + 1e-6). Returns
/// the norm before clipping. A non-finite norm is returned and the gradients are left as they
/// are, so the caller can record the event. max_norm comes first because C++ parameter packs
/// must be last: clip_grad_norm(0.5, g_policy, g_value).
template <typename... Grads>
double clip_grad_norm(double max_norm, Grads&&... grads) {
  const double norm = std::sqrt(nn_detail::sum_squares(grads...));
  if (std::isfinite(norm) && norm > max_norm)
    nn_detail::scale_all(max_norm / (norm + 1e-6), std::forward<Grads>(grads)...);
  return norm;
}

/// The same gradients as clip_grad_norm(max_norm, grads...), bit for bit, without its norm:
/// a sum of squares in any order is within n·2⁻⁵³ (relative) of the index-ordered one, so when
/// an unordered sum (eight accumulators, several times faster) is below max_norm² by far more
/// than that, clip_grad_norm would not scale and nothing is done; otherwise clip_grad_norm
/// runs. For callers that do not use the norm (the self-model fit: one call a minibatch).
/// Returns whether the gradients were scaled.
template <typename... Grads>
bool clip_grad_norm_if_over(double max_norm, Grads&&... grads) {
  // 1e-6 ≫ n·2⁻⁵³ for n < 1e8 values (2⁻⁵³ ≈ 1.1e-16); larger vectors take the exact path.
  const double sum = nn_detail::sum_squares_unordered(grads...);
  if (nn_detail::total_size(grads...) < 100000000 && std::isfinite(sum) &&
      sum <= max_norm * max_norm * (1.0 - 1e-6))
    return false;
  const double norm = clip_grad_norm(max_norm, std::forward<Grads>(grads)...);
  return std::isfinite(norm) && norm > max_norm;
}

}  // namespace selfmodel
