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
// A one-seed smoke test (one data set, one fit, one PPO run; the interval covers evaluation
// episodes only): the seeded claim over three training seeds is the `science` test
// DynaScience.HalfCheetahBranchedDynaAboveRandomOverThreeSeeds.
#include <gtest/gtest.h>

#include "support/above_random_pipelines.hpp"
#include "support/beats_random.hpp"

using namespace selfmodel;

TEST(DynaIntegration, HalfCheetahBranchedDynaOneSeedSmoke) {
  const test_support::TrainedOnRobot t = test_support::train_half_cheetah_branched(0);
  test_support::expect_above_random_smoke(t.result, t.robot, t.real, t.task, t.eval_episodes);
}
