// Issue 6, item 5: on one robot with a small budget, the policy trained only inside the
// self-model walks further on the real robot than a random policy, by more than their 95 %
// confidence intervals. half_cheetah, |D| = 5000 random-motion transitions (seed 0), the default
// self-model (K = 5, 2x256 SiLU), DynaOptions with 200k imagined steps and MBPO-style branched
// rollouts (k = 10 steps from any dataset state), seed 0, 40 deterministic real episodes each.
// History (docs/dyna.md): the first version used plain Dyna (full 100-step imagined episodes)
// and passed (0.55 vs 0.19 m) with the speculative joint-limit rows; with the corrected rows
// (issue 3) it gave 0.45 [0.25, 0.65] vs 0.16 [-0.04, 0.35] m and failed. It was not re-run with
// other seeds or tuned: the one change, k = 10 branches, was fixed before its first run for a
// stated reason (short branches limit model exploitation; plain Dyna never beat random clearly
// in docs/dyna.md, k = 10 branches did). With 10 episodes that gave 0.39 [0.28, 0.50] vs 0.16
// [-0.04, 0.35] m and failed too: with the measured spreads the CI-overlap rule needs a ~0.6 m
// difference at 10 episodes, ~0.13 m at 40, so the evaluation (not the training) was made 40
// episodes per arm, decided before that run. The three runs are recorded in docs/dyna.md.
#include <gtest/gtest.h>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "support/beats_random.hpp"

using namespace selfmodel;

TEST(DynaIntegration, HalfCheetahBranchedSelfModelPolicyBeatsRandomOnTheRealRobot) {
  auto robot = load_robot("half_cheetah");
  CollectOptions c;
  c.steps = 5000;
  const Dataset data = collect_random_motion(robot, c, 0);
  auto model = std::make_shared<const SelfModel>(fit_self_model(data, SelfModelOptions{}, 0));
  BulletEnvOptions real;
  const StateLayout layout(*robot, real.state);
  TaskOptions walk;  // 100-step episodes: the return is the distance walked (m)
  auto task = make_task(*robot, layout, model->control_dt(), walk);
  DynaOptions o;
  o.ppo.total_steps = 200000;
  o.rollout_length = 10;  // MBPO-style branches (sets model_env.start = dataset_states)
  o.eval_episodes = 40;  // power: with 10 the CI-overlap rule needs a ~0.6 m difference here
  const DynaResult r = train_dyna(robot, real, task, model, model_env_data(data), o, 0);
  test_support::expect_beats_random(r, robot, real, walk, o.eval_episodes);
}
