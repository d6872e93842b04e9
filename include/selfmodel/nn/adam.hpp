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

}  // namespace selfmodel
