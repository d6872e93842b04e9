// Rung 4 of the PPO ladder: probe environments with analytic answers, plus the rollout-level
// invariants (ratio 1 / KL 0 when nothing has been learned yet) and determinism.
#include <gtest/gtest.h>

#include "rl/probe_envs.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "rl/ppo_internal.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"
#include "selfmodel/core/rng.hpp"

namespace selfmodel {
namespace {

// Small, fast settings shared by the probes: 8 envs × 32 steps = 256 samples per update.
// Reward scaling off, so values are in the env's own units and have analytic targets.
PpoOptions probe_options(std::int64_t steps) {
  PpoOptions o;
  o.total_steps = steps;
  o.num_steps = 32;
  o.num_minibatches = 4;
  o.lr = 1e-3;
  o.anneal_lr = false;
  o.normalize_reward = false;
  return o;
}

double value_at(GaussianPolicy& p, double x) {
  Eigen::MatrixXd obs(1, 1);
  obs(0, 0) = x;
  Eigen::VectorXd v(1);
  p.value(obs, v);
  return v[0];
}

double mean_action_at(GaussianPolicy& p, double x) {
  Eigen::MatrixXd obs(1, 1), a(1, 1);
  obs(0, 0) = x;
  Rng rng(0);
  p.act(obs, true, rng, a);
  return a(0, 0);
}

TEST(PpoProbe, ConstantReward) {
  test::ConstantRewardEnv env(8);
  PpoResult r = train_ppo(env, probe_options(8192), 1);
  EXPECT_NEAR(value_at(r.policy, 0.0), 1.0, 0.05);
  EXPECT_EQ(r.summary.env_steps, 8192);
  EXPECT_EQ(r.summary.stop_reason, PpoStopReason::kBudgetReached);
}

TEST(PpoProbe, ObservationDependentReward) {
  test::ObsRewardEnv env(8);
  PpoResult r = train_ppo(env, probe_options(16384), 2);
  EXPECT_NEAR(value_at(r.policy, 1.0), 1.0, 0.1);
  EXPECT_NEAR(value_at(r.policy, -1.0), -1.0, 0.1);
}

TEST(PpoProbe, ActionDependentReward) {
  test::ActionRewardEnv env(8);
  PpoOptions o = probe_options(32768);
  PpoResult r = train_ppo(env, o, 3);
  EXPECT_NEAR(mean_action_at(r.policy, 1.0), 0.5, 0.1);
  EXPECT_NEAR(mean_action_at(r.policy, -1.0), -0.5, 0.1);
  // The exploration noise shrinks once the mean is right (σ starts at 1).
  EXPECT_LT(std::exp(r.policy.log_std()[0]), 0.8);
}

TEST(PpoProbe, TwoStepDiscounting) {
  test::TwoStepEnv env(8);
  PpoOptions o = probe_options(16384);
  o.gamma = 0.5;
  PpoResult r = train_ppo(env, o, 4);
  EXPECT_NEAR(value_at(r.policy, 1.0), 1.0, 0.05);
  EXPECT_NEAR(value_at(r.policy, 0.0), 0.5, 0.05);
}

TEST(PpoProbe, TruncationBootstrapsTheValue) {
  // r = 1 every step, one-step episodes ended by a time limit: V = 1 / (1 − γ) = 2 with γ = ½
  // (a time limit treated as terminal would give 1).
  test::TruncationEnv env(8);
  PpoOptions o = probe_options(16384);
  o.gamma = 0.5;
  PpoResult r = train_ppo(env, o, 5);
  EXPECT_NEAR(value_at(r.policy, 0.0), 2.0, 0.1);
}

TEST(PpoInvariants, NothingLearnedMeansRatioOneEverywhere) {
  // lr 0: the policy never changes, so every minibatch of every epoch sees ratio 1: this checks
  // that the log-probs and observations stored during the rollout are exactly those the loss
  // recomputes (same normalisation, same layout). Exact (1e-12) with double nets; with float
  // nets the recomputed mean differs from the rollout's double one by float rounding (relative
  // ~1e-7 of a mean of size ~0.01 at the 0.01 output gain), so |mean log r| stays far below
  // 1e-8 (observed ~5e-11), while a layout or normalisation mismatch gives ~1e-2 and more.
  for (PpoPrecision prec : {PpoPrecision::kDouble, PpoPrecision::kFloat}) {
    SCOPED_TRACE(enum_to_string(prec));
    test::PointMassEnv env(4);
    PpoOptions o;
    o.total_steps = 4 * 200;
    o.num_steps = 100;
    o.lr = 0.0;
    o.update_precision = prec;
    const double tol = prec == PpoPrecision::kDouble ? 1e-12 : 1e-8;
    PpoResult r = train_ppo(env, o, 6);
    ASSERT_EQ(r.history.size(), 2u);
    for (const PpoUpdateStats& s : r.history) {
      EXPECT_LT(std::abs(s.approx_kl), tol * tol + 1e-15);
      EXPECT_LT(std::abs(s.old_approx_kl), tol);
      EXPECT_EQ(s.clip_fraction, 0.0);
      EXPECT_EQ(s.epochs_run, 10);
    }
  }
}

TEST(PpoPrecision, FloatUpdateTracksTheDoubleUpdate) {
  // One full update (10 epochs × 4 minibatches) from the same policy and rollout in float and
  // in double: the float weights end within 0.1 % of the update's own size of the double ones
  // (observed ~7e-6 for actor and critic; float rounding in the nets, not a different update).
  test::PointMassEnv env(4);
  PpoOptions o = ppo_options_for_budget(256, 4);
  PpoResult r = train_ppo(env, o, 21);  // a trained-a-little policy and normaliser to start from
  GaussianPolicy start = r.policy;
  RolloutBuffer buf(start.obs_dim(), start.action_dim(), 4, 64);
  buf.steps = 64;
  Rng data(22);
  for (Eigen::Index k = 0; k < buf.obs.size(); ++k) buf.obs.data()[k] = data.normal();
  start.sample_normalized(buf.obs, data, buf.actions, buf.log_probs);
  for (int t = 0; t < 64; ++t)
    for (int i = 0; i < 4; ++i) {
      buf.rewards(t, i) = data.normal();
      buf.values(t, i) = data.normal(0.0, 0.1);
      buf.next_values(t, i) = data.normal(0.0, 0.1);
      buf.terminated(t, i) = 0.0;
      buf.done(t, i) = data.uniform() < 0.02 ? 1.0 : 0.0;
    }
  buf.finish(o.gamma, o.gae_lambda);
  auto run = [&](PpoPrecision prec) {
    GaussianPolicy p = start;
    PpoOptions q = o;
    q.update_precision = prec;
    PpoOptimizer opt(p, q);
    PpoUpdateScratch sc;
    Rng rng(23);
    const PpoUpdateResult res = ppo_update(p, buf, q, opt, rng, sc);
    EXPECT_EQ(res.epochs_run, 10);
    EXPECT_FALSE(res.non_finite);
    return p;
  };
  const GaussianPolicy pd = run(PpoPrecision::kDouble), pf = run(PpoPrecision::kFloat);
  const Eigen::VectorXd step = pd.actor().params() - start.actor().params();
  const Eigen::VectorXd diff = pf.actor().params() - pd.actor().params();
  ASSERT_GT(step.norm(), 0.0);
  EXPECT_LT(diff.norm(), 1e-3 * step.norm());
  const Eigen::VectorXd cstep = pd.critic().params() - start.critic().params();
  EXPECT_LT((pf.critic().params() - pd.critic().params()).norm(), 1e-3 * cstep.norm());
  EXPECT_LT((pf.log_std() - pd.log_std()).norm(), 1e-3 * (pd.log_std() - start.log_std()).norm());
  // The float result is float-representable (it round-trips exactly through the next update).
  EXPECT_EQ(pf.actor().params(), pf.actor().params().cast<float>().cast<double>());
}

TEST(PpoBudget, ExactStepCountWithShortLastRollout) {
  // The real-data budget mode: |D| = 1000 with 4 envs × 64 steps gives 4 updates of 256, 256,
  // 256 and 232 samples.
  test::PointMassEnv env(4);
  PpoOptions o = ppo_options_for_budget(1000, 4);
  PpoResult r = train_ppo(env, o, 7);
  EXPECT_EQ(r.summary.env_steps, 1000);
  ASSERT_EQ(r.history.size(), 4u);
  EXPECT_EQ(r.history[0].batch_size, 256);
  EXPECT_EQ(r.history[3].batch_size, 232);
  EXPECT_THROW(ppo_options_for_budget(1001, 4), ConfigError);
  o.total_steps = 1002;
  EXPECT_THROW(train_ppo(env, o, 7), ConfigError);
}

TEST(PpoDeterminism, SameSeedSamePolicyBytes) {
  for (PpoPrecision prec : {PpoPrecision::kFloat, PpoPrecision::kDouble}) {
    SCOPED_TRACE(enum_to_string(prec));
    test::PointMassEnv env(4);
    PpoOptions o = ppo_options_for_budget(2000, 4);
    o.update_precision = prec;
    const std::string a = train_ppo(env, o, 11).policy.serialize();
    const std::string b = train_ppo(env, o, 11).policy.serialize();
    const std::string c = train_ppo(env, o, 12).policy.serialize();
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

TEST(PolicyFile, RoundTripAndCorruption) {
  test::PointMassEnv env(4);
  PpoResult r = train_ppo(env, ppo_options_for_budget(1000, 4), 13);
  r.policy.metadata()["robot"] = "point_mass";
  const std::string bytes = r.policy.serialize();
  GaussianPolicy q = GaussianPolicy::deserialize(bytes);
  EXPECT_EQ(q.serialize(), bytes);
  EXPECT_TRUE(q.normalizer().frozen());
  EXPECT_EQ(q.normalizer(), r.policy.normalizer());
  EXPECT_EQ(q.metadata()["robot"], "point_mass");
  Eigen::MatrixXd obs = Eigen::MatrixXd::Random(4, 5), a1(2, 5), a2(2, 5);
  Rng rng(0);
  r.policy.act(obs, true, rng, a1);
  q.act(obs, true, rng, a2);
  EXPECT_EQ(a1, a2);
  std::string bad = bytes;
  bad[bad.size() / 2] ^= 0x10;
  EXPECT_THROW(GaussianPolicy::deserialize(bad), FormatError);
  EXPECT_THROW(GaussianPolicy::deserialize(bytes.substr(0, bytes.size() - 3)), FormatError);
}

TEST(PolicyInit, MatchesCleanRl) {
  PolicyNetOptions o;
  Rng rng(1);
  GaussianPolicy p(6, 3, o, rng);
  EXPECT_EQ(p.actor().spec().sizes, (std::vector<int>{6, 64, 64, 3}));
  EXPECT_EQ(p.critic().spec().sizes, (std::vector<int>{6, 64, 64, 1}));
  EXPECT_EQ(p.log_std(), Eigen::VectorXd::Zero(3));
  // Orthogonal rows scaled by the gain: W Wᵀ = gain² I for the (wide) output layers.
  const Eigen::MatrixXd wa = p.actor().weight(2), wc = p.critic().weight(2);
  EXPECT_LT((wa * wa.transpose() - 1e-4 * Eigen::MatrixXd::Identity(3, 3)).norm(), 1e-12);
  EXPECT_NEAR((wc * wc.transpose())(0, 0), 1.0, 1e-12);
  const Eigen::MatrixXd w1 = p.actor().weight(1);
  EXPECT_LT((w1.transpose() * w1 - 2.0 * Eigen::MatrixXd::Identity(64, 64)).norm(), 1e-9);
  EXPECT_EQ(p.actor().bias(0), Eigen::VectorXd::Zero(64));
}

// Rewards NaN from the start: the first loss is non-finite, training stops cleanly and the
// policy is the untouched initial one.
class NanRewardEnv : public test::ConstantRewardEnv {
 public:
  using ConstantRewardEnv::ConstantRewardEnv;
  void step(const Eigen::Ref<const Eigen::MatrixXd>& a, VecStep& out) override {
    ConstantRewardEnv::step(a, out);
    out.reward.setConstant(NAN);
  }
};

TEST(PpoStop, NonFiniteLossStopsCleanly) {
  NanRewardEnv env(4);
  PpoOptions o = probe_options(4096);
  o.normalize_reward = false;
  PpoResult r = train_ppo(env, o, 8);
  EXPECT_EQ(r.summary.stop_reason, PpoStopReason::kNonFiniteLoss);
  EXPECT_EQ(r.summary.updates, 1);
  EXPECT_TRUE(r.policy.actor().params().allFinite());
  EXPECT_TRUE(r.policy.critic().params().allFinite());
}

TEST(PpoStop, CallbackCancels) {
  test::ConstantRewardEnv env(4);
  PpoCallbacks cb;
  int calls = 0;
  std::int64_t last_done = 0;
  cb.on_update = [&](const PpoUpdateStats& s) { return ++calls < 2 && s.update == calls; };
  cb.progress = [&](const ProgressEvent& e) { last_done = e.done; };
  PpoResult r = train_ppo(env, probe_options(4096), 9, cb);
  EXPECT_EQ(r.summary.stop_reason, PpoStopReason::kCancelled);
  EXPECT_EQ(r.summary.updates, 2);
  EXPECT_EQ(r.summary.env_steps, 2 * 4 * 32);
  EXPECT_EQ(last_done, 2 * 4 * 32);
  EXPECT_EQ(r.history.size(), 2u);
}

}  // namespace
}  // namespace selfmodel
