// Unit tests of the sweep machinery that need no training: enumeration, keys, seeds, hashes,
// config errors, the benefit arithmetic and merge on hand-written cell results.
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"

#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/version.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("selfmodel_sweep_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

SweepConfig three_robots() {
  return load_sweep_config_text(
      "seed: 7\nrobots: [hopper, walker2d, ant]\nseeds: 2\ntransitions: [1000]\nbootstrap_resamples: 200\n"
      "reference:\n  hopper: 5.1\n  ant: 4.0\n",
      "<test>", "");
}

TEST(SweepConfigTest, DefaultsFollowTheProtocol) {
  const SweepConfig c = load_sweep_config_text("", "<empty>", "");
  EXPECT_EQ(c.robots, (std::vector<std::string>{"hopper", "walker2d", "half_cheetah", "ant", "quadruped12", "humanoid"}));
  EXPECT_EQ(c.transitions, std::vector<int>{1000});
  EXPECT_EQ(c.eval_episodes, 10);
  EXPECT_EQ(c.episode_steps, 100);
  EXPECT_EQ(c.arms, (std::vector<std::string>{"self_model", "model_free", "random"}));
}

TEST(SweepConfigTest, ShippedConfigsLoad) {
  for (const char* name : {"ci.yaml", "paper.yaml", "data_sweep.yaml"}) {
    SCOPED_TRACE(name);
    const SweepConfig c = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs" / name);
    EXPECT_EQ(c.robots.size(), 6u);
    EXPECT_EQ(c.episode_steps, 100);
  }
  const SweepConfig q = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/quadruped12_d6000.yaml");
  EXPECT_EQ(q.transitions, std::vector<int>{6000});
  const SweepConfig ci = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/ci.yaml");
  EXPECT_EQ(ci.seeds, 5);
  const SweepConfig paper = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/paper.yaml");
  EXPECT_EQ(paper.seeds, 10);
  EXPECT_EQ(paper.dyna.ppo.total_steps, 1000000);
}

TEST(SweepConfigTest, TransferYamlIsTheFirstChoiceWithTheMultiStepFit) {
  // configs/transfer.yaml = transfer_v1.yaml's dyna section + the multi-step fit that the test
  // benchmark (configs/horizon_test.yaml) runs as its `horizon` arm.
  const fs::path dir = fs::path(SELFMODEL_SOURCE_DIR) / "configs";
  const Config now = Config::from_file(dir / "transfer.yaml"), v1 = Config::from_file(dir / "transfer_v1.yaml");
  for (const char* k : {"dyna.ppo.total_steps", "dyna.iterative.rounds"}) EXPECT_EQ(now.scalar(k), v1.scalar(k)) << k;
  const SweepConfig bench = load_sweep_config(dir / "horizon_test.yaml");
  const Config variant = Config::from_file(dir / "horizon_test.yaml");
  for (const char* k : {"rollout_loss.horizon", "rollout_loss.decay", "rollout_loss.warm_start_selection",
                        "selection_horizon", "grad_clip"})
    EXPECT_EQ(now.scalar(std::string("model.") + k), variant.scalar(std::string("variants.horizon.set.model.") + k))
        << k;
  EXPECT_EQ(bench.arm_kind("horizon"), Arm::kSelfModelIterative);
}

TEST(SweepConfigTest, HorizonConfigsShareTheCellsOfProtocolV2) {
  // paper_v2_horizon.yaml is paper_v2.yaml plus one arm: every protocol-v2 cell keeps its hash
  // (its finished cells are reused), and the horizon test benchmark's cells are its cells.
  const fs::path dir = fs::path(SELFMODEL_SOURCE_DIR) / "configs";
  const SweepConfig v2 = load_sweep_config(dir / "paper_v2.yaml");
  const SweepConfig plus = load_sweep_config(dir / "paper_v2_horizon.yaml");
  const SweepConfig bench = load_sweep_config(dir / "horizon_test.yaml");
  std::map<std::string, std::string> hash;
  for (const SweepCell& c : enumerate_cells(plus)) hash[c.key()] = cell_config_hash(plus, c);
  EXPECT_EQ(hash.size(), enumerate_cells(v2).size() / 4 * 5);
  for (const SweepCell& c : enumerate_cells(v2)) EXPECT_EQ(hash.at(c.key()), cell_config_hash(v2, c)) << c.key();
  for (const SweepCell& c : enumerate_cells(bench)) EXPECT_EQ(hash.at(c.key()), cell_config_hash(bench, c)) << c.key();
  EXPECT_EQ(plus.repro.arm, Arm::kSelfModelIterative);  // the pre-registered claim's arm
}

TEST(SweepConfigTest, ProtocolV2ConfigsUseTheTransferChoice) {
  // The iterative arm of protocol v2 is the configuration chosen in issue 12, kept as
  // configs/transfer_v1.yaml (configs/transfer.yaml adds the multi-step fit to it).
  const Config transfer = Config::from_file(fs::path(SELFMODEL_SOURCE_DIR) / "configs/transfer_v1.yaml");
  EXPECT_FALSE(transfer.has("model.rollout_loss.horizon"));
  const int rounds = std::stoi(transfer.scalar("dyna.iterative.rounds"));
  for (const char* name : {"paper_v2.yaml", "ci_v2.yaml"}) {
    SCOPED_TRACE(name);
    const SweepConfig c = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs" / name);
    EXPECT_EQ(c.robots.size(), 8u);
    EXPECT_EQ(c.arms, (std::vector<std::string>{"self_model", "self_model_iterative", "model_free", "random"}));
    EXPECT_EQ(c.dyna.iterative.rounds, rounds);
    EXPECT_EQ(c.axes.morphology.size(), 6u);
    EXPECT_EQ(c.axes.same_body, (std::vector<std::string>{"quadruped4", "quadruped8", "quadruped12"}));
    EXPECT_EQ(c.repro.metric, BenefitMetric::kNormalisedGain);
    EXPECT_EQ(c.repro.arm, Arm::kSelfModelIterative);
    EXPECT_TRUE(c.repro.slope_ci_above);
  }
}

TEST(SweepConfigTest, UnknownKeyNamesFileLineAndKey) {
  const fs::path dir = temp_dir("badkey");
  write_atomic(dir / "bad.yaml", "seed: 1\nseeds: 2\nrobotz: [hopper]\n");
  try {
    load_sweep_config(dir / "bad.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find(":3"), std::string::npos) << m;
    EXPECT_NE(m.find("robotz"), std::string::npos) << m;
  }
}

TEST(SweepConfigTest, BadValuesAreRefused) {
  auto bad = [](const std::string& yaml, const std::string& needle) {
    try {
      load_sweep_config_text(yaml, "<test>", "");
      ADD_FAILURE() << "expected ConfigError for " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad("robots: [hopper, octopus]\n", "octopus");
  bad("robots: [hopper, hopper]\n", "twice");
  // The key, the expected names and what was found.
  bad("arms: [self_model, oracle]\n",
      "arms[1]: expected one of {self_model, self_model_iterative, model_free, random} or a name of variants, "
      "found \"oracle\" at <test>:1");
  bad("arms: self_model\n", "arms: expected a list of strings");
  bad("tasks: [pybullet]\n", "tasks: expected walk or jump (tasks a self-model can score), found 'pybullet'");
  bad("tasks: [walk, fly]\n", "tasks[1]: expected one of {walk, jump, pybullet}, found \"fly\" at <test>:1");
  bad("tasks: [walk, walk]\n", "tasks: 'walk' is listed twice");
  bad("arms: [random, random]\n", "arms: 'random' is listed twice");
  bad("transitions: [1002]\n", "multiple of model_free.num_envs");
  bad("transitions: [100]\n", "hold-out");
  bad("seeds: 0\n", "seeds");
  bad("seeds: two\n", "seeds");
  bad("repro:\n  metric: r2\n", "repro.metric");
  // The iterative arm, the axes and the repro check's arm and axis.
  bad("arms: [self_model_iterative, model_free]\n", "dyna.iterative.rounds");
  bad("robots: [hopper, ant]\naxes:\n  same_body: [hopper]\n", "at least 2 robots");
  bad("robots: [hopper, ant]\naxes:\n  same_body: [hopper, quadruped8]\n", "'quadruped8' is not one of");
  bad("robots: [hopper, ant]\naxes:\n  morphology: [hopper, ant, hopper]\n", "twice");
  bad("repro:\n  arm: model_free\n", "repro.arm: expected self_model or self_model_iterative, found 'model_free'");
  bad("repro:\n  arm: oracle\n", "repro.arm: expected one of {self_model, self_model_iterative, model_free, random}, found \"oracle\" at <test>:2");
  bad("repro:\n  arm: self_model_iterative\n", "not one of the sweep's arms");
  bad("repro:\n  axis: same_body\n", "does not set");
  bad("repro:\n  axis: dof\n", "repro.axis");
  bad("repro:\n  above_random: [random]\n", "repro.above_random: 'random' cannot be compared with itself");
  bad("repro:\n  above_random: [self_model_iterative]\n", "repro.above_random: 'self_model_iterative' is not one of");
  bad("arms: [self_model, model_free]\nrepro:\n  above_random: [self_model]\n",
      "repro.above_random: 'random' is not one of the sweep's arms");
}

TEST(SweepConfigTest, IterativeArmAndAxesLoad) {
  const SweepConfig c = load_sweep_config_text(
      "robots: [hopper, ant, quadruped12]\narms: [self_model, self_model_iterative, model_free, random]\n"
      "dyna:\n  iterative:\n    rounds: 2\naxes:\n  same_body: [ant, quadruped12]\n"
      "repro:\n  arm: self_model_iterative\n  axis: same_body\n  slope_ci_above: true\n",
      "<test>", "");
  EXPECT_EQ(c.dyna.iterative.rounds, 2);
  ASSERT_EQ(c.axes.named().size(), 1u);
  EXPECT_EQ(c.axes.named()[0].first, "same_body");
  EXPECT_EQ(enumerate_cells(c).size(), 3u * 5u * 4u);
}

TEST(SweepConfigTest, ReferenceFileIsReadAndConfigWins) {
  const fs::path dir = temp_dir("ref");
  write_atomic(dir / "ref.yaml", "reference:\n  hopper: 3.0\n  ant: 2.0\n");
  write_atomic(dir / "s.yaml", "reference_file: ref.yaml\nreference:\n  ant: 9.0\n");
  const SweepConfig c = load_sweep_config(dir / "s.yaml", {"reference.walker2d=1.5"});
  EXPECT_EQ(c.reference.get("hopper"), 3.0);
  EXPECT_EQ(c.reference.get("ant"), 9.0);
  EXPECT_EQ(c.reference.get("walker2d"), 1.5);
  EXPECT_FALSE(c.reference.get("humanoid").has_value());
  write_atomic(dir / "t.yaml", "reference_file: nope.yaml\n");
  EXPECT_THROW(load_sweep_config(dir / "t.yaml"), ConfigError);
}

TEST(SweepCellsTest, EnumerationIsStableWithKeysAndDof) {
  const SweepConfig c = three_robots();
  const auto cells = enumerate_cells(c);
  ASSERT_EQ(cells.size(), 3u * 2u * 3u);
  EXPECT_EQ(cells[0].key(), "hopper/walk/d1000/s0/self_model");
  EXPECT_EQ(cells[1].key(), "hopper/walk/d1000/s0/model_free");
  EXPECT_EQ(cells[3].key(), "hopper/walk/d1000/s1/self_model");
  EXPECT_EQ(cells.back().key(), "ant/walk/d1000/s1/random");
  EXPECT_EQ(cells[0].dof, 3);
  EXPECT_EQ(cells[6].dof, 6);
  EXPECT_EQ(cells.back().dof, 8);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(cells[i].index, i);
    keys.insert(cells[i].key());
  }
  EXPECT_EQ(keys.size(), cells.size());
  const auto again = enumerate_cells(c);
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(again[i].key(), cells[i].key());
}

TEST(SweepCellsTest, SeedsDeriveFromKeyPartsOnly) {
  const SweepConfig c = three_robots();
  const auto cells = enumerate_cells(c);
  const CellSeeds sm = cell_seeds(c, cells[0]), mf = cell_seeds(c, cells[1]), s1 = cell_seeds(c, cells[3]);
  EXPECT_EQ(sm.data, mf.data);    // same robot and seed: same collection
  EXPECT_EQ(sm.eval, mf.eval);    // arms face the same evaluation episodes
  EXPECT_NE(sm.train, mf.train);  // but train independently
  EXPECT_NE(sm.data, s1.data);
  EXPECT_NE(sm.eval, s1.eval);
  // Another |D| shares the collection (a prefix) but not the training stream.
  SweepConfig c2 = c;
  c2.transitions = {400, 1000};
  const auto cells2 = enumerate_cells(c2);
  EXPECT_EQ(cell_seeds(c2, cells2[0]).data, sm.data);
  EXPECT_NE(cell_seeds(c2, cells2[0]).train, sm.train);
  // Another config seed changes everything.
  SweepConfig c3 = c;
  c3.seed = 8;
  EXPECT_NE(cell_seeds(c3, cells[0]).data, sm.data);
  EXPECT_NE(cell_seeds(c3, cells[0]).train, sm.train);
}

TEST(SweepCellsTest, HashIsStableAndTracksRelevantOptions) {
  const SweepConfig c = three_robots();
  const auto cells = enumerate_cells(c);
  const std::string h = cell_config_hash(c, cells[0]);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, cell_config_hash(three_robots(), cells[0]));
  SweepConfig more = c;
  more.dyna.ppo.total_steps = 12345;
  EXPECT_NE(cell_config_hash(more, cells[0]), h);             // self-model arm changes
  EXPECT_EQ(cell_config_hash(more, cells[1]), cell_config_hash(c, cells[1]));  // model-free does not
  SweepConfig ref = c;
  ref.reference.values["hopper"] = 99.0;  // merge-only settings leave the cells alone
  ref.repro.enforce = false;
  for (const auto& cell : cells) EXPECT_EQ(cell_config_hash(ref, cell), cell_config_hash(c, cell));
  // Plain Dyna ignores dyna.iterative, so its cells keep their hash; the iterative arm's change.
  SweepConfig it = c;
  it.arms = {"self_model", "self_model_iterative", "model_free", "random"};
  it.dyna.iterative.rounds = 2;
  SweepConfig it3 = it;
  it3.dyna.iterative.rounds = 3;
  const auto it_cells = enumerate_cells(it);
  for (const auto& cell : it_cells) {
    if (cell.arm == Arm::kSelfModelIterative)
      EXPECT_NE(cell_config_hash(it, cell), cell_config_hash(it3, cell)) << cell.key();
    else
      EXPECT_EQ(cell_config_hash(it, cell), cell_config_hash(it3, cell)) << cell.key();
    if (cell.arm == Arm::kSelfModel) {
      SweepCell same = cell;
      EXPECT_EQ(cell_config_hash(it, same), cell_config_hash(c, same)) << cell.key();
    }
  }
  // The code's revision is not part of the config hash (results.csv keeps its bytes across
  // changes that leave the results alone); cell_state checks it separately.
  EXPECT_FALSE(cell_config_json(c, cells[0]).contains("results_revision"));
}

TEST(SweepCellsTest, ResultsRevisionIsTheBuildsSourceHash) {
  const std::string rev = results_revision();
  ASSERT_EQ(rev.size(), 16u);
  EXPECT_EQ(rev.find_first_not_of("0123456789abcdef"), std::string::npos) << rev;
  EXPECT_EQ(library_versions().at("results_revision"), rev);
}

TEST(SweepCellsTest, ShardsPartitionTheCells) {
  const SweepConfig c = three_robots();
  const auto cells = enumerate_cells(c);
  std::multiset<std::string> seen;
  for (int i = 0; i < 4; ++i)
    for (const auto& cell : shard_cells(cells, i, 4)) {
      EXPECT_EQ(static_cast<int>(cell.index % 4), i);
      seen.insert(cell.key());
    }
  EXPECT_EQ(seen.size(), cells.size());
  for (const auto& cell : cells) EXPECT_EQ(seen.count(cell.key()), 1u);
  const auto all = shard_cells(cells, 0, 1);
  EXPECT_EQ(all.front().arm, Arm::kSelfModel);
  EXPECT_EQ(all.front().robot, "ant");  // the costliest cells first
  EXPECT_THROW(shard_cells(cells, 4, 4), ConfigError);
  EXPECT_THROW(shard_cells(cells, 0, 0), ConfigError);
}

TEST(SweepCellsTest, CellResultKeepsTheArmAndRefusesAnUnknownOne) {
  const SweepConfig c = three_robots();
  for (const auto& cell : enumerate_cells(c)) {
    CellResult r;
    r.cell = cell;
    r.config_hash = "0123456789abcdef";
    const nlohmann::json j = r.to_json();
    EXPECT_EQ(j.at("arm"), arm_name(cell.arm));
    EXPECT_EQ(CellResult::from_json(j).cell.arm, cell.arm) << cell.key();
  }
  CellResult r;
  r.config_hash = "0123456789abcdef";
  nlohmann::json j = r.to_json();
  j["arm"] = "oracle";
  try {
    CellResult::from_json(j);
    ADD_FAILURE() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("arm: expected self_model, self_model_iterative, model_free or random, "
                                         "found 'oracle'"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepMergeTest, BenefitFiguresByHand) {
  const BenefitFigures b = benefit_figures({2, 4}, {1, 1}, {0, 0.2}, 5.1);
  EXPECT_DOUBLE_EQ(b.r_sm, 3.0);
  EXPECT_DOUBLE_EQ(b.r_mf, 1.0);
  EXPECT_DOUBLE_EQ(b.r_rand, 0.1);
  EXPECT_DOUBLE_EQ(b.improvement_pct, 200.0);
  EXPECT_DOUBLE_EQ(b.diff_m, 2.0);
  EXPECT_DOUBLE_EQ(b.normalised_gain, 2.0 / 5.0);
  // |R_mf| in the denominator: a negative baseline still gives a positive improvement.
  const BenefitFigures n = benefit_figures({1, 3}, {-1, -3}, {0, 0}, std::nullopt);
  EXPECT_DOUBLE_EQ(n.improvement_pct, 200.0);
  EXPECT_TRUE(std::isnan(n.normalised_gain));
  // Missing seeds (NaN) are skipped.
  const BenefitFigures m = benefit_figures({2, NAN}, {1, 1}, {0, 0}, std::nullopt);
  EXPECT_DOUBLE_EQ(m.r_sm, 2.0);
}

// Writes a finished-looking result.json for `cell` with the given mean return.
void fake_result(const SweepConfig& c, const SweepCell& cell, const fs::path& out, double ret) {
  nlohmann::json r;
  r["key"] = cell.key();
  r["config_hash"] = cell_config_hash(c, cell);
  r["results_revision"] = results_revision();
  r["dof"] = cell.dof;  // the report's DoF comes from here
  r["mean_return"] = ret;
  r["real_training_steps"] = cell.arm == Arm::kRandom ? 0 : cell.transitions;
  r["real_eval"] = {{"episodes", 10}, {"mean_return", ret}, {"ci95", {ret - 0.1, ret + 0.1}}, {"stddev", 0.2}};
  write_json(out / "cells" / cell.key() / "result.json", r);
}

// Fake results of three_robots()' cells: robot → arm → per-seed returns (the hand-computed
// figures are in the tests that use them).
void write_three_robot_results(const SweepConfig& c, const fs::path& out) {
  const std::map<std::string, std::map<std::string, std::vector<double>>> returns{
      {"hopper", {{"self_model", {2, 4}}, {"model_free", {1, 1}}, {"random", {0, 0.2}}}},
      {"walker2d", {{"self_model", {3, 3}}, {"model_free", {2, 2}}, {"random", {0, 0}}}},
      {"ant", {{"self_model", {1, 3}}, {"model_free", {-1, -3}}, {"random", {0, 0}}}}};
  for (const auto& cell : enumerate_cells(c))
    fake_result(c, cell, out, returns.at(cell.robot).at(arm_name(cell.arm))[static_cast<std::size_t>(cell.seed)]);
}

TEST(SweepMergeTest, MergeMatchesHandComputedRegression) {
  const SweepConfig c = three_robots();
  const fs::path out = temp_dir("merge");
  // Hand-computed figures below (returns: write_three_robot_results).
  write_three_robot_results(c, out);
  const nlohmann::json s = merge_sweep(c, out).to_json(c);
  ASSERT_EQ(s["groups"].size(), 1u);
  const nlohmann::json& g = s["groups"][0];
  ASSERT_EQ(g["robots"].size(), 3u);
  EXPECT_EQ(g["robots"][0]["robot"], "hopper");
  EXPECT_DOUBLE_EQ(g["robots"][0]["improvement_pct"].get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(g["robots"][1]["improvement_pct"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(g["robots"][2]["improvement_pct"].get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(g["robots"][0]["normalised_gain"].get<double>(), 0.4);
  EXPECT_TRUE(g["robots"][1]["normalised_gain"].is_null());  // no R_ref for walker2d
  EXPECT_DOUBLE_EQ(g["robots"][2]["normalised_gain"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(g["robots"][2]["diff_m"].get<double>(), 4.0);
  // x = DoF (3, 6, 8), y = (200, 50, 200): Sxx = 38/3, Sxy = −50, Syy = 15000.
  const nlohmann::json& reg = g["regression"]["improvement_pct"];
  EXPECT_NEAR(reg["slope"].get<double>(), -150.0 / 38.0, 1e-9);
  EXPECT_NEAR(reg["intercept"].get<double>(), 150.0 + 850.0 / 38.0, 1e-9);
  EXPECT_NEAR(reg["r2"].get<double>(), 1.0 / 76.0, 1e-12);
  EXPECT_EQ(reg["n"].get<int>(), 3);
  EXPECT_EQ(g["regression"]["normalised_gain"]["n"].get<int>(), 2);
  EXPECT_EQ(g["robots"][0]["arms"]["self_model"]["mean"].get<double>(), 3.0);
  EXPECT_FALSE(s["repro"]["claim_met"].get<bool>());
  EXPECT_TRUE(s["repro"]["sanity"].empty());  // the config states no sanity claim
  EXPECT_EQ(s["finished"].get<int>(), 18);
  for (const char* f : {"results.csv", "summary.json", "report.md", "benefit_vs_dof_walk_d1000.svg", "returns_walk_d1000.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = read_file(out / "results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 19);
  const std::string md = read_file(out / "report.md");
  EXPECT_NE(md.find("0.90"), std::string::npos);
  // Deterministic: merging again gives the same bytes.
  const std::string summary_bytes = read_file(out / "summary.json");
  merge_sweep(c, out);
  EXPECT_EQ(read_file(out / "summary.json"), summary_bytes);
  EXPECT_EQ(read_file(out / "results.csv"), csv);
}

TEST(SweepMergeTest, AboveRandomSanityClaimByHand) {
  SweepConfig c = three_robots();
  c.repro.above_random = {"self_model", "model_free"};
  c.validate();
  const fs::path out = temp_dir("merge_sanity");
  // Per seed, mean over the three robots of R − R_rand: self_model (2 + 3 + 1) / 3 = 2 and
  // (3.8 + 3 + 3) / 3 = 3.2667; model_free (1 + 2 − 1) / 3 = 2/3 and (0.8 + 2 − 3) / 3 = −1/15.
  write_three_robot_results(c, out);
  const SweepSummary merged = merge_sweep(c, out);
  const ReproResult& r = merged.repro;
  ASSERT_EQ(r.sanity.size(), 2u);
  const SanityResult& sm = r.sanity[0];
  EXPECT_EQ(sm.arm, "self_model");
  EXPECT_EQ(sm.robots, 3);
  ASSERT_EQ(sm.per_seed.size(), 2u);
  EXPECT_NEAR(sm.per_seed[0], 2.0, 1e-12);
  EXPECT_NEAR(sm.per_seed[1], 9.8 / 3, 1e-12);
  EXPECT_NEAR(sm.ci.estimate, (2.0 + 9.8 / 3) / 2, 1e-12);
  // Every resample of two seeds has a mean between the two: the CI lies within [2, 3.27].
  EXPECT_GE(sm.ci.lo, 2.0 - 1e-12);
  EXPECT_LE(sm.ci.hi, 9.8 / 3 + 1e-12);
  EXPECT_TRUE(sm.met);
  // model_free: one seed below 0, so the CI's lower end is −1/15 and the claim fails.
  EXPECT_NEAR(r.sanity[1].ci.lo, -1.0 / 15, 1e-12);
  EXPECT_FALSE(r.sanity[1].met);
  EXPECT_FALSE(r.sanity_met);
  const nlohmann::json j = r.to_json();
  EXPECT_EQ(j["sanity"][1]["arm"], "model_free");
  EXPECT_FALSE(j["sanity"][1]["met"].get<bool>());
  EXPECT_NE(read_file(out / "report.md").find("Sanity claim (always enforced): model_free above random actions"),
            std::string::npos);
  // A broken pipeline whose self-model policies do only as well as random actions fails.
  std::vector<GroupSummary> groups = merged.groups;
  for (RobotSummary& robot : groups[0].robots) robot.arms["self_model"] = robot.arms["random"];
  const SanityResult broken = repro_check(c, groups).sanity[0];
  EXPECT_NEAR(broken.ci.estimate, 0.0, 1e-15);
  EXPECT_FALSE(broken.met);
  // A seed some robot lacks is left out of the bootstrap (NaN per seed, null in JSON).
  groups = merged.groups;
  groups[0].robots[1].arms["self_model"].per_seed[1] = NAN;
  const ReproResult partial = repro_check(c, groups);
  EXPECT_TRUE(std::isnan(partial.sanity[0].per_seed[1]));
  EXPECT_NEAR(partial.sanity[0].ci.estimate, 2.0, 1e-12);
  EXPECT_TRUE(partial.to_json()["sanity"][0]["per_seed"][1].is_null());
}

TEST(SweepMergeTest, IterativeArmAndAxesAreRegressedByHand) {
  SweepConfig c = three_robots();
  c.arms = {"self_model", "self_model_iterative", "model_free", "random"};
  c.dyna.iterative.rounds = 2;
  c.axes.same_body = {"walker2d", "ant"};
  c.repro.arm = Arm::kSelfModelIterative;
  c.repro.axis = RobotAxis::kSameBody;
  c.repro.metric = BenefitMetric::kDiffM;
  c.repro.min_r2 = 0.0;
  c.validate();
  const fs::path out = temp_dir("merge_iter");
  const std::map<std::string, std::map<std::string, std::vector<double>>> returns{
      {"hopper", {{"self_model", {2, 4}}, {"self_model_iterative", {3, 3}}, {"model_free", {1, 1}}, {"random", {0, 0.2}}}},
      {"walker2d", {{"self_model", {3, 3}}, {"self_model_iterative", {2, 4}}, {"model_free", {2, 2}}, {"random", {0, 0}}}},
      {"ant", {{"self_model", {1, 3}}, {"self_model_iterative", {5, 7}}, {"model_free", {-1, -3}}, {"random", {0, 0}}}}};
  for (const auto& cell : enumerate_cells(c))
    fake_result(c, cell, out, returns.at(cell.robot).at(arm_name(cell.arm))[static_cast<std::size_t>(cell.seed)]);
  const SweepSummary merged = merge_sweep(c, out);
  const nlohmann::json s = merged.to_json(c);
  const nlohmann::json& g = s["groups"][0];
  // The paper's figures are those of self_model, as without the further arm.
  EXPECT_DOUBLE_EQ(g["robots"][0]["improvement_pct"].get<double>(), 200.0);
  // Iterative: hopper R = 3 against R_mf = 1 (R_ref 5.1, R_rand 0.1): diff 2, gain 2 / 5 = 0.4;
  // walker2d 3 against 2: diff 1; ant 6 against −2: diff 8, gain 8 / 4 = 2.
  const nlohmann::json& hb = g["robots"][0]["benefit_by_arm"]["self_model_iterative"];
  EXPECT_DOUBLE_EQ(hb["diff_m"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(hb["normalised_gain"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(g["robots"][2]["benefit_by_arm"]["self_model_iterative"]["normalised_gain"].get<double>(), 2.0);
  EXPECT_TRUE(g["robots"][1]["benefit_by_arm"]["self_model_iterative"]["normalised_gain"].is_null());
  // Regressions, per arm in config order: self_model on same_body; self_model_iterative on all
  // robots (x = 3, 6, 8; y = 2, 1, 8) and on same_body.
  ASSERT_EQ(g["regressions"].size(), 3u);
  const nlohmann::json& all = g["regressions"][1];
  EXPECT_EQ(all["arm"], "self_model_iterative");
  EXPECT_EQ(all["axis"], "all");
  // Sxx = 38/3, Sxy = 3·2 + 6·1 + 8·8 − 17·11/3 = 76 − 187/3 = 41/3: slope 41/38.
  EXPECT_NEAR(all["diff_m"]["slope"].get<double>(), 41.0 / 38.0, 1e-12);
  const nlohmann::json& sb_plain = g["regressions"][0];
  EXPECT_EQ(sb_plain["arm"], "self_model");
  EXPECT_EQ(sb_plain["axis"], "same_body");
  EXPECT_EQ(sb_plain["robots"], nlohmann::json({"walker2d", "ant"}));
  // self_model on walker2d (6 DoF, diff 1) and ant (8 DoF, diff 4): slope 3/2, n 2.
  EXPECT_NEAR(sb_plain["diff_m"]["slope"].get<double>(), 1.5, 1e-12);
  EXPECT_EQ(sb_plain["diff_m"]["n"].get<int>(), 2);
  const nlohmann::json& sb_it = g["regressions"][2];
  EXPECT_EQ(sb_it["arm"], "self_model_iterative");
  // iterative on walker2d (diff 1) and ant (diff 8): slope 7/2.
  EXPECT_NEAR(sb_it["diff_m"]["slope"].get<double>(), 3.5, 1e-12);
  // The repro check reads the arm and axis it names.
  EXPECT_EQ(s["repro"]["arm"], "self_model_iterative");
  EXPECT_EQ(s["repro"]["axis"], "same_body");
  EXPECT_NEAR(s["repro"]["slope"].get<double>(), 3.5, 1e-12);
  EXPECT_TRUE(s["repro"]["claim_met"].get<bool>());
  // With slope_ci_above the claim also needs the slope's bootstrap CI above 0.
  // The claim line names that condition and whether it holds.
  c.repro.slope_ci_above = true;
  std::vector<GroupSummary> strict = merged.groups;
  ASSERT_EQ(strict[0].regressions.size(), 4u);  // the paper's first, then the three above
  ASSERT_EQ(strict[0].regressions[3].arm, "self_model_iterative");
  ASSERT_EQ(strict[0].regressions[3].axis, RobotAxis::kSameBody);
  ConfidenceInterval& ci = strict[0].regressions[3].by_metric.at(BenefitMetric::kDiffM).slope_ci;
  ci = {3.5, -0.5, 4.0, 0.95};
  const ReproResult no = repro_check(c, strict);
  EXPECT_FALSE(no.claim_met);
  EXPECT_TRUE(no.slope_ok && no.r2_ok);
  EXPECT_FALSE(no.slope_ci_ok);
  EXPECT_NE(no.claim_line().find("slope's 95% CI above 0 (no): NOT met"), std::string::npos) << no.claim_line();
  ci.lo = 0.5;
  const ReproResult yes = repro_check(c, strict);
  EXPECT_TRUE(yes.claim_met);
  EXPECT_NE(yes.claim_line().find("slope > 0 (yes), R^2 >= 0 (yes), slope's 95% CI above 0 (yes): met"),
            std::string::npos)
      << yes.claim_line();
  // summary.json's repro object is the typed result's.
  EXPECT_EQ(s["repro"], merged.repro.to_json());
  EXPECT_NE(read_file(out / "report.md").find("| self_model_iterative | same_body | diff_m | 2 |"), std::string::npos);
}

TEST(SweepMergeTest, StatusListsMissingStaleAndFailed) {
  const SweepConfig c = three_robots();
  const fs::path out = temp_dir("status");
  const auto cells = enumerate_cells(c);
  fake_result(c, cells[0], out, 1.0);
  SweepConfig other = c;
  other.dyna.ppo.total_steps = 777;
  fake_result(other, cells[3], out, 1.0);  // written by another config: stale
  fake_result(c, cells[4], out, 1.0);
  {  // the same config computed by other code (another results revision): stale
    const fs::path f = out / "cells" / cells[4].key() / "result.json";
    nlohmann::json r = read_json(f);
    r["results_revision"] = "0000000000000000";
    write_json(f, r);
  }
  write_atomic(out / "cells" / cells[1].key() / "error.txt", "boom\n");
  EXPECT_EQ(cell_state(c, cells[0], out), CellState::kFinished);
  EXPECT_EQ(cell_state(c, cells[3], out), CellState::kStale);
  EXPECT_EQ(cell_state(c, cells[1], out), CellState::kFailed);
  EXPECT_EQ(cell_state(c, cells[2], out), CellState::kMissing);
  EXPECT_EQ(cell_state(c, cells[4], out), CellState::kStale);
  const std::string st = sweep_status(c, out);
  EXPECT_NE(st.find("finished hopper/walk/d1000/s0/self_model"), std::string::npos) << st;
  EXPECT_NE(st.find("failed hopper/walk/d1000/s0/model_free: boom"), std::string::npos) << st;
  EXPECT_NE(st.find("1 finished, 14 missing, 2 stale, 1 failed"), std::string::npos) << st;
  const nlohmann::json s = merge_sweep(c, out).to_json(c);
  EXPECT_EQ(s["missing"].size(), 17u);
}

}  // namespace
}  // namespace selfmodel
