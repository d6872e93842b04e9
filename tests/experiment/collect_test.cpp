#include "selfmodel/experiment/collect.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

namespace {
bool same_bytes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}
}  // namespace

TEST(Collect, ExactCountEpisodesAndContinuity) {
  CollectOptions o;
  o.steps = 250;
  o.episode_steps = 100;
  const Dataset d = collect_random_motion(load_robot("hopper"), o, 1);
  ASSERT_EQ(d.num_transitions(), 250);
  ASSERT_EQ(d.num_episodes(), 3);
  EXPECT_EQ(d.episode_begin, (std::vector<std::int64_t>{0, 100, 200, 250}));
  // Within an episode the next state of one transition is the state of the next.
  for (int e = 0; e < d.num_episodes(); ++e)
    for (auto t = d.episode_begin[e]; t + 1 < d.episode_begin[e + 1]; ++t)
      ASSERT_EQ(d.next_states.col(t), d.states.col(t + 1)) << "t=" << t;
  EXPECT_LE(d.actions.maxCoeff(), 1.0);
  EXPECT_GE(d.actions.minCoeff(), -1.0);
  EXPECT_EQ(d.state_dim(), 2 * 3 + 5);
}

TEST(Collect, DeterministicPerSeedAndIndependentOfThreads) {
  CollectOptions o;
  o.steps = 300;
  o.episode_steps = 50;
  const Dataset a = collect_random_motion(load_robot("ant"), o, 7);
  o.threads = 2;
  const Dataset b = collect_random_motion(load_robot("ant"), o, 7);
  EXPECT_TRUE(same_bytes(a.states, b.states));
  EXPECT_TRUE(same_bytes(a.actions, b.actions));
  EXPECT_TRUE(same_bytes(a.next_states, b.next_states));
  const Dataset c = collect_random_motion(load_robot("ant"), o, 8);
  EXPECT_FALSE(same_bytes(a.states, c.states));
}

TEST(Collect, BadOptionsAreRejected) {
  CollectOptions o;
  o.steps = 0;
  EXPECT_THROW(collect_random_motion(load_robot("hopper"), o, 0), ConfigError);
  o.steps = 10;
  o.episode_steps = -3;
  EXPECT_THROW(collect_random_motion(load_robot("hopper"), o, 0), ConfigError);
}
