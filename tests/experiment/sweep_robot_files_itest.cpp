// A robot added from files alone: a URDF and a robot YAML in a temporary directory, named by
// path in a tiny sweep next to a shipped robot, runs through every arm and the merge (its
// reference return from the config's `reference` mapping); and a robot YAML dropped into a
// data directory's configs/robots/ becomes a shipped robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/version.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "support/app_runner.hpp"

namespace fs = std::filesystem;
using namespace selfmodel;
using selfmodel::test_support::scratch_dir;
using selfmodel::test_support::slurp;

namespace {

const fs::path kData = fs::path(SELFMODEL_TEST_DATA_DIR);

// dir/<name>.urdf (a two-motor cart, tests/data/robots/pendulum_cart.urdf) and dir/<name>.yaml.
fs::path write_cart_robot(const fs::path& dir, const std::string& name) {
  fs::create_directories(dir);
  fs::copy_file(kData / "robots/pendulum_cart.urdf", dir / (name + ".urdf"), fs::copy_options::overwrite_existing);
  write_atomic(dir / (name + ".yaml"), "urdf: " + name + ".urdf\ntorso: body\nmotors:\n"
                                       "  - {joint: hinge_a, max_torque: 2.0}\n  - {joint: hinge_b, max_torque: 2.0}\n"
                                       "feet: [leg_a, leg_b]\nbase: {position: [0, 0, 0.4], rpy: [0, 0, 0]}\n"
                                       "reset_noise: 0.05\n");
  return dir / (name + ".yaml");
}

// sweep_tiny.yaml with its robots (and seeds, if > 0) replaced, and `extra` appended.
std::string tiny_with(const std::string& robots, int seeds, const std::string& extra) {
  std::string yaml = slurp(kData / "sweep_tiny.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("robots: [hopper, ant]", "robots: " + robots);
  if (seeds > 0) replace("seeds: 2\n", "seeds: " + std::to_string(seeds) + "\n");
  return yaml + extra;
}

}  // namespace

TEST(SweepRobotFiles, ARobotFromAUrdfAndAYamlRunsThroughTheSweep) {
  const fs::path d = scratch_dir("sweep_robot_files");
  write_cart_robot(d / "my_robots", "cart2");
  write_atomic(d / "sweep.yaml", tiny_with("[hopper, my_robots/cart2.yaml]", 1, "reference:\n  cart2: 1.5\n"));

  const SweepConfig config = load_sweep_config(d / "sweep.yaml");
  EXPECT_EQ(config.robot_names(), (std::vector<std::string>{"hopper", "cart2"}));
  EXPECT_EQ(config.reference.get("cart2"), 1.5);
  EXPECT_FALSE(config.reference.get("hopper").has_value());
  const std::vector<SweepCell> cells = enumerate_cells(config);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[3].key(), "cart2/walk/d200/s0/self_model");
  EXPECT_EQ(cells[3].dof, 2);
  EXPECT_EQ(fs::path(cells[3].robot_file), fs::absolute(d / "my_robots/cart2.yaml").lexically_normal());
  EXPECT_EQ(cell_config_json(config, cells[3]).at("robot_file").get<std::string>(), cells[3].robot_file);
  EXPECT_FALSE(cell_config_json(config, cells[0]).contains("robot_file"));  // a shipped robot: as before

  const fs::path out = d / "out";
  const SweepRunSummary run = run_sweep(config, out);
  EXPECT_EQ(run.finished, 6);
  EXPECT_EQ(run.failed, 0);
  const SweepSummary s = merge_sweep(config, out);
  ASSERT_EQ(s.rows.size(), 6u);
  ASSERT_EQ(s.groups.size(), 1u);
  bool found = false;
  for (const RobotSummary& r : s.groups[0].robots)
    if (r.robot == "cart2") {
      found = true;
      EXPECT_EQ(r.dof, 2);
      EXPECT_EQ(r.reference, 1.5);
      EXPECT_EQ(r.arms.at("self_model").seeds, 1);
    }
  EXPECT_TRUE(found);
  // The resolved sweep.yaml loads back to the same cells and reference.
  const SweepConfig again = load_sweep_config(out / "sweep.yaml");
  EXPECT_EQ(again.reference.get("cart2"), 1.5);
  EXPECT_EQ(cell_config_hash(again, cells[3]), cell_config_hash(config, cells[3]));
}

TEST(SweepRobotFiles, APathRobotsHashCoversItsFilesContents) {
  const fs::path d = scratch_dir("sweep_robot_files_hash");
  const fs::path yaml = write_cart_robot(d / "r", "cart4");
  const fs::path urdf = d / "r/cart4.urdf";
  write_atomic(d / "sweep.yaml", tiny_with("[hopper, r/cart4.yaml]", 1, ""));
  auto hashes = [&] {
    const SweepConfig c = load_sweep_config(d / "sweep.yaml");
    std::map<std::string, std::string> out;
    for (const SweepCell& cell : enumerate_cells(c)) out[cell.key()] = cell_config_hash(c, cell);
    return out;
  };
  const std::map<std::string, std::string> before = hashes();
  ASSERT_EQ(before.size(), 6u);
  // A finished cell of the path robot (result.json with this hash and this build's revision).
  const SweepConfig config = load_sweep_config(d / "sweep.yaml");
  const SweepCell cell = find_cell(config, "cart4/walk/d200/s0/model_free");
  const fs::path out = d / "out";
  write_json(out / "cells" / cell.key() / "result.json",
             {{"key", cell.key()}, {"config_hash", before.at(cell.key())}, {"results_revision", results_revision()},
              {"mean_return", 0.0}, {"real_eval", {{"episodes", 1}, {"mean_return", 0.0}, {"ci95", {0, 0}}, {"stddev", 0}}}});
  ASSERT_EQ(cell_state(config, cell, out), CellState::kFinished);

  auto changed = [&](const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
    for (const auto& [key, h] : a) {
      const bool path_robot = key.rfind("cart4/", 0) == 0;
      EXPECT_EQ(h != b.at(key), path_robot) << key;  // the shipped robot's cells keep theirs
    }
  };
  const std::string urdf_text = slurp(urdf), yaml_text = slurp(yaml);
  write_atomic(urdf, urdf_text + "<!-- edited -->\n");
  const std::map<std::string, std::string> urdf_edited = hashes();
  changed(before, urdf_edited);
  const SweepConfig edited = load_sweep_config(d / "sweep.yaml");
  EXPECT_EQ(cell_state(edited, find_cell(edited, cell.key()), out), CellState::kStale);  // resume reruns it
  write_atomic(urdf, urdf_text);
  std::string noisier = yaml_text;
  noisier.replace(noisier.find("reset_noise: 0.05"), 17, "reset_noise: 0.06");
  write_atomic(yaml, noisier);
  changed(before, hashes());
  // Back to the same bytes: the same hashes (contents, not modification times).
  write_atomic(yaml, yaml_text);
  EXPECT_EQ(hashes(), before);
  EXPECT_EQ(cell_state(load_sweep_config(d / "sweep.yaml"), cell, out), CellState::kFinished);
}

TEST(SweepRobotFiles, BadRobotEntriesAreRefusedByName) {
  const fs::path d = scratch_dir("sweep_robot_files_bad");
  write_cart_robot(d / "x", "hopper");
  auto message = [&](const std::string& robots) {
    write_atomic(d / "s.yaml", tiny_with(robots, 0, ""));
    try {
      load_sweep_config(d / "s.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("[hopper, nope.yaml]").find("no such file"), std::string::npos);
  const std::string unknown = message("[nobot]");
  EXPECT_NE(unknown.find("expected a shipped robot name"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("found 'nobot'"), std::string::npos) << unknown;
  EXPECT_NE(message("[hopper, x/hopper.yaml]").find("'hopper' is listed twice"), std::string::npos);
}

TEST(SweepRobotFiles, AYamlInADataDirectoryIsAShippedRobot) {
  const fs::path d = scratch_dir("sweep_robot_files_data_dir");
  write_cart_robot(d / "configs/robots", "cart3");
  ASSERT_EQ(setenv("SELFMODEL_DATA_DIR", d.c_str(), 1), 0);
  const std::vector<std::string> names = shipped_robot_names();
  const std::optional<fs::path> file = shipped_robot_file("cart3");
  std::string error;
  try {
    load_sweep_config_text("robots: [cart3, hopper]\nseeds: 1\n", "<test>", "");
  } catch (const Error& e) {
    error = e.what();
  }
  unsetenv("SELFMODEL_DATA_DIR");
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "cart3");  // 2 DoF: first in DoF order
  EXPECT_NE(std::find(names.begin(), names.end(), "hopper"), names.end());
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(*file, d / "configs/robots/cart3.yaml");
  EXPECT_EQ(error, "");
  const std::vector<std::string> after = shipped_robot_names();
  EXPECT_EQ(std::find(after.begin(), after.end(), "cart3"), after.end());
}
