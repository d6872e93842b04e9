#pragma once
// The "beats random actions on the real robot" check of the Dyna and transfer integration
// tests: the same number of deterministic episodes of uniform random actions (seed 0), the two
// returns and intervals recorded as test properties, and the claim that the policy's 95 %
// interval lies wholly above random's.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/policy_eval.hpp"

namespace selfmodel::test_support {

inline void expect_beats_random(const DynaResult& r, std::shared_ptr<const RobotModel> robot,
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

}  // namespace selfmodel::test_support
