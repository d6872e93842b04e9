#include "selfmodel/env/bullet_vec_env.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <limits>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

namespace {

struct Rollout {
  std::vector<double> obs;
  std::vector<double> rewards;
};

Rollout run(const std::string& robot_name, std::uint64_t seed, int num_envs, int threads, int steps,
            const std::string& task = "walk") {
  auto robot = load_robot(robot_name);
  BulletEnvOptions o;
  o.num_envs = num_envs;
  o.threads = threads;
  if (task == "pybullet") o.state.kind = StateKind::kPybullet;
  const StateLayout layout(*robot, o.state);
  TaskOptions t;
  t.name = enum_from_string<TaskName>(task);
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, t));
  Eigen::MatrixXd obs(env.obs_dim(), num_envs), act(env.action_dim(), num_envs);
  env.reset(seed, obs);
  Rng rng(seed + 1000);
  VecStep out;
  Rollout r;
  r.obs.assign(obs.data(), obs.data() + obs.size());
  for (int t2 = 0; t2 < steps; ++t2) {
    for (Eigen::Index k = 0; k < act.size(); ++k) act.data()[k] = rng.uniform(-1.0, 1.0);
    env.step(act, out);
    r.obs.insert(r.obs.end(), out.obs.data(), out.obs.data() + out.obs.size());
    for (int i = 0; i < num_envs; ++i) r.rewards.push_back(out.reward[i]);
  }
  return r;
}

}  // namespace

TEST(BulletVecEnv, LayoutSizesFollowThePaper) {
  for (const auto& name : shipped_robot_names()) {
    auto robot = load_robot(name);
    const int m = robot->num_motors(), f = robot->num_feet();
    EXPECT_EQ(StateLayout(*robot, {}).dim(), 2 * m + 5) << name;
    StateOptions pb;
    pb.kind = StateKind::kPybullet;
    EXPECT_EQ(StateLayout(*robot, pb).dim(), 8 + 2 * m + f) << name;
    StateOptions extra;
    extra.torso_height = extra.foot_contacts = true;
    EXPECT_EQ(StateLayout(*robot, extra).dim(), 2 * m + 5 + 1 + f) << name;
  }
}

TEST(BulletVecEnv, SameSeedSameBytesDifferentSeedsDiffer) {
  const Rollout a = run("hopper", 3, 2, 1, 60), b = run("hopper", 3, 2, 1, 60);
  ASSERT_EQ(a.obs.size(), b.obs.size());
  EXPECT_EQ(std::memcmp(a.obs.data(), b.obs.data(), a.obs.size() * sizeof(double)), 0);
  const Rollout c = run("hopper", 4, 2, 1, 60);
  EXPECT_NE(std::memcmp(a.obs.data(), c.obs.data(), a.obs.size() * sizeof(double)), 0);
}

TEST(BulletVecEnv, ThreadCountDoesNotChangeResults) {
  const Rollout a = run("ant", 5, 4, 1, 30), b = run("ant", 5, 4, 2, 30);
  ASSERT_EQ(a.obs.size(), b.obs.size());
  EXPECT_EQ(std::memcmp(a.obs.data(), b.obs.data(), a.obs.size() * sizeof(double)), 0);
}

// Uneven shards (5 worlds on 3 threads), more threads than worlds, and Hopper's frequent
// falls (resets inside the parallel step, so the threads' loads differ and items get stolen).
TEST(BulletVecEnv, ResultsIndependentOfShardingAndStealing) {
  const Rollout a = run("hopper", 7, 5, 1, 80, "pybullet");
  for (int threads : {2, 3, 8}) {
    const Rollout b = run("hopper", 7, 5, threads, 80, "pybullet");
    ASSERT_EQ(a.obs.size(), b.obs.size());
    EXPECT_EQ(std::memcmp(a.obs.data(), b.obs.data(), a.obs.size() * sizeof(double)), 0) << threads;
    EXPECT_EQ(std::memcmp(a.rewards.data(), b.rewards.data(), a.rewards.size() * sizeof(double)), 0) << threads;
  }
}

TEST(BulletVecEnv, TruncatesAtEpisodeLengthAndResets) {
  auto robot = load_robot("half_cheetah");
  BulletEnvOptions o;
  o.num_envs = 2;
  const StateLayout layout(*robot, o.state);
  TaskOptions t;
  t.walk.episode_steps = 7;
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, t));
  Eigen::MatrixXd obs(env.obs_dim(), 2), act = Eigen::MatrixXd::Zero(env.action_dim(), 2);
  env.reset(0, obs);
  VecStep out;
  double ret = 0.0;
  for (int k = 1; k <= 7; ++k) {
    env.step(act, out);
    ret += out.reward[0];
    EXPECT_EQ(out.terminated[0], 0);
    EXPECT_EQ(out.truncated[0], k == 7 ? 1 : 0) << "step " << k;
  }
  EXPECT_EQ(out.episode_length[0], 7);
  EXPECT_NEAR(out.episode_return[0], ret, 1e-12);
  // After the reset the new observation differs from the final one.
  EXPECT_GT((out.obs.col(0) - out.final_obs.col(0)).norm(), 1e-6);
}

TEST(BulletVecEnv, WalkRewardIsForwardVelocityTimesDt) {
  auto robot = load_robot("ant");
  BulletEnvOptions o;
  const StateLayout layout(*robot, o.state);
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, {}));
  Eigen::MatrixXd obs(env.obs_dim(), 1), act = Eigen::MatrixXd::Constant(env.action_dim(), 1, 0.3);
  env.reset(1, obs);
  VecStep out;
  const int v = layout.offset("v");
  for (int k = 0; k < 20; ++k) {
    env.step(act, out);
    EXPECT_DOUBLE_EQ(out.reward[0], out.obs(v, 0) * o.physics.control_dt);
  }
}

TEST(BulletVecEnv, NonFiniteActionEndsEpisodeAsNumericalFailure) {
  auto robot = load_robot("hopper");
  BulletEnvOptions o;
  const StateLayout layout(*robot, o.state);
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, {}));
  Eigen::MatrixXd obs(env.obs_dim(), 1),
      act = Eigen::MatrixXd::Constant(env.action_dim(), 1, std::numeric_limits<double>::quiet_NaN());
  env.reset(1, obs);
  VecStep out;
  env.step(act, out);
  EXPECT_EQ(out.terminated[0], 1);
  EXPECT_EQ(out.numerical_failure[0], 1);
  EXPECT_TRUE(out.obs.allFinite());
  EXPECT_TRUE(out.final_obs.allFinite());
}

TEST(BulletVecEnv, BadShapesAreRejected) {
  auto robot = load_robot("hopper");
  BulletEnvOptions o;
  const StateLayout layout(*robot, o.state);
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, {}));
  Eigen::MatrixXd obs(env.obs_dim() + 1, 1);
  EXPECT_THROW(env.reset(0, obs), ConfigError);
  Eigen::MatrixXd ok(env.obs_dim(), 1), act(env.action_dim() + 2, 1);
  env.reset(0, ok);
  VecStep out;
  EXPECT_THROW(env.step(act, out), ConfigError);
  BulletEnvOptions bad;
  bad.num_envs = 0;
  EXPECT_THROW(BulletVecEnv(robot, bad, make_task(*robot, layout, 0.0165, {})), ConfigError);
}

TEST(BulletVecEnv, PybulletTaskRunsAndRandomHopperFallsQuickly) {
  // Under random actions PyBullet's Hopper episodes last 6-24 steps (spec, 20 episodes).
  auto robot = load_robot("hopper");
  BulletEnvOptions o;
  o.state.kind = StateKind::kPybullet;
  const StateLayout layout(*robot, o.state);
  TaskOptions t;
  t.name = TaskName::kPybullet;
  BulletVecEnv env(robot, o, make_task(*robot, layout, o.physics.control_dt, t));
  Eigen::MatrixXd obs(env.obs_dim(), 1), act(env.action_dim(), 1);
  env.reset(0, obs);
  Rng rng(9);
  VecStep out;
  std::vector<int> lengths;
  for (int k = 0; k < 2000 && lengths.size() < 20; ++k) {
    for (Eigen::Index j = 0; j < act.size(); ++j) act.data()[j] = rng.uniform(-1.0, 1.0);
    env.step(act, out);
    if (out.done(0)) lengths.push_back(out.episode_length[0]);
  }
  ASSERT_EQ(lengths.size(), 20u);
  double mean = 0;
  for (int l : lengths) mean += l / 20.0;
  EXPECT_GT(mean, 4.0);
  EXPECT_LT(mean, 40.0);
}

TEST(Tasks, JumpTerminatesAboveTargetHeightAndIntegratesWithoutRealInfo) {
  auto robot = load_robot("ant");
  const StateLayout layout(*robot, {});
  JumpTaskOptions jo;
  jo.target_height = 0.1;
  JumpTask task(layout, 0.5, jo);
  std::vector<double> s(layout.dim(), 0.0), a(robot->num_motors(), 0.0);
  TaskMemory mem;
  task.begin_episode(s.data(), nullptr, mem);
  const int v = layout.offset("v");
  s[v + 2] = 0.1;  // 0.1 m/s up: +0.05 m per 0.5 s step
  TaskInput in{s.data(), a.data(), s.data(), robot->num_motors(), nullptr};
  TaskOutput o1 = task.evaluate(in, mem);
  EXPECT_NEAR(o1.reward, 0.05, 1e-15);
  EXPECT_FALSE(o1.terminated);
  TaskOutput o2 = task.evaluate(in, mem);
  EXPECT_TRUE(o2.terminated);
  s[v + 2] = -1.0;  // falling earns nothing
  EXPECT_EQ(task.evaluate(in, mem).reward, 0.0);
}

TEST(Tasks, UnknownTaskAndMissingChannelsAreConfigErrors) {
  auto robot = load_robot("hopper");
  const StateLayout layout(*robot, {});
  TaskOptions t;
  // An unknown name stops at loading: the key, the valid names and what was found.
  try {
    load_options(Config::from_string("task:\n  name: fly\n", "run.yaml"), "task", t);
    ADD_FAILURE() << "no ConfigError for task.name fly";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("task.name: expected one of {walk, jump, pybullet}, found \"fly\" at run.yaml:2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(t.name, TaskName::kWalk);  // unchanged
  t.name = static_cast<TaskName>(7);  // outside the enum (a bad cast)
  EXPECT_THROW(make_task(*robot, layout, 0.0165, t), ConfigError);
  t.name = TaskName::kPybullet;  // needs the pybullet layout
  EXPECT_THROW(make_task(*robot, layout, 0.0165, t), ConfigError);
  t.name = TaskName::kJump;
  t.jump.target_height = -1.0;
  EXPECT_THROW(make_task(*robot, layout, 0.0165, t), ConfigError);
}

TEST(BulletVecEnv, NullRobotOrTaskIsACallerMistake) {
  auto robot = load_robot("hopper");
  const StateLayout layout(*robot, {});
  const auto task = make_task(*robot, layout, 0.0165, TaskOptions{});
  EXPECT_THROW(BulletVecEnv(robot, BulletEnvOptions{}, nullptr), std::invalid_argument);
  EXPECT_THROW(BulletVecEnv(nullptr, BulletEnvOptions{}, task), std::invalid_argument);
}
