// Issue 12, tests: the chosen transfer configuration (configs/transfer.yaml, read from the
// source tree as a user passes it) on hopper at |D| = 10k: the policy trained only inside the
// self-model walks further on the real robot than random actions, with non-overlapping 95 %
// intervals. Settings fixed before the test's first run: hopper, 10000 random-motion
// transitions (collect seed 0, 100-step episodes), the default self-model (K = 5, 2x256 SiLU,
// fit seed 0), configs/transfer.yaml's dyna section as it is (300032 imagined steps, penalty
// 0.01 x max pairwise disagreement), training seed 0, 40 deterministic real episodes for the
// policy and 40 for random actions (the power argument of dyna_itest.cpp). The outcome of every
// run of this test is recorded in docs/dyna.md ("Transfer").
#include <gtest/gtest.h>

#include "selfmodel/core/config.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "support/beats_random.hpp"

using namespace selfmodel;

TEST(TransferIntegration, HopperChosenConfigurationBeatsRandomOnTheRealRobot) {
  const Config config = Config::from_file(std::string(SELFMODEL_SOURCE_DIR) + "/configs/transfer.yaml");
  DynaOptions o;
  load_options(config, "dyna", o);
  o.eval_episodes = 40;
  auto robot = load_robot("hopper");
  CollectOptions c;
  c.steps = 10000;
  const Dataset data = collect_random_motion(robot, c, 0);
  auto model = std::make_shared<const SelfModel>(fit_self_model(data, SelfModelOptions{}, 0));
  BulletEnvOptions real;
  const StateLayout layout(*robot, real.state);
  TaskOptions walk;
  auto task = make_task(*robot, layout, model->control_dt(), walk);
  const DynaResult r = train_dyna(robot, real, task, model, model_env_data(data), o, 0);
  test_support::expect_beats_random(r, robot, real, walk, o.eval_episodes);
}
