#pragma once
// The two training pipelines whose policies are checked against random actions on the real
// robot, for one seed (collection, fit and training all use it): the one-seed smoke tests
// (tests/experiment/dyna_itest.cpp, transfer_itest.cpp) and the seeded `science` tests
// (tests/experiment/above_random_science.cpp) run the same code.
#include <memory>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/dyna_iterative.hpp"
#include "selfmodel/experiment/policy_eval.hpp"

namespace selfmodel::test_support {

/// A trained policy with the robot, real env and task it is evaluated on.
struct TrainedOnRobot {
  std::shared_ptr<const RobotModel> robot;
  BulletEnvOptions real;
  TaskOptions task;  // walk, 100-step episodes: the return is the distance walked (m)
  DynaResult result;
  int eval_episodes = 40;
};

/// half_cheetah, |D| = 5000 random-motion transitions, the default self-model (K = 5, 2x256
/// SiLU), 200k imagined steps of MBPO-style branched rollouts (k = 10), 40 real episodes.
inline TrainedOnRobot train_half_cheetah_branched(std::uint64_t seed) {
  TrainedOnRobot t;
  t.robot = load_robot("half_cheetah");
  CollectOptions c;
  c.steps = 5000;
  const Dataset data = collect_random_motion(t.robot, c, seed);
  auto model = std::make_shared<const SelfModel>(fit_self_model(data, SelfModelOptions{}, seed));
  const StateLayout layout(*t.robot, t.real.state);
  auto task = make_task(*t.robot, layout, model->control_dt(), t.task);
  DynaOptions o;
  o.ppo.total_steps = 200000;
  o.rollout_length = 10;  // MBPO-style branches (sets model_env.start = dataset_states)
  o.eval_episodes = t.eval_episodes;  // power: with 10 the CI-overlap rule needs a ~0.6 m difference here
  t.result = train_dyna(t.robot, t.real, task, model, model_env_data(data), o, seed);
  return t;
}

/// hopper, |D| = 10000, configs/transfer.yaml's `model` and `dyna` sections (its iterative mode
/// when it sets one) under that real budget, 40 real episodes. ASSERTs the budget is spent exactly.
inline TrainedOnRobot train_hopper_transfer(std::uint64_t seed) {
  const Config config = Config::from_file(std::string(SELFMODEL_SOURCE_DIR) + "/configs/transfer.yaml");
  SelfModelOptions mo;
  if (config.has("model")) load_options(config, "model", mo);
  DynaOptions o;
  load_options(config, "dyna", o);
  TrainedOnRobot t;
  o.eval_episodes = t.eval_episodes;
  constexpr std::int64_t kBudget = 10000;
  t.robot = load_robot("hopper");
  CollectOptions c;
  c.steps = kBudget;
  const Dataset data = collect_random_motion(t.robot, c, seed);
  const StateLayout layout(*t.robot, t.real.state);
  auto task = make_task(*t.robot, layout, t.real.physics.control_dt, t.task);
  if (o.iterative.rounds > 0) {
    IterativeResult ir = train_dyna_iterative(t.robot, t.real, task, data, kBudget, mo, o, seed);
    EXPECT_EQ(ir.real_transitions(), kBudget);
    t.result = std::move(ir.final);
  } else {
    auto model = std::make_shared<const SelfModel>(fit_self_model(data, mo, seed));
    t.result = train_dyna(t.robot, t.real, task, model, model_env_data(data, kBudget, *model), o, seed);
  }
  return t;
}

}  // namespace selfmodel::test_support
