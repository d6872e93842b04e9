// The multi-step (rollout) loss: finite-difference gradient check through time with masks at an
// episode end, H = 1 equal to the one-step MSE, the open-loop error by hand, the fit with the
// multi-step loss (determinism, warm start kept when it is the best), and h* on a model with a
// known drift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "model/linear_system.hpp"
#include "model/rollout_loss.hpp"
#include "nn/grad_check.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/nn/loss.hpp"

using namespace selfmodel;
using namespace selfmodel::rollout;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// Normalisers with given statistics (S state values, A actions).
struct Norms {
  RunningMeanStd in, dy;
};
Norms make_norms(Rng& rng, int s, int a) {
  Norms n{RunningMeanStd(s + a, 1e-6), RunningMeanStd(s, 1e-8)};
  VectorXd m_in(s + a), v_in(s + a), m_dy(s), v_dy(s);
  for (int i = 0; i < s + a; ++i) {
    m_in[i] = 0.3 * rng.normal();
    v_in[i] = 0.5 + rng.uniform(0, 1.5);
  }
  for (int i = 0; i < s; ++i) {
    m_dy[i] = 0.05 * rng.normal();
    v_dy[i] = 0.05 + rng.uniform(0, 0.2);
  }
  n.in.set_stats(m_in, v_in, 100.0);
  n.dy.set_stats(m_dy, v_dy, 100.0);
  return n;
}

// Two episodes (lengths 4 and 3) of random states and actions.
Dataset tiny_dataset(Rng& rng, int s, int a) {
  Dataset d;
  d.robot = "tiny";
  d.layout_signature = "tiny";
  for (int i = 0; i < s; ++i) d.state_names.push_back("x" + std::to_string(i));
  for (int i = 0; i < a; ++i) d.action_names.push_back("u" + std::to_string(i));
  d.control_dt = 0.01;
  const int n = 7;
  d.states = test::random_matrix(rng, s, n);
  d.actions = test::random_matrix(rng, a, n);
  d.next_states = d.states + 0.3 * test::random_matrix(rng, s, n);
  for (int t : {0, 1, 2, 4, 5}) d.states.col(t + 1) = d.next_states.col(t);  // within-episode continuity
  d.episode_begin = {0, 4, 7};
  d.terminated.assign(n, 0);
  return d;
}

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> inputs_of(const Dataset& d, const RunningMeanStd& in) {
  MatrixXd x(d.state_dim() + d.action_dim(), d.num_transitions());
  x.topRows(d.state_dim()) = d.states;
  x.bottomRows(d.action_dim()) = d.actions;
  MatrixXd y(x.rows(), x.cols());
  in.normalize(x, y);
  return y.cast<T>();
}

}  // namespace

TEST(RolloutLoss, GradientMatchesCentralDifferencesThroughTimeWithMasks) {
  Rng rng(3);
  const int s = 3, a = 2, horizon = 3;
  const Dataset d = tiny_dataset(rng, s, a);
  const Norms nm = make_norms(rng, s, a);
  const auto data = make_rollout_data<double>(d, inputs_of<double>(d, nm.in));
  const auto norms = Normalisers<double>::from(nm.in, nm.dy, s);
  ASSERT_EQ(data.remaining, (std::vector<std::int32_t>{4, 3, 2, 1, 3, 2, 1}));
  // Windows: full (0), cut by the episode end after 2 steps (2) and after 1 (3), next episode (4).
  const std::vector<std::int64_t> starts = {0, 2, 3, 4};
  const MlpSpec spec({s + a, 6, 5, s}, Activation::kTanh, Activation::kIdentity);
  for (int member = 0; member < 2; ++member) {  // two members: two independent networks
    Rng init(10 + member);
    Mlp<double> net(spec, init);
    for (double noise : {0.0, 0.1}) {
      for (double decay : {1.0, 0.5}) {
        RolloutWorkspace<double> ws(spec, s, horizon, 8);
        auto loss = [&]() {
          Rng nr(77);  // the same noise at every evaluation: the gradient treats it as a constant
          VectorXd g = VectorXd::Zero(net.num_params());
          return rollout_loss<double>(net, data, norms, starts.data(), 4, horizon, decay, noise, &nr, ws, g);
        };
        VectorXd grad = VectorXd::Zero(net.num_params());
        Rng nr(77);
        const double l = rollout_loss<double>(net, data, norms, starts.data(), 4, horizon, decay, noise, &nr, ws, grad);
        EXPECT_GT(l, 0.0);
        const VectorXd num = test::numeric_grad(net.params(), loss);
        EXPECT_LT(test::rel_err(grad, num), 1e-6) << "member " << member << " noise " << noise << " decay " << decay;
      }
    }
  }
}

TEST(RolloutLoss, MaskedStepsDoNotContribute) {
  // A window starting at an episode's last transition has one live step: its loss and gradient
  // equal those of the one-step loss of that transition, for any horizon.
  Rng rng(4);
  const int s = 3, a = 2;
  const Dataset d = tiny_dataset(rng, s, a);
  const Norms nm = make_norms(rng, s, a);
  const auto data = make_rollout_data<double>(d, inputs_of<double>(d, nm.in));
  const auto norms = Normalisers<double>::from(nm.in, nm.dy, s);
  const MlpSpec spec({s + a, 6, s}, Activation::kSilu, Activation::kIdentity);
  Rng init(5);
  const Mlp<double> net(spec, init);
  const std::int64_t start[] = {3};
  RolloutWorkspace<double> w1(spec, s, 1, 1), w5(spec, s, 5, 1);
  VectorXd g1 = VectorXd::Zero(net.num_params()), g5 = g1;
  const double l1 = rollout_loss<double>(net, data, norms, start, 1, 1, 1.0, 0.0, nullptr, w1, g1);
  const double l5 = rollout_loss<double>(net, data, norms, start, 1, 5, 1.0, 0.0, nullptr, w5, g5);
  // The loss is normalised by Σ_h ρ^(h−1) = 5 over the window's steps, of which one is live.
  EXPECT_NEAR(l5 * 5, l1, 1e-12);
  EXPECT_LT(test::rel_err(g5 * 5, g1), 1e-12);
}

TEST(RolloutLoss, OneStepHorizonEqualsTheOneStepMse) {
  Rng rng(6);
  const int s = 3, a = 2;
  const Dataset d = tiny_dataset(rng, s, a);
  const Norms nm = make_norms(rng, s, a);
  const Eigen::MatrixXf X = inputs_of<float>(d, nm.in);
  MatrixXd yd(s, d.num_transitions());
  nm.dy.normalize(MatrixXd(d.next_states - d.states), yd);
  const Eigen::MatrixXf Y = yd.cast<float>();
  const auto data = make_rollout_data<float>(d, X);
  const auto norms = Normalisers<float>::from(nm.in, nm.dy, s);
  const MlpSpec spec({s + a, 8, s}, Activation::kSilu, Activation::kIdentity);
  Rng init(7);
  const Mlp<float> net(spec, init);
  const std::vector<std::int64_t> starts = {0, 1, 2, 3, 4, 5, 6};
  RolloutWorkspace<float> ws(spec, s, 1, 7);
  Eigen::VectorXf g_roll = Eigen::VectorXf::Zero(net.num_params()), g_mse = g_roll;
  const double l_roll = rollout_loss<float>(net, data, norms, starts.data(), 7, 1, 0.9, 0.0, nullptr, ws, g_roll);
  MlpWorkspace<float> mws(spec, 7);
  Eigen::MatrixXf dy(s, 7);
  const double l_mse = mse_loss(net.forward(X, mws), Y, dy);
  net.backward(mws, dy, g_mse);
  EXPECT_NEAR(l_roll, l_mse, 1e-5 * l_mse);
  EXPECT_LT((g_roll - g_mse).norm(), 1e-4 * g_mse.norm());
}

TEST(RolloutLoss, OpenLoopErrorByHand) {
  // The zero network predicts Δs = μ_Δ each step; the error after h steps is then known.
  Rng rng(8);
  const int s = 2, a = 1;
  const Dataset d = tiny_dataset(rng, s, a);
  const Norms nm = make_norms(rng, s, a);
  const auto data = make_rollout_data<double>(d, inputs_of<double>(d, nm.in));
  const auto norms = Normalisers<double>::from(nm.in, nm.dy, s);
  const MlpSpec spec({s + a, 4, s}, Activation::kTanh, Activation::kIdentity);
  const Mlp<double> zero(spec);  // all parameters 0: output 0
  RolloutWorkspace<double> ws(spec, s, 2, 16);
  double sum = 0.0, count = 0.0;
  const VectorXd mu = nm.dy.mean(), inv = nm.dy.stddev().cwiseInverse();
  for (int t = 0; t < 7; ++t) {
    const int remaining = t < 4 ? 4 - t : 7 - t;
    for (int h = 1; h <= std::min(2, remaining); ++h) {
      const VectorXd pred = d.states.col(t) + h * mu;
      sum += (pred - d.next_states.col(t + h - 1)).cwiseProduct(inv).squaredNorm() / s;
      count += 1;
    }
  }
  EXPECT_NEAR(open_loop_error<double>(zero, data, norms, 2, 1, ws), sum / count, 1e-12);
}

namespace {
SelfModelOptions multi_options() {
  SelfModelOptions o;
  o.hidden = {32, 32};
  o.ensemble = 2;
  o.max_epochs = 15;
  o.patience = 5;
  o.rollout_loss.horizon = 4;
  o.rollout_loss.decay = 0.8;
  o.selection_horizon = 6;
  o.grad_clip = 10.0;
  return o;
}
}  // namespace

TEST(RolloutFit, SameSeedSameBytesDifferentSeedsDiffer) {
  const auto sys = test::make_linear_system(3, 2, 1);
  const Dataset d = test::make_linear_dataset(sys, 30, 20, 2);
  const SelfModelOptions o = multi_options();
  FitSummary fa;
  const SelfModel a = fit_self_model(d, o, 5, {}, &fa), b = fit_self_model(d, o, 5), c = fit_self_model(d, o, 6);
  for (int k = 0; k < a.ensemble_size(); ++k) {
    const auto pa = a.member(k).params(), pb = b.member(k).params(), pc = c.member(k).params();
    EXPECT_EQ(0, std::memcmp(pa.data(), pb.data(), sizeof(float) * pa.size()));
    EXPECT_NE(0, std::memcmp(pa.data(), pc.data(), sizeof(float) * pa.size()));
  }
  EXPECT_EQ(fa.loss, "open_loop");
  EXPECT_EQ(fa.selection_horizon, 6);
  ASSERT_EQ(fa.rollout_epochs.size(), 2u);
  EXPECT_GT(fa.rollout_epochs[0], 0);
  EXPECT_EQ(a.info()["options"]["rollout_loss"]["horizon"], 4);
}

TEST(RolloutFit, OneStepOptionsKeepTheirBytes) {
  // rollout_loss.horizon = 1, selection_horizon = 1 and no input noise are today's fit: the
  // same members and the same info JSON as a fit that never heard of them.
  const auto sys = test::make_linear_system(3, 2, 1);
  const Dataset d = test::make_linear_dataset(sys, 20, 20, 2);
  SelfModelOptions o;
  o.hidden = {16};
  o.ensemble = 2;
  o.max_epochs = 10;
  FitSummary f;
  const SelfModel m = fit_self_model(d, o, 9, {}, &f);
  EXPECT_FALSE(m.info()["options"].contains("rollout_loss"));
  EXPECT_FALSE(m.info()["options"].contains("selection_horizon"));
  EXPECT_FALSE(f.to_json().contains("rollout_epochs"));
  EXPECT_EQ(f.loss, "mse");
}

TEST(RolloutFit, WarmStartKeepsTheOneStepWeightsUnlessBeaten) {
  // The multi-step phase starts from the one-step phase's best weights and keeps them unless an
  // H-step epoch lowers the selection error: the kept loss is never above the one-step fit's.
  const auto sys = test::make_linear_system(3, 2, 1);
  const Dataset d = test::make_linear_dataset(sys, 30, 20, 2);
  SelfModelOptions o = multi_options();
  FitSummary f;
  const SelfModel m = fit_self_model(d, o, 5, {}, &f);
  for (std::size_t k = 0; k < f.best_epoch.size(); ++k) EXPECT_NE(f.best_epoch[k], 0);
  // Each member's kept loss is no worse than the best of its one-step phase: re-fit without
  // the multi-step phase and compare the selection losses.
  SelfModelOptions one = o;
  one.rollout_loss.horizon = 1;
  FitSummary f1;
  fit_self_model(d, one, 5, {}, &f1);
  for (std::size_t k = 0; k < f.best_holdout_loss.size(); ++k)
    EXPECT_LE(f.best_holdout_loss[k], f1.best_holdout_loss[k] + 1e-12);
}

TEST(RolloutFit, GaussianMembersWithMultiStepAreRefused) {
  SelfModelOptions o;
  o.member = MemberType::kGaussian;
  o.rollout_loss.horizon = 3;
  EXPECT_THROW(o.validate(), ConfigError);
  o.rollout_loss.horizon = 1;
  o.selection_horizon = 5;
  EXPECT_THROW(o.validate(), ConfigError);
}

TEST(TrustedHorizon, KnownDriftGivesItsHorizon) {
  // A model whose error grows as 0.01 h² against a linear model at a constant 0.3: below 0.5
  // and below the linear model while 0.01 h² < 0.3, i.e. up to h = 5 (0.25 < 0.3 < 0.36).
  std::vector<double> model, linear;
  for (int h = 1; h <= 100; ++h) {
    model.push_back(0.01 * h * h);
    linear.push_back(0.3);
  }
  EXPECT_EQ(trusted_horizon(model, linear, 0.5), 5);
  EXPECT_EQ(trusted_horizon(model, linear, 0.2), 4);  // 0.16 < 0.2 < 0.25
  model[0] = 0.4;                                       // worse than linear at once
  EXPECT_EQ(trusted_horizon(model, linear, 0.5), 0);
  EXPECT_THROW(trusted_horizon(model, {0.1}, 0.5), ConfigError);
}

TEST(TrustedHorizon, EvaluateFindsTheDriftOfAPerturbedModel) {
  // Fit on a linear system, then measure h* on held-out episodes: it is a whole number within
  // the rollout length, and the curves it is computed from are those in the JSON.
  const auto sys = test::make_linear_system(3, 2, 1);
  const Dataset train = test::make_linear_dataset(sys, 30, 30, 2);
  const Dataset eval = test::make_linear_dataset(sys, 10, 30, 3);
  SelfModelOptions o;
  o.hidden = {32};
  o.ensemble = 2;
  o.max_epochs = 40;
  const SelfModel m = fit_self_model(train, o, 1);
  MetricsOptions mo;
  mo.horizons = {1, 10, 25};
  const ModelMetrics mm = evaluate_self_model(m, train, eval, mo);
  ASSERT_EQ(mm.model_curve.size(), 25u);
  EXPECT_EQ(mm.trusted_horizon, trusted_horizon(mm.model_curve, mm.linear_curve, 0.5));
  EXPECT_GE(mm.trusted_horizon, 0);
  EXPECT_LE(mm.trusted_horizon, 25);
  EXPECT_EQ(mm.to_json()["trusted_horizon"]["h_star"], mm.trusted_horizon);
  EXPECT_NEAR(mm.model_curve[9], mm.model.open_loop_mse[1], 1e-12);
}

TEST(RolloutFit, OneStepWarmStartSelectionIsTheOneStepFit) {
  // warm_start_selection: one_step: the warm start early-stops on the one-step MSE, exactly as a
  // one-step fit; members whose multi-step epochs never beat it keep the one-step fit's weights.
  const auto sys = test::make_linear_system(3, 2, 1);
  const Dataset d = test::make_linear_dataset(sys, 30, 20, 2);
  SelfModelOptions o = multi_options();
  o.rollout_loss.warm_start_selection = WarmStartSelection::kOneStep;
  SelfModelOptions one;
  one.hidden = o.hidden;
  one.ensemble = o.ensemble;
  one.max_epochs = o.max_epochs;
  one.patience = o.patience;
  one.grad_clip = o.grad_clip;
  FitSummary f, f1;
  const SelfModel m = fit_self_model(d, o, 5, {}, &f);
  const SelfModel m1 = fit_self_model(d, one, 5, {}, &f1);
  EXPECT_EQ(f.epochs, f1.epochs);
  EXPECT_EQ(m.info()["options"]["rollout_loss"]["warm_start_selection"], "one_step");
  for (int k = 0; k < m.ensemble_size(); ++k) {
    if (f.best_epoch[static_cast<std::size_t>(k)] > 0) {  // kept the warm start
      EXPECT_EQ(f.best_epoch[static_cast<std::size_t>(k)], f1.best_epoch[static_cast<std::size_t>(k)]);
      const auto a = m.member(k).params(), b = m1.member(k).params();
      EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(float) * a.size()));
    }
  }
}
