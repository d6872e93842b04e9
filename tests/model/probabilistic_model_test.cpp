// Probabilistic (gaussian) self-model members and elites: calibration on data with known noise,
// prediction paths use the mean head, predict_members fills σ, determinism, file versions 1 and
// 2, elite selection, options, and the imagined env's refusal of max_sigma without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "model/linear_system.hpp"
#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/model/self_model.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;
using Eigen::Index;

namespace {

const test::LinearSystem& system4() {
  static const test::LinearSystem sys = test::make_linear_system(4, 2, 11);
  return sys;
}

SelfModelOptions gaussian_options() {
  SelfModelOptions o;
  o.hidden = {32, 32};
  o.ensemble = 3;
  o.batch_size = 64;
  o.max_epochs = 60;
  o.patience = 10;
  o.member = MemberType::kGaussian;
  return o;
}

/// The linear system with N(0, noise²) added to every next-state value.
Dataset noisy_dataset(double noise, int episodes, std::uint64_t seed) {
  Dataset d = test::make_linear_dataset(system4(), episodes, 25, seed);
  Rng rng(seed + 1000);
  for (Index j = 0; j < d.next_states.cols(); ++j)
    for (Index i = 0; i < d.next_states.rows(); ++i) d.next_states(i, j) += noise * rng.normal();
  return d;
}

const SelfModel& gaussian_model() {
  static const SelfModel m = fit_self_model(noisy_dataset(0.05, 80, 3), gaussian_options(), 42);
  return m;
}

std::uint32_t file_version(const std::string& bytes) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, 4);  // little-endian hosts only, as the files are
  return v;
}

void random_batch(Rng& rng, int b, Eigen::MatrixXd& s, Eigen::MatrixXd& a) {
  s.resize(4, b);
  a.resize(2, b);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < 4; ++i) s(i, j) = rng.normal();
    for (int i = 0; i < 2; ++i) a(i, j) = rng.uniform(-1, 1);
  }
}

}  // namespace

TEST(GaussianSelfModel, LearnsTheNoiseLevelOfTheData) {
  const SelfModel& m = gaussian_model();
  ASSERT_TRUE(m.probabilistic());
  EXPECT_EQ(m.member_type(), MemberType::kGaussian);
  EXPECT_EQ(m.spec().output_dim(), 8);  // mean and raw log-variance of 4 values
  // The true σ of each normalised Δs value is noise / std(Δs); the members' σ must match it.
  const Eigen::VectorXd truth = 0.05 * m.target_normalizer().stddev().cwiseInverse();
  Rng rng(9);
  Eigen::MatrixXd s, a;
  random_batch(rng, 200, s, a);
  PredictWorkspace ws;
  MemberPredictions mp;
  m.predict_members(s, a, mp, ws);
  ASSERT_EQ(mp.stddev.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    for (int i = 0; i < 4; ++i) {
      Eigen::VectorXf r = mp.stddev[k].row(i).leftCols(mp.cols).transpose();
      std::vector<float> v(r.data(), r.data() + r.size());
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      const double median = v[v.size() / 2];
      EXPECT_GT(median, 0.75 * truth[i]) << "member " << k << " value " << i;
      EXPECT_LT(median, 1.25 * truth[i]) << "member " << k << " value " << i;
    }
  // The learned bounds stay ordered and moved from their initial values.
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE((m.min_logvar(k).array() < m.max_logvar(k).array()).all());
    EXPECT_NE(m.max_logvar(k)[0], static_cast<float>(kGaussianMaxLogvarInit));
  }
  EXPECT_THROW(m.max_logvar(3), ConfigError);
}

TEST(GaussianSelfModel, PredictPathsUseTheMeanHead) {
  const SelfModel& m = gaussian_model();
  Rng rng(4);
  Eigen::MatrixXd s, a;
  random_batch(rng, 23, s, a);
  PredictWorkspace ws;
  MemberPredictions mp;
  m.predict_members(s, a, mp, ws);
  ASSERT_EQ(mp.cols, 23);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(4, 23);
  for (int k = 0; k < 3; ++k) {
    Eigen::MatrixXd member(4, 23), composed(4, 23);
    m.predict(s, a, member, ws, PredictMode::kMember, k);
    m.compose_next(s, mp.mean[static_cast<std::size_t>(k)].leftCols(23), composed);
    EXPECT_LT((member - composed).cwiseAbs().maxCoeff(), 1e-9) << "member " << k;
    // The mean head is the network's first S outputs.
    Eigen::MatrixXd sa(6, 23);
    sa << s, a;
    const Eigen::MatrixXf x = ((sa.colwise() - m.input_normalizer().mean()).array().colwise() /
                               m.input_normalizer().stddev().array())
                                  .matrix()
                                  .cast<float>();
    const Eigen::MatrixXf y = m.member(k).predict(x);
    EXPECT_LT((y.topRows(4) - mp.mean[static_cast<std::size_t>(k)].leftCols(23))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-5);
    Eigen::MatrixXf lv(4, 23);
    soft_bounded_logvar(y.bottomRows(4), m.max_logvar(k), m.min_logvar(k), lv);
    EXPECT_LT(((0.5f * lv.array()).exp().matrix() - mp.stddev[static_cast<std::size_t>(k)].leftCols(23))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-5);
    sum += member;
  }
  Eigen::MatrixXd mean(4, 23), spread(4, 23), mean2(4, 23), rnd(4, 23);
  m.predict(s, a, mean, ws, PredictMode::kMean);
  EXPECT_LT((mean - sum / 3.0).cwiseAbs().maxCoeff(), 1e-5);
  m.predict_with_spread(s, a, mean2, spread, ws);
  EXPECT_LT((mean2 - mean).cwiseAbs().maxCoeff(), 1e-6);
  Rng draw(2);
  m.predict(s, a, rnd, ws, PredictMode::kRandomMember, 0, &draw);
  EXPECT_TRUE(rnd.allFinite());
}

TEST(GaussianSelfModel, DeterministicMembersReportZeroStddev) {
  SelfModelOptions o = gaussian_options();
  o.member = MemberType::kDeterministic;
  o.max_epochs = 3;
  const SelfModel m = fit_self_model(noisy_dataset(0.05, 10, 3), o, 1);
  EXPECT_FALSE(m.probabilistic());
  EXPECT_EQ(m.spec().output_dim(), 4);
  EXPECT_THROW(m.max_logvar(0), ConfigError);
  Rng rng(1);
  Eigen::MatrixXd s, a;
  random_batch(rng, 5, s, a);
  PredictWorkspace ws;
  MemberPredictions mp;
  m.predict_members(s, a, mp, ws);
  for (const auto& sd : mp.stddev) EXPECT_EQ(sd.leftCols(5).cwiseAbs().maxCoeff(), 0.0f);
}

TEST(GaussianSelfModel, FitIsDeterministicAndFilesRoundTrip) {
  const Dataset d = noisy_dataset(0.05, 10, 3);
  SelfModelOptions o = gaussian_options();
  o.max_epochs = 4;
  const std::string a = fit_self_model(d, o, 7).serialize();
  const std::string b = fit_self_model(d, o, 7).serialize();
  const std::string c = fit_self_model(d, o, 8).serialize();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(file_version(a), 2u);
  const SelfModel l = SelfModel::deserialize(a, "g.model");
  EXPECT_TRUE(l.probabilistic());
  EXPECT_EQ(l.serialize(), a);
  const SelfModel orig = SelfModel::deserialize(a);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(l.max_logvar(k), orig.max_logvar(k));
    EXPECT_EQ(l.min_logvar(k), orig.min_logvar(k));
  }
  // Truncation inside the bounds is refused, naming the file.
  try {
    SelfModel::deserialize(a.substr(0, a.size() - 9), "g.model");
    ADD_FAILURE() << "accepted a truncated file";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("g.model"), std::string::npos) << e.what();
  }
  // Deterministic fits keep writing version 1 (their bytes are unchanged by gaussian members).
  SelfModelOptions det = o;
  det.member = MemberType::kDeterministic;
  const std::string dv = fit_self_model(d, det, 7).serialize();
  EXPECT_EQ(file_version(dv), 1u);
  EXPECT_EQ(dv.find("\"member\""), std::string::npos);
  EXPECT_EQ(dv.find("\"elites\""), std::string::npos);
  EXPECT_NE(a.find("\"member\":\"gaussian\""), std::string::npos);
}

TEST(GaussianSelfModel, VersionOneFileOfTheOldCodeStillLoads) {
  // Written by selfmodel-train-model at commit e05a62c (before gaussian members):
  // hopper, 400 transitions, model.hidden=[8], model.ensemble=2, model.max_epochs=3, seed 100.
  const std::string path = std::string(SELFMODEL_TEST_DATA_DIR) + "/self_model_v1_hopper_tiny.smself";
  const std::string bytes = read_file(path);
  ASSERT_EQ(file_version(bytes), 1u);
  const SelfModel m = load_self_model(path);
  EXPECT_FALSE(m.probabilistic());
  EXPECT_EQ(m.ensemble_size(), 2);
  EXPECT_EQ(m.state_dim(), 11);
  EXPECT_EQ(m.robot(), "hopper");
  // Re-serialising reproduces the old file byte for byte.
  EXPECT_EQ(m.serialize(), bytes);
  const Eigen::MatrixXd next = m.predict(Eigen::MatrixXd::Zero(11, 2), Eigen::MatrixXd::Zero(3, 2));
  EXPECT_TRUE(next.allFinite());
  // Another version number is refused, naming the current one.
  std::string v9 = bytes;
  v9[8] = 9;
  try {
    SelfModel::deserialize(v9, "x.model");
    ADD_FAILURE() << "accepted version 9";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("version 9 (expected 2)"), std::string::npos) << e.what();
  }
}

TEST(GaussianSelfModel, ElitesAreTheMembersOfLowestHoldoutLoss) {
  const Dataset d = noisy_dataset(0.05, 12, 5);
  for (MemberType type : {MemberType::kDeterministic, MemberType::kGaussian}) {
    SelfModelOptions o = gaussian_options();
    o.member = type;
    o.ensemble = 5;
    o.max_epochs = 6;
    FitSummary all_sum, elite_sum;
    const SelfModel all = fit_self_model(d, o, 3, {}, &all_sum);
    o.elites = 3;
    const SelfModel elite = fit_self_model(d, o, 3, {}, &elite_sum);
    ASSERT_EQ(all.ensemble_size(), 5);
    ASSERT_EQ(elite.ensemble_size(), 3);
    EXPECT_EQ(all_sum.elites, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(elite_sum.loss, type == MemberType::kGaussian ? "nll" : "mse");
    // Every member trains on its own streams, so the K losses are those of the full fit.
    EXPECT_EQ(elite_sum.best_holdout_loss, all_sum.best_holdout_loss);
    ASSERT_EQ(elite_sum.best_holdout_loss.size(), 5u);
    ASSERT_EQ(elite_sum.elites.size(), 3u);
    EXPECT_TRUE(std::is_sorted(elite_sum.elites.begin(), elite_sum.elites.end()));
    double worst_elite = -1e300, best_other = 1e300;
    for (int k = 0; k < 5; ++k) {
      const double l = elite_sum.best_holdout_loss[static_cast<std::size_t>(k)];
      if (std::count(elite_sum.elites.begin(), elite_sum.elites.end(), k))
        worst_elite = std::max(worst_elite, l);
      else
        best_other = std::min(best_other, l);
    }
    EXPECT_LE(worst_elite, best_other);
    for (int e = 0; e < 3; ++e)
      EXPECT_EQ(elite.member(e).params(),
                all.member(elite_sum.elites[static_cast<std::size_t>(e)]).params());
    if (type == MemberType::kGaussian) {
      EXPECT_EQ(elite.max_logvar(1), all.max_logvar(elite_sum.elites[1]));
      for (std::size_t k = 0; k < 5; ++k)
        EXPECT_NE(all_sum.best_holdout_mse[k], all_sum.best_holdout_loss[k]);
    }
  }
}

TEST(GaussianSelfModel, OptionsAreCheckedAndReadFromYaml) {
  const Dataset d = noisy_dataset(0.05, 5, 3);
  SelfModelOptions o = gaussian_options();
  o.elites = 4;  // > ensemble 3
  try {
    fit_self_model(d, o, 1);
    ADD_FAILURE() << "accepted elites > ensemble";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.elites"), std::string::npos) << e.what();
  }
  SelfModelOptions y;
  load_options(Config::from_string("model:\n  member: gaussian\n  elites: 5\n  ensemble: 7\n",
                                   "t.yaml"),
               "model", y);
  EXPECT_EQ(y.member, MemberType::kGaussian);
  EXPECT_EQ(y.elites, 5);
  EXPECT_THROW(load_options(Config::from_string("model:\n  member: bayesian\n", "t.yaml"), "model", y),
               ConfigError);
}

TEST(GaussianSelfModel, ModelEnvRefusesMaxSigmaWithoutProbabilisticMembers) {
  const auto& f = test_support::hopper();
  TaskOptions t;
  t.name = TaskName::kWalk;
  t.walk.episode_steps = 10;
  const auto task =
      make_task(*f.robot, StateLayout(*f.robot, StateOptions{}), f.model->control_dt(), t);
  ModelEnvOptions o;
  o.member_mode = MemberMode::kMean;
  o.uncertainty = Uncertainty::kMaxSigma;
  o.uncertainty_penalty = 1.0;
  try {
    ModelVecEnv env(f.model, task, f.data, o);
    ADD_FAILURE() << "accepted max_sigma with deterministic members";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model_env.uncertainty"), std::string::npos) << e.what();
  }
  // With gaussian members the same options are accepted and the penalty lowers the reward.
  SelfModelOptions g;
  g.hidden = {16};
  g.ensemble = 2;
  g.max_epochs = 3;
  g.member = MemberType::kGaussian;
  const auto gm = std::make_shared<const SelfModel>(fit_self_model(f.data, g, 2));
  ModelVecEnv env(gm, task, f.data, o);
  ModelEnvOptions off = o;
  off.uncertainty_penalty = 0.0;
  ModelVecEnv plain(gm, task, f.data, off);
  Eigen::MatrixXd obs(env.obs_dim(), 1), obs2(env.obs_dim(), 1);
  const Eigen::MatrixXd act = Eigen::MatrixXd::Zero(env.action_dim(), 1);
  env.reset(5, obs);
  plain.reset(5, obs2);
  ASSERT_EQ(obs, obs2);
  VecStep out, out2;
  env.step(act, out);
  plain.step(act, out2);
  // u = max_k ‖σ_k‖₂ > 0, so the penalised reward is clearly lower.
  EXPECT_LT(out.reward[0], out2.reward[0] - 1e-3);
}

TEST(GaussianSelfModel, UncertaintyMetricsAreCalibratedOnKnownNoise) {
  const SelfModel& m = gaussian_model();
  const Dataset eval = noisy_dataset(0.05, 20, 77);  // fresh episodes, same system and noise
  const DatasetSplit split = split_for_fit(noisy_dataset(0.05, 80, 3), gaussian_options(), 42);
  const ModelMetrics mm = evaluate_self_model(m, split.train, eval);
  const UncertaintyMetrics& u = mm.uncertainty;
  EXPECT_TRUE(u.probabilistic);
  ASSERT_EQ(u.member_nll.size(), 3u);
  // Gaussian noise, a nearly exact mean and σ within 25 % of the truth (see above): coverage
  // near the nominal 0.683 / 0.954.
  EXPECT_GT(u.coverage_1sigma, 0.55);
  EXPECT_LT(u.coverage_1sigma, 0.8);
  EXPECT_GT(u.coverage_2sigma, 0.88);
  EXPECT_LT(u.coverage_2sigma, 0.99);
  // The NLL of the true noise distribution, ½ log(2π e σ_i²) averaged over the values.
  const Eigen::VectorXd sd = 0.05 * m.target_normalizer().stddev().cwiseInverse();
  const double ideal = kHalfLog2Pi + 0.5 + sd.array().log().mean();
  EXPECT_NEAR(u.nll_moment_matched, ideal, 0.05);
  EXPECT_GE(u.nll_moment_matched, u.nll_mixture - 0.05);
  for (double v : u.member_nll) EXPECT_TRUE(std::isfinite(v));
  EXPECT_TRUE(std::isfinite(u.disagreement_error_spearman));
  EXPECT_GT(u.disagreement_error_auc, 0.0);
  const nlohmann::json j = mm.to_json();
  EXPECT_TRUE(j["uncertainty"]["coverage_2sigma"].is_number());
  // A single deterministic member has no disagreement: rank statistics undefined / chance, and
  // no NLL.
  SelfModelOptions one = gaussian_options();
  one.member = MemberType::kDeterministic;
  one.ensemble = 1;
  one.max_epochs = 5;
  const SelfModel d = fit_self_model(split, one, 1);
  const UncertaintyMetrics ud = evaluate_self_model(d, split.train, eval).uncertainty;
  EXPECT_FALSE(ud.probabilistic);
  EXPECT_TRUE(ud.member_nll.empty());
  EXPECT_TRUE(std::isnan(ud.nll_moment_matched));
  EXPECT_TRUE(std::isnan(ud.disagreement_error_spearman));
  EXPECT_DOUBLE_EQ(ud.disagreement_error_auc, 0.5);
  EXPECT_EQ(ud.mean_disagreement, 0.0);
  EXPECT_LT(ud.coverage_2sigma, 0.01);  // a zero-width interval covers (almost) nothing
  EXPECT_TRUE(j["uncertainty"].contains("nll_mixture"));
  // Undefined values are written as JSON null.
  EXPECT_EQ(evaluate_self_model(d, split.train, eval).to_json()["uncertainty"]["nll_mixture"].dump(),
            "null");
}
