// The rank statistics of the uncertainty metrics against hand-computed values, ties included,
// and evaluate_self_model's errors and baselines on a hand-made 1-D dataset against values
// computed by hand (baselines) or by an independent loop over the model's own predictions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"

using namespace selfmodel;

TEST(RankStatistics, MidranksShareTiedRanks) {
  EXPECT_EQ(midranks({3.0, 1.0, 3.0}), (std::vector<double>{2.5, 1.0, 2.5}));
  EXPECT_EQ(midranks({5.0, 5.0, 5.0, 5.0}), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
  EXPECT_EQ(midranks({0.2, -1.0, 7.0, 0.2, 0.2}), (std::vector<double>{3.0, 1.0, 5.0, 3.0, 3.0}));
  EXPECT_TRUE(midranks({}).empty());
}

TEST(RankStatistics, SpearmanAgainstHandComputedValues) {
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3}, {30, 20, 10}), -1.0);
  // Monotone but nonlinear: ranks only.
  EXPECT_DOUBLE_EQ(spearman_correlation({1, 2, 3, 4}, {1, 8, 27, 1000}), 1.0);
  // y has a tie: ranks y = {1, 2, 3.5, 5, 3.5}; Σdx·dy = 8, Σdx² = 10, Σdy² = 9.5.
  EXPECT_NEAR(spearman_correlation({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8.0 / std::sqrt(95.0), 1e-15);
  // No spread or too few values: undefined.
  EXPECT_TRUE(std::isnan(spearman_correlation({1, 1, 1}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(spearman_correlation({1}, {2})));
  EXPECT_THROW(spearman_correlation({1, 2}, {1, 2, 3}), ConfigError);
}

TEST(RankStatistics, RocAucAgainstHandComputedValues) {
  // The classic example: 3 of the 4 positive-negative pairs are ordered correctly.
  EXPECT_DOUBLE_EQ(roc_auc({0.1, 0.4, 0.35, 0.8}, {0, 0, 1, 1}), 0.75);
  // Ties count one half: pairs (2,1) 1, (2,2) ½, (3,1) 1, (3,2) 1 → 3.5 / 4.
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 2, 3}, {0, 1, 0, 1}), 0.875);
  EXPECT_DOUBLE_EQ(roc_auc({4, 4, 4, 4, 4}, {1, 0, 1, 0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3}, {1, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3}, {0, 0, 7}), 1.0);  // any nonzero label is positive
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {1, 1})));
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {0, 0})));
  EXPECT_THROW(roc_auc({1, 2}, {1}), ConfigError);
}

namespace {

// A dataset of 1-D states and actions from (s, a, s') rows and episode lengths.
Dataset hand_dataset(const std::vector<std::array<double, 3>>& rows, const std::vector<int>& lengths) {
  Dataset d;
  d.robot = "hand";
  d.layout_signature = "hand-test";
  d.state_names = {"x"};
  d.action_names = {"u"};
  d.control_dt = 0.01;
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  d.states.resize(1, n);
  d.actions.resize(1, n);
  d.next_states.resize(1, n);
  d.terminated.assign(rows.size(), 0);
  for (Eigen::Index t = 0; t < n; ++t) {
    d.states(0, t) = rows[static_cast<std::size_t>(t)][0];
    d.actions(0, t) = rows[static_cast<std::size_t>(t)][1];
    d.next_states(0, t) = rows[static_cast<std::size_t>(t)][2];
  }
  d.episode_begin = {0};
  for (int l : lengths) d.episode_begin.push_back(d.episode_begin.back() + l);
  d.validate();
  return d;
}

// Training rows (s, a, s'), four one-step episodes: Δs = (1, 1, 1, −1), mean 0.5, population
// variance 0.75; s and a each have mean 0 and variance 0.5. s, a and 1 are orthogonal over these
// rows, so the least-squares fit Δs ≈ w_s s + w_a a + b has w_s = (s·Δs)/(s·s) = 0,
// w_a = (a·Δs)/(a·a) = 1, b = mean Δs = 0.5: the linear baseline is s' = s + a + 0.5.
// Evaluation: one episode 0 →(a=1) 1 →(a=1) 3 →(a=−1) 2.
DatasetSplit hand_split() {
  DatasetSplit split;
  split.train = hand_dataset({{-1, 0, 0}, {1, 0, 2}, {0, 1, 1}, {0, -1, -1}}, {1, 1, 1, 1});
  split.holdout = hand_dataset({{0, 1, 1}, {1, 1, 3}, {3, -1, 2}}, {3});
  split.train_episodes = {0, 1, 2, 3};
  split.holdout_episodes = {4};
  return split;
}

// A small ensemble fitted on the hand-made split (its predictions are whatever the fit gives:
// the tests below need only the baselines, or recompute the model's errors from predict()).
SelfModel hand_model(const DatasetSplit& split) {
  SelfModelOptions o;
  o.hidden = {8};
  o.ensemble = 3;
  o.max_epochs = 20;
  o.batch_size = 4;
  return fit_self_model(split, o, 5);
}

// Open-loop horizons 1, 2, 3 from every step.
MetricsOptions hand_metrics_options() {
  MetricsOptions mo;
  mo.horizons = {1, 2, 3};
  mo.start_stride = 1;
  return mo;
}

}  // namespace

TEST(ModelMetrics, BaselinesAgainstHandComputedValues) {
  const DatasetSplit split = hand_split();
  const SelfModel m = hand_model(split);
  const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, hand_metrics_options());
  // The normalisers' variances, with their default floors (target_eps, input_eps).
  const double var_dy = 0.75 + 1e-8, var_s = 0.5 + 1e-6;
  // The linear fit carries a ridge of 1e-6 per transition: relative errors of ~1e-6.
  auto near = [](double got, double want) { EXPECT_NEAR(got, want, 1e-5 * std::max(1.0, std::abs(want))); };
  ASSERT_EQ(mm.transitions, 3);
  EXPECT_EQ(mm.open_loop_starts, (std::vector<std::int64_t>{3, 2, 1}));
  // No change: one-step errors s − s' = (−1, −2, 1): mean square 2, in units of var(Δs).
  near(mm.no_change.one_step_mse, 2.0 / var_dy);
  // Open loop (starts t0 = 0, 1, 2; predicted state s_t0 for every H), in units of var(s):
  // H = 1: (0−1)², (1−3)², (3−2)² → 2; H = 2: (0−3)², (1−2)² → 5; H = 3: (0−2)² → 4.
  near(mm.no_change.open_loop_mse[0], 2.0 / var_s);
  near(mm.no_change.open_loop_mse[1], 5.0 / var_s);
  near(mm.no_change.open_loop_mse[2], 4.0 / var_s);
  // Linear s' = s + a + 0.5: one-step predictions 1.5, 2.5, 2.5 against 1, 3, 2 → 0.25.
  near(mm.linear.one_step_mse, 0.25 / var_dy);
  // Open loop: from 0: 1.5, 3.0, 2.5 (real 1, 3, 2); from 1: 2.5, 2.0 (real 3, 2); from 3:
  // 2.5 (real 2). H = 1: mean of 0.25 × 3 → 0.25; H = 2: 0, 0 → 0; H = 3: 0.25.
  near(mm.linear.open_loop_mse[0], 0.25 / var_s);
  near(mm.linear.open_loop_mse[1], 0.0);
  near(mm.linear.open_loop_mse[2], 0.25 / var_s);
  ASSERT_EQ(mm.no_change.one_step_mse_per_channel.size(), 1u);
  near(mm.no_change.one_step_mse_per_channel[0], 2.0 / var_dy);
}

TEST(ModelMetrics, ModelErrorsMatchAnIndependentLoopOverItsPredictions) {
  // The model's errors recomputed from predict() alone, one transition and one start at a time,
  // and the disagreement statistics from each member's own prediction.
  const DatasetSplit split = hand_split();
  const Dataset& ev = split.holdout;
  const SelfModel m = hand_model(split);
  const ModelMetrics mm = evaluate_self_model(m, split.train, ev, hand_metrics_options());
  const double sd_dy = std::sqrt(0.75 + 1e-8), sd_s = std::sqrt(0.5 + 1e-6), mu_dy = 0.5;
  auto one = [](double x) { return Eigen::MatrixXd::Constant(1, 1, x); };
  auto predict = [&](double s, double a, PredictMode mode = PredictMode::kMean, int k = 0) {
    return m.predict(one(s), one(a), mode, k)(0, 0);
  };
  double one_step = 0.0;
  std::vector<double> dis, err;
  for (int t = 0; t < 3; ++t) {
    const double s = ev.states(0, t), a = ev.actions(0, t), s1 = ev.next_states(0, t);
    one_step += std::pow((predict(s, a) - s1) / sd_dy, 2) / 3.0;
    // Each member's normalised Δs; disagreement = the largest pairwise distance (1-D: max − min).
    std::vector<double> mu;
    for (int k = 0; k < 3; ++k) mu.push_back((predict(s, a, PredictMode::kMember, k) - s - mu_dy) / sd_dy);
    const double mean = (mu[0] + mu[1] + mu[2]) / 3.0;
    dis.push_back(*std::max_element(mu.begin(), mu.end()) - *std::min_element(mu.begin(), mu.end()));
    err.push_back(std::abs(mean - (s1 - s - mu_dy) / sd_dy));
  }
  EXPECT_NEAR(mm.model.one_step_mse, one_step, 1e-6 * (1 + one_step));
  for (int h = 1; h <= 3; ++h) {
    double sum = 0.0;
    int starts = 0;
    for (int t0 = 0; t0 + h <= 3; ++t0, ++starts) {
      double x = ev.states(0, t0);
      for (int k = 0; k < h; ++k) x = predict(x, ev.actions(0, t0 + k));
      sum += std::pow((x - ev.next_states(0, t0 + h - 1)) / sd_s, 2);
    }
    const double want = sum / starts;
    EXPECT_NEAR(mm.model.open_loop_mse[static_cast<std::size_t>(h - 1)], want, 1e-6 * (1 + want)) << "H = " << h;
  }
  const UncertaintyMetrics& u = mm.uncertainty;
  EXPECT_NEAR(u.mean_disagreement, (dis[0] + dis[1] + dis[2]) / 3.0, 1e-5);
  EXPECT_NEAR(u.mean_error, (err[0] + err[1] + err[2]) / 3.0, 1e-5);
  // Three transitions: the one whose error is above the median is the positive, so the AUC is
  // (rank of its disagreement − 1) / 2 and Spearman is that of the two rankings.
  const std::size_t top = static_cast<std::size_t>(std::max_element(err.begin(), err.end()) - err.begin());
  const auto below = std::count_if(dis.begin(), dis.end(), [&](double x) { return x < dis[top]; });
  EXPECT_DOUBLE_EQ(u.disagreement_error_auc, static_cast<double>(below) / 2.0);
  EXPECT_NEAR(u.disagreement_error_spearman, spearman_correlation(dis, err), 1e-12);
}

TEST(ModelMetrics, ClippedRolloutsAgainstHandComputedValues) {
  // The linear baseline s' = s + a + 0.5 rolled out with every predicted state clipped to the
  // training range of states and next states, [−1, 2], ± margin · 3 (starts are real states and
  // stay unclipped).
  const DatasetSplit split = hand_split();
  const SelfModel m = hand_model(split);
  MetricsOptions mo = hand_metrics_options();
  mo.clipped_rollouts = true;
  mo.clip_margin = 0.0;
  const double var_s = 0.5 + 1e-6;
  auto near = [](double got, double want) { EXPECT_NEAR(got, want, 1e-5 * std::max(1.0, std::abs(want))); };
  {
    const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
    ASSERT_TRUE(mm.linear_clipped && mm.model_clipped);
    // From 0: 1.5 (real 1), 3→2 (real 3), 1.5 (real 2); from 1: 2.5→2 (real 3), 1.5 (real 2);
    // from 3: 2.5→2 (real 2). H = 1: (0.25 + 1 + 0) / 3; H = 2: (1 + 0.25) / 2; H = 3: 0.25.
    near(mm.linear_clipped->open_loop_mse[0], (1.25 / 3.0) / var_s);
    near(mm.linear_clipped->open_loop_mse[1], 0.625 / var_s);
    near(mm.linear_clipped->open_loop_mse[2], 0.25 / var_s);
    EXPECT_EQ(mm.linear_clipped->one_step_mse, mm.linear.one_step_mse);  // one-step stays unclipped
    const nlohmann::json j = mm.to_json();
    EXPECT_TRUE(j.contains("model_clipped") && j.contains("linear_clipped"));
  }
  mo.clip_margin = 0.5;  // box [−2.5, 3.5]: no prediction reaches it
  {
    const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
    // The unclipped rollouts: H = 1: 0.25; H = 2: 0; H = 3: 0.25.
    near(mm.linear_clipped->open_loop_mse[0], 0.25 / var_s);
    near(mm.linear_clipped->open_loop_mse[1], 0.0);
    near(mm.linear_clipped->open_loop_mse[2], 0.25 / var_s);
  }
  mo.clip_margin = 1e9;  // a box nothing reaches: the clipped rollouts are the plain ones
  {
    const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
    EXPECT_EQ(mm.model_clipped->open_loop_mse, mm.model.open_loop_mse);
    EXPECT_EQ(mm.linear_clipped->open_loop_mse, mm.linear.open_loop_mse);
  }
  // Off by default: no clipped figures and no keys in the JSON.
  const ModelMetrics plain = evaluate_self_model(m, split.train, split.holdout, hand_metrics_options());
  EXPECT_FALSE(plain.model_clipped || plain.linear_clipped);
  EXPECT_FALSE(plain.to_json().contains("model_clipped"));
  mo.clip_margin = -0.1;
  EXPECT_THROW(evaluate_self_model(m, split.train, split.holdout, mo), ConfigError);
}

TEST(ModelMetrics, RandomMemberRolloutsStayWithinTheMembersAndRepeat) {
  const DatasetSplit split = hand_split();
  const SelfModel m = hand_model(split);
  MetricsOptions mo = hand_metrics_options();
  mo.random_member_rollouts = true;
  const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
  ASSERT_TRUE(mm.model_random_member);
  EXPECT_FALSE(mm.model_random_member_clipped);  // only with clipped_rollouts
  // H = 1 from each start (and the one-step error of each transition) is some member's own
  // prediction: the mean over columns lies between the means of the per-column smallest and
  // largest member errors.
  const Dataset& ev = split.holdout;
  const double sd_s = m.input_normalizer().stddev()(0), sd_dy = m.target_normalizer().stddev()(0);
  double lo = 0.0, hi = 0.0;
  for (Eigen::Index t = 0; t < ev.num_transitions(); ++t) {
    double e_min = 1e300, e_max = -1e300;
    for (int k = 0; k < m.ensemble_size(); ++k) {
      const Eigen::MatrixXd p = m.predict(ev.states.col(t), ev.actions.col(t), PredictMode::kMember, k);
      const double e = p(0, 0) - ev.next_states(0, t);
      e_min = std::min(e_min, e * e);
      e_max = std::max(e_max, e * e);
    }
    lo += e_min;
    hi += e_max;
  }
  const double n = static_cast<double>(ev.num_transitions());
  const double one = mm.model_random_member->one_step_mse * sd_dy * sd_dy * n;
  EXPECT_GE(one, lo * (1 - 1e-9));
  EXPECT_LE(one, hi * (1 + 1e-9));
  const double h1 = mm.model_random_member->open_loop_mse[0] * sd_s * sd_s * n;
  EXPECT_GE(h1, lo * (1 - 1e-9));
  EXPECT_LE(h1, hi * (1 + 1e-9));
  // A fixed stream: the same bytes again; the default figures and keys unchanged by the option.
  const ModelMetrics again = evaluate_self_model(m, split.train, split.holdout, mo);
  EXPECT_EQ(again.model_random_member->open_loop_mse, mm.model_random_member->open_loop_mse);
  EXPECT_EQ(again.model_random_member->one_step_mse, mm.model_random_member->one_step_mse);
  const ModelMetrics plain = evaluate_self_model(m, split.train, split.holdout, hand_metrics_options());
  EXPECT_EQ(plain.model.open_loop_mse, mm.model.open_loop_mse);
  EXPECT_FALSE(plain.model_random_member);
  EXPECT_FALSE(plain.to_json().contains("model_random_member"));
  EXPECT_TRUE(mm.to_json().contains("model_random_member"));
  // Members differ, so some draw differs from the ensemble mean somewhere.
  EXPECT_NE(mm.model_random_member->open_loop_mse, mm.model.open_loop_mse);
  // With clipped_rollouts and a box nothing reaches, the clipped figures are the plain ones
  // (the same draws), and the unclipped ones do not move.
  mo.clipped_rollouts = true;
  mo.clip_margin = 1e9;
  const ModelMetrics both = evaluate_self_model(m, split.train, split.holdout, mo);
  ASSERT_TRUE(both.model_random_member_clipped);
  EXPECT_EQ(both.model_random_member_clipped->open_loop_mse, both.model_random_member->open_loop_mse);
  EXPECT_EQ(both.model_random_member->open_loop_mse, mm.model_random_member->open_loop_mse);
  EXPECT_TRUE(both.to_json().contains("model_random_member_clipped"));
  // A box the rollouts reach changes the clipped figures only.
  mo.clip_margin = 0.0;
  const ModelMetrics tight = evaluate_self_model(m, split.train, split.holdout, mo);
  EXPECT_EQ(tight.model_random_member->open_loop_mse, mm.model_random_member->open_loop_mse);
}

TEST(ModelMetrics, RandomMemberRolloutsOfOneMemberAreTheModelsOwn) {
  const DatasetSplit split = hand_split();
  SelfModelOptions o;
  o.hidden = {8};
  o.ensemble = 1;
  o.max_epochs = 20;
  o.batch_size = 4;
  const SelfModel m = fit_self_model(split, o, 5);
  MetricsOptions mo = hand_metrics_options();
  mo.random_member_rollouts = true;
  const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
  ASSERT_TRUE(mm.model_random_member);
  EXPECT_EQ(mm.model_random_member->open_loop_mse, mm.model.open_loop_mse);
  EXPECT_EQ(mm.model_random_member->one_step_mse, mm.model.one_step_mse);
}
