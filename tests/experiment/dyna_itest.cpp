// Issue 6, item 5: on one robot with a small budget, the policy trained only inside the
// self-model walks further on the real robot than a random policy, by more than their 95 %
// confidence intervals. Settings chosen before the first run and not tuned: half_cheetah, |D| =
// 5000 random-motion transitions (seed 0), the default self-model (K = 5, 2x256 SiLU), the
// default DynaOptions with 200k imagined steps, seed 0, 10 deterministic real episodes each.
#include <gtest/gtest.h>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/policy_eval.hpp"

using namespace selfmodel;

TEST(DynaIntegration, HalfCheetahSelfModelPolicyBeatsRandomOnTheRealRobot) {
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
  const DynaResult r = train_dyna(robot, real, task, model, model_env_data(data), o, 0);
  RealEvalOptions eo;
  eo.episodes = o.eval_episodes;
  const RealEvalResult rnd = evaluate_baseline_in_real_env(robot, real, walk, Baseline::kRandom, eo, 0);
  const ConfidenceInterval& a = r.real_eval.ci;
  const ConfidenceInterval& b = rnd.evaluation.ci;
  RecordProperty("dyna_real", std::to_string(a.estimate));
  RecordProperty("random_real", std::to_string(b.estimate));
  RecordProperty("imagined", std::to_string(r.imagined_eval.ci.estimate));
  EXPECT_GT(a.lo, b.hi) << "self-model policy " << a.estimate << " [" << a.lo << ", " << a.hi
                        << "] vs random " << b.estimate << " [" << b.lo << ", " << b.hi
                        << "]; imagined " << r.imagined_eval.ci.estimate;
}
