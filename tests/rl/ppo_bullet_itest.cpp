// PPO on the real Bullet robot, end to end but tiny: the |D| = 1000 budget mode on the hopper,
// the policy file, and the real-env evaluation with trajectories.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "selfmodel/core/io.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {
namespace {

TEST(PpoBullet, BudgetModeOnHopperThenEvaluate) {
  auto robot = load_robot("hopper");
  BulletEnvOptions eo;
  eo.num_envs = 4;
  const StateLayout layout(*robot, eo.state);
  TaskOptions to;  // walk, 100-step episodes
  BulletVecEnv env(robot, eo, make_task(*robot, layout, eo.physics.control_dt, to));
  const PpoResult r = train_ppo(env, ppo_options_for_budget(1000, 4), 1);
  EXPECT_EQ(r.summary.env_steps, 1000);
  EXPECT_EQ(env.total_steps(), 1000);  // exactly |D| real transitions, none hidden
  EXPECT_EQ(r.summary.updates, 4);
  EXPECT_EQ(r.summary.episodes, 8);  // 4 envs × 250 steps = 2 complete 100-step episodes each
  EXPECT_EQ(r.summary.stop_reason, PpoStopReason::kBudgetReached);
  for (const PpoUpdateStats& s : r.history) {
    EXPECT_TRUE(std::isfinite(s.policy_loss));
    EXPECT_TRUE(std::isfinite(s.approx_kl));
  }

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("selfmodel_ppo_bullet_itest_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  save_policy(dir / "policy.smpol", r.policy);
  GaussianPolicy loaded = load_policy(dir / "policy.smpol");
  RealEvalOptions ev;
  ev.episodes = 3;
  ev.record_trajectories = true;
  const RealEvalResult a = evaluate_in_real_env(robot, eo, to, loaded, ev, 5);
  const RealEvalResult b = evaluate_in_real_env(robot, eo, to, loaded, ev, 5);
  ASSERT_EQ(a.evaluation.returns.size(), 3u);
  EXPECT_EQ(a.evaluation.returns, b.evaluation.returns);  // deterministic given the seed
  for (int len : a.evaluation.lengths) EXPECT_EQ(len, 100);
  ASSERT_EQ(a.trajectories.size(), 3u);
  EXPECT_EQ(a.trajectories[0].x.size(), 100u);  // reset state + 99 in-episode steps
  EXPECT_NEAR(a.trajectories[0].t[1], eo.physics.control_dt, 1e-12);
  write_trajectories_csv(dir / "trajectories.csv", a.trajectories);
  write_trajectory_plots(dir, a.trajectories, "hopper / walk");
  EXPECT_TRUE(std::filesystem::exists(dir / "path.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "height.svg"));
  EXPECT_NE(read_file(dir / "trajectories.csv").find("episode,step,t,x,y,z"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace selfmodel
