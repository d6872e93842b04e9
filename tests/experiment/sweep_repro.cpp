// The CI reproductions of the DoF question, each run from scratch with 2 jobs:
// * configs/ci.yaml (protocol v1: 6 robots, 5 seeds, |D| = 1000): the paper's headline on its
//   primary metric (improvement %), slope > 0 and R² ≥ 0.8 (the paper: R² = 0.90);
// * configs/ci_v2.yaml (protocol v2: 8 robots, plain and iterative self-model arms): the claim
//   written in that config before its first run (the iterative arm's normalised gain grows with
//   DoF on the morphology axis, the slope's bootstrap CI above 0).
// When a config's repro.enforce is false (the measured result does not meet its claim; the
// figures and the reason are in the config and docs/results.md) the sweep still runs and the
// figures are printed, and only the machinery is checked.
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

void run_and_check(const std::string& config_name, const std::string& out_name) {
  const SweepConfig c = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs" / config_name);
  const fs::path out = fs::path(SELFMODEL_BINARY_DIR) / out_name;
  fs::remove_all(out);  // a fresh run: finished cells of an older build must not be reused
  SweepRunOptions o;
  o.jobs = 2;
  if (const char* j = std::getenv("SELFMODEL_SWEEP_JOBS")) o.jobs = std::max(1, std::atoi(j));
  o.on_cell = [](const SweepCell& cell, CellState st, double secs, const std::string& msg) {
    std::cout << cell.key() << (st == CellState::kFinished ? " " : " FAILED ") << secs << " s " << msg << "\n";
  };
  const SweepRunSummary run = run_sweep(c, out, o);
  std::cout << config_name << ": " << run.finished << " cells in " << run.wall_s << " s wall with " << o.jobs
            << " jobs\n";
  ASSERT_EQ(run.failed, 0);
  const SweepSummary merged = merge_sweep(c, out);
  const nlohmann::json r = merged.repro.to_json();
  std::cout << read_file(out / "report.md") << "\n";
  std::cout << "repro: " << merged.repro.claim_line() << "\n";
  ASSERT_TRUE(r["slope"].is_number());
  ASSERT_TRUE(r["r2"].is_number());
  if (c.repro.enforce) {
    EXPECT_GT(r["slope"].get<double>(), c.repro.min_slope);
    EXPECT_GE(r["r2"].get<double>(), c.repro.min_r2);
    if (c.repro.slope_ci_above) {
      ASSERT_TRUE(r["slope_ci95"][0].is_number());
      EXPECT_GT(r["slope_ci95"][0].get<double>(), c.repro.min_slope);
    }
    EXPECT_TRUE(r["claim_met"].get<bool>());
  }
}

TEST(SweepRepro, CiSweepBenefitGrowsWithDof) { run_and_check("ci.yaml", "sweep-ci-repro"); }

TEST(SweepRepro, CiV2IterativeGainGrowsWithDof) { run_and_check("ci_v2.yaml", "sweep-ci-v2-repro"); }

}  // namespace
}  // namespace selfmodel
