// Rung 3: GAE against a brute-force λ-return with random terminations and truncations.
#include <gtest/gtest.h>

#include <cmath>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"

namespace selfmodel {
namespace {

// G^λ_t = (1−λ) Σ_{n=1}^{L−1} λ^{n−1} G^(n) + λ^{L−1} G^(L), where L is the number of steps from
// t to the end of the episode or rollout, and the n-step return bootstraps with
// next_values(t+n−1) (0 if that step terminated).
double lambda_return(const Eigen::MatrixXd& r, const Eigen::MatrixXd& nv, const Eigen::MatrixXd& term,
                     const Eigen::MatrixXd& done, int t, int i, double g, double l) {
  const int T = static_cast<int>(r.rows());
  int L = 1;
  while (t + L - 1 < T - 1 && done(t + L - 1, i) == 0.0) ++L;
  double total = 0.0;
  for (int n = 1; n <= L; ++n) {
    double gn = 0.0;
    for (int k = 0; k < n; ++k) gn += std::pow(g, k) * r(t + k, i);
    const int s = t + n - 1;
    gn += term(s, i) != 0.0 ? 0.0 : std::pow(g, n) * nv(s, i);
    total += (n < L ? (1 - l) * std::pow(l, n - 1) : std::pow(l, L - 1)) * gn;
  }
  return total;
}

TEST(Gae, MatchesBruteForceLambdaReturn) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const int T = 40, N = 5;
    const double g = 0.9, l = 0.8;
    Eigen::MatrixXd r(T, N), v(T, N), nv(T, N), term = Eigen::MatrixXd::Zero(T, N),
        done = Eigen::MatrixXd::Zero(T, N);
    int n_term = 0, n_trunc = 0;
    for (int i = 0; i < N; ++i)
      for (int t = 0; t < T; ++t) {
        r(t, i) = rng.normal();
        v(t, i) = rng.normal();
        const double u = rng.uniform();
        if (u < 0.1) { term(t, i) = done(t, i) = 1; ++n_term; }
        else if (u < 0.2) { done(t, i) = 1; ++n_trunc; }
      }
    // Bootstrap values: V(s_{t+1}) inside an episode, V(final obs) (random) at a truncation or
    // at the end of the rollout, garbage (must be ignored) at a termination.
    for (int i = 0; i < N; ++i)
      for (int t = 0; t < T; ++t)
        nv(t, i) = (done(t, i) == 0.0 && t + 1 < T) ? v(t + 1, i)
                   : term(t, i) != 0.0 ? 1e6 : rng.normal();
    ASSERT_GT(n_term, 5);
    ASSERT_GT(n_trunc, 5);
    Eigen::MatrixXd adv, ret;
    compute_gae(r, v, nv, term, done, g, l, adv, ret);
    for (int i = 0; i < N; ++i)
      for (int t = 0; t < T; ++t) {
        const double G = lambda_return(r, nv, term, done, t, i, g, l);
        EXPECT_NEAR(ret(t, i), G, 1e-10) << "t=" << t << " i=" << i;
        EXPECT_NEAR(adv(t, i), G - v(t, i), 1e-10);
      }
  }
}

TEST(Gae, LambdaOneIsMonteCarloAndLambdaZeroIsTd) {
  Rng rng(9);
  const int T = 6;
  Eigen::MatrixXd r(T, 1), v(T, 1), nv(T, 1), term = Eigen::MatrixXd::Zero(T, 1),
      done = Eigen::MatrixXd::Zero(T, 1);
  for (int t = 0; t < T; ++t) { r(t, 0) = rng.normal(); v(t, 0) = rng.normal(); }
  for (int t = 0; t + 1 < T; ++t) nv(t, 0) = v(t + 1, 0);
  nv(T - 1, 0) = 0.0;
  term(T - 1, 0) = done(T - 1, 0) = 1;
  Eigen::MatrixXd adv, ret;
  compute_gae(r, v, nv, term, done, 0.5, 1.0, adv, ret);
  double G = 0;
  for (int t = T - 1; t >= 0; --t) {
    G = r(t, 0) + 0.5 * G;
    EXPECT_NEAR(ret(t, 0), G, 1e-12);
  }
  compute_gae(r, v, nv, term, done, 0.5, 0.0, adv, ret);
  for (int t = 0; t < T; ++t)
    EXPECT_NEAR(adv(t, 0), r(t, 0) + (t + 1 < T ? 0.5 * v(t + 1, 0) : 0.0) - v(t, 0), 1e-12);
}

}  // namespace
}  // namespace selfmodel
