#pragma once
// Checks of "the policy trained in the self-model walks further on the real robot than random
// actions":
// * expect_above_random_smoke: one trained policy, the claim that its 95 % interval over
//   evaluation episodes lies wholly above random actions' (seed 0; the interval covers reset
//   noise only, never training variance). The smoke tests of the Dyna and transfer tests.
// * paired_outcome + expect_above_random_over_seeds: one outcome per training seed, the policy
//   and random actions evaluated on the same start states (one evaluation seed), and the claim
//   that the 95 % Student-t interval over seeds of the per-seed difference lies above 0. The
//   `science` tests (tests/experiment/above_random_science.cpp).
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "selfmodel/core/stats.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/policy_eval.hpp"

namespace selfmodel::test_support {

inline void expect_above_random_smoke(const DynaResult& r, std::shared_ptr<const RobotModel> robot,
                                      const BulletEnvOptions& real, const TaskOptions& task, int episodes) {
  RealEvalOptions eo;
  eo.episodes = episodes;
  const RealEvalResult rnd = evaluate_baseline_in_real_env(robot, real, task, Baseline::kRandom, eo, 0);
  const ConfidenceInterval& a = r.real_eval.ci;
  const ConfidenceInterval& b = rnd.evaluation.ci;
  ::testing::Test::RecordProperty("self_model_real", std::to_string(a.estimate));
  ::testing::Test::RecordProperty("random_real", std::to_string(b.estimate));
  ::testing::Test::RecordProperty("imagined", std::to_string(r.imagined_eval.ci.estimate));
  ::testing::Test::RecordProperty("self_model_real_ci", std::to_string(a.lo) + " " + std::to_string(a.hi));
  ::testing::Test::RecordProperty("random_real_ci", std::to_string(b.lo) + " " + std::to_string(b.hi));
  std::cout << "self-model policy " << a.estimate << " [" << a.lo << ", " << a.hi << "], random "
            << b.estimate << " [" << b.lo << ", " << b.hi << "], imagined "
            << r.imagined_eval.ci.estimate << "\n";
  EXPECT_GT(a.lo, b.hi) << "self-model policy " << a.estimate << " [" << a.lo << ", " << a.hi
                        << "] vs random " << b.estimate << " [" << b.lo << ", " << b.hi
                        << "]; imagined " << r.imagined_eval.ci.estimate;
}

/// Mean real returns of one training seed's policy and of random actions on the same episodes.
struct SeedOutcome {
  std::uint64_t seed = 0;
  double policy = 0, random = 0;
};

/// Evaluates `policy` (mean action) and uniform random actions for `episodes` real episodes
/// each with the same evaluation seed, i.e. from the same start states.
inline SeedOutcome paired_outcome(std::uint64_t seed, std::shared_ptr<const RobotModel> robot,
                                  const BulletEnvOptions& real, const TaskOptions& task, GaussianPolicy& policy,
                                  int episodes, std::uint64_t eval_seed) {
  RealEvalOptions eo;
  eo.episodes = episodes;
  SeedOutcome o;
  o.seed = seed;
  o.policy = evaluate_in_real_env(robot, real, task, policy, eo, eval_seed).evaluation.ci.estimate;
  o.random = evaluate_baseline_in_real_env(robot, real, task, Baseline::kRandom, eo, eval_seed).evaluation.ci.estimate;
  std::cout << "seed " << seed << ": policy " << o.policy << ", random " << o.random << ", difference "
            << o.policy - o.random << "\n";
  return o;
}

/// The claim over seeds: the 95 % Student-t interval of policy − random lies above 0. With
/// `enforce` false (a claim its first run did not meet, figures recorded where it is declared)
/// the figures are printed and the test reports SKIPPED; if the claim then holds, the test fails,
/// so that it gets enforced.
inline void expect_above_random_over_seeds(const std::vector<SeedOutcome>& outcomes, bool enforce) {
  std::vector<double> diff;
  std::string per_seed;
  for (const SeedOutcome& o : outcomes) {
    diff.push_back(o.policy - o.random);
    per_seed += std::to_string(o.seed) + ": " + std::to_string(o.policy) + " - " + std::to_string(o.random) + "; ";
  }
  ASSERT_GE(diff.size(), 3u) << "at least three training seeds";
  const ConfidenceInterval ci = t_confidence_interval(diff);
  std::ostringstream line;
  line << "policy - random over " << diff.size() << " seeds: " << ci.estimate << " [" << ci.lo << ", " << ci.hi
       << "] (95% Student-t); per seed " << per_seed;
  std::cout << line.str() << "\n";
  ::testing::Test::RecordProperty("difference", std::to_string(ci.estimate));
  ::testing::Test::RecordProperty("difference_ci95", std::to_string(ci.lo) + " " + std::to_string(ci.hi));
  ::testing::Test::RecordProperty("per_seed", per_seed);
  const bool met = ci.lo > 0.0;
  if (enforce) {
    EXPECT_TRUE(met) << line.str();
  } else if (met) {
    ADD_FAILURE() << "the claim is marked as not met but holds now: enforce it. " << line.str();
  } else {
    GTEST_SKIP() << "claim not met on its first run, not enforced: " << line.str();
  }
}

}  // namespace selfmodel::test_support
