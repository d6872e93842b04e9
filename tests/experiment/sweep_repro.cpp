// The CI reproduction of the paper's headline: runs configs/ci.yaml (6 robots, 5 seeds,
// |D| = 1000) from scratch with 2 jobs and checks, on the primary metric (improvement %), that
// the benefit grows with DoF: slope > 0 and R² ≥ 0.8 (the paper: R² = 0.90). When the config's
// repro.enforce is false (the faithful implementation does not meet the claim; docs/results.md)
// the sweep still runs and the figures are printed, and only the machinery is checked.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/sweep.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

TEST(SweepRepro, CiSweepBenefitGrowsWithDof) {
  const SweepConfig c = load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "configs/ci.yaml");
  const fs::path out = fs::path(SELFMODEL_BINARY_DIR) / "sweep-ci-repro";
  fs::remove_all(out);  // a fresh run: finished cells of an older build must not be reused
  SweepRunOptions o;
  o.jobs = 2;
  if (const char* j = std::getenv("SELFMODEL_SWEEP_JOBS")) o.jobs = std::max(1, std::atoi(j));
  o.on_cell = [](const SweepCell& cell, CellState st, double secs, const std::string& msg) {
    std::cout << cell.key() << (st == CellState::kFinished ? " " : " FAILED ") << secs << " s " << msg << "\n";
  };
  const SweepRunSummary run = run_sweep(c, out, o);
  std::cout << "CI sweep: " << run.finished << " cells in " << run.wall_s << " s wall with " << o.jobs << " jobs\n";
  ASSERT_EQ(run.failed, 0);
  const nlohmann::json summary = merge_sweep(c, out);
  const nlohmann::json& r = summary["repro"];
  std::cout << read_file(out / "report.md") << "\n";
  std::cout << "repro (" << r["metric"].get<std::string>() << "): slope " << r["slope"].dump() << ", R^2 "
            << r["r2"].dump() << " (95% CI " << r["r2_ci95"].dump() << "), p " << r["p_value"].dump()
            << "; paper R^2 0.90; claim " << (r["claim_met"].get<bool>() ? "met" : "NOT met")
            << (c.repro.enforce ? " (enforced)" : " (repro.enforce: false, reported only)") << "\n";
  ASSERT_TRUE(r["slope"].is_number());
  ASSERT_TRUE(r["r2"].is_number());
  if (c.repro.enforce) {
    EXPECT_GT(r["slope"].get<double>(), c.repro.min_slope);
    EXPECT_GE(r["r2"].get<double>(), c.repro.min_r2);
  }
}

}  // namespace
}  // namespace selfmodel
