// |D| is `transitions` in sweep configs, result.json and the cell plan. The deprecated names
// (`data_sizes` in configs and --set, `data_size` in result.json) are still read; configs with
// both are refused; the cell hash is of the plan as first spelled, so the rename kept it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "support/app_runner.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;

// Collects the warnings logged while it lives.
class WarningCapture {
 public:
  WarningCapture() {
    previous_ = set_log_sink([this](LogLevel level, std::string_view m) {
      if (level == LogLevel::kWarn) warnings.emplace_back(m);
    });
  }
  ~WarningCapture() { set_log_sink(previous_); }
  std::vector<std::string> warnings;

 private:
  LogSink previous_;
};

// `text` as file `name` of this process's scratch directory.
fs::path write_config(const std::string& name, const std::string& text) {
  static const fs::path dir = test_support::scratch_dir("sweep_transitions");
  write_atomic(dir / name, text);
  return dir / name;
}

const char* kBase = "seed: 3\nrobots: [hopper, ant]\nseeds: 2\n";

TEST(SweepTransitionsTest, TheNewKeyIsReadWithoutAWarning) {
  WarningCapture capture;
  const SweepConfig c = load_sweep_config(write_config("new.yaml", std::string(kBase) + "transitions: [400, 1000]\n"));
  EXPECT_EQ(c.transitions, (std::vector<int>{400, 1000}));
  EXPECT_TRUE(capture.warnings.empty());
  EXPECT_EQ(enumerate_cells(c).front().transitions, 400);
}

TEST(SweepTransitionsTest, TheOldKeyIsReadWithAWarningNamingTheFileAndTheNewKey) {
  const fs::path old_file = write_config("old.yaml", std::string(kBase) + "data_sizes: [400, 1000]\n");
  const fs::path new_file = write_config("new2.yaml", std::string(kBase) + "transitions: [400, 1000]\n");
  WarningCapture capture;
  const SweepConfig old_config = load_sweep_config(old_file);
  EXPECT_EQ(old_config.transitions, (std::vector<int>{400, 1000}));
  ASSERT_EQ(capture.warnings.size(), 1u);
  const std::string& w = capture.warnings[0];
  EXPECT_NE(w.find(old_file.string() + ":4"), std::string::npos) << w;
  EXPECT_NE(w.find("'data_sizes' is deprecated"), std::string::npos) << w;
  EXPECT_NE(w.find("'transitions'"), std::string::npos) << w;
  // The same cells with the same hashes as under the new key.
  const SweepConfig new_config = load_sweep_config(new_file);
  const auto cells = enumerate_cells(old_config);
  ASSERT_EQ(cells.size(), enumerate_cells(new_config).size());
  for (const SweepCell& cell : cells)
    EXPECT_EQ(cell_config_hash(old_config, cell), cell_config_hash(new_config, cell)) << cell.key();
}

TEST(SweepTransitionsTest, BothKeysAreRefusedNamingTheFileAndBothKeys) {
  const fs::path p = write_config("both.yaml", std::string(kBase) + "data_sizes: [400]\ntransitions: [1000]\n");
  try {
    load_sweep_config(p);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string() + ":4"), std::string::npos) << m;
    EXPECT_NE(m.find(p.string() + ":5"), std::string::npos) << m;
    EXPECT_NE(m.find("'data_sizes'"), std::string::npos) << m;
    EXPECT_NE(m.find("'transitions'"), std::string::npos) << m;
    EXPECT_NE(m.find("both given"), std::string::npos) << m;
  }
}

TEST(SweepTransitionsTest, SetOfTheOldKeyOverridesTheFilesNewKey) {
  const fs::path p = write_config("new3.yaml", std::string(kBase) + "transitions: [1000]\n");
  WarningCapture capture;
  const SweepConfig c = load_sweep_config(p, {"data_sizes=[400]"});
  EXPECT_EQ(c.transitions, std::vector<int>{400});
  ASSERT_EQ(capture.warnings.size(), 1u);
  EXPECT_NE(capture.warnings[0].find("--set data_sizes=[400]"), std::string::npos) << capture.warnings[0];
  EXPECT_EQ(load_sweep_config(p, {"transitions=[2000]"}).transitions, std::vector<int>{2000});
}

TEST(SweepTransitionsTest, ThePlanSaysTransitionsAndItsHashIsOfTheFirstSpelling) {
  const SweepConfig c = load_sweep_config_text(std::string(kBase) + "transitions: [400]\n", "<test>", "");
  for (const SweepCell& cell : enumerate_cells(c)) {
    nlohmann::json j = cell_config_json(c, cell);
    ASSERT_TRUE(j.contains("transitions")) << cell.key();
    EXPECT_FALSE(j.contains("data_size"));
    EXPECT_EQ(j["transitions"].get<int>(), 400);
    j["data_size"] = j["transitions"];
    j.erase("transitions");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(j.dump())));
    EXPECT_EQ(cell_config_hash(c, cell), hex) << cell.key();
  }
}

TEST(SweepTransitionsTest, ResultFilesOfEitherSpellingAreRead) {
  nlohmann::json r = {{"config_hash", "0123456789abcdef"},
                      {"robot", "hopper"},
                      {"seed", 1},
                      {"arm", "model_free"},
                      {"mean_return", 0.5},
                      {"real_eval", {{"episodes", 10}, {"mean_return", 0.5}, {"ci95", {0.4, 0.6}}, {"stddev", 0.1}}}};
  r["data_size"] = 400;  // as earlier builds wrote it
  const CellResult old_result = CellResult::from_json(r);
  EXPECT_EQ(old_result.cell.transitions, 400);
  EXPECT_FALSE(old_result.details.contains("data_size"));
  const nlohmann::json written = old_result.to_json();
  EXPECT_EQ(written.at("transitions").get<int>(), 400);
  EXPECT_FALSE(written.contains("data_size"));
  EXPECT_EQ(CellResult::from_json(written).cell.transitions, 400);
}

}  // namespace
}  // namespace selfmodel
