// The filmstrip (experiment/view_page.hpp): one row per track of the chosen episode, each panel
// centred on that track's own torso, headers with the displacement; same scene same bytes;
// bad options are a ConfigError naming the flag and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/experiment/view_page.hpp"
#include "support/app_runner.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

// A track of the ant standing still in its zero pose while its torso slides along x by `dx`
// per frame (frames 0..20): every panel looks the same relative to the torso.
ViewTrack sliding_track(const RobotModel& robot, const std::string& label, int episode, bool imagined, double dx) {
  ViewTrack t;
  t.label = label;
  t.episode = episode;
  t.imagined = imagined;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_motors());
  for (int f = 0; f <= 20; ++f) {
    const double x = dx * f;
    t.torso.push_back({x, 0.0, 0.75, 0.0, 0.0, 0.0});
    t.frames.emplace_back();
    forward_kinematics(robot, {{x, 0.0, 0.75}, {0.0, 0.0, 0.0, 1.0}}, q, t.frames.back());
    t.returns.push_back(0.0);
  }
  return t;
}

ViewScene sliding_scene() {
  auto robot = load_robot("ant");
  ViewScene s = make_view_scene(*robot, "ant / walk", 0.0165);
  s.tracks.push_back(sliding_track(*robot, "walk", 0, false, 0.05));
  s.tracks.push_back(sliding_track(*robot, "walk (imagined)", 0, true, -0.04));
  s.tracks.push_back(sliding_track(*robot, "walk", 1, false, 0.02));  // episode 1
  return s;
}

using Polygon = std::vector<std::pair<double, double>>;

std::vector<Polygon> polygons(const std::string& svg) {
  std::vector<Polygon> out;
  const std::regex re("<polygon points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    std::istringstream in((*it)[1].str());
    Polygon p;
    double x = 0, y = 0;
    char comma = 0;
    while (in >> x >> comma >> y) p.emplace_back(x, y);
    out.push_back(std::move(p));
  }
  return out;
}

// Every point of b is the point of a moved by one common (dx, dy); returns it.
std::pair<double, double> common_shift(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  EXPECT_EQ(a.size(), b.size());
  const double dx = b.at(0).at(0).first - a.at(0).at(0).first, dy = b.at(0).at(0).second - a.at(0).at(0).second;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    EXPECT_EQ(a[i].size(), b[i].size());
    for (std::size_t k = 0; k < a[i].size() && k < b[i].size(); ++k) {
      EXPECT_NEAR(b[i][k].first - a[i][k].first, dx, 0.002) << "polygon " << i;  // 3 decimals
      EXPECT_NEAR(b[i][k].second - a[i][k].second, dy, 0.002) << "polygon " << i;
    }
  }
  return {dx, dy};
}

}  // namespace

TEST(Filmstrip, OneRowPerTrackEachPanelCentredOnItsOwnTorso) {
  const ViewScene scene = sliding_scene();
  FilmstripOptions o;
  o.every = 5;     // frames 0, 5, 10, 15, 20
  o.decimals = 3;  // exact enough to compare panels
  const std::string svg = filmstrip_svg(scene, o);
  EXPECT_NE(svg.find("walk: torso x 0.00 to 1.00 m (+1.00 m in 20 steps), torso z 0.75 to 0.75 m"), std::string::npos) << svg.substr(0, 600);
  EXPECT_NE(svg.find("walk (imagined): torso x 0.00 to -0.80 m (-0.80 m in 20 steps)"), std::string::npos);
  EXPECT_EQ(svg.find("+0.40 m in 20 steps"), std::string::npos) << "episode 1 is not drawn";
  for (const char* x : {"x = 0.25 m", "x = 1.00 m", "x = -0.40 m", "x = -0.80 m"})
    EXPECT_NE(svg.find(x), std::string::npos) << x;
  for (const char* s : {"step 0<", "step 5<", "step 20<"}) EXPECT_NE(svg.find(s), std::string::npos) << s;
  std::size_t shapes = 0;
  for (const auto& l : scene.shapes) shapes += l.size();
  const std::vector<Polygon> all = polygons(svg);
  ASSERT_EQ(all.size(), 2 * 5 * shapes);
  auto panel = [&](std::size_t row, std::size_t i) {
    const auto b = all.begin() + static_cast<std::ptrdiff_t>((row * 5 + i) * shapes);
    return std::vector<Polygon>(b, b + static_cast<std::ptrdiff_t>(shapes));
  };
  // Along a row the robot only slides with its torso: each panel is the first moved right by
  // whole panel widths; the imagined row is the real one moved down, not sideways.
  const double pw = common_shift(panel(0, 0), panel(0, 1)).first;
  EXPECT_GT(pw, 50.0);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_NEAR(common_shift(panel(0, 0), panel(0, i)).first, pw * static_cast<double>(i), 0.01);
    EXPECT_NEAR(common_shift(panel(1, 0), panel(1, i)).first, pw * static_cast<double>(i), 0.01);
  }
  const auto rows = common_shift(panel(0, 2), panel(1, 2));
  EXPECT_NEAR(rows.first, 0.0, 0.002);
  EXPECT_GT(rows.second, 100.0);
  // Imagined outlines are dashed, real ones are not.
  std::size_t dashed = 0;
  for (std::size_t p = svg.find("stroke-dasharray"); p != std::string::npos; p = svg.find("stroke-dasharray", p + 1)) ++dashed;
  EXPECT_EQ(dashed, 5 * shapes);
  // Episode 1 alone: one row.
  o.episode = 1;
  EXPECT_EQ(polygons(filmstrip_svg(scene, o)).size(), 5 * shapes);
}

TEST(Filmstrip, SameSceneSameBytesDecimalsSetThePrecision) {
  const ViewScene scene = sliding_scene();
  FilmstripOptions o;
  EXPECT_EQ(filmstrip_svg(scene, o), filmstrip_svg(sliding_scene(), o));
  o.decimals = 0;
  const std::string coarse = filmstrip_svg(scene, o);
  o.decimals = 3;
  const std::string fine = filmstrip_svg(scene, o);
  EXPECT_LT(coarse.size(), filmstrip_svg(scene, {}).size());
  EXPECT_LT(filmstrip_svg(scene, {}).size(), fine.size());
  const std::regex point0("<polygon points=\"-?[0-9]+,-?[0-9]+ "), point3("<polygon points=\"-?[0-9]+\\.[0-9]{3},");
  EXPECT_TRUE(std::regex_search(coarse, point0));
  EXPECT_TRUE(std::regex_search(fine, point3));
}

TEST(Filmstrip, BadOptionsNameTheFlagAndWriteNothing) {
  const ViewScene scene = sliding_scene();
  const fs::path d = test_support::scratch_dir("filmstrip_bad");
  auto expect_refused = [&](const FilmstripOptions& o, const std::string& needle, const std::string& needle2) {
    try {
      write_filmstrip_svg(d / "f.svg", scene, o);
      ADD_FAILURE() << "expected ConfigError mentioning " << needle;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle2), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(d / "f.svg"));
  };
  FilmstripOptions o;
  o.every = 0;
  expect_refused(o, "--filmstrip-every", "found 0");
  o = {};
  o.decimals = 4;
  expect_refused(o, "--filmstrip-decimals", "found 4");
  o = {};
  o.episode = -1;
  expect_refused(o, "--filmstrip-episode", "found -1");
  o = {};
  o.episode = 2;
  expect_refused(o, "episode 2", "found episodes 0, 1");
  ViewScene empty = scene;
  empty.tracks.clear();
  try {
    (void)filmstrip_svg(empty, {});
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("found no track"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}
