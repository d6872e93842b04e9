#include "selfmodel/nn/adam.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

void AdamOptions::validate() const {
  auto bad = [](const char* field, double v, const char* range) {
    throw ConfigError(std::string("AdamOptions.") + field + ": expected " + range + ", got " +
                      std::to_string(v));
  };
  if (!(lr >= 0.0) || !std::isfinite(lr)) bad("lr", lr, "a finite value >= 0");
  if (!(beta1 >= 0.0 && beta1 < 1.0)) bad("beta1", beta1, "a value in [0, 1)");
  if (!(beta2 >= 0.0 && beta2 < 1.0)) bad("beta2", beta2, "a value in [0, 1)");
  if (!(eps > 0.0) || !std::isfinite(eps)) bad("eps", eps, "a finite value > 0");
  if (!(weight_decay >= 0.0) || !std::isfinite(weight_decay))
    bad("weight_decay", weight_decay, "a finite value >= 0");
}

template <typename Scalar>
Adam<Scalar>::Adam(Eigen::Index num_params, AdamOptions options) : options_(options) {
  options_.validate();
  if (num_params < 0) throw std::invalid_argument("Adam: negative parameter count");
  m_.setZero(num_params);
  v_.setZero(num_params);
}

template <typename Scalar>
void Adam<Scalar>::step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grads) {
  if (params.size() != m_.size() || grads.size() != m_.size())
    throw std::invalid_argument("Adam::step: expected " + std::to_string(m_.size()) +
                                " parameters and gradients, got " +
                                std::to_string(params.size()) + " and " +
                                std::to_string(grads.size()));
  ++t_;
  const double bc1 = 1.0 - std::pow(options_.beta1, static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(options_.beta2, static_cast<double>(t_));
  const Scalar b1 = static_cast<Scalar>(options_.beta1), b2 = static_cast<Scalar>(options_.beta2);
  // 1 − β rounded once from double: in float, 1 − 0.999f is 0.0010000467, which would bias
  // √v̂ against the double bias correction.
  const Scalar omb1 = static_cast<Scalar>(1.0 - options_.beta1);
  const Scalar omb2 = static_cast<Scalar>(1.0 - options_.beta2);
  const Scalar step_size = static_cast<Scalar>(options_.lr / bc1);
  const Scalar inv_sqrt_bc2 = static_cast<Scalar>(1.0 / std::sqrt(bc2));
  const Scalar eps = static_cast<Scalar>(options_.eps);
  const Scalar decay = static_cast<Scalar>(1.0 - options_.lr * options_.weight_decay);
  // Eigen array expressions, not a scalar loop: std::sqrt in a loop is not vectorised
  // without -fno-math-errno (it was 6x slower here), Eigen's packet sqrt is. In chunks of
  // kChunk so that the three passes find g, m, v and the parameters in L1. Eigen's packet
  // sqrt is not the scalar one (with AVX it is rsqrt and a Newton step), so which elements
  // take the packet path must not change: chunks start at multiples of kChunk (itself a
  // multiple of every packet size) from the same (aligned) bases, so the packet and scalar
  // elements are those of one pass over the whole vector.
  constexpr Eigen::Index kChunk = 512;
  const Eigen::Index n = m_.size();
  auto aligned = [](const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % EIGEN_MAX_ALIGN_BYTES == 0;
  };
  // Another base alignment would move the packet boundaries: one pass then.
  const Eigen::Index chunk =
      aligned(params.data()) && aligned(m_.data()) && aligned(v_.data()) ? kChunk : n;
  for (Eigen::Index i = 0; i < n; i += chunk) {
    const Eigen::Index c = std::min(chunk, n - i);
    auto g = grads.segment(i, c).array();
    auto m = m_.segment(i, c).array();
    auto v = v_.segment(i, c).array();
    m = b1 * m + omb1 * g;
    v = b2 * v + omb2 * g.square();
    auto p = params.segment(i, c).array();
    p = p * decay - step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
  }
}

template <typename Scalar>
void Adam<Scalar>::set_lr(double lr) {
  if (!(lr >= 0.0) || !std::isfinite(lr))
    throw ConfigError("Adam::set_lr: expected a finite learning rate >= 0, got " +
                      std::to_string(lr));
  options_.lr = lr;
}

template <typename Scalar>
void Adam<Scalar>::reset() {
  m_.setZero();
  v_.setZero();
  t_ = 0;
}

template <typename Scalar>
void Adam<Scalar>::set_state(const Eigen::Ref<const Vector>& m, const Eigen::Ref<const Vector>& v,
                             std::int64_t t) {
  if (m.size() != m_.size() || v.size() != v_.size() || t < 0)
    throw std::invalid_argument("Adam::set_state: expected moments of size " +
                                std::to_string(m_.size()) + " and t >= 0");
  m_ = m;
  v_ = v;
  t_ = t;
}

template class Adam<float>;
template class Adam<double>;

}  // namespace selfmodel
