// PPO's update on 1 and 2 threads: the same bytes (the actor's and the critic's parts run on
// different threads, and neither's arithmetic depends on it).
#include "selfmodel/rl/ppo_threads.hpp"

#include <gtest/gtest.h>

#include "rl/probe_envs.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/rl/ppo.hpp"

namespace selfmodel {
namespace {

PpoResult train(int threads, PpoPrecision precision, std::uint64_t seed) {
  set_ppo_update_threads(threads);
  test::PointMassEnv env(8);
  PpoOptions o;
  o.total_steps = 8 * 32 * 4;
  o.num_steps = 32;
  o.num_minibatches = 4;
  o.epochs = 3;
  o.update_precision = precision;
  PpoResult r = train_ppo(env, o, seed);
  set_ppo_update_threads(1);
  return r;
}

void expect_same(const PpoResult& a, const PpoResult& b) {
  EXPECT_EQ(a.policy.actor().params(), b.policy.actor().params());
  EXPECT_EQ(a.policy.critic().params(), b.policy.critic().params());
  EXPECT_EQ(a.policy.log_std(), b.policy.log_std());
}

TEST(PpoUpdateThreads, OneAndTwoThreadsGiveTheSameBytes) {
  for (PpoPrecision p : {PpoPrecision::kFloat, PpoPrecision::kDouble}) {
    const PpoResult one = train(1, p, 5), two = train(2, p, 5), three = train(3, p, 5);
    expect_same(one, two);
    expect_same(one, three);
    // A different seed trains a different policy (the comparison can fail).
    EXPECT_NE(one.policy.actor().params(), train(2, p, 6).policy.actor().params());
  }
}

TEST(PpoUpdateThreads, RejectsFewerThanOne) {
  EXPECT_THROW(set_ppo_update_threads(0), ConfigError);
  EXPECT_EQ(ppo_update_threads(), 1);
}

}  // namespace
}  // namespace selfmodel
