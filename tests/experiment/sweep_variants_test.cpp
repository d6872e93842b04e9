// Named arm variants of a sweep (a base arm plus overlays of the config's sections), the cell
// plan that is hashed and run, and the per-arm table of the merge, on hand-written results.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/core/version.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("selfmodel_sweep_variants_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const char* const kBase =
    "seed: 7\nrobots: [hopper, ant]\nseeds: 3\ntransitions: [1000]\nbootstrap_resamples: 100\n"
    "reference:\n  hopper: 5.1\n  ant: 4.0\n";

SweepConfig with_variants() {
  return load_sweep_config_text(
      std::string(kBase) +
          "arms: [self_model, halt, rich, model_free, wide, random]\n"
          "variants:\n"
          "  halt: {arm: self_model, set: {dyna.model_env.halt_threshold: 0.5, dyna.model_env.halt_reward: -1}}\n"
          "  rich:\n    arm: self_model\n    set:\n      env.state: {torso_height: true}\n      model.ensemble: 3\n"
          "  wide: {arm: model_free, set: {model_free.num_envs: 8}}\n"
          "  unused: {arm: random}\n",
      "<test>", "");
}

TEST(SweepVariantsTest, OverlaysApplyToTheirArmOnly) {
  const SweepConfig c = with_variants();
  ASSERT_EQ(c.variants.size(), 4u);
  EXPECT_EQ(c.arm_kind("halt"), Arm::kSelfModel);
  EXPECT_EQ(c.arm_kind("wide"), Arm::kModelFree);
  EXPECT_EQ(c.self_model_arms(), (std::vector<std::string>{"self_model", "halt", "rich"}));
  const ArmSettings halt = c.arm_settings("halt");
  EXPECT_DOUBLE_EQ(halt.dyna.model_env.halt_threshold, 0.5);
  EXPECT_DOUBLE_EQ(halt.dyna.model_env.halt_reward, -1.0);
  EXPECT_DOUBLE_EQ(c.arm_settings("self_model").dyna.model_env.halt_threshold, 0.0);
  const ArmSettings rich = c.arm_settings("rich");  // nested and dotted keys alike
  EXPECT_TRUE(rich.env.state.torso_height);
  EXPECT_EQ(rich.model.ensemble, 3);
  EXPECT_DOUBLE_EQ(rich.dyna.model_env.halt_threshold, 0.0);
  EXPECT_EQ(c.arm_settings("wide").model_free.num_envs, 8);
}

TEST(SweepVariantsTest, CellsAreKeyedByNameAndPlannedWithTheOverlay) {
  const SweepConfig c = with_variants();
  const auto cells = enumerate_cells(c);
  ASSERT_EQ(cells.size(), 2u * 3u * 6u);
  EXPECT_EQ(cells[1].key(), "hopper/walk/d1000/s0/halt");
  EXPECT_EQ(cells[1].arm, Arm::kSelfModel);
  const CellPlan halt = cell_plan(c, cells[1]);
  EXPECT_DOUBLE_EQ(halt.dyna.model_env.halt_threshold, 0.5);
  const nlohmann::json j = halt.to_json();
  EXPECT_EQ(j.at("arm"), "halt");
  EXPECT_EQ(j.at("base_arm"), "self_model");
  EXPECT_EQ(cell_config_json(c, cells[1]), j);  // the hash is of the plan
  const CellPlan rich = cell_plan(c, cells[2]);
  EXPECT_TRUE(rich.eval_env.state.torso_height);
  EXPECT_TRUE(rich.collect.state.torso_height);  // its own collection, in its own state
  const CellPlan wide = cell_plan(c, cells[4]);
  EXPECT_EQ(wide.train_env.num_envs, 8);
  EXPECT_EQ(wide.to_json().at("model_free_num_envs"), 8);
  // The base arms plan and hash as in a config without variants (the shipped sweeps' bytes).
  const SweepConfig plain = load_sweep_config_text(std::string(kBase) + "arms: [self_model, model_free, random]\n",
                                                   "<test>", "");
  const auto plain_cells = enumerate_cells(plain);
  for (const auto& pc : plain_cells)
    for (const auto& vc : cells)
      if (vc.key() == pc.key()) {
        SweepCell same = vc;
        same.index = pc.index;
        EXPECT_EQ(cell_config_hash(c, same), cell_config_hash(plain, pc)) << pc.key();
        EXPECT_FALSE(cell_config_json(c, same).contains("base_arm"));
      }
  // A variant's result.json keeps its name and base arm, and reads back as both.
  CellResult r;
  r.cell = cells[1];
  r.config_hash = cell_config_hash(c, cells[1]);
  const nlohmann::json rj = r.to_json();
  EXPECT_EQ(rj.at("arm"), "halt");
  EXPECT_EQ(rj.at("base_arm"), "self_model");
  const CellResult back = CellResult::from_json(rj);
  EXPECT_EQ(back.cell.arm, Arm::kSelfModel);
  EXPECT_EQ(back.cell.label(), "halt");
  EXPECT_FALSE(back.details.contains("base_arm"));
}

TEST(SweepVariantsTest, ResolvedSweepYamlKeepsTheVariants) {
  const SweepConfig c = with_variants();
  const fs::path out = temp_dir("yaml");
  prepare_sweep(c, out);
  const SweepConfig again = load_sweep_config(out / "sweep.yaml");
  ASSERT_EQ(again.variants.size(), c.variants.size());
  for (const auto& cell : enumerate_cells(c)) EXPECT_EQ(cell_config_hash(again, cell), cell_config_hash(c, cell)) << cell.key();
  // Without variants the resolved YAML is to_yaml(config) alone (the shipped sweeps' bytes).
  EXPECT_EQ(variants_yaml({}), "");
}

TEST(SweepVariantsTest, BadVariantsAreRefusedNamingTheVariantAndKey) {
  auto bad = [](const std::string& yaml, const std::string& needle) {
    try {
      load_sweep_config_text(std::string(kBase) + yaml, "<test>", "");
      ADD_FAILURE() << "expected ConfigError for " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad("arms: [self_model, halt]\n", "arms[1]: expected one of {self_model, self_model_iterative, model_free, random} "
                                    "or a name of variants, found \"halt\" at <test>:");
  bad("arms: [x]\nvariants:\n  x: {arm: oracle}\n", "variants.x.arm: expected self_model, self_model_iterative, "
                                                    "model_free or random, found 'oracle'");
  bad("arms: [x]\nvariants:\n  x: {set: {dyna.eval_every: 1}}\n", "variants.x.arm: expected the base arm");
  bad("arms: [x]\nvariants:\n  x: {arm: self_model, sett: {}}\n", "sett");
  bad("arms: [x]\nvariants:\n  x: {arm: self_model, set: {seeds: 3}}\n",
      "variants.x.set: 'seeds' is not a per-arm setting");
  bad("arms: [x]\nvariants:\n  x: {arm: self_model, set: {dyna.model_env.halt: 0.5}}\n", "halt");
  bad("arms: [x]\nvariants:\n  x: {arm: self_model, set: {dyna.model_env.halt_threshold: -1}}\n", "halt_threshold");
  bad("arms: [model_free]\nvariants:\n  model_free: {arm: model_free}\n", "the name of a base arm cannot name a variant");
  bad("arms: [x]\nvariants:\n  x: {arm: self_model_iterative}\n", "the arm x (self_model_iterative) needs at least 1 round");
  bad("arms: [x]\nvariants:\n  x: {arm: model_free, set: {model_free.num_envs: 3}}\n",
      "not a multiple of model_free.num_envs = 3 of arm x");
  bad("arms: [self_model]\nvariants: 3\n", "variants: expected a mapping");
}

// result.json of `cell` with return `ret` and, for a self-model arm, imagined return `imagined`.
void fake_result(const SweepConfig& c, const SweepCell& cell, const fs::path& out, double ret, double imagined) {
  nlohmann::json r;
  r["key"] = cell.key();
  r["config_hash"] = cell_config_hash(c, cell);
  r["results_revision"] = results_revision();
  r["dof"] = cell.dof;
  r["mean_return"] = ret;
  r["real_eval"] = {{"episodes", 10}, {"mean_return", ret}, {"ci95", {ret - 0.1, ret + 0.1}}, {"stddev", 0.2}};
  if (is_self_model_arm(cell.arm)) r["imagined_eval"] = {{"mean_return", imagined}};
  write_json(out / "cells" / cell.key() / "result.json", r);
}

// Student-t 95 % half-width of xs, computed here from its definition.
double half_width(const std::vector<double>& xs) {
  const double n = static_cast<double>(xs.size());
  double m = 0, ss = 0;
  for (double x : xs) m += x / n;
  for (double x : xs) ss += (x - m) * (x - m);
  return student_t_quantile(0.975, n - 1) * std::sqrt(ss / (n - 1)) / std::sqrt(n);
}

TEST(SweepVariantsTest, ArmTableByHand) {
  SweepConfig c = load_sweep_config_text(
      std::string(kBase) + "arms: [self_model, pen, model_free, random]\n"
                           "variants:\n  pen: {arm: self_model, set: {dyna.model_env.uncertainty_penalty: 0.01}}\n",
      "<test>", "");
  const fs::path out = temp_dir("table");
  // hopper only (ant has no results): per seed 0, 1, 2.
  const std::map<std::string, std::vector<double>> real{{"self_model", {1.0, 2.0, 4.0}},
                                                        {"pen", {2.0, 2.5, 4.5}},
                                                        {"model_free", {0.5, 1.0, 1.5}},
                                                        {"random", {0.0, 0.1, 0.2}}};
  const std::map<std::string, std::vector<double>> imagined{{"self_model", {3.0, 3.0, 6.0}}, {"pen", {2.0, 5.0, 9.0}}};
  for (const auto& cell : enumerate_cells(c)) {
    if (cell.robot != "hopper") continue;
    const std::size_t s = static_cast<std::size_t>(cell.seed);
    const auto im = imagined.find(cell.label());
    fake_result(c, cell, out, real.at(cell.label())[s], im == imagined.end() ? NAN : im->second[s]);
  }
  const SweepSummary summary = merge_sweep(c, out);
  const std::vector<ArmRow>& rows = summary.groups.at(0).arm_rows;
  ASSERT_EQ(rows.size(), 4u);  // hopper's four arms, config order; ant has no row
  const ArmRow& pen = rows[1];
  EXPECT_EQ(pen.robot, "hopper");
  EXPECT_EQ(pen.arm, "pen");
  EXPECT_EQ(pen.seeds, 3);
  EXPECT_DOUBLE_EQ(pen.real.estimate, 3.0);
  EXPECT_NEAR(0.5 * (pen.real.hi - pen.real.lo), half_width({2.0, 2.5, 4.5}), 1e-12);
  // Normalised score per seed: (R - 0.1) / (5.1 - 0.1) with R_rand = 0.1, the random arm's mean.
  EXPECT_NEAR(pen.normalised.estimate, (3.0 - 0.1) / 5.0, 1e-12);
  EXPECT_NEAR(0.5 * (pen.normalised.hi - pen.normalised.lo), half_width({1.9 / 5, 2.4 / 5, 4.4 / 5}), 1e-12);
  // Paired differences: − random (2, 2.4, 4.3), − model_free (1.5, 1.5, 3), − self_model (1, 0.5, 0.5).
  EXPECT_NEAR(pen.minus_random.estimate, 8.7 / 3, 1e-12);
  EXPECT_NEAR(0.5 * (pen.minus_random.hi - pen.minus_random.lo), half_width({2.0, 2.4, 4.3}), 1e-12);
  EXPECT_NEAR(pen.minus_model_free.estimate, 2.0, 1e-12);
  EXPECT_NEAR(pen.minus_self_model.estimate, 2.0 / 3, 1e-12);
  EXPECT_NEAR(0.5 * (pen.minus_self_model.hi - pen.minus_self_model.lo), half_width({1.0, 0.5, 0.5}), 1e-12);
  // Imagined: (2, 5, 9); imagined − real (0, 2.5, 4.5); imagined / real (1, 2, 2).
  EXPECT_NEAR(pen.imagined.estimate, 16.0 / 3, 1e-12);
  EXPECT_NEAR(pen.imagined_minus_real.estimate, 7.0 / 3, 1e-12);
  EXPECT_NEAR(pen.imagined_over_real.estimate, 5.0 / 3, 1e-12);
  // Not applicable: plain Dyna against itself, model-free against itself, random's imagined.
  EXPECT_TRUE(std::isnan(rows[0].minus_self_model.estimate));
  EXPECT_TRUE(std::isfinite(rows[0].minus_model_free.estimate));
  EXPECT_TRUE(std::isnan(rows[2].minus_model_free.estimate));
  EXPECT_TRUE(std::isnan(rows[3].minus_random.estimate));
  EXPECT_TRUE(std::isnan(rows[3].imagined.estimate));
  EXPECT_NEAR(rows[3].normalised.estimate, 0.0, 1e-12);
  // The writers read the same rows: report.md's table and ranking, summary.json's arm_table.
  const std::string md = read_file(out / "report.md");
  char line[160];
  std::snprintf(line, sizeof line, "| hopper | 1000 | pen | 3 | 3.000 ± %.3f | 0.580 ± %.3f |", half_width({2.0, 2.5, 4.5}),
                half_width({1.9 / 5, 2.4 / 5, 4.4 / 5}));
  EXPECT_NE(md.find(line), std::string::npos) << md;
  EXPECT_NE(md.find("| 1000 | pen | 0.580 | hopper |\n| 1000 | self_model |"), std::string::npos) << md;
  const nlohmann::json j = read_json(out / "summary.json");
  ASSERT_EQ(j["groups"][0]["arm_table"].size(), 4u);
  EXPECT_EQ(j["groups"][0]["arm_table"][1]["arm"], "pen");
  EXPECT_DOUBLE_EQ(j["groups"][0]["arm_table"][1]["real"]["mean"].get<double>(), 3.0);
  // The benefit of the variant over model_free is reported as for any self-model arm.
  EXPECT_DOUBLE_EQ(j["groups"][0]["robots"][0]["benefit_by_arm"]["pen"]["diff_m"].get<double>(), 2.0);
}

TEST(SweepVariantsTest, ShippedBenchmarkConfigsLoad) {
  const SweepConfig t = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/transfer_bench.yaml");
  EXPECT_EQ(t.arm_kind("halt"), Arm::kSelfModel);
  EXPECT_DOUBLE_EQ(t.arm_settings("halt").dyna.model_env.halt_threshold, 0.5);
  EXPECT_DOUBLE_EQ(t.arm_settings("pen01").dyna.model_env.uncertainty_penalty, 0.01);
  EXPECT_EQ(t.arm_settings("gausspen01").model.ensemble, 7);
  EXPECT_TRUE(t.arm_settings("richchosen").env.state.foot_contacts);
  EXPECT_EQ(t.arm_kind("richchosen"), Arm::kSelfModelIterative);
  const SweepConfig d = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/dyna_results.yaml");
  EXPECT_EQ(d.arm_settings("mbpo10").dyna.rollout_length, 10);
  EXPECT_EQ(d.arm_settings("self_model").dyna.rollout_length, 0);
}

}  // namespace
}  // namespace selfmodel
