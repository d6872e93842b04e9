// ModelVecEnv::step does not touch the heap after construction and the first step (every
// member mode, with and without the disagreement penalty, across auto-resets).
#include <gtest/gtest.h>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/sim/robot_model.hpp"

#include "support/malloc_counter.hpp"

using selfmodel::test_support::g_allocs;
using selfmodel::test_support::g_counting;

using namespace selfmodel;

TEST(ModelVecEnvAlloc, StepDoesNotAllocate) {
  auto robot = load_robot("hopper");
  CollectOptions c;
  c.steps = 200;
  c.episode_steps = 50;
  const Dataset data = collect_random_motion(robot, c, 1);
  SelfModelOptions o;
  o.hidden = {16};
  o.ensemble = 3;
  o.max_epochs = 2;
  auto model = std::make_shared<const SelfModel>(fit_self_model(data, o, 0));
  TaskOptions t;
  t.walk.episode_steps = 5;
  auto task = make_task(*robot, StateLayout(*robot, StateOptions{}), model->control_dt(), t);
  for (MemberMode mode : {MemberMode::kRandom, MemberMode::kMean, MemberMode::kFixed}) {
    for (double penalty : {0.0, 0.3}) {
      ModelEnvOptions eo;
      eo.num_envs = 16;
      eo.member_mode = mode;
      eo.member = 2;
      eo.disagreement_penalty = penalty;
      ModelVecEnv env(model, task, data, eo);
      Eigen::MatrixXd obs(env.obs_dim(), 16);
      env.reset(1, obs);
      Eigen::MatrixXd a = Eigen::MatrixXd::Random(env.action_dim(), 16) * 1.5;
      VecStep out;
      env.step(a, out);  // sizes `out`
      g_allocs = 0;
      g_counting = true;
      for (int k = 0; k < 12; ++k) env.step(a, out);
      g_counting = false;
      EXPECT_EQ(g_allocs.load(), 0) << "mode " << static_cast<int>(mode) << " penalty " << penalty;
    }
  }
}
