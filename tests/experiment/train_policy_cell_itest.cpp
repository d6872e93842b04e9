// selfmodel-train-policy --sweep FILE --cell KEY runs the sweep cell's own plan: its
// result.json equals the sweep's cells/<key>/result.json byte for byte (timing aside), for a
// model-free and a self-model cell; another seed's cell differs; an iterative cell keeps its real
// data; bad input is refused with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/model/dataset.hpp"
#include "support/app_runner.hpp"

namespace fs = std::filesystem;
using namespace selfmodel;
using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
using selfmodel::test_support::scratch_dir;

namespace {

const fs::path kTiny = fs::path(SELFMODEL_SOURCE_DIR) / "tests/data/sweep_tiny.yaml";
const std::string kHopperOnly = "robots=[hopper]";

// A result.json's text without its timing (the one part that differs between runs).
std::string without_timing(const fs::path& result_json) {
  nlohmann::json j = read_json(result_json);
  j.erase("timing");
  return j.dump(2);
}

// The sweep cell `key` run by run_cell into `dir`, and by the app into `dir`/cli; returns both
// result.json texts (timing removed).
std::pair<std::string, std::string> cell_and_cli(const std::string& key, const fs::path& dir) {
  const SweepConfig config = load_sweep_config(kTiny, {kHopperOnly});
  run_cell(config, find_cell(config, key), dir / "sweep");
  const fs::path cli = dir / "cli";
  const auto r = run_app_binary("selfmodel-train-policy", "--sweep " + q(kTiny) + " --set '" + kHopperOnly +
                                                              "' --cell " + key + " --quiet --out " + q(cli));
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* f : {"config.yaml", "run.json", "ppo.csv", "policy.smpol", "learning_curve.svg", "summary.json"})
    EXPECT_TRUE(fs::exists(cli / f)) << f;
  const nlohmann::json summary = read_json(cli / "summary.json");
  EXPECT_EQ(summary.at("cell").get<std::string>(), key);
  return {without_timing(dir / "sweep/cells" / key / "result.json"), without_timing(cli / "result.json")};
}

}  // namespace

TEST(TrainPolicyCell, ModelFreeCellAndCliRunGiveTheSameBytes) {
  const fs::path d = scratch_dir("train_policy_cell_mf");
  const auto [cell, cli] = cell_and_cli("hopper/walk/d200/s0/model_free", d);
  EXPECT_EQ(cell, cli);
  // Another seed index is another plan: its figures differ.
  const auto [cell1, cli1] = cell_and_cli("hopper/walk/d200/s1/model_free", d / "s1");
  EXPECT_EQ(cell1, cli1);
  EXPECT_NE(read_json(d / "cli/result.json")["real_eval"].dump(), read_json(d / "s1/cli/result.json")["real_eval"].dump());
}

TEST(TrainPolicyCell, SelfModelCellAndCliRunGiveTheSameBytes) {
  const fs::path d = scratch_dir("train_policy_cell_sm");
  const auto [cell, cli] = cell_and_cli("hopper/walk/d200/s0/self_model", d);
  EXPECT_EQ(cell, cli);
  for (const char* f : {"dyna.csv", "dyna.svg", "model.smself"}) EXPECT_TRUE(fs::exists(d / "cli" / f)) << f;
}

// An iterative cell also keeps the data its last fit saw, so that its policy and model can be
// diagnosed on the real robot (selfmodel-eval --model --data) as the cell trained them.
TEST(TrainPolicyCell, IterativeCellKeepsItsRealData) {
  const fs::path d = scratch_dir("train_policy_cell_iter");
  const fs::path cli = d / "cli";
  const auto r = run_app_binary("selfmodel-train-policy",
                                "--sweep " + q(kTiny) + " --set '" + kHopperOnly +
                                    "' --set 'arms=[self_model_iterative]' --set 'transitions=[400]'"
                                    " --set dyna.iterative.rounds=1 --cell hopper/walk/d400/s0/self_model_iterative"
                                    " --quiet --out " + q(cli));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"rounds.csv", "model.smself", "real_data.npz"}) EXPECT_TRUE(fs::exists(cli / f)) << f;
  const Dataset data = load_dataset(cli / "real_data.npz");
  EXPECT_EQ(data.num_transitions(), read_json(cli / "summary.json").at("transitions").get<std::int64_t>());
  const auto e = run_app_binary("selfmodel-eval", "--policy " + q(cli / "policy.smpol") + " --model " +
                                                      q(cli / "model.smself") + " --data " + q(cli / "real_data.npz") +
                                                      " --episodes 2 --quiet --out " + q(d / "eval"));
  EXPECT_EQ(e.code, 0) << e.err;
}

TEST(TrainPolicyCell, RefusesBadInputAndWritesNothing) {
  const fs::path d = scratch_dir("train_policy_cell_bad");
  struct Case {
    std::string args;
    std::vector<std::string> expect;
  };
  const std::string sweep = "--sweep " + q(kTiny) + " --set '" + kHopperOnly + "' ";
  const Case cases[] = {
      {sweep + "--cell hopper/walk/d999/s0/model_free", {"--cell", "hopper/walk/d200/s0/self_model", "found 'hopper/walk/d999/s0/model_free'"}},
      {sweep + "--cell hopper/walk/d200/s0/random", {"--cell", "random arm"}},
      {sweep + "--cell hopper/walk/d200/s0/model_free --robot ant", {"--robot", "not with --cell"}},
      {"--cell hopper/walk/d200/s0/model_free", {"--cell and --sweep go together"}},
  };
  int i = 0;
  for (const Case& c : cases) {
    const fs::path out = d / ("out" + std::to_string(i++));
    const auto r = run_app_binary("selfmodel-train-policy", c.args + " --quiet --out " + q(out));
    EXPECT_NE(r.code, 0) << c.args;
    for (const auto& e : c.expect) EXPECT_NE(r.err.find(e), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}
