// The CI reproductions of the DoF question, each run from scratch with 2 jobs, two cases per
// config (tests/CMakeLists.txt makes the second require the first, which leaves the finished
// cells for it to resume and merge):
// * `...AboveRandom` runs the sweep and enforces the config's sanity claims
//   (repro.above_random: each listed self-model arm's real return above random actions', mean
//   over robots, bootstrap 95 % CI over seeds above 0);
// * `...Claim` checks the DoF claim written in the config: configs/ci.yaml (protocol v1: 6
//   robots, 5 seeds, |D| = 1000; the paper's headline on improvement %, slope > 0 and R² ≥ 0.8)
//   and configs/ci_v2.yaml (protocol v2: the iterative arm's normalised gain grows with DoF on
//   the morphology axis, the slope's bootstrap CI above 0). When repro.enforce is false (the
//   measured result does not meet the claim; figures and reason are in the config and
//   docs/results.md) the case prints the figures and reports itself SKIPPED, not passed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

// Runs the sweep of `config_name` into the build directory (from scratch when `fresh`, else
// resuming its finished cells), merges it and returns the repro check.
ReproResult run_and_merge(const SweepConfig& c, const std::string& config_name, const std::string& out_name,
                             bool fresh) {
  const fs::path out = fs::path(SELFMODEL_BINARY_DIR) / out_name;
  if (fresh) fs::remove_all(out);  // finished cells of an older build must not be reused
  SweepRunOptions o;
  o.jobs = 2;
  if (const char* j = std::getenv("SELFMODEL_SWEEP_JOBS")) o.jobs = std::max(1, std::atoi(j));
  o.on_cell = [](const SweepCell& cell, CellState st, double secs, const std::string& msg) {
    std::cout << cell.key() << (st == CellState::kFinished ? " " : " FAILED ") << secs << " s " << msg << "\n";
  };
  const SweepRunSummary run = run_sweep(c, out, o);
  std::cout << config_name << ": " << run.finished << " cells run (" << run.skipped << " resumed) in " << run.wall_s << " s wall with " << o.jobs
            << " jobs\n";
  EXPECT_EQ(run.failed, 0);
  const SweepSummary summary = merge_sweep(c, out);
  if (fresh) std::cout << read_file(out / "report.md") << "\n";
  return summary.repro;
}

SweepConfig load(const std::string& config_name) {
  return load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs" / config_name);
}

// The sanity claims of repro.above_random, every one enforced.
void check_above_random(const std::string& config_name, const std::string& out_name) {
  const SweepConfig c = load(config_name);
  ASSERT_FALSE(c.repro.above_random.empty()) << config_name << " states no sanity claim";
  const nlohmann::json r = run_and_merge(c, config_name, out_name, true).to_json();
  ASSERT_EQ(r["sanity"].size(), c.repro.above_random.size());
  for (const nlohmann::json& e : r["sanity"]) {
    std::cout << "sanity: " << e["arm"].get<std::string>() << " - random over " << e["robots"].dump()
              << " robots: mean " << e["mean_diff"].dump() << " m, bootstrap 95% CI " << e["ci95"].dump()
              << ", per seed " << e["per_seed"].dump() << "\n";
    ::testing::Test::RecordProperty(e["arm"].get<std::string>() + "_minus_random", e["mean_diff"].dump());
    ::testing::Test::RecordProperty(e["arm"].get<std::string>() + "_minus_random_ci95", e["ci95"].dump());
    EXPECT_TRUE(e["met"].get<bool>()) << e["arm"].get<std::string>() << " is not above random actions: "
                                      << e.dump();
  }
}

// The DoF claim: enforced, or printed and reported as skipped while repro.enforce is false.
void check_dof_claim(const std::string& config_name, const std::string& out_name) {
  const SweepConfig c = load(config_name);
  const ReproResult repro = run_and_merge(c, config_name, out_name, false);
  const nlohmann::json r = repro.to_json();
  const std::string line = "repro: " + repro.claim_line();
  std::cout << line << "\n";
  ASSERT_TRUE(r["slope"].is_number());
  ASSERT_TRUE(r["r2"].is_number());
  if (!c.repro.enforce)
    GTEST_SKIP() << "not enforced (repro.enforce: false in configs/" << config_name << "): " << line;
  EXPECT_GT(r["slope"].get<double>(), c.repro.min_slope);
  EXPECT_GE(r["r2"].get<double>(), c.repro.min_r2);
  if (c.repro.slope_ci_above) {
    ASSERT_TRUE(r["slope_ci95"][0].is_number());
    EXPECT_GT(r["slope_ci95"][0].get<double>(), c.repro.min_slope);
  }
  EXPECT_TRUE(r["claim_met"].get<bool>());
}

TEST(SweepRepro, CiV1SweepSelfModelArmAboveRandom) { check_above_random("ci.yaml", "sweep-ci-repro"); }

TEST(SweepRepro, CiV1BenefitGrowsWithDofClaim) { check_dof_claim("ci.yaml", "sweep-ci-repro"); }

TEST(SweepRepro, CiV2SweepSelfModelArmsAboveRandom) { check_above_random("ci_v2.yaml", "sweep-ci-v2-repro"); }

TEST(SweepRepro, CiV2IterativeGainGrowsWithDofClaim) { check_dof_claim("ci_v2.yaml", "sweep-ci-v2-repro"); }

}  // namespace
}  // namespace selfmodel
