// Dataset subsetting and the by-episode split (file refusal: dataset_io_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "model/linear_system.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"

using namespace selfmodel;

namespace {

Dataset sample(int episodes = 10, int length = 20) {
  return test::make_linear_dataset(test::make_linear_system(3, 2, 1), episodes, length, 2);
}

}  // namespace

TEST(Dataset, FirstTransitionsCutsTheLastEpisode) {
  const Dataset d = sample(10, 20);
  const Dataset f = d.first_transitions(45);
  f.validate();
  EXPECT_EQ(f.num_transitions(), 45);
  EXPECT_EQ(f.episode_begin, (std::vector<std::int64_t>{0, 20, 40, 45}));
  EXPECT_EQ(f.states, d.states.leftCols(45));
  EXPECT_EQ(f.next_states, d.next_states.leftCols(45));
  EXPECT_EQ(d.first_transitions(40).episode_begin, (std::vector<std::int64_t>{0, 20, 40}));
  EXPECT_EQ(d.first_transitions(1000).num_transitions(), 200);
  EXPECT_THROW(d.first_transitions(0), ConfigError);
}

TEST(Dataset, SplitIsByWholeEpisodesDisjointAndSeeded) {
  const Dataset d = sample(20, 15);
  Rng r1(5), r2(5), r3(6);
  const DatasetSplit a = split_by_episode(d, 0.25, r1);
  const DatasetSplit b = split_by_episode(d, 0.25, r2);
  const DatasetSplit c = split_by_episode(d, 0.25, r3);
  EXPECT_EQ(a.holdout_episodes.size(), 5u);
  EXPECT_EQ(a.train_episodes.size(), 15u);
  EXPECT_EQ(a.holdout_episodes, b.holdout_episodes);
  EXPECT_NE(a.holdout_episodes, c.holdout_episodes);
  std::set<int> all(a.train_episodes.begin(), a.train_episodes.end());
  for (int e : a.holdout_episodes) EXPECT_TRUE(all.insert(e).second) << "episode " << e << " on both sides";
  EXPECT_EQ(all.size(), 20u);
  // Every hold-out episode appears whole and unchanged; no hold-out transition is in training.
  ASSERT_EQ(a.holdout.num_episodes(), 5);
  for (int i = 0; i < 5; ++i) {
    const int e = a.holdout_episodes[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.holdout.states.middleCols(a.holdout.episode_begin[i], 15),
              d.states.middleCols(d.episode_begin[e], 15));
  }
  for (Eigen::Index j = 0; j < a.holdout.num_transitions(); ++j)
    for (Eigen::Index k = 0; k < a.train.num_transitions(); ++k)
      ASSERT_FALSE(a.holdout.states.col(j) == a.train.states.col(k) &&
                   a.holdout.actions.col(j) == a.train.actions.col(k));
  EXPECT_EQ(a.train.num_transitions() + a.holdout.num_transitions(), d.num_transitions());
}

TEST(Dataset, SplitNeedsTwoEpisodes) {
  Rng r(1);
  EXPECT_THROW(split_by_episode(sample(1, 30), 0.1, r), ConfigError);
  EXPECT_THROW(split_by_episode(sample(5, 30), 0.0, r), ConfigError);
  // A tiny fraction still holds out one episode and keeps one for training.
  const DatasetSplit s = split_by_episode(sample(2, 30), 0.01, r);
  EXPECT_EQ(s.holdout_episodes.size(), 1u);
  EXPECT_EQ(s.train_episodes.size(), 1u);
}

TEST(Dataset, SplitForFitUsesOnlyTheFirstTransitions) {
  const Dataset d = sample(30, 20);
  SelfModelOptions o;
  o.transitions = 200;
  const DatasetSplit s = split_for_fit(d, o, 3);
  EXPECT_EQ(s.train.num_transitions() + s.holdout.num_transitions(), 200);
  for (int e : s.holdout_episodes) EXPECT_LT(e, 10);
  EXPECT_EQ(split_for_fit(d, o, 3).holdout_episodes, s.holdout_episodes);
  o.transitions = 601;
  EXPECT_THROW(split_for_fit(d, o, 3), ConfigError);
}
