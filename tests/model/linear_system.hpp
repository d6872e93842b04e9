#pragma once
// Synthetic datasets for the model tests: a known stable linear system s' = A s + B a, episode
// by episode with uniform random actions, so tests can check what a fit should recover.
#include <Eigen/Core>
#include <string>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/dataset.hpp"

namespace selfmodel::test {

struct LinearSystem {
  Eigen::MatrixXd A, B;
};

/// A random stable system: A = 0.9 · (random orthogonal-ish matrix scaled to norm < 1), B random.
inline LinearSystem make_linear_system(int s, int a, std::uint64_t seed) {
  Rng rng(seed);
  LinearSystem sys;
  sys.A.resize(s, s);
  sys.B.resize(s, a);
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) sys.A(i, j) = (i == j ? 0.9 : 0.0) + 0.05 * rng.normal();
  for (int j = 0; j < a; ++j)
    for (int i = 0; i < s; ++i) sys.B(i, j) = 0.2 * rng.normal();
  return sys;
}

/// `episodes` episodes of `length` steps from N(0, 1) start states.
inline Dataset make_linear_dataset(const LinearSystem& sys, int episodes, int length,
                                   std::uint64_t seed, const std::string& signature = "linear-test") {
  const int s = static_cast<int>(sys.A.rows()), a = static_cast<int>(sys.B.cols());
  Rng rng(seed);
  Dataset d;
  d.robot = "linear";
  d.layout_signature = signature;
  for (int i = 0; i < s; ++i) d.state_names.push_back("x" + std::to_string(i));
  for (int i = 0; i < a; ++i) d.action_names.push_back("u" + std::to_string(i));
  d.control_dt = 0.01;
  d.seed = seed;
  const Eigen::Index n = static_cast<Eigen::Index>(episodes) * length;
  d.states.resize(s, n);
  d.actions.resize(a, n);
  d.next_states.resize(s, n);
  d.terminated.assign(static_cast<std::size_t>(n), 0);
  Eigen::Index t = 0;
  for (int e = 0; e < episodes; ++e) {
    d.episode_begin.push_back(t);
    Eigen::VectorXd x(s);
    for (int i = 0; i < s; ++i) x[i] = rng.normal();
    for (int k = 0; k < length; ++k, ++t) {
      Eigen::VectorXd u(a);
      for (int i = 0; i < a; ++i) u[i] = rng.uniform(-1.0, 1.0);
      d.states.col(t) = x;
      d.actions.col(t) = u;
      x = sys.A * x + sys.B * u;
      d.next_states.col(t) = x;
    }
  }
  d.episode_begin.push_back(t);
  d.validate();
  return d;
}

}  // namespace selfmodel::test
