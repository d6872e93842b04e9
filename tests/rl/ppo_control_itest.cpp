// Rung 5 of the PPO ladder: a small continuous-control task (the 2-D point mass of
// probe_envs.hpp) solved within a fixed budget, seeds fixed in advance.
#include <gtest/gtest.h>

#include "rl/probe_envs.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/ppo.hpp"

namespace selfmodel {
namespace {

// Mean return of a fixed controller a = clip(−kp·p − kd·v) over the evaluation episodes.
double controller_return(double kp, double kd, int episodes, std::uint64_t seed) {
  test::PointMassEnv env(8);
  double total = 0;
  int done = 0;
  for (int round = 0; done < episodes; ++round) {
    Eigen::MatrixXd obs(4, 8), a(2, 8);
    env.reset(seed + static_cast<std::uint64_t>(round), obs);
    VecStep st;
    for (int t = 0; t < test::PointMassEnv::kEpisodeSteps; ++t) {
      a = (-kp * obs.topRows(2) - kd * obs.bottomRows(2)).cwiseMax(-1.0).cwiseMin(1.0);
      env.step(a, st);
      obs = st.obs;
      if (t + 1 == test::PointMassEnv::kEpisodeSteps)
        for (int i = 0; i < 8; ++i) total += st.episode_return[i];
    }
    done += 8;
  }
  return total / done;
}

TEST(PpoControl, PointMassReachesTheOrigin) {
  // References: doing nothing scores about −50·E‖p0‖² = −33; a hand-tuned PD controller
  // (kp 3, kd 2.5) about −3. Pass: PPO's deterministic policy removes at least 75 % of the
  // do-nothing cost within 200k steps, for both pre-chosen seeds.
  const double zero = controller_return(0.0, 0.0, 64, 99);
  const double pd = controller_return(3.0, 2.5, 64, 99);
  RecordProperty("zero_action_return", std::to_string(zero));
  RecordProperty("pd_return", std::to_string(pd));
  ASSERT_LT(zero, -25.0);
  ASSERT_GT(pd, -8.0);
  for (std::uint64_t seed : {1u, 2u}) {
    test::PointMassEnv env(8);
    PpoOptions o;
    o.total_steps = 200000;
    o.num_steps = 256;  // 8 × 256 = 2048 samples per update, CleanRL's batch
    PpoResult r = train_ppo(env, o, seed);
    test::PointMassEnv eval_env(8);
    const PolicyEvaluation ev = evaluate_policy(eval_env, r.policy, 64, 1000 + seed);
    std::cout << "seed " << seed << ": PPO " << ev.ci.estimate << " [" << ev.ci.lo << ", "
              << ev.ci.hi << "], zero " << zero << ", PD " << pd << ", train " << r.summary.wall_s
              << " s\n";
    EXPECT_GT(ev.ci.estimate, 0.25 * zero);
  }
}

}  // namespace
}  // namespace selfmodel
