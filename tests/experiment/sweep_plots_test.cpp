// The sweep report's figures (src/experiment/sweep_plots.cpp) and where its DoF comes from, on
// hand-written cell results: one figure set per axis, every robot labelled, labels apart, error
// bars inside the padded axes, the fitted line inside its band, grouped returns, same bytes on
// a second merge, missing cells and NaN intervals; DoF only from the results (FormatError else).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <unistd.h>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/version.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"
#include "support/svg_test_util.hpp"

namespace selfmodel {
namespace {

namespace fs = std::filesystem;
using namespace svg_test;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("selfmodel_sweep_plots_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Six robots, two of them at 6 DoF and two at 8, both axes, all four arms.
SweepConfig six_robots() {
  return load_sweep_config_text(
      "seed: 7\nrobots: [hopper, walker2d, half_cheetah, ant, quadruped4, quadruped8]\nseeds: 3\n"
      "transitions: [1000]\narms: [self_model, self_model_iterative, model_free, random]\n"
      "dyna:\n  iterative:\n    rounds: 2\nbootstrap_resamples: 200\n"
      "reference:\n  hopper: 5.1\n  walker2d: 3.0\n  half_cheetah: 4.0\n  ant: 4.0\n"
      "axes:\n  morphology: [hopper, walker2d, half_cheetah, ant]\n  same_body: [quadruped4, quadruped8]\n",
      "<test>", "");
}

// A finished-looking result.json for `cell`; `dof` as given (null json: the key left out).
void fake_result(const SweepConfig& c, const SweepCell& cell, const fs::path& out, double ret,
                 const nlohmann::json& dof) {
  nlohmann::json r;
  r["key"] = cell.key();
  r["config_hash"] = cell_config_hash(c, cell);
  r["results_revision"] = results_revision();
  if (!dof.is_null()) r["dof"] = dof;
  r["mean_return"] = ret;
  r["real_training_steps"] = cell.arm == Arm::kRandom ? 0 : cell.transitions;
  r["real_eval"] = {{"episodes", 10}, {"mean_return", ret}, {"ci95", {ret - 0.1, ret + 0.1}}, {"stddev", 0.2}};
  write_json(out / "cells" / cell.key() / "result.json", r);
}

// Returns with a trend in DoF; walker2d and half_cheetah (both 6 DoF) get the same figures, so
// their points and labels would coincide without the offsets.
double synthetic_return(const SweepCell& cell) {
  static const std::map<std::string, double> base{{"hopper", 0.1}, {"walker2d", 0.3}, {"half_cheetah", 0.3},
                                                  {"ant", 0.2},    {"quadruped4", 0.0}, {"quadruped8", 0.1}};
  const double b = base.at(cell.robot), s = cell.seed, dof = cell.dof;
  switch (cell.arm) {
    case Arm::kSelfModel: return b + 0.05 * dof + 0.1 * s;
    case Arm::kSelfModelIterative: return b + 0.04 * dof + 0.2 * (cell.seed % 2);
    case Arm::kModelFree: return b - 0.1 + 0.05 * s;
    case Arm::kRandom: return b - 0.2 + 0.01 * s;
  }
  return 0;
}

void write_all(const SweepConfig& c, const fs::path& out) {
  for (const auto& cell : enumerate_cells(c)) fake_result(c, cell, out, synthetic_return(cell), cell.dof);
}

std::set<std::string> label_texts(const std::string& svg) {
  std::set<std::string> out;
  for (const Label& l : point_labels(svg)) EXPECT_TRUE(out.insert(l.text).second) << l.text << " labelled twice";
  return out;
}

void expect_inside_frame(const std::string& svg, const std::string& name) {
  const Box f = plot_frame(svg);
  for (const ErrorBar& b : error_bars(svg)) {
    EXPECT_GT(b.x - b.cap, f.x0) << name;
    EXPECT_LT(b.x + b.cap, f.x1) << name;
    EXPECT_GE(std::min(b.y0, b.y1), f.y0) << name;
    EXPECT_LE(std::max(b.y0, b.y1), f.y1) << name;
  }
  const std::vector<Label> labels = point_labels(svg);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_GE(labels[i].box.x0, f.x0) << name << " " << labels[i].text;
    EXPECT_LE(labels[i].box.x1, f.x1) << name << " " << labels[i].text;
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i].box.overlaps(labels[j].box)) << name << ": " << labels[i].text << " / " << labels[j].text;
  }
}

TEST(SweepPlotsTest, OneFigureSetPerAxisWithLabelsBandsAndGroupedReturns) {
  const SweepConfig c = six_robots();
  const fs::path out = temp_dir("axes");
  write_all(c, out);
  merge_sweep(c, out);
  const std::map<std::string, std::set<std::string>> axes{
      {"", {"hopper", "walker2d", "half_cheetah", "ant", "quadruped4", "quadruped8"}},
      {"_morphology", {"hopper", "walker2d", "half_cheetah", "ant"}},
      {"_same_body", {"quadruped4", "quadruped8"}}};
  for (const auto& [suffix, robots] : axes) {
    for (const char* stem : {"benefit_vs_dof_", "benefit_diff_m_vs_dof_"}) {
      const std::string name = std::string(stem) + "walk_d1000" + suffix + ".svg";
      ASSERT_TRUE(fs::exists(out / name)) << name;
      const std::string svg = read_file(out / name);
      EXPECT_EQ(label_texts(svg), robots) << name;  // every robot of the axis, once
      expect_inside_frame(svg, name);
      // Both self-model arms: points with bars, and each one's fitted line inside its band.
      EXPECT_NE(svg.find(">self_model (95% bootstrap CI over seeds)</text>"), std::string::npos) << name;
      EXPECT_NE(svg.find(">self_model_iterative (95% bootstrap CI over seeds)</text>"), std::string::npos) << name;
      const auto bands = polygons(svg);
      const auto lines = polylines(svg);
      ASSERT_EQ(bands.size(), 2u) << name;
      ASSERT_EQ(lines.size(), 2u) << name;
      for (std::size_t a = 0; a < 2; ++a) {
        ASSERT_EQ(lines[a].size(), 2u);
        for (int k = 1; k < 20; ++k) {
          const double t = k / 20.0;
          const Point p{lines[a][0].x + t * (lines[a][1].x - lines[a][0].x), lines[a][0].y + t * (lines[a][1].y - lines[a][0].y)};
          EXPECT_TRUE(inside(bands[a], p)) << name << " arm " << a << " t " << t;
        }
      }
    }
    const std::string rname = "returns_walk_d1000" + suffix + ".svg";
    ASSERT_TRUE(fs::exists(out / rname)) << rname;
    const std::string rsvg = read_file(out / rname);
    expect_inside_frame(rsvg, rname);
    EXPECT_EQ(count(rsvg, "class=\"category\""), robots.size()) << rname;
    EXPECT_EQ(count(rsvg, "<circle"), 4 * robots.size() + 4) << rname;  // 4 arms per robot + legend
    EXPECT_EQ(error_bars(rsvg).size(), 4 * robots.size()) << rname;
    for (const char* arm : {"self_model", "self_model_iterative", "model_free", "random"})
      EXPECT_NE(rsvg.find(std::string(">") + arm + "</text>"), std::string::npos) << rname << " legend " << arm;
  }
  // Categories in DoF order (ties by name).
  const std::string all = read_file(out / "returns_walk_d1000.svg");
  std::size_t last = 0;
  for (const char* r : {"hopper", "quadruped4", "half_cheetah", "walker2d", "ant", "quadruped8"}) {
    const std::size_t p = all.find(std::string(">") + r + "</tspan>");
    ASSERT_NE(p, std::string::npos) << r;
    EXPECT_GT(p, last) << r;
    last = p;
  }
  // No R_ref on the same-body axis: no normalised-gain figure there, and the report says so.
  EXPECT_TRUE(fs::exists(out / "benefit_normalised_gain_vs_dof_walk_d1000_morphology.svg"));
  EXPECT_FALSE(fs::exists(out / "benefit_normalised_gain_vs_dof_walk_d1000_same_body.svg"));
  const std::string md = read_file(out / "report.md");
  EXPECT_NE(md.find("pointwise 95% band"), std::string::npos);
  EXPECT_NE(md.find("| same_body | quadruped4, quadruped8 | `benefit_vs_dof_walk_d1000_same_body.svg`"), std::string::npos) << md;
  // Same results, same bytes.
  std::map<std::string, std::string> first;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".svg" || e.path().filename() == "report.md") first[e.path().filename().string()] = read_file(e.path());
  EXPECT_EQ(first.size(), 12u);  // benefit 3 + 3 + 2 (same_body: no R_ref), returns 3, report.md
  merge_sweep(c, out);
  for (const auto& [name, bytes] : first) EXPECT_EQ(read_file(out / name), bytes) << name;
}

TEST(SweepPlotsTest, DofIsTakenFromTheResultsOnly) {
  const SweepConfig c = load_sweep_config_text("seed: 1\nrobots: [hopper, ant]\nseeds: 2\nbootstrap_resamples: 50\n", "<test>", "");
  const fs::path out = temp_dir("dof");
  const auto cells = enumerate_cells(c);
  // Results that say hopper has 5 DoF (its URDF has 3): the report follows the results.
  for (const auto& cell : cells) fake_result(c, cell, out, 0.1 * cell.seed, cell.robot == "hopper" ? 5 : cell.dof);
  const nlohmann::json s = merge_sweep(c, out).to_json(c);
  EXPECT_EQ(s["groups"][0]["robots"][0]["robot"], "hopper");
  EXPECT_EQ(s["groups"][0]["robots"][0]["dof"].get<int>(), 5);
  EXPECT_NE(read_file(out / "results.csv").find("hopper/walk/d1000/s0/self_model,hopper,5,"), std::string::npos);
  // A result without a valid dof names its file and the key.
  const fs::path file = out / "cells" / cells[1].key() / "result.json";
  for (const nlohmann::json& bad : {nlohmann::json(), nlohmann::json(0), nlohmann::json(-3), nlohmann::json("three"),
                                    nlohmann::json(2.5)}) {
    fake_result(c, cells[1], out, 0.0, bad);
    try {
      merge_sweep(c, out);
      ADD_FAILURE() << "dof " << bad.dump() << " was accepted";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'dof'"), std::string::npos) << e.what();
    }
  }
  // Two results of one robot that disagree.
  fake_result(c, cells[1], out, 0.0, 4);
  try {
    merge_sweep(c, out);
    ADD_FAILURE() << "disagreeing dofs were accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("'dof'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(SweepPlotsTest, MissingCellsAndNaNIntervalsAreDrawnWithoutThem) {
  SweepConfig c = six_robots();
  c.seeds = 1;  // Student-t intervals of one seed are NaN
  const fs::path out = temp_dir("missing");
  for (const auto& cell : enumerate_cells(c)) {
    if (cell.robot == "ant" || cell.robot == "quadruped8") continue;                 // no result at all
    if (cell.robot == "hopper" && is_self_model_arm(cell.arm)) continue;  // no benefit
    fake_result(c, cell, out, synthetic_return(cell), cell.dof);
  }
  const nlohmann::json s = merge_sweep(c, out).to_json(c);
  const nlohmann::json& robots = s["groups"][0]["robots"];
  ASSERT_EQ(robots.size(), 6u);
  EXPECT_TRUE(robots[4]["dof"].is_null());  // robots without results: last, DoF unknown
  EXPECT_TRUE(robots[5]["dof"].is_null());
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".svg") continue;
    const std::string svg = read_file(e.path());
    EXPECT_EQ(svg.find("nan"), std::string::npos) << e.path();
    EXPECT_EQ(svg.find(">ant<"), std::string::npos) << e.path();
  }
  // The same-body axis has one robot with results (quadruped4): a point, no fitted line.
  const std::string sb = read_file(out / "benefit_diff_m_vs_dof_walk_d1000_same_body.svg");
  EXPECT_EQ(label_texts(sb), std::set<std::string>{"quadruped4"});
  EXPECT_EQ(polygons(sb).size(), 0u);
  EXPECT_EQ(error_bars(read_file(out / "returns_walk_d1000.svg")).size(), 0u);  // every interval NaN
  EXPECT_EQ(label_texts(read_file(out / "benefit_diff_m_vs_dof_walk_d1000.svg")),
            (std::set<std::string>{"walker2d", "half_cheetah", "quadruped4"}));
  // Nothing finished (the cells of an earlier merge gone): the report and an empty returns
  // figure, no crash, and no benefit figure left from the earlier merge.
  const fs::path none = temp_dir("none");
  write_all(c, none);
  merge_sweep(c, none);
  ASSERT_TRUE(fs::exists(none / "benefit_vs_dof_walk_d1000.svg"));
  fs::remove_all(none / "cells");
  // A merge of 0 finished cells does not replace a merge of some: it refuses, naming both
  // counts, and leaves every file as it was.
  const std::string summary_before = read_file(none / "summary.json");
  const std::string report_before = read_file(none / "report.md");
  try {
    merge_sweep(c, none);
    ADD_FAILURE() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    const std::string n = std::to_string(enumerate_cells(c).size());
    EXPECT_NE(m.find("0 of the " + n + " cells"), std::string::npos) << m;
    EXPECT_NE(m.find("is a merge of " + n + " finished cells"), std::string::npos) << m;
    EXPECT_NE(m.find("nothing written"), std::string::npos) << m;
  }
  EXPECT_EQ(read_file(none / "summary.json"), summary_before);
  EXPECT_EQ(read_file(none / "report.md"), report_before);
  ASSERT_TRUE(fs::exists(none / "benefit_vs_dof_walk_d1000.svg"));
  // Without the earlier summary (removed on purpose) the empty merge is written.
  fs::remove(none / "summary.json");
  merge_sweep(c, none);
  EXPECT_TRUE(fs::exists(none / "returns_walk_d1000.svg"));
  EXPECT_FALSE(fs::exists(none / "benefit_vs_dof_walk_d1000.svg"));
  EXPECT_FALSE(fs::exists(none / "benefit_diff_m_vs_dof_walk_d1000_morphology.svg"));
  EXPECT_EQ(read_file(none / "returns_walk_d1000.svg").find("nan"), std::string::npos);
}

}  // namespace
}  // namespace selfmodel
