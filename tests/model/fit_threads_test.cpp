// fit_self_model on 1, 2 and 3 threads: the same model bytes and the same fit summary (each
// member trains with its own stream and scratch; the epoch means are summed in member order).
#include "selfmodel/model/fit_threads.hpp"

#include <gtest/gtest.h>

#include "model/linear_system.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/self_model.hpp"

namespace selfmodel {
namespace {

struct Fit {
  std::string bytes;
  FitSummary summary;
  std::vector<std::pair<int, double>> progress;  // (epoch, mean hold-out loss) of every event
};

Fit fit(int threads, const SelfModelOptions& o, std::uint64_t seed) {
  static const test::LinearSystem sys = test::make_linear_system(4, 2, 11);
  Dataset d = test::make_linear_dataset(sys, 30, 25, 3);
  // Noise and a kink, so that members, epochs and early stopping differ from one another.
  Rng rng(9);
  for (Eigen::Index j = 0; j < d.next_states.cols(); ++j)
    for (Eigen::Index i = 0; i < d.next_states.rows(); ++i)
      d.next_states(i, j) += 0.05 * rng.normal() + 0.1 * std::abs(d.states(i, j));
  set_fit_threads(threads);
  Fit f;
  const SelfModel m = fit_self_model(
      d, o, seed,
      [&](const ProgressEvent& e) {
        f.progress.emplace_back(static_cast<int>(e.done), e.metrics.empty() ? 0.0 : e.metrics.back().second);
      },
      &f.summary);
  set_fit_threads(1);
  f.bytes = m.serialize();
  return f;
}

SelfModelOptions base() {
  SelfModelOptions o;
  o.hidden = {24, 24};
  o.ensemble = 5;
  o.batch_size = 64;
  o.max_epochs = 12;
  o.patience = 3;
  return o;
}

void expect_same(const Fit& a, const Fit& b) {
  EXPECT_EQ(a.bytes, b.bytes);
  EXPECT_EQ(a.summary.epochs, b.summary.epochs);
  EXPECT_EQ(a.summary.rollout_epochs, b.summary.rollout_epochs);
  EXPECT_EQ(a.summary.best_epoch, b.summary.best_epoch);
  EXPECT_EQ(a.summary.best_holdout_loss, b.summary.best_holdout_loss);
  EXPECT_EQ(a.summary.stop_reason, b.summary.stop_reason);
  EXPECT_EQ(a.summary.elites, b.summary.elites);
  EXPECT_EQ(a.summary.ensemble_holdout_loss, b.summary.ensemble_holdout_loss);
  EXPECT_EQ(a.progress, b.progress);
}

void expect_thread_count_invisible(const SelfModelOptions& o) {
  const Fit one = fit(1, o, 4);
  expect_same(one, fit(2, o, 4));
  expect_same(one, fit(3, o, 4));
  expect_same(one, fit(8, o, 4));  // more threads than members
  // Another seed fits another model (the comparison can fail).
  EXPECT_NE(one.bytes, fit(2, o, 5).bytes);
}

TEST(FitThreads, OneStepEnsembleWithBootstrapAndNoise) {
  SelfModelOptions o = base();
  o.input_noise = 0.01;
  expect_thread_count_invisible(o);
}

TEST(FitThreads, GaussianMembersWithElites) {
  SelfModelOptions o = base();
  o.member = MemberType::kGaussian;
  o.elites = 3;
  expect_thread_count_invisible(o);
}

TEST(FitThreads, MultiStepFitSelectedOnTheOpenLoopError) {
  SelfModelOptions o = base();
  o.rollout_loss.horizon = 5;
  o.rollout_loss.decay = 0.9;
  o.rollout_loss.warm_start_selection = WarmStartSelection::kOneStep;
  o.selection_horizon = 8;
  o.grad_clip = 10.0;
  const Fit one = fit(1, o, 4);
  ASSERT_EQ(one.summary.rollout_epochs.size(), 5u);  // the multi-step phase ran
  expect_thread_count_invisible(o);
}

TEST(FitThreads, RejectsFewerThanOne) {
  EXPECT_THROW(set_fit_threads(0), ConfigError);
  EXPECT_EQ(fit_threads(), 1);
}

}  // namespace
}  // namespace selfmodel
