// Iterative self-modelling under a fixed real budget: the budget split, policy data collection
// (exact counts, episode boundaries, determinism), dataset concatenation, and train_dyna_iterative
// spending exactly |D| real transitions, deterministically; transfer diagnostics on a tiny run.
#include "selfmodel/experiment/dyna_iterative.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <string>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/transfer_diagnostics.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;
using test_support::hopper;

namespace {

std::shared_ptr<const Task> walk(int steps) {
  TaskOptions t;
  t.name = TaskName::kWalk;
  t.walk.episode_steps = steps;
  const auto& f = hopper();
  return make_task(*f.robot, StateLayout(*f.robot, StateOptions{}), f.model->control_dt(), t);
}

GaussianPolicy fresh_policy(std::uint64_t seed) {
  const auto& f = hopper();
  Rng rng(seed);
  return GaussianPolicy(f.data.state_dim(), f.data.action_dim(), PolicyNetOptions{}, rng);
}

DynaOptions tiny(int rounds) {
  DynaOptions o;
  o.model_env.num_envs = 4;
  o.ppo.num_steps = 16;
  o.ppo.total_steps = 4 * 16 * 6;
  o.ppo.epochs = 2;
  o.ppo.num_minibatches = 2;
  o.eval_episodes = 2;
  o.iterative.rounds = rounds;
  o.iterative.random_fraction = 0.5;
  return o;
}

SelfModelOptions tiny_model() {
  SelfModelOptions m;
  m.hidden = {16};
  m.ensemble = 2;
  m.batch_size = 64;
  m.max_epochs = 3;
  return m;
}

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST(RealBudget, SplitsExactly) {
  IterativeOptions o;
  o.rounds = 3;
  o.random_fraction = 0.5;
  for (std::int64_t budget : {4, 5, 10, 1000, 1001, 99999}) {
    const RealBudget b = split_real_budget(budget, o);
    EXPECT_EQ(b.total(), budget) << budget;
    ASSERT_EQ(b.rounds.size(), 3u);
    for (std::int64_t r : b.rounds) EXPECT_GE(r, 1);
    EXPECT_GE(b.random, 1);
  }
  EXPECT_EQ(split_real_budget(1000, o).random, 500);
  EXPECT_EQ(split_real_budget(1000, o).rounds, (std::vector<std::int64_t>{167, 167, 166}));
  EXPECT_THROW(split_real_budget(3, o), ConfigError);
  o.rounds = 0;
  EXPECT_EQ(split_real_budget(7, o).random, 7);
  o.random_fraction = 1.0;
  EXPECT_THROW(split_real_budget(7, o), ConfigError);
}

TEST(PolicyData, ExactCountsEpisodesAndDeterminism) {
  const auto& f = hopper();
  const GaussianPolicy p = fresh_policy(1);
  const Dataset a = collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), p, 95, true, 7);
  const Dataset b = collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), p, 95, true, 7);
  const Dataset c = collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), p, 95, true, 8);
  const Dataset m = collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), p, 95, false, 7);
  EXPECT_EQ(a.num_transitions(), 95);
  EXPECT_EQ(a.layout_signature, f.data.layout_signature);
  EXPECT_EQ(a.episode_begin.front(), 0);
  EXPECT_EQ(a.episode_begin.back(), 95);
  for (int e = 0; e < a.num_episodes(); ++e) EXPECT_LE(a.episode_length(e), 30);
  EXPECT_GE(a.num_episodes(), 4);  // 95 steps of at most 30-step episodes
  // Within an episode the next state is the following state.
  for (int e = 0; e < a.num_episodes(); ++e)
    for (std::int64_t t = a.episode_begin[e]; t + 1 < a.episode_begin[e + 1]; ++t)
      EXPECT_EQ(a.next_states.col(t), a.states.col(t + 1));
  EXPECT_TRUE(same(a.states, b.states));
  EXPECT_TRUE(same(a.actions, b.actions));
  EXPECT_FALSE(same(a.actions, c.actions));
  EXPECT_FALSE(same(a.actions, m.actions));  // sampled vs mean actions
  EXPECT_LE(a.actions.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_THROW(collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), p, 0, true, 7),
               ConfigError);
}

TEST(PolicyData, ConcatenationKeepsEpisodes) {
  const auto& f = hopper();
  const Dataset x = f.data.first_transitions(120);
  const Dataset y = collect_policy_transitions(f.robot, BulletEnvOptions{}, walk(30), fresh_policy(2), 40, true, 1);
  const Dataset z = concatenate_datasets(x, y);
  EXPECT_EQ(z.num_transitions(), 160);
  EXPECT_EQ(z.num_episodes(), x.num_episodes() + y.num_episodes());
  EXPECT_NO_THROW(z.validate());
  EXPECT_EQ(z.states.rightCols(40), y.states);
  EXPECT_EQ(z.states.leftCols(120), x.states);
  Dataset other = y;
  other.layout_signature = "something else";
  EXPECT_THROW(concatenate_datasets(x, other), ConfigError);
}

TEST(IterativeDyna, SpendsExactlyTheRealBudgetDeterministically) {
  const auto& f = hopper();
  auto run = [&](std::uint64_t seed) {
    return train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data, 300, tiny_model(),
                                tiny(2), seed);
  };
  const IterativeResult r = run(3);
  EXPECT_EQ(r.real_transitions(), 300);
  ASSERT_EQ(r.rounds.size(), 3u);
  EXPECT_EQ(r.rounds[0].added, 150);
  EXPECT_EQ(r.rounds[1].added, 75);
  EXPECT_EQ(r.rounds[2].added, 75);
  EXPECT_EQ(r.rounds[0].real_transitions, 150);
  EXPECT_EQ(r.rounds[2].real_transitions, 300);
  // The random part is the first 150 transitions of the random-motion data.
  EXPECT_EQ(r.real_data.states.leftCols(150), f.data.states.leftCols(150));
  EXPECT_EQ(r.rounds[2].fit.transitions, 300);
  std::int64_t imagined = 0;
  for (const IterativeRound& k : r.rounds) imagined += k.dyna.ppo.summary.env_steps;
  EXPECT_EQ(imagined, tiny(2).ppo.total_steps);
  // The curve counts on across phases.
  EXPECT_EQ(r.rounds[2].dyna.curve.back().imagined_steps, imagined);
  const IterativeResult again = run(3), other = run(4);
  EXPECT_EQ(r.final.ppo.policy.actor().params(), again.final.ppo.policy.actor().params());
  EXPECT_TRUE(same(r.real_data.states, again.real_data.states));
  EXPECT_FALSE(same(r.real_data.states, other.real_data.states));
  const std::string csv = iterative_rounds_csv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  // Not enough random data, or a budget too small for the rounds.
  EXPECT_THROW(train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data.first_transitions(100),
                                    300, tiny_model(), tiny(2), 3),
               ConfigError);
  EXPECT_THROW(train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data, 2, tiny_model(),
                                    tiny(2), 3),
               ConfigError);
}

TEST(IterativeDyna, ProgressNamesEachPhaseAndChangesNothing) {
  const auto& f = hopper();
  std::vector<std::string> stages;
  DynaCallbacks cb;
  cb.progress = [&](const ProgressEvent& e) {
    if (stages.empty() || stages.back() != e.stage) stages.push_back(e.stage);
  };
  const IterativeResult r =
      train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data, 300, tiny_model(), tiny(1), 3, cb);
  const std::vector<std::string> want{"round 1/2: fit", "round 1/2: imagined PPO", "round 2/2: real episodes",
                                      "round 2/2: fit", "round 2/2: imagined PPO"};
  EXPECT_EQ(stages, want);
  const IterativeResult quiet =
      train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data, 300, tiny_model(), tiny(1), 3);
  EXPECT_EQ(r.final.ppo.policy.actor().params(), quiet.final.ppo.policy.actor().params());
}

TEST(IterativeDyna, HybridTrainsPpoOnTheRealEpisodes) {
  const auto& f = hopper();
  auto run = [&](std::uint64_t seed, bool hybrid) {
    DynaOptions o = tiny(2);
    o.iterative.ppo_on_real = hybrid;
    return train_dyna_iterative(f.robot, BulletEnvOptions{}, walk(20), f.data, 300, tiny_model(), o, seed);
  };
  const IterativeResult h = run(3, true);
  EXPECT_EQ(h.real_transitions(), 300);
  ASSERT_EQ(h.rounds.size(), 3u);
  EXPECT_EQ(h.rounds[0].real_ppo_updates, 0);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(h.rounds[k].added, 75);
    EXPECT_EQ(h.rounds[k].real_ppo_updates, 1) << "75 real steps: one rollout of PPO on the real robot";
    EXPECT_EQ(h.rounds[k].episodes, 3) << "75 steps of 20-step episodes";  // ended within the budget
  }
  // The round's data are the PPO phase's real transitions: consecutive within episodes, clipped actions.
  const Dataset& d = h.real_data;
  int real_episodes = 0;
  for (int e = 0; e < d.num_episodes(); ++e) {
    if (d.episode_begin[e] < 150) continue;
    ++real_episodes;
    for (std::int64_t t = d.episode_begin[e]; t + 1 < d.episode_begin[e + 1]; ++t)
      EXPECT_EQ(d.next_states.col(t), d.states.col(t + 1));
  }
  EXPECT_EQ(real_episodes, 2 * 4) << "each round: 3 whole 20-step episodes and a cut one";
  EXPECT_LE(d.actions.rightCols(150).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_EQ(h.real_data.states.leftCols(150), f.data.states.leftCols(150));
  // Deterministic; another seed or the plain iterative mode differ.
  const IterativeResult again = run(3, true), other = run(4, true), plain = run(3, false);
  EXPECT_EQ(h.final.ppo.policy.actor().params(), again.final.ppo.policy.actor().params());
  EXPECT_TRUE(same(h.real_data.actions, again.real_data.actions));
  EXPECT_FALSE(same(h.real_data.actions, other.real_data.actions));
  EXPECT_FALSE(same(h.real_data.actions, plain.real_data.actions));
  EXPECT_NE(h.final.ppo.policy.actor().params(), plain.final.ppo.policy.actor().params());
  // The rounds' JSON names the real updates only for the hybrid.
  EXPECT_EQ(iterative_rounds_json(h)[1]["real_ppo_updates"], 1);
  EXPECT_FALSE(iterative_rounds_json(plain)[1].contains("real_ppo_updates"));
  // The hybrid needs rounds to train on.
  DynaOptions bad = tiny(0);
  bad.iterative.ppo_on_real = true;
  try {
    bad.validate();
    ADD_FAILURE() << "ppo_on_real with rounds 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dyna.iterative.ppo_on_real"), std::string::npos) << e.what();
  }
}

TEST(TransferDiagnostics, PairsRealAndImaginedEpisodes) {
  const auto& f = hopper();
  const GaussianPolicy p = fresh_policy(5);
  const TransferDiagnosis d = diagnose_transfer(f.robot, BulletEnvOptions{}, walk(15), f.model,
                                                model_env_data(f.data), ModelEnvOptions{}, p, 3, 2);
  ASSERT_EQ(d.episodes.size(), 3u);
  for (const PairedEpisode& e : d.episodes) {
    EXPECT_EQ(e.real_states.cols(), static_cast<Eigen::Index>(e.real_rewards.size()) + 1);
    EXPECT_EQ(e.one_step_error.size(), e.real_rewards.size());
    EXPECT_EQ(e.open_loop_error.size(), e.real_rewards.size());
    // Same start state on the robot and in the model.
    EXPECT_EQ(e.imagined_states.col(0), e.real_states.col(0));
    // The first open-loop step is the one-step prediction, in other units: both zero or both not.
    EXPECT_GT(e.one_step_error.front(), 0.0);
    EXPECT_GT(e.open_loop_error.front(), 0.0);
  }
  EXPECT_EQ(d.reached.front(), 3);
  const fs::path dir = fs::temp_directory_path() / ("selfmodel_diag_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_transfer_diagnosis(dir, d, "hopper / walk");
  for (const char* name : {"diagnostics.csv", "paired_trajectories.csv", "errors.svg", "returns.svg"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::ifstream in(dir / "paired_trajectories.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("episode,source,step,reward,return,", 0), 0u) << header;
  fs::remove_all(dir);
  EXPECT_THROW(diagnose_transfer(f.robot, BulletEnvOptions{}, walk(15), f.model, model_env_data(f.data),
                                 ModelEnvOptions{}, p, 0, 2),
               ConfigError);
}
