// Rungs 1–2 of the PPO ladder: the loss's gradient against central finite differences (both clip
// branches, log-prob and entropy terms, in double) and the first-minibatch invariants.
#include <gtest/gtest.h>

#include <cmath>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "rl/ppo_internal.hpp"

namespace selfmodel {
namespace {

constexpr double kHalfLog2Pi = 0.91893853320467274178;

GaussianPolicy make_policy(std::uint64_t seed, int obs_dim = 5, int act_dim = 3) {
  PolicyNetOptions o;
  o.hidden = {8, 8};
  // Larger output gains than the defaults so the mean and value depend visibly on the weights.
  o.actor_output_gain = 1.0;
  Rng rng(seed);
  GaussianPolicy p(obs_dim, act_dim, o, rng);
  for (int k = 0; k < act_dim; ++k) p.log_std()[k] = rng.uniform(-0.7, 0.3);
  return p;
}

// A batch where the old log-probs and old values are perturbed away from the current ones, so
// that the surrogate and the value loss take both branches of their max().
PpoBatch make_batch(GaussianPolicy& p, Eigen::Index B, std::uint64_t seed, double lp_noise,
                    double v_noise) {
  Rng rng(seed);
  PpoBatch b;
  b.resize(p.obs_dim(), p.action_dim(), B);
  for (Eigen::Index j = 0; j < B; ++j) {
    for (int i = 0; i < p.obs_dim(); ++i) b.obs(i, j) = rng.normal();
    b.advantages[j] = rng.normal(0.3, 1.0);
    b.returns[j] = rng.normal(0.0, 1.0);
  }
  Eigen::MatrixXd mean = p.actor().predict(b.obs);
  for (Eigen::Index j = 0; j < B; ++j)
    for (int k = 0; k < p.action_dim(); ++k)
      b.actions(k, j) = mean(k, j) + std::exp(p.log_std()[k]) * rng.normal();
  Eigen::VectorXd lp(B);
  GaussianPolicy::log_prob(b.actions, mean, p.log_std(), lp);
  Eigen::MatrixXd v = p.critic().predict(b.obs);
  for (Eigen::Index j = 0; j < B; ++j) {
    b.log_probs[j] = lp[j] + rng.normal(0.0, lp_noise);
    b.values[j] = v(0, j) + rng.normal(0.0, v_noise);
  }
  return b;
}

TEST(GaussianPolicy, LogProbMatchesClosedForm) {
  Eigen::MatrixXd a(2, 3), mu(2, 3);
  a << 0.1, -0.4, 2.0, 0.3, 0.0, -1.0;
  mu << 0.0, 0.5, 1.0, -0.2, 0.1, 0.3;
  Eigen::VectorXd ls(2);
  ls << -0.5, 0.2;
  Eigen::VectorXd out(3);
  GaussianPolicy::log_prob(a, mu, ls, out);
  for (int j = 0; j < 3; ++j) {
    double expect = 0;
    for (int k = 0; k < 2; ++k) {
      const double s = std::exp(ls[k]);
      expect += -0.5 * std::pow((a(k, j) - mu(k, j)) / s, 2) - std::log(s) - kHalfLog2Pi;
    }
    EXPECT_NEAR(out[j], expect, 1e-12);
  }
}

TEST(GaussianPolicy, EntropyIsMinusExpectedLogProb) {
  GaussianPolicy p = make_policy(3);
  Rng rng(11);
  const int n = 200000;
  Eigen::MatrixXd obs = Eigen::MatrixXd::Zero(p.obs_dim(), n), act(p.action_dim(), n);
  Eigen::VectorXd lp(n);
  p.sample_normalized(obs, rng, act, lp);
  // Monte Carlo −E[log π] with standard error ~ √(K/2)/√n ≈ 0.003.
  EXPECT_NEAR(-lp.mean(), p.entropy(), 0.015);
  // And sample_normalized's log-probs agree with log_prob() of the same actions.
  Eigen::MatrixXd mean = p.actor().predict(obs.leftCols(10));
  Eigen::VectorXd lp2(10);
  GaussianPolicy::log_prob(act.leftCols(10), mean, p.log_std(), lp2);
  EXPECT_LT((lp2 - lp.head(10)).cwiseAbs().maxCoeff(), 1e-12);
}

struct FlatParams {
  // Views the policy's parameters as one vector for finite differences.
  static Eigen::Index size(const GaussianPolicy& p) {
    return p.actor().num_params() + p.critic().num_params() + p.action_dim();
  }
  static double& at(GaussianPolicy& p, Eigen::Index i) {
    if (i < p.actor().num_params()) return p.actor().params()[i];
    i -= p.actor().num_params();
    if (i < p.critic().num_params()) return p.critic().params()[i];
    return p.log_std()[i - p.critic().num_params()];
  }
  static double grad(const PpoGradients& g, Eigen::Index i) {
    if (i < g.actor.size()) return g.actor[i];
    i -= g.actor.size();
    if (i < g.critic.size()) return g.critic[i];
    return g.log_std[i - g.critic.size()];
  }
};

void check_gradient(const PpoOptions& o, std::uint64_t seed) {
  GaussianPolicy p = make_policy(seed);
  const PpoBatch b = make_batch(p, 24, seed + 100, 0.4, 0.4);
  PpoLossWorkspace ws;
  PpoGradients g;
  g.reset(p);
  const PpoLossTerms t = ppo_loss(p, b, o, ws, &g);
  // Both surrogate branches must be exercised for the check to mean anything.
  ASSERT_GT(t.clip_fraction, 0.15);
  ASSERT_LT(t.clip_fraction, 0.85);
  const double h = 1e-6;
  double max_err = 0;
  for (Eigen::Index i = 0; i < FlatParams::size(p); ++i) {
    double& x = FlatParams::at(p, i);
    const double x0 = x;
    x = x0 + h;
    const double lp = ppo_loss(p, b, o, ws, nullptr).loss;
    x = x0 - h;
    const double lm = ppo_loss(p, b, o, ws, nullptr).loss;
    x = x0;
    const double fd = (lp - lm) / (2 * h);
    const double an = FlatParams::grad(g, i);
    max_err = std::max(max_err, std::abs(fd - an) / std::max(1e-3, std::abs(fd) + std::abs(an)));
  }
  EXPECT_LT(max_err, 1e-5);
}

TEST(PpoLoss, GradientMatchesFiniteDifferencesWithAllTerms) {
  PpoOptions o;
  o.ent_coef = 0.05;  // non-zero so the entropy term is checked
  check_gradient(o, 1);
  check_gradient(o, 2);
}

TEST(PpoLoss, GradientWithoutValueClipOrAdvantageNormalisation) {
  PpoOptions o;
  o.clip_value_loss = false;
  o.norm_adv = false;
  o.ent_coef = 0.01;
  check_gradient(o, 3);
}

TEST(PpoLoss, ValueClipBranchesAreBothUsed) {
  // With V_old far from V (noise 0.4 ≫ clip 0.2) and returns spread, some samples take the
  // clipped value error and some the unclipped: the clipped loss differs from the plain one.
  GaussianPolicy p = make_policy(5);
  const PpoBatch b = make_batch(p, 64, 6, 0.0, 0.4);
  PpoOptions clipped, plain;
  plain.clip_value_loss = false;
  PpoLossWorkspace ws;
  const double vc = ppo_loss(p, b, clipped, ws, nullptr).value_loss;
  const double vp = ppo_loss(p, b, plain, ws, nullptr).value_loss;
  EXPECT_GT(vc, vp);  // max(e1², e2²) ≥ e1², strictly for some samples
}

TEST(PpoLoss, FirstMinibatchInvariants) {
  // Old log-probs and values equal to the current ones: ratio 1 everywhere, so KL 0, clip
  // fraction 0, and the surrogate equals −mean(normalised A) = 0.
  GaussianPolicy p = make_policy(7);
  const PpoBatch b = make_batch(p, 64, 8, 0.0, 0.0);
  PpoOptions o;
  PpoLossWorkspace ws;
  const PpoLossTerms t = ppo_loss(p, b, o, ws, nullptr);
  EXPECT_NEAR(t.approx_kl, 0.0, 1e-14);
  EXPECT_NEAR(t.old_approx_kl, 0.0, 1e-14);
  EXPECT_EQ(t.clip_fraction, 0.0);
  EXPECT_NEAR(t.policy_loss, 0.0, 1e-12);
  EXPECT_NEAR(t.entropy, p.entropy(), 0.0);
}


TEST(PpoLoss, FloatNetsMatchTheDoubleLoss) {
  // The float update runs the same loss code with float nets: its terms and gradients agree with
  // the (finite-difference-checked) double ones to float precision.
  GaussianPolicy p = make_policy(9);
  const PpoBatch b = make_batch(p, 64, 10, 0.4, 0.4);
  PpoOptions o;
  o.ent_coef = 0.01;
  PpoLossWorkspace ws;
  PpoGradients g;
  g.reset(p);
  const PpoLossTerms t = ppo_loss(p, b, o, ws, &g);

  const Mlp<float> actor = p.actor().cast<float>(), critic = p.critic().cast<float>();
  PpoBatchT<float> bf;
  bf.resize(p.obs_dim(), p.action_dim(), 64);
  bf.obs = b.obs.cast<float>();
  bf.actions = b.actions;
  bf.log_probs = b.log_probs;
  bf.advantages = b.advantages;
  bf.returns = b.returns;
  bf.values = b.values;
  PpoLossWorkspaceT<float> wsf;
  PpoGradientsT<float> gf;
  gf.reset(p);
  const PpoLossTerms tf = ppo_loss<float>(actor, critic, p.log_std(), bf, o, wsf, &gf);
  ASSERT_GT(t.clip_fraction, 0.15);  // both branches taken, as in the gradient check
  EXPECT_EQ(tf.clip_fraction, t.clip_fraction);
  EXPECT_NEAR(tf.loss, t.loss, 1e-5 * (1 + std::abs(t.loss)));
  EXPECT_NEAR(tf.policy_loss, t.policy_loss, 1e-5 * (1 + std::abs(t.policy_loss)));
  EXPECT_NEAR(tf.value_loss, t.value_loss, 1e-5 * (1 + std::abs(t.value_loss)));
  EXPECT_NEAR(tf.approx_kl, t.approx_kl, 1e-5 * (1 + t.approx_kl));
  // Gradients: relative to each block's norm (float epsilon 6e-8, a few hundred roundings).
  EXPECT_LT((gf.actor.cast<double>() - g.actor).norm(), 1e-4 * g.actor.norm());
  EXPECT_LT((gf.critic.cast<double>() - g.critic).norm(), 1e-4 * g.critic.norm());
  EXPECT_LT((gf.log_std - g.log_std).norm(), 1e-4 * g.log_std.norm());
}

}  // namespace
}  // namespace selfmodel
