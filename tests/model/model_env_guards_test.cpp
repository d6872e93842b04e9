// The imagined env's guards against model exploitation: MOReL's HALT (fires exactly above its
// calibrated threshold), the uncertainty penalty against a hand computation, the calibration
// itself, the counters, determinism and bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;
using test_support::hopper;

namespace {

std::shared_ptr<const Task> walk_task(int steps) {
  TaskOptions t;
  t.name = TaskName::kWalk;
  t.walk.episode_steps = steps;
  return make_task(*hopper().robot, StateLayout(*hopper().robot, StateOptions{}),
                   hopper().model->control_dt(), t);
}

Eigen::MatrixXd random_actions(Rng& rng, int a, int n) {
  Eigen::MatrixXd m(a, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < a; ++i) m(i, j) = rng.uniform(-1.0, 1.0);
  return m;
}

// Hand computations, in double, from the members' own normalised predictions.
struct Hand {
  Eigen::VectorXd pairwise, spread;
};

Hand by_hand(const SelfModel& model, const Eigen::MatrixXd& s, const Eigen::MatrixXd& a) {
  MemberPredictions m;
  PredictWorkspace ws;
  model.predict_members(s, a, m, ws);
  const Eigen::Index b = s.cols();
  const int k = model.ensemble_size();
  Hand h;
  h.pairwise.setZero(b);
  h.spread.setZero(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int p = 0; p < k; ++p)
      for (int q = 0; q < k; ++q) {
        double d2 = 0.0;
        for (Eigen::Index i = 0; i < s.rows(); ++i) {
          const double d = static_cast<double>(m.mean[p](i, j)) - m.mean[q](i, j);
          d2 += d * d;
        }
        h.pairwise[j] = std::max(h.pairwise[j], std::sqrt(d2));
      }
    double total = 0.0;
    for (Eigen::Index i = 0; i < s.rows(); ++i) {
      double mean = 0.0;
      for (int p = 0; p < k; ++p) mean += m.mean[p](i, j);
      mean /= k;
      double var = 0.0;
      for (int p = 0; p < k; ++p) var += (m.mean[p](i, j) - mean) * (m.mean[p](i, j) - mean);
      total += var / k;
    }
    h.spread[j] = std::sqrt(total);
  }
  return h;
}

}  // namespace

TEST(ModelEnvGuards, MemberPredictionsComposeToPredict) {
  const auto& f = hopper();
  Rng rng(3);
  const Eigen::MatrixXd s = f.data.states.leftCols(7);
  const Eigen::MatrixXd a = random_actions(rng, f.data.action_dim(), 7);
  MemberPredictions m;
  PredictWorkspace ws;
  f.model->predict_members(s, a, m, ws);
  ASSERT_EQ(static_cast<int>(m.mean.size()), f.model->ensemble_size());
  for (int k = 0; k < f.model->ensemble_size(); ++k) {
    Eigen::MatrixXd next(s.rows(), 7);
    f.model->compose_next(s, m.mean[static_cast<std::size_t>(k)].leftCols(7), next);
    const Eigen::MatrixXd direct = f.model->predict(s, a, PredictMode::kMember, k);
    EXPECT_LT((next - direct).cwiseAbs().maxCoeff(), 1e-9) << "member " << k;
    EXPECT_TRUE(m.stddev[static_cast<std::size_t>(k)].leftCols(7).isZero());  // deterministic
  }
}

TEST(ModelEnvGuards, CalibrationIsTheLargestDisagreementOnTheData) {
  const auto& f = hopper();
  const DisagreementStats st = measure_disagreement(*f.model, f.data);
  const Hand h = by_hand(*f.model, f.data.states, f.data.actions);
  EXPECT_EQ(st.count, f.data.num_transitions());
  EXPECT_NEAR(st.max, h.pairwise.maxCoeff(), 1e-5 * h.pairwise.maxCoeff());
  EXPECT_NEAR(st.mean, h.pairwise.mean(), 1e-5 * h.pairwise.mean());
  EXPECT_LE(st.p50, st.p90);
  EXPECT_LE(st.p90, st.p99);
  EXPECT_LE(st.p99, st.max);
  EXPECT_GT(st.p50, 0.0);
  // Fewer transitions: the maximum over a prefix.
  const DisagreementStats part = measure_disagreement(*f.model, f.data, 50);
  EXPECT_NEAR(part.max, h.pairwise.head(50).maxCoeff(), 1e-5 * part.max);
  EXPECT_EQ(model_env_data(f.data, 0, *f.model).disagreement_max, st.max);
}

TEST(ModelEnvGuards, HaltFiresExactlyAboveTheThreshold) {
  const auto& f = hopper();
  const int n = 16;
  ModelEnvOptions o;
  o.num_envs = n;
  o.member_mode = MemberMode::kMean;
  o.halt_threshold = 1.0;
  o.halt_reward = -0.75;
  ModelEnvData d = model_env_data(f.data);
  d.disagreement_max = 1.0;  // placeholder, set below from this batch's disagreements
  ModelVecEnv probe(f.model, walk_task(50), d, o);
  Eigen::MatrixXd obs(probe.obs_dim(), n);
  probe.reset(11, obs);
  Rng rng(5);
  const Eigen::MatrixXd a = random_actions(rng, probe.action_dim(), n);
  Hand h = by_hand(*f.model, obs, a);
  // A threshold between the batch's median disagreements: some envs above it, some below.
  Eigen::VectorXd sorted = h.pairwise;
  std::sort(sorted.data(), sorted.data() + n);
  const double limit = 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  ASSERT_LT(sorted[n / 2 - 1], sorted[n / 2]);
  for (double pessimism : {1.0, 2.5}) {
    ModelEnvOptions oo = o;
    oo.halt_threshold = pessimism;
    d.disagreement_max = limit / pessimism;
    ModelVecEnv env(f.model, walk_task(50), d, oo);
    ModelEnvOptions off = o;
    off.halt_threshold = 0.0;
    ModelVecEnv plain(f.model, walk_task(50), d, off);
    EXPECT_DOUBLE_EQ(env.halt_limit(), limit);
    Eigen::MatrixXd o1(env.obs_dim(), n), o2(env.obs_dim(), n);
    env.reset(11, o1);
    plain.reset(11, o2);
    ASSERT_EQ(o1, obs);
    VecStep out, ref;
    env.step(a, out);
    plain.step(a, ref);
    int halted = 0;
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const bool above = h.pairwise[i] > limit;
      halted += above;
      EXPECT_EQ(out.terminated[ui], above ? 1 : ref.terminated[ui]) << i;
      EXPECT_EQ(out.numerical_failure[ui], 0);
      EXPECT_EQ(out.reward[i], above ? -0.75 : ref.reward[i]) << i;
      if (above) {
        EXPECT_EQ(out.final_obs.col(i), ref.obs.col(i)) << "HALT keeps the predicted state";
      }
    }
    EXPECT_EQ(halted, n / 2);
    EXPECT_EQ(env.guard_stats().halts, n / 2);
    EXPECT_EQ(env.guard_stats().steps, n);
    EXPECT_DOUBLE_EQ(env.guard_stats().halt_rate(), 0.5);
    EXPECT_NEAR(env.guard_stats().mean_disagreement(), h.pairwise.mean(), 1e-5 * h.pairwise.mean());
  }
}

TEST(ModelEnvGuards, PenaltyMatchesAHandComputation) {
  const auto& f = hopper();
  const int n = 6;
  for (Uncertainty u : {Uncertainty::kMaxPairwise, Uncertainty::kMeanSpread}) {
    ModelEnvOptions o;
    o.num_envs = n;
    o.member_mode = MemberMode::kMean;
    ModelVecEnv plain(f.model, walk_task(20), f.data, o);
    o.uncertainty_penalty = 0.3;
    o.uncertainty = u;
    ModelVecEnv pen(f.model, walk_task(20), f.data, o);
    Eigen::MatrixXd obs(plain.obs_dim(), n);
    plain.reset(4, obs);
    pen.reset(4, obs);
    Rng rng(9);
    const Eigen::MatrixXd a = random_actions(rng, plain.action_dim(), n);
    const Hand h = by_hand(*f.model, obs, a);
    VecStep p, q;
    plain.step(a, p);
    pen.step(a, q);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double expected = 0.3 * (u == Uncertainty::kMaxPairwise ? h.pairwise[i] : h.spread[i]);
      EXPECT_GT(expected, 0.0);
      EXPECT_NEAR(p.reward[i] - q.reward[i], expected, 1e-6 * expected + 1e-12) << i;
      sum += expected;
    }
    EXPECT_NEAR(pen.guard_stats().mean_penalty(), sum / n, 1e-6 * sum);
    EXPECT_EQ(pen.guard_stats().halts, 0);
    // Counters over an interval.
    const GuardStats first = pen.guard_stats();
    pen.step(a, q);
    EXPECT_EQ(pen.guard_stats().since(first).steps, n);
  }
}

TEST(ModelEnvGuards, GuardedRandomMembersAreDeterministicAndSeedDependent) {
  const auto& f = hopper();
  auto run = [&](std::uint64_t seed) {
    ModelEnvOptions o;
    o.num_envs = 5;
    o.halt_threshold = 1.5;
    o.halt_reward = -1.0;
    o.uncertainty_penalty = 0.1;
    ModelVecEnv env(f.model, walk_task(30), model_env_data(f.data, 0, *f.model), o);
    Eigen::MatrixXd obs(env.obs_dim(), 5);
    env.reset(seed, obs);
    Rng rng(seed + 100);
    VecStep out;
    std::vector<double> trace;
    for (int t = 0; t < 40; ++t) {
      env.step(random_actions(rng, env.action_dim(), 5), out);
      for (int i = 0; i < 5; ++i) trace.push_back(out.reward[i]);
      trace.insert(trace.end(), out.obs.data(), out.obs.data() + out.obs.size());
    }
    return trace;
  };
  const auto a = run(1), b = run(1), c = run(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(a, c);
}

TEST(ModelEnvGuards, RefusesBadOptionsAndAnUncalibratedHalt) {
  const auto& f = hopper();
  ModelEnvOptions o;
  o.halt_threshold = -1.0;
  EXPECT_THROW(o.validate(), ConfigError);
  o.halt_threshold = std::numeric_limits<double>::infinity();
  EXPECT_THROW(o.validate(), ConfigError);
  o = ModelEnvOptions{};
  o.uncertainty_penalty = std::nan("");
  EXPECT_THROW(o.validate(), ConfigError);
  o = ModelEnvOptions{};
  o.halt_reward = std::numeric_limits<double>::infinity();
  EXPECT_THROW(o.validate(), ConfigError);
  o = ModelEnvOptions{};
  o.halt_threshold = 2.0;
  try {
    ModelVecEnv env(f.model, walk_task(10), model_env_data(f.data), o);  // disagreement_max = 0
    FAIL() << "an uncalibrated HALT threshold was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("halt_threshold"), std::string::npos) << e.what();
  }
  ModelEnvData bad = model_env_data(f.data);
  bad.disagreement_max = -1.0;
  o.halt_threshold = 0.0;
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), bad, o), ConfigError);
}
