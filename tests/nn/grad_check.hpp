#pragma once
// Helpers shared by the gradient checks of tests/nn: random matrices, the relative error of two
// gradients and central differences.
#include <Eigen/Core>
#include <algorithm>

#include "selfmodel/core/rng.hpp"

namespace selfmodel::test {

/// r × c matrix of N(0, scale²) draws from rng, column by column.
inline Eigen::MatrixXd random_matrix(Rng& rng, Eigen::Index r, Eigen::Index c, double scale = 1.0) {
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) m(i, j) = scale * rng.normal();
  return m;
}

/// ‖a − b‖ / max(‖a‖, ‖b‖, 1e-12).
inline double rel_err(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double d = std::max({a.norm(), b.norm(), 1e-12});
  return (a - b).norm() / d;
}

/// Central differences (h = 1e-6) of the scalar f() over every entry of x (any dense Eigen
/// object with data() and size(), e.g. a matrix or Mlp::params()), as one vector.
template <class X, class F>
Eigen::VectorXd numeric_grad(X&& x, F f) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double p = x.data()[k];
    x.data()[k] = p + 1e-6;
    const double lp = f();
    x.data()[k] = p - 1e-6;
    const double lm = f();
    x.data()[k] = p;
    g[k] = (lp - lm) / 2e-6;
  }
  return g;
}

}  // namespace selfmodel::test
