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


// A policy whose nets output constants: all weights zero, so the actor's mean is its output
// bias (here 0) and the critic's value is its output bias (here 0) for every observation.
GaussianPolicy constant_policy(int obs_dim, int act_dim) {
  GaussianPolicy p = make_policy(1, obs_dim, act_dim);
  p.actor().params().setZero();
  p.critic().params().setZero();
  return p;
}

// Three samples with ratios chosen by hand, one in each branch of the surrogate, and old values
// and returns chosen so that the value loss takes both of its branches. σ = (1, e^−0.5), actions
// at the mean (z = 0), so log π = −Σ log σ_k − K·½ log 2π for every sample and the old
// log-probs fix the ratios r = (1.5, 1.5, 0.9). clip ε = 0.2, V = 0.
//   j  r    A     −A·r    −A·clip(r)  max      branch
//   0  1.5  2.0   −3.0    −2.4        −2.4     clipped (gradient 0)
//   1  1.5  −1.0  1.5     1.2         1.5      unclipped although r is outside [0.8, 1.2]
//   2  0.9  0.5   −0.45   −0.45       −0.45    inside the interval
// policy loss = (−2.4 + 1.5 − 0.45) / 3 = −0.45; clip fraction 2/3;
// approx KL = mean((r − 1) − log r) = 0.0648101…, old approx KL = mean(−log r) = −0.2351899…
// Value: V_old = (1, 1, 0.1), R = (0.5, 0, 1), V = 0:
//   j  e1 = V − R   e2 = V_old + clip(V − V_old, ±0.2) − R   ½ max(e1², e2²)
//   0  −0.5         0.8 − 0.5 = 0.3                          0.125 (unclipped)
//   1  0            0.8 − 0 = 0.8                            0.32  (clipped, gradient 0)
//   2  −1           0.1 − 0.1 − 1 = −1                       0.5   (equal: unclipped)
// clipped value loss = 0.945 / 3 = 0.315; unclipped = (0.125 + 0 + 0.5) / 3 = 0.208333…
// entropy = Σ_k (½ + ½ log 2π + log σ_k) = 2 · 1.4189385… − 0.5 = 2.3378771…
PpoBatch hand_batch(const GaussianPolicy& p) {
  PpoBatch b;
  b.resize(p.obs_dim(), p.action_dim(), 3);
  b.obs.setConstant(0.7);  // any value: the nets are constant
  b.actions.setZero();
  const double lp = -p.log_std().sum() - p.action_dim() * kHalfLog2Pi;
  const double ratio[3] = {1.5, 1.5, 0.9}, adv[3] = {2.0, -1.0, 0.5};
  const double v_old[3] = {1.0, 1.0, 0.1}, ret[3] = {0.5, 0.0, 1.0};
  for (int j = 0; j < 3; ++j) {
    b.log_probs[j] = lp - std::log(ratio[j]);
    b.advantages[j] = adv[j];
    b.values[j] = v_old[j];
    b.returns[j] = ret[j];
  }
  return b;
}

TEST(PpoLoss, HandComputedThreeSampleBatch) {
  GaussianPolicy p = constant_policy(4, 2);
  p.log_std() << 0.0, -0.5;
  const PpoBatch b = hand_batch(p);
  PpoOptions o;
  o.norm_adv = false;
  o.ent_coef = 0.01;
  o.vf_coef = 0.5;
  PpoLossWorkspace ws;
  PpoGradients g;
  g.reset(p);
  const PpoLossTerms t = ppo_loss(p, b, o, ws, &g);
  const double entropy = 2.0 * (0.5 + kHalfLog2Pi) - 0.5;
  EXPECT_NEAR(t.policy_loss, -0.45, 1e-12);
  EXPECT_NEAR(t.value_loss, 0.315, 1e-12);
  EXPECT_NEAR(t.entropy, entropy, 1e-12);
  EXPECT_NEAR(t.loss, -0.45 - 0.01 * entropy + 0.5 * 0.315, 1e-12);
  EXPECT_NEAR(t.clip_fraction, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(t.approx_kl, (2 * (0.5 - std::log(1.5)) + (-0.1 - std::log(0.9))) / 3, 1e-12);
  EXPECT_NEAR(t.old_approx_kl, (-2 * std::log(1.5) - std::log(0.9)) / 3, 1e-12);
  // Gradients by hand. ∂ log π / ∂ log σ_k = z² − 1 = −1 for every sample; ∂ loss / ∂ log π_j
  // = (0, −A₁r₁, −A₂r₂) / 3 = (0, 1.5, −0.45) / 3 (the clipped sample has none), so
  // ∂ loss / ∂ log σ_k = (−1.5 + 0.45) / 3 − ent_coef = −0.36.
  EXPECT_NEAR(g.log_std[0], -0.36, 1e-12);
  EXPECT_NEAR(g.log_std[1], -0.36, 1e-12);
  // ∂ loss / ∂ V_j = vf_coef · (e1₀, 0, e1₂) / 3 (the clipped sample has none): the critic's
  // output bias gets their sum, 0.5 · (−0.5 − 1) / 3 = −0.25; z = 0 leaves the actor's at 0.
  const MlpSpec& cs = p.critic().spec();
  EXPECT_NEAR(g.critic[cs.bias_offset(cs.num_layers() - 1)], -0.25, 1e-12);
  EXPECT_NEAR(g.actor.cwiseAbs().maxCoeff(), 0.0, 1e-15);

  // Without value clipping: every sample's ½ e1², and the advantage normalisation off as above.
  PpoOptions plain = o;
  plain.clip_value_loss = false;
  EXPECT_NEAR(ppo_loss(p, b, plain, ws, nullptr).value_loss, 0.625 / 3, 1e-12);

  // With advantage normalisation: A = (2, −1, 0.5) has mean 0.5 and (n − 1) standard deviation
  // 1.5, so Â = (1, −1, 0) (up to the 1e-8 guard): the surrogate is (−1.2 + 1.5 + 0) / 3 = 0.1
  // (sample 0 clipped at −1.2, sample 1 unclipped at 1.5).
  PpoOptions norm = o;
  norm.norm_adv = true;
  EXPECT_NEAR(ppo_loss(p, b, norm, ws, nullptr).policy_loss, 0.1, 1e-8);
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
