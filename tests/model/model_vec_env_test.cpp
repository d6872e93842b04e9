// ModelVecEnv: the self-model as a VecEnv (batching, task rewards, truncation, clipping,
// numerical failure, determinism, refusals). Small hopper model so the tests stay fast.
#include "selfmodel/model/model_vec_env.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <limits>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;

namespace {

using test_support::hopper;

StateLayout hopper_layout(const StateOptions& so = {}) { return StateLayout(*hopper().robot, so); }

std::shared_ptr<const Task> walk_task(int steps, const StateOptions& so = {}) {
  TaskOptions t;
  t.name = TaskName::kWalk;
  t.walk.episode_steps = steps;
  return make_task(*hopper().robot, hopper_layout(so), hopper().model->control_dt(), t);
}

std::shared_ptr<const Task> jump_task(int steps) {
  TaskOptions t;
  t.name = TaskName::kJump;
  t.jump.episode_steps = steps;
  return make_task(*hopper().robot, hopper_layout(), hopper().model->control_dt(), t);
}

Eigen::MatrixXd random_actions(Rng& rng, int a, int n, double scale = 1.0) {
  Eigen::MatrixXd m(a, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < a; ++i) m(i, j) = scale * rng.uniform(-1.0, 1.0);
  return m;
}

bool same_bytes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST(ModelVecEnv, ShapesAndStartStatesComeFromTheDataset) {
  const auto& f = hopper();
  ModelEnvOptions o;
  o.num_envs = 6;
  ModelVecEnv env(f.model, walk_task(10), f.data, o);
  EXPECT_EQ(env.num_envs(), 6);
  EXPECT_EQ(env.obs_dim(), f.data.state_dim());
  EXPECT_EQ(env.action_dim(), f.data.action_dim());
  EXPECT_EQ(env.layout().signature(), f.data.layout_signature);
  EXPECT_DOUBLE_EQ(env.control_dt(), f.data.control_dt);
  Eigen::MatrixXd obs(env.obs_dim(), 6);
  env.reset(3, obs);
  const ModelEnvData d = model_env_data(f.data);
  ASSERT_EQ(d.start_states.cols(), f.data.num_episodes());
  for (int i = 0; i < 6; ++i) {
    bool found = false;
    for (int k = 0; k < d.start_states.cols(); ++k) found |= obs.col(i) == d.start_states.col(k);
    EXPECT_TRUE(found) << "env " << i << " did not start from a dataset episode start";
  }
  // The data range covers every state and next state.
  EXPECT_TRUE(((f.data.states.colwise() - d.state_min).array() >= 0).all());
  EXPECT_TRUE(((f.data.next_states.colwise() - d.state_max).array() <= 0).all());
}

TEST(ModelVecEnv, BatchEqualsEachEnvironmentAlone) {
  const auto& f = hopper();
  // One start state, so every environment's episodes start alike whatever its reset draws.
  ModelEnvData one = model_env_data(f.data);
  one.start_states = one.start_states.col(2).eval();
  for (MemberMode mode : {MemberMode::kMean, MemberMode::kFixed}) {
    const int n = 5, steps = 23;  // episodes of 8 steps: several auto-resets
    ModelEnvOptions o;
    o.num_envs = n;
    o.member_mode = mode;
    o.member = 1;
    ModelVecEnv batch(f.model, walk_task(8), one, o);
    o.num_envs = 1;
    std::vector<std::unique_ptr<ModelVecEnv>> alone;
    for (int i = 0; i < n; ++i)
      alone.push_back(std::make_unique<ModelVecEnv>(f.model, walk_task(8), one, o));
    Eigen::MatrixXd obs(batch.obs_dim(), n), obs1(batch.obs_dim(), 1);
    batch.reset(5, obs);
    for (auto& e : alone) e->reset(5, obs1);
    Rng rng(9);
    VecStep out, out1;
    for (int t = 0; t < steps; ++t) {
      const Eigen::MatrixXd a = random_actions(rng, batch.action_dim(), n);
      batch.step(a, out);
      for (int i = 0; i < n; ++i) {
        alone[static_cast<std::size_t>(i)]->step(a.col(i), out1);
        EXPECT_LT((out.obs.col(i) - out1.obs.col(0)).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_NEAR(out.reward[i], out1.reward[0], 1e-9);
        EXPECT_EQ(out.terminated[static_cast<std::size_t>(i)], out1.terminated[0]);
        ASSERT_EQ(out.truncated[static_cast<std::size_t>(i)], out1.truncated[0]);
        if (out.done(i)) {
          EXPECT_LT((out.final_obs.col(i) - out1.final_obs.col(0)).cwiseAbs().maxCoeff(), 1e-9);
          EXPECT_NEAR(out.episode_return[i], out1.episode_return[0], 1e-9);
        }
      }
    }
  }
}

TEST(ModelVecEnv, RewardsAreTheTasksOnThePredictedStates) {
  const auto& f = hopper();
  for (const auto& task : {walk_task(12), jump_task(12)}) {
    const int n = 4;
    ModelEnvOptions o;
    o.num_envs = n;
    o.member_mode = MemberMode::kMean;
    ModelVecEnv env(f.model, task, f.data, o);
    Eigen::MatrixXd obs(env.obs_dim(), n);
    env.reset(11, obs);
    std::vector<TaskMemory> mem(n);
    for (int i = 0; i < n; ++i) task->begin_episode(obs.col(i).data(), nullptr, mem[static_cast<std::size_t>(i)]);
    Rng rng(4);
    VecStep out;
    for (int t = 0; t < 30; ++t) {
      const Eigen::MatrixXd a = random_actions(rng, env.action_dim(), n);
      env.step(a, out);
      for (int i = 0; i < n; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const Eigen::VectorXd next = out.done(i) ? out.final_obs.col(i) : out.obs.col(i);
        TaskInput in;
        in.state = obs.col(i).data();
        in.action = a.col(i).data();
        in.next_state = next.data();
        in.action_dim = env.action_dim();
        const TaskOutput ref = task->evaluate(in, mem[ui]);
        EXPECT_DOUBLE_EQ(out.reward[i], ref.reward) << task->name() << " t=" << t;
        EXPECT_EQ(out.terminated[ui] != 0, ref.terminated) << task->name() << " t=" << t;
        if (out.done(i)) task->begin_episode(out.obs.col(i).data(), nullptr, mem[ui]);
      }
      obs = out.obs;
    }
  }
}

TEST(ModelVecEnv, TruncationIsNotTermination) {
  const auto& f = hopper();
  ModelEnvOptions o;
  o.num_envs = 3;
  ModelVecEnv env(f.model, walk_task(7), f.data, o);
  Eigen::MatrixXd obs(env.obs_dim(), 3);
  env.reset(1, obs);
  Rng rng(2);
  VecStep out;
  for (int t = 1; t <= 14; ++t) {
    const Eigen::MatrixXd prev = obs;
    const Eigen::MatrixXd a = random_actions(rng, env.action_dim(), 3);
    env.step(a, out);
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      EXPECT_EQ(out.terminated[ui], 0);
      EXPECT_EQ(out.numerical_failure[ui], 0);
      EXPECT_EQ(out.truncated[ui] != 0, t % 7 == 0) << "t=" << t;
      if (t % 7 == 0) {
        EXPECT_EQ(out.episode_length[ui], 7);
        EXPECT_TRUE(out.final_obs.col(i).allFinite());
        EXPECT_NE(out.final_obs.col(i), prev.col(i));  // the last predicted state, not the old one
      }
    }
    obs = out.obs;
  }
}

TEST(ModelVecEnv, PredictedStatesStayInTheClipBox) {
  const auto& f = hopper();
  // A narrow box (the start states' own range, no margin) so that clipping is active.
  ModelEnvData d = model_env_data(f.data);
  d.state_min = d.start_states.rowwise().minCoeff();
  d.state_max = d.start_states.rowwise().maxCoeff();
  ModelEnvOptions o;
  o.num_envs = 8;
  o.clip_margin = 0.0;
  ModelVecEnv env(f.model, walk_task(20), d, o);
  EXPECT_EQ(env.clip_low(), d.state_min);
  EXPECT_EQ(env.clip_high(), d.state_max);
  Eigen::MatrixXd obs(env.obs_dim(), 8);
  env.reset(6, obs);
  Rng rng(3);
  VecStep out;
  int at_bound = 0;
  for (int t = 0; t < 40; ++t) {
    env.step(random_actions(rng, env.action_dim(), 8, 5.0), out);  // out-of-range actions clip
    for (int i = 0; i < 8; ++i) {
      const Eigen::VectorXd s = out.done(i) ? out.final_obs.col(i) : out.obs.col(i);
      ASSERT_TRUE((s.array() >= d.state_min.array()).all() && (s.array() <= d.state_max.array()).all());
      at_bound += ((s.array() == d.state_min.array()) || (s.array() == d.state_max.array())).count();
    }
  }
  EXPECT_GT(at_bound, 0);
  // With the default margin the box is the data range widened by 10% of the range per side.
  const ModelEnvData full = model_env_data(f.data);
  ModelVecEnv wide(f.model, walk_task(20), f.data, ModelEnvOptions{});
  const Eigen::VectorXd range = full.state_max - full.state_min;
  EXPECT_LT((wide.clip_low() - (full.state_min - 0.1 * range)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((wide.clip_high() - (full.state_max + 0.1 * range)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ModelVecEnv, NonFinitePredictionsEndTheEpisode) {
  const auto& f = hopper();
  // A start state far outside float range: the float networks overflow to inf/NaN.
  ModelEnvData d = model_env_data(f.data);
  d.start_states = Eigen::MatrixXd::Constant(f.data.state_dim(), 1, 1e300);
  d.state_max.setConstant(1e300);
  ModelEnvOptions o;
  o.num_envs = 2;
  o.disagreement_penalty = 0.5;
  ModelVecEnv env(f.model, walk_task(10), d, o);
  Eigen::MatrixXd obs(env.obs_dim(), 2);
  env.reset(0, obs);
  VecStep out;
  for (int t = 0; t < 3; ++t) {
    env.step(Eigen::MatrixXd::Zero(env.action_dim(), 2), out);
    for (int i = 0; i < 2; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      EXPECT_EQ(out.numerical_failure[ui], 1);
      EXPECT_EQ(out.terminated[ui], 1);
      EXPECT_EQ(out.truncated[ui], 0);
      EXPECT_EQ(out.reward[i], 0.0);
      EXPECT_EQ(out.episode_length[ui], 1);
      EXPECT_TRUE(out.obs.col(i).allFinite());
      EXPECT_TRUE(out.final_obs.col(i).allFinite());
    }
  }
}

TEST(ModelVecEnv, DisagreementPenaltyLowersTheReward) {
  const auto& f = hopper();
  ModelEnvOptions o;
  o.num_envs = 4;
  o.member_mode = MemberMode::kMean;
  ModelVecEnv plain(f.model, walk_task(10), f.data, o);
  o.disagreement_penalty = 2.0;
  ModelVecEnv penalised(f.model, walk_task(10), f.data, o);
  Eigen::MatrixXd obs(plain.obs_dim(), 4);
  plain.reset(8, obs);
  penalised.reset(8, obs);
  Rng rng(1);
  const Eigen::MatrixXd a = random_actions(rng, plain.action_dim(), 4);
  VecStep p, q;
  plain.step(a, p);
  penalised.step(a, q);
  // The penalty is 2 · mean ensemble std of the prediction from the same states and actions.
  Eigen::MatrixXd mean(plain.obs_dim(), 4), spread(plain.obs_dim(), 4);
  PredictWorkspace ws;
  f.model->predict_with_spread(obs, a, mean, spread, ws);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(spread.col(i).mean(), 0.0);
    EXPECT_NEAR(p.reward[i] - q.reward[i], 2.0 * spread.col(i).mean(), 1e-12);
  }
}

TEST(ModelVecEnv, DeterministicForASeed) {
  const auto& f = hopper();
  auto run = [&](std::uint64_t seed) {
    ModelEnvOptions o;
    o.num_envs = 4;  // random member per env per step (the default)
    ModelVecEnv env(f.model, walk_task(9), f.data, o);
    Eigen::MatrixXd obs(env.obs_dim(), 4);
    env.reset(seed, obs);
    Rng rng(5);
    VecStep out;
    Eigen::MatrixXd trace(env.obs_dim() + 1, 4 * 21);
    trace.topLeftCorner(env.obs_dim(), 4) = obs;
    trace.row(env.obs_dim()).setZero();
    for (int t = 1; t <= 20; ++t) {
      env.step(random_actions(rng, env.action_dim(), 4), out);
      trace.block(0, 4 * t, env.obs_dim(), 4) = out.obs;
      trace.block(env.obs_dim(), 4 * t, 1, 4) = out.reward.transpose();
    }
    return trace;
  };
  const Eigen::MatrixXd a = run(7), b = run(7), c = run(8);
  EXPECT_TRUE(same_bytes(a, b));
  EXPECT_FALSE(same_bytes(a, c));
}

TEST(ModelVecEnv, RandomMembersDifferFromTheMean) {
  const auto& f = hopper();
  ModelEnvData one = model_env_data(f.data);
  one.start_states = one.start_states.col(0).eval();
  ModelEnvOptions o;
  o.num_envs = 16;
  ModelVecEnv rnd(f.model, walk_task(9), one, o);
  Eigen::MatrixXd obs(rnd.obs_dim(), 16);
  rnd.reset(1, obs);
  VecStep out;
  rnd.step(Eigen::MatrixXd::Zero(rnd.action_dim(), 16), out);
  // Same state and action everywhere: the columns differ only by the member drawn.
  int distinct = 0;
  for (int i = 1; i < 16; ++i) distinct += out.obs.col(i) != out.obs.col(0);
  EXPECT_GT(distinct, 0);
}

TEST(ModelVecEnv, RefusesMismatchesAndBadOptions) {
  const auto& f = hopper();
  StateOptions z;
  z.torso_height = true;
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10, z), f.data, ModelEnvOptions{}), ConfigError);
  Dataset other = f.data;
  other.layout_signature = "something-else";
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), other, ModelEnvOptions{}), ConfigError);
  // Null pointers are caller mistakes: std::invalid_argument naming what is null.
  try {
    ModelVecEnv(f.model, nullptr, f.data, ModelEnvOptions{});
    ADD_FAILURE() << "no std::invalid_argument for a null task";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ModelVecEnv: task is null");
  }
  EXPECT_THROW(ModelVecEnv(f.model, nullptr, model_env_data(f.data), ModelEnvOptions{}), std::invalid_argument);
  EXPECT_THROW(ModelVecEnv(nullptr, walk_task(10), model_env_data(f.data), ModelEnvOptions{}),
               std::invalid_argument);
  ModelEnvOptions bad;
  bad.num_envs = 0;
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), f.data, bad), ConfigError);
  bad = {};
  bad.member_mode = MemberMode::kFixed;
  bad.member = 3;  // ensemble of 3
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), f.data, bad), ConfigError);
  bad = {};
  bad.clip_margin = -0.1;
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), f.data, bad), ConfigError);
  ModelEnvData d = model_env_data(f.data);
  d.start_states.resize(3, 1);
  EXPECT_THROW(ModelVecEnv(f.model, walk_task(10), d, ModelEnvOptions{}), ConfigError);
  ModelVecEnv env(f.model, walk_task(10), f.data, ModelEnvOptions{});
  VecStep out;
  EXPECT_THROW(env.step(Eigen::MatrixXd::Zero(env.action_dim(), 1), out), ConfigError);  // no reset
  Eigen::MatrixXd obs(env.obs_dim(), 1);
  env.reset(0, obs);
  EXPECT_THROW(env.step(Eigen::MatrixXd::Zero(env.action_dim() + 1, 1), out), ConfigError);
}
