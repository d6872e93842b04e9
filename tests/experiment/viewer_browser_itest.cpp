// The viewer page in a real browser: Debian's headless Chromium with software WebGL (installed
// by scripts/install-deps.sh; this test installs nothing) loads a page of an ant trajectory that
// moves 1 m along +x; the page reports no script error and draws every link, and two
// screenshots of the side view at steps 0 and 40 show the robot's pixels moved right by what
// the page's own projection of the torso says.
#include <gtest/gtest.h>
#include <png.h>

#include <nlohmann/json.hpp>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "selfmodel/core/io.hpp"
#include "selfmodel/experiment/view_run.hpp"
#include "support/app_runner.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

std::string chromium_command(const std::string& what, const fs::path& page, const std::string& fragment) {
  return "timeout 180 chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
         "--window-size=800,600 --virtual-time-budget=3000 " + what + " 'file://" + page.string() + "#" + fragment +
         "' 2>/dev/null";
}

nlohmann::json page_state(const fs::path& page, const std::string& fragment, const fs::path& dir) {
  const fs::path dom = dir / "dom.html";
  const int rc = std::system((chromium_command("--dump-dom", page, fragment) + " > '" + dom.string() + "'").c_str());
  EXPECT_EQ(rc, 0) << "chromium --dump-dom failed (is Debian's chromium installed? scripts/install-deps.sh)";
  const std::string html = read_file(dom);
  const std::string open = "<pre id=\"state\">";
  const std::size_t a = html.find(open);
  if (a == std::string::npos) return nlohmann::json();
  const std::size_t b = html.find("</pre>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

struct Shot {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Shot screenshot(const fs::path& page, const std::string& fragment, const fs::path& png) {
  fs::remove(png);
  const int rc = std::system(chromium_command("--screenshot='" + png.string() + "'", page, fragment).c_str());
  EXPECT_EQ(rc, 0);
  Shot s;
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, png.c_str())) return s;
  img.format = PNG_FORMAT_RGBA;
  s.width = static_cast<int>(img.width);
  s.height = static_cast<int>(img.height);
  s.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, s.rgba.data(), 0, nullptr)) s.rgba.clear();
  return s;
}

// Centroid (x, y) and count of the real robot's orange pixels (group 0's colour, lit).
std::array<double, 3> robot_pixels(const Shot& s) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const unsigned char* p = &s.rgba[static_cast<std::size_t>(4 * (y * s.width + x))];
      if (p[0] > 90 && p[0] > p[1] + 40 && p[1] > p[2] + 10) sx += x, sy += y, ++n;
    }
  return {n ? sx / n : 0, n ? sy / n : 0, n};
}

}  // namespace

TEST(ViewerBrowser, ChromiumDrawsTheRobotAndScreenshotsFollowTheTrajectory) {
  const fs::path d = test_support::scratch_dir("viewer_browser");
  auto robot = load_robot("ant");
  // An ant sliding 1 m along +x in 40 steps, joints fixed, as a selfmodel-replay CSV.
  std::ostringstream csv;
  csv << "step,x,y,z,roll,pitch,yaw";
  for (const auto& m : robot->motor_names()) csv << ",q_" << m;
  csv << '\n';
  for (int t = 0; t <= 40; ++t) {
    csv << t << ',' << t / 40.0 << ",0,0.6,0,0,0";
    for (int m = 0; m < robot->num_motors(); ++m) csv << ',' << (m % 2 ? 0.6 : 0.0);
    csv << '\n';
  }
  write_atomic(d / "slide.csv", csv.str());
  ViewRequest r;
  r.robot = "ant";
  r.trajectories = {(d / "slide.csv").string()};
  write_view_file(r, {d / "view.html", false, {}});

  int links = 0, meshes = 0;
  for (const auto& l : link_shapes(*robot)) {
    links += !l.empty();
    for (const LinkShape& s : l) meshes += s.kind == LinkShape::Kind::kCapsule ? 3 : 1;
  }
  const nlohmann::json s0 = page_state(d / "view.html", "t=0&view=side&size=800x400", d);
  const nlohmann::json s1 = page_state(d / "view.html", "t=40&view=side&size=800x400", d);
  ASSERT_TRUE(s0.is_object()) << "the page reported no state";
  ASSERT_TRUE(s1.is_object());
  for (const auto* s : {&s0, &s1}) {
    EXPECT_TRUE((*s)["ready"].get<bool>());
    EXPECT_TRUE((*s)["errors"].empty()) << (*s)["errors"].dump();
    EXPECT_EQ((*s)["links_drawn"].get<int>(), links);
    EXPECT_EQ((*s)["meshes"].get<int>(), meshes);
    EXPECT_EQ((*s)["frames"].get<int>(), 41);
  }
  EXPECT_EQ(s0["frame"].get<int>(), 0);
  EXPECT_EQ(s1["frame"].get<int>(), 40);
  const double bx0 = s0["base_screen"][0][0], by0 = s0["base_screen"][0][1];
  const double bx1 = s1["base_screen"][0][0], by1 = s1["base_screen"][0][1];
  // Side view: +x is to the right; the torso neither rose nor fell.
  EXPECT_GT(bx1 - bx0, 50.0);
  EXPECT_LT(std::abs(by1 - by0), 0.1 * (bx1 - bx0));

  const Shot a = screenshot(d / "view.html", "t=0&view=side&size=800x400", d / "a.png");
  const Shot b = screenshot(d / "view.html", "t=40&view=side&size=800x400", d / "b.png");
  ASSERT_EQ(a.width, 800);
  ASSERT_EQ(b.width, 800);
  ASSERT_FALSE(a.rgba.empty());
  EXPECT_NE(a.rgba, b.rgba);
  const auto pa = robot_pixels(a), pb = robot_pixels(b);
  ASSERT_GT(pa[2], 300) << "too few robot pixels in the first screenshot";
  ASSERT_GT(pb[2], 300) << "too few robot pixels in the second screenshot";
  // The drawn robot moved right by about the torso's projected displacement.
  const double shift = pb[0] - pa[0];
  EXPECT_NEAR(shift, bx1 - bx0, 0.25 * (bx1 - bx0)) << "robot pixels " << pa[0] << " -> " << pb[0];
  EXPECT_LT(std::abs(pb[1] - pa[1]), 0.15 * (bx1 - bx0));
  fs::remove_all(d);
}
