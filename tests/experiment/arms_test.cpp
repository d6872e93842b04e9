// The arm steps (experiment/arms.hpp): names, caller mistakes, and that each arm reports the
// real transitions it used and the figures it owns. Small hopper model, tiny budgets.
#include "selfmodel/experiment/arms.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "selfmodel/core/config.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;

namespace {

using test_support::hopper;

ArmContext context(bool with_evaluation) {
  const auto& f = hopper();
  TaskOptions t;
  t.walk.episode_steps = 20;
  ArmContext c;
  c.robot = f.robot;
  c.task = make_task(*f.robot, StateLayout(*f.robot, StateOptions{}), f.model->control_dt(), t);
  if (with_evaluation) {
    ArmEvaluation& e = c.evaluation.emplace();
    e.task = t;
    e.options.episodes = 2;
    e.options.num_envs = 2;
    e.seed = 7;
  }
  return c;
}

DynaOptions tiny_dyna() {
  DynaOptions o;
  o.model_env.num_envs = 4;
  o.ppo.num_steps = 16;
  o.ppo.total_steps = 4 * 16 * 2;
  o.ppo.epochs = 1;
  o.ppo.num_minibatches = 2;
  o.eval_episodes = 2;
  return o;
}

}  // namespace

TEST(ArmsTest, NamesRoundTrip) {
  for (const auto& [arm, name] : enum_names(Arm{})) {
    EXPECT_EQ(arm_name(arm), name);
    EXPECT_EQ(enum_from_string<Arm>(name), arm);
  }
  EXPECT_EQ(arm_name(Arm::kSelfModelIterative), "self_model_iterative");
  EXPECT_TRUE(is_self_model_arm(Arm::kSelfModel));
  EXPECT_TRUE(is_self_model_arm(Arm::kSelfModelIterative));
  EXPECT_FALSE(is_self_model_arm(Arm::kModelFree));
  EXPECT_FALSE(is_self_model_arm(Arm::kRandom));
  EXPECT_THROW(enum_from_string<Arm>("oracle"), ConfigError);
}

TEST(ArmsTest, CallerMistakesAreInvalidArgument) {
  ArmContext no_robot = context(true);
  no_robot.robot = nullptr;
  EXPECT_THROW(run_random_arm(no_robot), std::invalid_argument);
  EXPECT_THROW(run_random_arm(context(false)), std::invalid_argument);
  EXPECT_THROW(run_model_free_arm(no_robot, BulletEnvOptions{}, PpoOptions{}, 1), std::invalid_argument);
  EXPECT_THROW(run_dyna_arm(context(true), BulletEnvOptions{}, nullptr, hopper().data, 0, tiny_dyna(), 1),
               std::invalid_argument);
}

TEST(ArmsTest, RandomArmIsEvaluatedOnly) {
  const ArmResult r = run_random_arm(context(true));
  EXPECT_EQ(r.arm, Arm::kRandom);
  EXPECT_FALSE(r.ppo);
  EXPECT_EQ(r.real_transitions, 0);
  ASSERT_TRUE(r.real_eval);
  EXPECT_EQ(r.real_eval->returns.size(), 2u);
}

TEST(ArmsTest, ModelFreeArmUsesExactlyItsBudget) {
  BulletEnvOptions env;
  env.num_envs = 4;
  const ArmResult r = run_model_free_arm(context(true), env, ppo_options_for_budget(200, 4), 3);
  EXPECT_EQ(r.arm, Arm::kModelFree);
  ASSERT_TRUE(r.ppo);
  EXPECT_EQ(r.real_transitions, 200);
  EXPECT_EQ(r.ppo->summary.env_steps, 200);
  EXPECT_TRUE(r.real_eval);
  EXPECT_FALSE(r.imagined_eval);
}

TEST(ArmsTest, DynaArmInAGivenModelReportsItsFigures) {
  const auto& f = hopper();
  const ArmResult r = run_dyna_arm(context(false), BulletEnvOptions{}, f.model, f.data, 300, tiny_dyna(), 5);
  EXPECT_EQ(r.arm, Arm::kSelfModel);
  EXPECT_EQ(r.real_transitions, 300);
  ASSERT_TRUE(r.ppo && r.imagined_eval && r.dyna_real_eval);
  EXPECT_EQ(r.model, f.model);
  EXPECT_FALSE(r.fit);
  EXPECT_FALSE(r.real_eval);  // no ArmContext::evaluation
  EXPECT_FALSE(r.disagreement);
  ASSERT_FALSE(r.curve.empty());
  EXPECT_EQ(r.curve.back().real.returns, r.dyna_real_eval->returns);
}

TEST(ArmsTest, SelfModelArmFitsOnItsData) {
  const auto& f = hopper();
  SelfModelOptions mo;
  mo.hidden = {16};
  mo.ensemble = 2;
  mo.batch_size = 64;
  mo.max_epochs = 2;
  const ArmResult r = run_self_model_arm(context(true), BulletEnvOptions{}, f.data, mo, tiny_dyna(), 5);
  ASSERT_TRUE(r.fit);
  EXPECT_EQ(r.fit->transitions, f.data.num_transitions());
  EXPECT_EQ(r.real_transitions, f.data.num_transitions());
  ASSERT_TRUE(r.model);
  EXPECT_EQ(r.model->info().at("fit").at("transitions").get<std::int64_t>(), f.data.num_transitions());
  EXPECT_TRUE(r.real_eval);
}
