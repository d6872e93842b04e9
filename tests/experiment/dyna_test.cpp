// train_dyna and the MBPO-style branching of ModelVecEnv: determinism, evaluation does not
// perturb training, branched rollouts start from dataset states and truncate at k, bad options
// are refused with the key named, CSV/SVG output, baselines. Small hopper model, tiny budgets.
#include "selfmodel/experiment/dyna.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/arms.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

using test_support::hopper;

std::shared_ptr<const Task> task(const std::string& name, int steps) {
  TaskOptions t;
  t.name = enum_from_string<TaskName>(name);
  t.walk.episode_steps = steps;
  t.jump.episode_steps = steps;
  t.pybullet.episode_steps = steps;
  const auto& f = hopper();
  return make_task(*f.robot, StateLayout(*f.robot, StateOptions{}), f.model->control_dt(), t);
}

// A few PPO updates of 4 envs x 16 steps; 2 evaluation episodes of 20 steps.
DynaOptions tiny() {
  DynaOptions o;
  o.model_env.num_envs = 4;
  o.ppo.num_steps = 16;
  o.ppo.total_steps = 4 * 16 * 4;  // 4 updates
  o.ppo.epochs = 2;
  o.ppo.num_minibatches = 2;
  o.eval_episodes = 2;
  return o;
}

DynaResult run(const DynaOptions& o, std::uint64_t seed, const std::string& task_name = "walk") {
  const auto& f = hopper();
  return train_dyna(f.robot, BulletEnvOptions{}, task(task_name, 20), f.model,
                    model_env_data(f.data), o, seed);
}

bool contains(const Eigen::MatrixXd& m, const Eigen::VectorXd& v) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    if (m.col(j) == v) return true;
  return false;
}

template <class F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

}  // namespace

TEST(ModelEnvBranching, DatasetStatesAreEveryStateOfTheFirstTransitions) {
  const auto& f = hopper();
  const ModelEnvData all = model_env_data(f.data);
  EXPECT_EQ(all.dataset_states.cols(), f.data.num_transitions());
  EXPECT_EQ(all.start_states.cols(), f.data.num_episodes());
  const ModelEnvData cut = model_env_data(f.data, 120);
  ASSERT_EQ(cut.dataset_states.cols(), 120);
  EXPECT_EQ(cut.dataset_states, f.data.states.leftCols(120));
}

TEST(ModelEnvBranching, StartsFromAnyDatasetStateAndTruncatesAtK) {
  const auto& f = hopper();
  const ModelEnvData d = model_env_data(f.data);
  ModelEnvOptions o;
  o.num_envs = 8;
  o.start = StartMode::kDatasetStates;
  o.rollout_length = 5;
  ModelVecEnv env(f.model, task("walk", 100), d, o);
  EXPECT_EQ(env.max_episode_steps(), 5);
  Eigen::MatrixXd obs(env.obs_dim(), o.num_envs);
  env.reset(3, obs);
  int not_episode_start = 0, starts = 0, ended = 0;
  auto check_start = [&](const Eigen::VectorXd& s) {
    ++starts;
    EXPECT_TRUE(contains(d.dataset_states, s));
    if (!contains(d.start_states, s)) ++not_episode_start;
  };
  for (int i = 0; i < o.num_envs; ++i) check_start(obs.col(i));
  Rng rng(9);
  VecStep out;
  for (int t = 1; t <= 20; ++t) {
    Eigen::MatrixXd a(env.action_dim(), o.num_envs);
    for (Eigen::Index k = 0; k < a.size(); ++k) a.data()[k] = rng.uniform(-1.0, 1.0);
    env.step(a, out);
    for (int i = 0; i < o.num_envs; ++i) {
      // Every env ends exactly at steps 5, 10, 15, 20: by truncation (bootstrap), not termination.
      const bool cut = t % 5 == 0;
      EXPECT_EQ(out.done(i), cut) << "t " << t << " env " << i;
      if (!out.done(i)) continue;
      ++ended;
      EXPECT_FALSE(out.terminated[static_cast<std::size_t>(i)]);
      EXPECT_TRUE(out.truncated[static_cast<std::size_t>(i)]);
      EXPECT_EQ(out.episode_length[static_cast<std::size_t>(i)], 5);
      check_start(out.obs.col(i));
    }
  }
  EXPECT_EQ(ended, 4 * o.num_envs);
  // 40 starts from 400 states of which 8 are episode starts: almost all are mid-episode states.
  EXPECT_GT(not_episode_start, starts / 2);
}

TEST(ModelEnvBranching, DefaultStartsAreEpisodeStartsAndKCappedByTheTask) {
  const auto& f = hopper();
  const ModelEnvData d = model_env_data(f.data);
  ModelEnvOptions o;
  o.num_envs = 16;
  ModelVecEnv env(f.model, task("walk", 7), d, o);
  Eigen::MatrixXd obs(env.obs_dim(), o.num_envs);
  env.reset(1, obs);
  for (int i = 0; i < o.num_envs; ++i) EXPECT_TRUE(contains(d.start_states, obs.col(i)));
  EXPECT_EQ(env.max_episode_steps(), 7);
  o.rollout_length = 50;  // longer than the task: the task's length wins
  EXPECT_EQ(ModelVecEnv(f.model, task("walk", 7), d, o).max_episode_steps(), 7);
}

TEST(ModelEnvBranching, RefusesBadBranchingOptions) {
  const auto& f = hopper();
  ModelEnvOptions o;
  o.rollout_length = -1;
  EXPECT_NE(config_error([&] { o.validate(); }).find("model_env.rollout_length"), std::string::npos);
  o = {};
  o.start = StartMode::kDatasetStates;
  ModelEnvData d = model_env_data(f.data);
  d.dataset_states.resize(0, 0);
  EXPECT_NE(config_error([&] { ModelVecEnv(f.model, task("walk", 10), d, o); }).find("dataset_states"),
            std::string::npos);
  d = model_env_data(f.data);
  d.dataset_states.conservativeResize(d.dataset_states.rows() - 1, Eigen::NoChange);
  EXPECT_THROW(ModelVecEnv(f.model, task("walk", 10), d, o), ConfigError);
}

TEST(Dyna, DeterministicForASeedAndSeedsDiffer) {
  const DynaOptions o = tiny();
  const DynaResult a = run(o, 5), b = run(o, 5), c = run(o, 6);
  EXPECT_EQ(a.ppo.policy.serialize(), b.ppo.policy.serialize());
  EXPECT_EQ(a.real_eval.returns, b.real_eval.returns);
  EXPECT_EQ(a.imagined_eval.returns, b.imagined_eval.returns);
  EXPECT_NE(a.ppo.policy.serialize(), c.ppo.policy.serialize());
  EXPECT_EQ(a.ppo.summary.env_steps, o.ppo.total_steps);
}

TEST(Dyna, EvaluatingDoesNotChangeTheTrainingTrajectory) {
  DynaOptions o = tiny();
  o.eval_every = 0;
  const DynaResult none = run(o, 11);
  o.eval_every = 1;
  const DynaResult every = run(o, 11);
  o.eval_every = 3;
  const DynaResult some = run(o, 11);
  EXPECT_EQ(none.ppo.policy.serialize(), every.ppo.policy.serialize());
  EXPECT_EQ(none.ppo.policy.serialize(), some.ppo.policy.serialize());
  // Curves: the final policy only; every update; update 3 and the final update 4.
  ASSERT_EQ(none.curve.size(), 1u);
  EXPECT_EQ(none.curve[0].update, 4);
  ASSERT_EQ(every.curve.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(every.curve[static_cast<std::size_t>(k)].update, k + 1);
    EXPECT_EQ(every.curve[static_cast<std::size_t>(k)].imagined_steps, (k + 1) * 64);
  }
  ASSERT_EQ(some.curve.size(), 2u);
  EXPECT_EQ(some.curve[0].update, 3);
  EXPECT_EQ(some.curve[1].update, 4);
  // The final evaluation uses the same seed whatever eval_every was: identical numbers.
  EXPECT_EQ(none.real_eval.returns, every.real_eval.returns);
  EXPECT_EQ(none.imagined_eval.returns, every.imagined_eval.returns);
  EXPECT_EQ(every.real_eval.returns, every.curve.back().real.returns);
  EXPECT_EQ(none.real_eval.returns.size(), 2u);
  for (int len : none.real_eval.lengths) EXPECT_EQ(len, 20);  // full task episodes
  for (int len : none.imagined_eval.lengths) EXPECT_EQ(len, 20);
}

TEST(Dyna, BranchedTrainingEvaluatesOnFullEpisodes) {
  DynaOptions o = tiny();
  o.rollout_length = 4;
  EXPECT_EQ(o.training_env().start, StartMode::kDatasetStates);
  EXPECT_EQ(o.training_env().rollout_length, 4);
  const DynaResult r = run(o, 2);
  // Training episodes are the 4-step branches; the evaluation is on the 20-step task episodes.
  for (const PpoUpdateStats& s : r.ppo.history) EXPECT_DOUBLE_EQ(s.episode_length, 4.0);
  for (int len : r.imagined_eval.lengths) EXPECT_EQ(len, 20);
  EXPECT_NE(r.ppo.policy.serialize(), run(tiny(), 2).ppo.policy.serialize());
}

TEST(Dyna, TrainsTheJumpTaskFromTheSameModel) {
  const DynaResult r = run(tiny(), 1, "jump");
  EXPECT_EQ(r.ppo.summary.env_steps, tiny().ppo.total_steps);
  EXPECT_EQ(r.real_eval.returns.size(), 2u);
}

TEST(Dyna, RefusesBadOptionsNamingTheKey) {
  auto message = [](const DynaOptions& o) { return config_error([&] { o.validate(); }); };
  DynaOptions o = tiny();
  o.eval_episodes = 0;
  EXPECT_NE(message(o).find("dyna.eval_episodes"), std::string::npos);
  o = tiny();
  o.eval_every = -1;
  EXPECT_NE(message(o).find("dyna.eval_every"), std::string::npos);
  o = tiny();
  o.rollout_length = -2;
  EXPECT_NE(message(o).find("dyna.rollout_length"), std::string::npos);
  o = tiny();
  o.rollout_length = 5;
  o.model_env.rollout_length = 7;
  EXPECT_NE(message(o).find("contradicts"), std::string::npos);
  o = tiny();
  o.ppo.total_steps = 4 * 16 + 1;
  EXPECT_NE(message(o).find("dyna.ppo.total_steps"), std::string::npos);
  o = tiny();
  o.ppo.lr = -1;
  EXPECT_NE(message(o).find("dyna.ppo.lr"), std::string::npos) << message(o);
  o = tiny();
  o.model_env.num_envs = 0;
  EXPECT_NE(message(o).find("dyna.model_env.num_envs"), std::string::npos);

  const auto& f = hopper();
  const ModelEnvData d = model_env_data(f.data);
  // A model of another robot (or another state layout) is refused.
  auto ant = load_robot("ant");
  EXPECT_NE(config_error([&] {
              train_dyna(ant, BulletEnvOptions{}, task("walk", 20), f.model, d, tiny(), 0);
            }).find("real env"),
            std::string::npos);
  BulletEnvOptions with_z;
  with_z.state.torso_height = true;
  EXPECT_THROW(train_dyna(f.robot, with_z, task("walk", 20), f.model, d, tiny(), 0), ConfigError);
  // Null pointers are the caller's mistake, not bad input.
  EXPECT_THROW(train_dyna(f.robot, BulletEnvOptions{}, nullptr, f.model, d, tiny(), 0), std::invalid_argument);
  EXPECT_THROW(train_dyna(f.robot, BulletEnvOptions{}, task("walk", 20), nullptr, d, tiny(), 0),
               std::invalid_argument);
  EXPECT_THROW(train_dyna(nullptr, BulletEnvOptions{}, task("walk", 20), f.model, d, tiny(), 0),
               std::invalid_argument);
}

TEST(Dyna, CallbacksCsvAndPlot) {
  DynaOptions o = tiny();
  o.eval_every = 2;
  int updates = 0, evals = 0;
  DynaCallbacks cb;
  cb.on_update = [&](const PpoUpdateStats&) { ++updates; };
  cb.on_eval = [&](const DynaEvalPoint& p) {
    ++evals;
    EXPECT_EQ(p.update % 2, 0);
  };
  const auto& f = hopper();
  const DynaResult r = train_dyna(f.robot, BulletEnvOptions{}, task("walk", 20), f.model,
                                  model_env_data(f.data), o, 3, cb);
  EXPECT_EQ(updates, 4);
  EXPECT_EQ(evals, 2);
  EXPECT_EQ(dyna_csv_header(),
            "update,imagined_steps,imagined_return,imagined_lo,imagined_hi,real_return,real_lo,"
            "real_hi,gap,halt_rate,mean_penalty,mean_disagreement\n");
  const std::string row = dyna_csv_row(r.curve.back());
  EXPECT_EQ(row.rfind("4,256,", 0), 0u) << row;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 11);
  EXPECT_NEAR(r.curve.back().gap(), r.imagined_eval.ci.estimate - r.real_eval.ci.estimate, 1e-12);
  const fs::path svg = fs::temp_directory_path() / ("selfmodel_dyna_test_" + std::to_string(::getpid()) + ".svg");
  write_dyna_plot(svg, r.curve, "hopper / walk");
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("imagined (self-model)"), std::string::npos);
  EXPECT_NE(text.find("real (Bullet)"), std::string::npos);
  fs::remove(svg);
}

TEST(Baselines, ZeroAndRandomActionsInTheRealEnv) {
  const auto& f = hopper();
  TaskOptions t;
  t.walk.episode_steps = 15;
  RealEvalOptions eo;
  eo.episodes = 3;
  eo.record_trajectories = true;
  const RealEvalResult z = evaluate_baseline_in_real_env(f.robot, BulletEnvOptions{}, t, Baseline::kZero, eo, 4);
  const RealEvalResult r1 = evaluate_baseline_in_real_env(f.robot, BulletEnvOptions{}, t, Baseline::kRandom, eo, 4);
  const RealEvalResult r2 = evaluate_baseline_in_real_env(f.robot, BulletEnvOptions{}, t, Baseline::kRandom, eo, 4);
  const RealEvalResult r3 = evaluate_baseline_in_real_env(f.robot, BulletEnvOptions{}, t, Baseline::kRandom, eo, 5);
  EXPECT_EQ(z.evaluation.returns.size(), 3u);
  EXPECT_EQ(z.trajectories.size(), 3u);
  EXPECT_EQ(r1.evaluation.returns, r2.evaluation.returns);
  EXPECT_NE(r1.evaluation.returns, r3.evaluation.returns);
  EXPECT_NE(r1.evaluation.returns, z.evaluation.returns);
  Eigen::MatrixXd obs(3, 2), act(4, 2);
  baseline_actions(Baseline::kZero, 0)(obs, act);
  EXPECT_TRUE(act.isZero());
  baseline_actions(Baseline::kRandom, 0)(obs, act);
  EXPECT_LE(act.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_FALSE(act.isZero());
}

TEST(DynaAutoRollout, BranchesForTheModelsTrustedHorizon) {
  const auto& f = hopper();
  auto stamped = std::make_shared<SelfModel>(*f.model);
  stamped->info()["trusted_horizon"] = 7;
  DynaOptions o = tiny();
  o.rollout_length_auto = true;
  const DynaResult r = train_dyna(f.robot, BulletEnvOptions{}, task("walk", 20), stamped, model_env_data(f.data), o, 3);
  EXPECT_EQ(r.rollout_length, 7);
  // The same as a fixed k = 7, to the byte.
  DynaOptions fixed = tiny();
  fixed.rollout_length = 7;
  const DynaResult k7 = train_dyna(f.robot, BulletEnvOptions{}, task("walk", 20), stamped, model_env_data(f.data), fixed, 3);
  EXPECT_EQ(r.ppo.policy.serialize(), k7.ppo.policy.serialize());
  // h* = 0 (not even one step better than linear) still branches one step.
  stamped->info()["trusted_horizon"] = 0;
  EXPECT_EQ(train_dyna(f.robot, BulletEnvOptions{}, task("walk", 20), stamped, model_env_data(f.data), o, 3).rollout_length, 1);
}

TEST(DynaAutoRollout, NeedsARecordedHorizonAndNoFixedLength) {
  DynaOptions o = tiny();
  o.rollout_length_auto = true;
  EXPECT_NE(config_error([&] { run(o, 1); }).find("records no trusted horizon"), std::string::npos);
  o.rollout_length = 5;
  EXPECT_NE(config_error([&] { o.validate(); }).find("rollout_length_auto"), std::string::npos);
}

TEST(DynaAutoRollout, TheArmMeasuresHStarOnItsOwnHoldout) {
  // End to end: the self_model arm fits, measures h* on the fit's hold-out episodes, records it
  // and trains PPO on branches of that length.
  const auto& f = hopper();
  SelfModelOptions mo;
  mo.hidden = {32};
  mo.ensemble = 2;
  mo.max_epochs = 5;
  DynaOptions o = tiny();
  o.rollout_length_auto = true;
  ArmContext c;
  c.robot = f.robot;
  c.task = task("walk", 20);
  const ArmResult r = run_self_model_arm(c, BulletEnvOptions{}, f.data, mo, o, 4);
  ASSERT_TRUE(r.model->info().contains("trusted_horizon"));
  const int h = r.model->info()["trusted_horizon"].get<int>();
  const DatasetSplit split = split_for_fit(f.data, mo, 4);
  EXPECT_EQ(h, measure_trusted_horizon(*r.model, split));
  EXPECT_EQ(trusted_rollout_length(*r.model), std::max(1, h));
}
