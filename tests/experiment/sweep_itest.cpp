// Integration test of a tiny sweep (2 robots, 2 seeds, tiny budgets): the merged results are
// byte-identical whatever --jobs, shards or interruption/resume.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("selfmodel_sweep_itest_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

SweepConfig tiny() { return load_sweep_config(fs::path(SELFMODEL_SOURCE_DIR) / "tests/data/sweep_tiny.yaml"); }

struct Merged {
  std::string csv, summary;
};

Merged merged(const SweepConfig& c, const fs::path& out) {
  merge_sweep(c, out);
  return {read_file(out / "results.csv"), read_file(out / "summary.json")};
}

class SweepItest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = new fs::path(temp_dir("jobs1"));
    SweepRunOptions o;
    o.jobs = 1;
    const SweepRunSummary s = run_sweep(tiny(), *reference_dir_, o);
    ASSERT_EQ(s.failed, 0);
    ASSERT_EQ(s.finished, 12);
    reference_ = new Merged(merged(tiny(), *reference_dir_));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete reference_dir_;
  }
  static fs::path* reference_dir_;
  static Merged* reference_;
};
fs::path* SweepItest::reference_dir_ = nullptr;
Merged* SweepItest::reference_ = nullptr;

TEST_F(SweepItest, EveryCellFinishedWithSaneFigures) {
  const SweepConfig c = tiny();
  for (const auto& cell : enumerate_cells(c)) {
    ASSERT_EQ(cell_state(c, cell, *reference_dir_), CellState::kFinished) << cell.key();
    const nlohmann::json r = read_json(*reference_dir_ / "cells" / cell.key() / "result.json");
    EXPECT_TRUE(r["mean_return"].is_number()) << cell.key();
    EXPECT_EQ(r["real_eval"]["episodes"].get<int>(), 2);
    if (cell.arm == Arm::kModelFree) {
      EXPECT_EQ(r["real_training_steps"].get<int>(), 200);
    }
    if (cell.arm == Arm::kSelfModel) {
      EXPECT_EQ(r["ppo"]["env_steps"].get<int>(), 1024);
    }
    // Provenance sits beside the result, never inside it (result bytes are run-independent).
    const nlohmann::json info = read_json(*reference_dir_ / "cells" / cell.key() / "run.json");
    EXPECT_TRUE(info.contains("git_revision") && info.contains("library_versions")) << cell.key();
    EXPECT_FALSE(r.contains("git_revision"));
  }
  const nlohmann::json s = read_json(*reference_dir_ / "summary.json");
  EXPECT_EQ(s["groups"][0]["robots"].size(), 2u);
  EXPECT_TRUE(s["groups"][0]["regression"]["improvement_pct"]["r2"].is_number());
  EXPECT_TRUE(fs::exists(*reference_dir_ / "report.md"));
  EXPECT_TRUE(fs::exists(*reference_dir_ / "sweep.yaml"));
  EXPECT_EQ(read_json(*reference_dir_ / "run.json")["seed"].get<std::uint64_t>(), c.seed);
}

TEST_F(SweepItest, TwoJobsGiveIdenticalResults) {
  const fs::path out = temp_dir("jobs2");
  SweepRunOptions o;
  o.jobs = 2;
  EXPECT_EQ(run_sweep(tiny(), out, o).finished, 12);
  const Merged m = merged(tiny(), out);
  EXPECT_EQ(m.csv, reference_->csv);
  EXPECT_EQ(m.summary, reference_->summary);
}

TEST_F(SweepItest, ShardsUnionIsTheFullRun) {
  const fs::path out = temp_dir("shards");
  int total = 0;
  for (int i = 0; i < 3; ++i) {
    SweepRunOptions o;
    o.shard_index = i;
    o.shard_count = 3;
    total += run_sweep(tiny(), out, o).finished;
  }
  EXPECT_EQ(total, 12);
  const Merged m = merged(tiny(), out);
  EXPECT_EQ(m.csv, reference_->csv);
  EXPECT_EQ(m.summary, reference_->summary);
}

TEST_F(SweepItest, ResumeSkipsFinishedCellsAndGivesIdenticalBytes) {
  const fs::path out = temp_dir("resume");
  const SweepConfig c = tiny();
  // An interrupted run: half of the cells, plus a cell killed mid-way (directory, no result).
  SweepRunOptions half;
  half.shard_count = 2;
  EXPECT_EQ(run_sweep(c, out, half).finished, 6);
  const auto cells = enumerate_cells(c);
  fs::create_directories(out / "cells" / cells[1].key());
  write_atomic(out / "cells" / cells[1].key() / "partial.tmp", "killed");
  const std::string kept = read_file(out / "cells" / cells[0].key() / "result.json");
  const SweepRunSummary s = run_sweep(c, out);
  EXPECT_EQ(s.skipped, 6);
  EXPECT_EQ(s.finished, 6);
  EXPECT_EQ(read_file(out / "cells" / cells[0].key() / "result.json"), kept);  // not re-run
  const Merged m = merged(c, out);
  EXPECT_EQ(m.csv, reference_->csv);
  EXPECT_EQ(m.summary, reference_->summary);
  // Nothing left to do.
  const SweepRunSummary again = run_sweep(c, out);
  EXPECT_EQ(again.skipped, 12);
  EXPECT_EQ(again.finished, 0);
  // Changing a self-model option re-runs exactly the self-model cells.
  SweepConfig changed = c;
  changed.dyna.ppo.total_steps = 512;
  int stale = 0;
  for (const auto& cell : cells) stale += cell_state(changed, cell, out) == CellState::kStale;
  EXPECT_EQ(stale, 4);
}

TEST_F(SweepItest, FailingCellIsRecordedAndOthersGoOn) {
  const fs::path out = temp_dir("fail");
  SweepConfig c = tiny();
  c.robots = {"hopper"};
  c.seeds = 1;
  // The self-model cell cannot write its result (a directory stands where result.json goes).
  const auto cells0 = enumerate_cells(c);
  fs::create_directories(out / "cells" / cells0[0].key() / "result.json");
  const SweepRunSummary s = run_sweep(c, out);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.finished, 2);
  const auto cells = enumerate_cells(c);
  EXPECT_EQ(cell_state(c, cells[0], out), CellState::kFailed);
  EXPECT_NE(sweep_status(c, out).find("failed hopper/walk/d200/s0/self_model"), std::string::npos);
}

TEST(SweepIterativeItest, SpendsExactlyDAndIsDeterministic) {
  SweepConfig c = tiny();
  c.robots = {"hopper"};
  c.seeds = 1;
  c.transitions = {400};  // 200 random transitions (2 episodes: a hold-out one), 2 rounds of 100
  c.arms = {"self_model_iterative", "model_free"};
  c.dyna.iterative.rounds = 2;
  c.validate();
  const fs::path a = temp_dir("iter_a"), b = temp_dir("iter_b");
  SweepRunOptions o;
  o.jobs = 1;
  ASSERT_EQ(run_sweep(c, a, o).finished, 2);
  ASSERT_EQ(run_sweep(c, b, o).finished, 2);
  const auto cells = enumerate_cells(c);
  const nlohmann::json r = read_json(a / "cells" / cells[0].key() / "result.json");
  EXPECT_EQ(r.at("arm"), "self_model_iterative");
  EXPECT_EQ(r.at("real_training_steps").get<int>(), 400);
  ASSERT_EQ(r.at("rounds").size(), 3u);
  EXPECT_EQ(r.at("rounds")[0].at("real_transitions").get<int>(), 200);
  EXPECT_EQ(r.at("rounds")[2].at("real_transitions").get<int>(), 400);
  EXPECT_TRUE(std::isfinite(r.at("mean_return").get<double>()));
  // Same config and seed, same bytes; another config seed, another result.
  EXPECT_EQ(merged(c, a).csv, merged(c, b).csv);
  SweepConfig other = c;
  other.seed = 4;
  const fs::path d = temp_dir("iter_d");
  ASSERT_EQ(run_sweep(other, d, o).finished, 2);
  const nlohmann::json rd = read_json(d / "cells" / enumerate_cells(other)[0].key() / "result.json");
  EXPECT_NE(rd.at("mean_return").get<double>(), r.at("mean_return").get<double>());
}

}  // namespace
}  // namespace selfmodel
