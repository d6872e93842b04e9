// SelfModel: recovery of a known linear system, determinism, prediction modes, files.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "model/linear_system.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"

using namespace selfmodel;

namespace {

SelfModelOptions small_options() {
  SelfModelOptions o;
  o.hidden = {32, 32};
  o.ensemble = 3;
  o.batch_size = 64;
  o.max_epochs = 30;
  o.patience = 5;
  return o;
}

const test::LinearSystem& system4() {
  static const test::LinearSystem sys = test::make_linear_system(4, 2, 11);
  return sys;
}

std::filesystem::path temp_file(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("selfmodel_self_model_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

const SelfModel& small_model() {
  static const SelfModel m =
      fit_self_model(test::make_linear_dataset(system4(), 20, 25, 3), small_options(), 42);
  return m;
}

}  // namespace

TEST(SelfModel, RecoversAKnownLinearSystem) {
  // With identity activations the network is linear, so the fit must find A and B themselves.
  SelfModelOptions o;
  o.hidden = {16};
  o.activation = Activation::kIdentity;
  o.ensemble = 1;
  o.batch_size = 64;
  o.max_epochs = 300;
  o.patience = 30;
  o.weight_decay = 0.0;
  const Dataset d = test::make_linear_dataset(system4(), 40, 25, 5);
  FitSummary sum;
  const SelfModel m = fit_self_model(d, o, 1, {}, &sum);
  EXPECT_LT(sum.ensemble_holdout_loss, 1e-4);
  // Jacobian by finite differences at fresh points equals [A B].
  Rng rng(9);
  Eigen::MatrixXd s(4, 1), a(2, 1);
  for (int i = 0; i < 4; ++i) s(i, 0) = rng.normal();
  for (int i = 0; i < 2; ++i) a(i, 0) = rng.uniform(-1, 1);
  const double h = 0.1;
  for (int j = 0; j < 6; ++j) {
    Eigen::MatrixXd sp = s, ap = a;
    if (j < 4) sp(j, 0) += h; else ap(j - 4, 0) += h;
    const Eigen::VectorXd col = (m.predict(sp, ap) - m.predict(s, a)) / h;
    const Eigen::VectorXd truth = j < 4 ? Eigen::VectorXd(system4().A.col(j))
                                        : Eigen::VectorXd(system4().B.col(j - 4));
    EXPECT_LT((col - truth).cwiseAbs().maxCoeff(), 0.02) << "column " << j;
  }
  // And the default nonlinear ensemble also fits it well and beats both baselines' no-change one.
  const SelfModel n = fit_self_model(d, small_options(), 1);
  const DatasetSplit split = split_for_fit(d, small_options(), 1);
  const ModelMetrics mm = evaluate_self_model(n, split.train, split.holdout);
  EXPECT_LT(mm.model.one_step_mse, 0.02);
  EXPECT_LT(mm.model.one_step_mse, 0.1 * mm.no_change.one_step_mse);
  // The linear baseline is exact on a linear system.
  EXPECT_LT(mm.linear.one_step_mse, 1e-8);
}

TEST(SelfModel, FitIsDeterministicForASeed) {
  const Dataset d = test::make_linear_dataset(system4(), 10, 20, 3);
  SelfModelOptions o = small_options();
  o.max_epochs = 5;
  const std::string a = fit_self_model(d, o, 7).serialize();
  const std::string b = fit_self_model(d, o, 7).serialize();
  const std::string c = fit_self_model(d, o, 8).serialize();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SelfModel, HoldoutEpisodesAreTheSplitsAndNeverTrainedOn) {
  const Dataset d = test::make_linear_dataset(system4(), 20, 10, 3);
  SelfModelOptions o = small_options();
  o.max_epochs = 2;
  o.holdout_fraction = 0.2;
  FitSummary sum;
  fit_self_model(d, o, 4, {}, &sum);
  const DatasetSplit split = split_for_fit(d, o, 4);
  EXPECT_EQ(sum.holdout_episodes, split.holdout_episodes);
  EXPECT_EQ(sum.train_episodes, split.train_episodes);
  EXPECT_EQ(sum.train_transitions, split.train.num_transitions());
  EXPECT_EQ(sum.holdout_transitions, 40);
  for (int e : sum.holdout_episodes)
    EXPECT_EQ(std::count(sum.train_episodes.begin(), sum.train_episodes.end(), e), 0);
  // The normalisers come from the training episodes only.
  const SelfModel m = fit_self_model(split, o, 4);
  Eigen::MatrixXd in(6, split.train.num_transitions());
  in << split.train.states, split.train.actions;
  EXPECT_LT((m.input_normalizer().mean() - in.rowwise().mean()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SelfModel, PredictModesAgree) {
  const SelfModel& m = small_model();
  ASSERT_EQ(m.ensemble_size(), 3);
  Rng rng(3);
  const int b = 37;
  Eigen::MatrixXd s(4, b), a(2, b);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < 4; ++i) s(i, j) = rng.normal();
    for (int i = 0; i < 2; ++i) a(i, j) = rng.uniform(-1, 1);
  }
  PredictWorkspace ws;
  m.prepare(ws, 64);
  Eigen::MatrixXd mean(4, b), k0(4, b), k1(4, b), k2(4, b), rnd(4, b), spread(4, b), mean2(4, b);
  m.predict(s, a, mean, ws, PredictMode::kMean);
  m.predict(s, a, k0, ws, PredictMode::kMember, 0);
  m.predict(s, a, k1, ws, PredictMode::kMember, 1);
  m.predict(s, a, k2, ws, PredictMode::kMember, 2);
  EXPECT_LT((mean - (k0 + k1 + k2) / 3.0).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_GT((k0 - k1).cwiseAbs().maxCoeff(), 1e-6);  // members differ (own init, bootstrap)
  Rng draw(17);
  m.predict(s, a, rnd, ws, PredictMode::kRandomMember, 0, &draw);
  Rng replay(17);
  std::vector<int> used(3, 0);
  for (int j = 0; j < b; ++j) {
    const int k = static_cast<int>(replay.uniform_int(3));
    ++used[static_cast<std::size_t>(k)];
    const Eigen::MatrixXd& ref = k == 0 ? k0 : k == 1 ? k1 : k2;
    EXPECT_LT((rnd.col(j) - ref.col(j)).cwiseAbs().maxCoeff(), 1e-9) << "column " << j;
  }
  for (int c : used) EXPECT_GT(c, 0);
  m.predict_with_spread(s, a, mean2, spread, ws);
  EXPECT_LT((mean2 - mean).cwiseAbs().maxCoeff(), 1e-6);  // float sums in another order
  const Eigen::MatrixXd var = ((k0 - mean).array().square() + (k1 - mean).array().square() +
                               (k2 - mean).array().square()) / 3.0;
  EXPECT_LT((spread.array().square() - var.array()).abs().maxCoeff(), 1e-5);
  // In-place stepping (next_states is the states matrix) gives the same result.
  Eigen::MatrixXd inplace = s;
  m.predict(inplace, a, inplace, ws, PredictMode::kMean);
  EXPECT_EQ(inplace, mean);
  // Columns are independent: one column alone predicts the same as within the batch.
  Eigen::MatrixXd one(4, 1);
  m.predict(s.col(5), a.col(5), one, ws, PredictMode::kMember, 1);
  EXPECT_LT((one.col(0) - k1.col(5)).cwiseAbs().maxCoeff(), 1e-9);
  // Larger batches than prepared are handled (the workspace grows).
  Eigen::MatrixXd big_s = s.replicate(1, 3), big_a = a.replicate(1, 3), big(4, 3 * b);
  m.predict(big_s, big_a, big, ws, PredictMode::kMean);
  EXPECT_LT((big.rightCols(b) - mean).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SelfModel, PredictRejectsBadArguments) {
  const SelfModel& m = small_model();
  PredictWorkspace ws;
  Eigen::MatrixXd s(4, 2), a(2, 2), out(4, 2), bad_a(3, 2);
  s.setZero();
  a.setZero();
  EXPECT_THROW(m.predict(s, bad_a, out, ws), ConfigError);
  EXPECT_THROW(m.predict(s, a, out, ws, PredictMode::kMember, 3), ConfigError);
  EXPECT_THROW(m.predict(s, a, out, ws, PredictMode::kRandomMember), ConfigError);
  SelfModel empty;
  EXPECT_THROW(empty.predict(s, a, out, ws), ConfigError);
}

TEST(SelfModel, SaveLoadRoundTripAndRefusals) {
  const SelfModel& m = small_model();
  const auto path = temp_file("m.model");
  save_self_model(path, m);
  const SelfModel l = load_self_model(path);
  EXPECT_EQ(l.serialize(), m.serialize());
  Eigen::MatrixXd s = Eigen::MatrixXd::Ones(4, 3), a = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_EQ(l.predict(s, a), m.predict(s, a));
  EXPECT_EQ(l.layout_signature(), "linear-test");
  EXPECT_EQ(l.state_names(), m.state_names());

  const std::string bytes = read_file(path);
  auto expect_format_error = [&](const std::string& data, const std::string& needle) {
    try {
      SelfModel::deserialize(data, "x.model");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_format_error(bytes.substr(0, bytes.size() - 100), "truncated");
  expect_format_error(bytes.substr(0, 10), "too short");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 1);
  expect_format_error(flipped, "CRC");
  std::string magic = bytes;
  magic[0] = 'X';
  expect_format_error(magic, "magic");
  std::string version = bytes;
  version[8] = 9;
  expect_format_error(version, "version");
  // An MLP file is not a self-model file.
  expect_format_error(std::string("SMMLP\r\n\x1a") + std::string(40, '\0'), "magic");
  EXPECT_THROW(load_self_model(temp_file("missing.model")), IoError);
}

TEST(SelfModel, LayoutMismatchIsAnError) {
  const SelfModel& m = small_model();
  EXPECT_NO_THROW(m.check_layout("linear-test", "a robot"));
  EXPECT_THROW(m.check_layout("other-layout", "a robot"), ConfigError);
  // Evaluating on data of another layout is refused too.
  const Dataset other = test::make_linear_dataset(system4(), 3, 10, 3, "other-layout");
  EXPECT_THROW(evaluate_self_model(m, other, other), ConfigError);
}

TEST(SelfModel, BadOptionsAreRejected) {
  const Dataset d = test::make_linear_dataset(system4(), 5, 10, 3);
  SelfModelOptions o = small_options();
  o.activation = static_cast<Activation>(9);  // outside the enum (a bad cast)
  EXPECT_THROW(fit_self_model(d, o, 1), ConfigError);
  o = small_options();
  o.ensemble = 0;
  EXPECT_THROW(fit_self_model(d, o, 1), ConfigError);
  o = small_options();
  o.hidden = {};
  EXPECT_THROW(fit_self_model(d, o, 1), ConfigError);
  o = small_options();
  o.holdout_fraction = 1.0;
  EXPECT_THROW(fit_self_model(d, o, 1), ConfigError);
}

TEST(ModelMetrics, BaselinesAndHorizonsOnALinearSystem) {
  const Dataset d = test::make_linear_dataset(system4(), 20, 25, 3);
  const DatasetSplit split = split_for_fit(d, small_options(), 42);
  const SelfModel& m = small_model();
  MetricsOptions mo;
  mo.horizons = {1, 5, 25, 50};
  const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout, mo);
  ASSERT_EQ(mm.model.open_loop_mse.size(), 4u);
  EXPECT_EQ(mm.open_loop_starts[0], split.holdout.num_episodes() * 5);  // stride 5 in 25 steps
  EXPECT_EQ(mm.open_loop_starts[2], split.holdout.num_episodes());     // only t0 = 0 reaches 25
  EXPECT_EQ(mm.open_loop_starts[3], 0);
  EXPECT_TRUE(std::isnan(mm.model.open_loop_mse[3]));
  // H = 1 open loop from every 5th step is a subset of the one-step errors: both finite, small.
  EXPECT_LT(mm.model.open_loop_mse[0], mm.no_change.open_loop_mse[0]);
  EXPECT_LT(mm.linear.open_loop_mse[2], 1e-8);
  EXPECT_GT(mm.disagreement[1], 0.0);
  const nlohmann::json j = mm.to_json();
  EXPECT_TRUE(j["model"]["one_step_mse_per_channel"].contains("x0"));
  // The per-value open-loop errors average to the overall one.
  ASSERT_EQ(mm.model.open_loop_mse_per_channel.size(), 4u);
  double mean = 0.0;
  for (double v : mm.model.open_loop_mse_per_channel[1]) mean += v / 4.0;
  EXPECT_NEAR(mean, mm.model.open_loop_mse[1], 1e-12);
  EXPECT_TRUE(j["linear"]["open_loop_mse_per_channel"][1].contains("x3"));
}
