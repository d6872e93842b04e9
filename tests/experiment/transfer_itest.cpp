// Issue 12, tests: the chosen transfer configuration (configs/transfer.yaml, read from the
// source tree as a user passes it, its `model` and `dyna` sections, the iterative mode when it
// sets one) on hopper at |D| = 10k: the policy trained only inside the self-model walks further
// on the real robot than random actions, with non-overlapping 95 % intervals. Settings fixed
// before the test's first run: hopper, 10000 random-motion transitions (collect seed 0, 100-step
// episodes), the configuration's self-model (fit seed 0) and training (training seed 0), 40
// deterministic real episodes for the policy and 40 for random actions (the power argument of
// dyna_itest.cpp). The outcome of every run of this test is recorded in docs/dyna.md.
// A one-seed smoke test (see dyna_itest.cpp): the seeded claim is the `science` test
// TransferScience.HopperChosenConfigurationAboveRandomOverThreeSeeds.
#include <gtest/gtest.h>

#include "support/above_random_pipelines.hpp"
#include "support/beats_random.hpp"

using namespace selfmodel;

TEST(TransferIntegration, HopperChosenConfigurationOneSeedSmoke) {
  const test_support::TrainedOnRobot t = test_support::train_hopper_transfer(0);
  test_support::expect_above_random_smoke(t.result, t.robot, t.real, t.task, t.eval_episodes);
}
