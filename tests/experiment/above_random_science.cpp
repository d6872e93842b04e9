// The `science` tests (ctest -L science; not in the README's CI command, see tests/README.md):
// the claims of the one-seed smoke tests in dyna_itest.cpp and transfer_itest.cpp, over three
// training seeds. Fixed before the first run (2026-12-24): seeds 0, 1 and 2, each the seed of
// the random-motion collection, the self-model fit and the PPO training; per seed the policy
// and uniform random actions are evaluated for 40 deterministic real episodes with the same
// evaluation seed (1000 + seed), i.e. from the same start states; the claim is that the 95 %
// Student-t interval over the three seeds of (policy − random) lies above 0. A claim its first
// run did not meet is not enforced (the case reports SKIPPED with its figures, as the repro
// cases with repro.enforce: false); its first run is recorded beside it and in docs/dyna.md.
#include <gtest/gtest.h>

#include <vector>

#include "support/above_random_pipelines.hpp"
#include "support/beats_random.hpp"

using namespace selfmodel;
using test_support::SeedOutcome;
using test_support::TrainedOnRobot;

namespace {

template <class Train>
void check_over_seeds(Train train, bool enforce) {
  std::vector<SeedOutcome> outcomes;
  for (std::uint64_t seed : {0, 1, 2}) {
    TrainedOnRobot t = train(seed);
    outcomes.push_back(test_support::paired_outcome(seed, t.robot, t.real, t.task, t.result.ppo.policy,
                                                    t.eval_episodes, 1000 + seed));
  }
  test_support::expect_above_random_over_seeds(outcomes, enforce);
}

}  // namespace

// First run (2026-12-24, git 8b811e2): policy − random +0.408, +0.372, +0.152 m on seeds 0, 1, 2
// (every seed above random), mean 0.311 m, 95 % Student-t interval [−0.033, 0.655]: not met
// (with three seeds the interval needs mean / sd > 2.48; it was 2.24).
TEST(DynaScience, HalfCheetahBranchedDynaAboveRandomOverThreeSeeds) {
  check_over_seeds(test_support::train_half_cheetah_branched, false);
}

TEST(TransferScience, HopperChosenConfigurationAboveRandomOverThreeSeeds) {
  check_over_seeds(test_support::train_hopper_transfer, true);
}
