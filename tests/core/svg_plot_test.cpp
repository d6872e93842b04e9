#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <unistd.h>
#include <vector>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/svg_plot.hpp"
#include "support/svg_test_util.hpp"

namespace selfmodel {
namespace {

using namespace svg_test;

TEST(SvgPlot, WritesSeriesLegendAndReferenceLines) {
  SvgSeries a{"seed 1", {0, 1, 2}, {0, 1, 4}, "", false};
  SvgSeries b{"", {0, 1, NAN, 3}, {1, 1, 1, 2}, "red", true};
  SvgPlotOptions o;
  o.title = "A < B";
  o.hlines = {{3.0, "published"}};
  const std::string svg = svg_line_plot({a, b}, o);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("A &lt; B"), std::string::npos);
  EXPECT_NE(svg.find("seed 1"), std::string::npos);
  EXPECT_NE(svg.find("published"), std::string::npos);
  // The NaN point splits series b into two polylines: 1 (a) + 2 (b) in total.
  EXPECT_EQ(count(svg, "<polyline"), 3u);
  EXPECT_THROW(svg_line_plot({SvgSeries{"bad", {0, 1}, {0}, "", false}}, o), std::invalid_argument);
}

TEST(SvgPlot, EmptyAndConstantDataDoNotProduceNaN) {
  SvgPlotOptions o;
  o.equal_aspect = true;
  const std::string svg = svg_line_plot({SvgSeries{"c", {1, 1}, {2, 2}, "", false}}, o);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg_line_plot({}, o).find("nan"), std::string::npos);
}

// Points at both ends of x with error bars and labels (one long, at the right edge).
SvgPlotOptions edge_options() {
  SvgPlotOptions o;
  o.x_padding = o.y_padding = 0.06;
  o.point_labels = {{3, 1.0, "hopper"}, {17, -0.5, "humanoid_with_a_long_name"}, {12, 0.2, "quadruped12"}};
  return o;
}
SvgSeries edge_points() {
  SvgSeries s{"arm", {3, 12, 17}, {1.0, 0.2, -0.5}, "", true};
  s.line = false;
  s.y_lo = {0.2, -0.4, -1.5};
  s.y_hi = {1.8, 0.9, 0.5};
  return s;
}

TEST(SvgPlot, PaddedAxesContainEveryErrorBarAndLabel) {
  const std::string svg = svg_line_plot({edge_points()}, edge_options());
  const Box frame = plot_frame(svg);
  const std::vector<ErrorBar> bars = error_bars(svg);
  ASSERT_EQ(bars.size(), 3u);
  for (const ErrorBar& b : bars) {
    EXPECT_GT(b.x - b.cap, frame.x0) << b.x;  // the caps too, strictly inside
    EXPECT_LT(b.x + b.cap, frame.x1) << b.x;
    EXPECT_GT(std::min(b.y0, b.y1), frame.y0);
    EXPECT_LT(std::max(b.y0, b.y1), frame.y1);
  }
  const std::vector<Label> labels = point_labels(svg);
  ASSERT_EQ(labels.size(), 3u);
  for (const Label& l : labels) {
    EXPECT_GE(l.box.x0, frame.x0) << l.text;
    EXPECT_LE(l.box.x1, frame.x1) << l.text;
    EXPECT_GE(l.box.y0, frame.y0) << l.text;
    EXPECT_LE(l.box.y1, frame.y1) << l.text;
  }
  // The long label at the right edge went to the left of its point.
  EXPECT_EQ(labels[1].text, "humanoid_with_a_long_name");
  EXPECT_EQ(labels[1].anchor, "end");
  EXPECT_EQ(labels[0].anchor, "start");
}

TEST(SvgPlot, LabelsOfPointsAtOneXDoNotOverlap) {
  SvgPlotOptions o;
  o.x_padding = o.y_padding = 0.06;
  // quadruped12 and a laikago-like duplicate at the same point, two more at the same DoF nearby.
  o.point_labels = {{12, 0.5, "quadruped12"}, {12, 0.5, "laikago"}, {12, 0.52, "twin_a"}, {12, 0.49, "twin_b"},
                    {6, 0.5, "walker2d"}, {6, 0.5, "half_cheetah"}, {3, 0.0, "hopper"}};
  SvgSeries s{"", {3, 6, 12}, {0.0, 0.5, 0.5}, "", true};
  const std::string svg = svg_line_plot({s}, o);
  const std::vector<Label> labels = point_labels(svg);
  ASSERT_EQ(labels.size(), o.point_labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(labels[i].text, o.point_labels[i].text);
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i].box.overlaps(labels[j].box)) << labels[i].text << " / " << labels[j].text;
  }
  EXPECT_GE(count(svg, "class=\"leader\""), 1u);  // the labels moved away are tied to their point
}

TEST(SvgPlot, BandPolygonContainsItsLine) {
  SvgPlotOptions o;
  std::vector<double> x, lo, hi;
  for (int k = 0; k <= 10; ++k) {
    const double xv = 3 + 1.4 * k, line = 0.1 + 0.02 * xv, half = 0.05 + 0.01 * std::abs(xv - 10);
    x.push_back(xv);
    lo.push_back(line - half);
    hi.push_back(line + half);
  }
  o.bands = {{"band", x, lo, hi, "#d62728", 0.2}};
  SvgSeries fit{"fit", {3, 17}, {0.1 + 0.06, 0.1 + 0.34}, "#d62728", false};
  const std::string svg = svg_line_plot({fit}, o);
  const std::vector<std::vector<Point>> polys = polygons(svg);
  ASSERT_EQ(polys.size(), 1u);
  const std::vector<std::vector<Point>> lines = polylines(svg);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].size(), 2u);
  for (int k = 1; k < 50; ++k) {  // points along the line, its ends excluded (they lie on the edge)
    const double t = k / 50.0;
    const Point p{lines[0][0].x + t * (lines[0][1].x - lines[0][0].x), lines[0][0].y + t * (lines[0][1].y - lines[0][0].y)};
    EXPECT_TRUE(inside(polys[0], p)) << t;
  }
  EXPECT_NE(svg.find("fill-opacity=\"0.2\""), std::string::npos);
  // A NaN in the band splits it into two polygons; the legend has the band's entry.
  o.bands[0].lo[5] = NAN;
  const std::string split = svg_line_plot({fit}, o);
  EXPECT_EQ(polygons(split).size(), 2u);
  EXPECT_NE(split.find(">band</text>"), std::string::npos);
}

TEST(SvgPlot, CategoricalAxisWithGroupedPoints) {
  SvgPlotOptions o;
  o.x_categories = {"hopper\n3 DoF", "ant\n8 DoF", "humanoid\n17 DoF"};
  o.legend_above = true;
  SvgSeries a{"self_model", {-0.1, 0.9, 1.9}, {0.5, 0.1, 0.0}, "#1f77b4", true};
  SvgSeries b{"model_free", {0.1, 1.1, 2.1}, {-0.2, 0.0, -0.1}, "#ff7f0e", true};
  for (SvgSeries* s : {&a, &b}) {
    s->line = false;
    s->y_lo = {s->y[0] - 0.1, NAN, s->y[2] - 0.1};  // a NaN CI: that bar is left out
    s->y_hi = {s->y[0] + 0.1, NAN, s->y[2] + 0.1};
  }
  const std::string svg = svg_line_plot({a, b}, o);
  EXPECT_EQ(count(svg, "class=\"category\""), 3u);
  EXPECT_NE(svg.find(">hopper</tspan>"), std::string::npos);
  EXPECT_NE(svg.find(">17 DoF</tspan>"), std::string::npos);
  EXPECT_LT(svg.find(">hopper<"), svg.find(">ant<"));
  EXPECT_EQ(count(svg, "<polyline"), 0u);  // points only
  EXPECT_EQ(count(svg, "<circle"), 6u + 2u);  // 6 points and the 2 legend glyphs
  EXPECT_EQ(error_bars(svg).size(), 4u);
  // The legend sits above the plot.
  const Box frame = plot_frame(svg);
  const std::smatch m = first_match(svg, std::regex("<text x=\"[0-9.]+\" y=\"([0-9.]+)\">self_model</text>"));
  ASSERT_FALSE(m.empty());
  EXPECT_LT(std::stod(m[1]), frame.y0);
  // Points of the two series at one category sit side by side, inside it.
  std::vector<double> cx;
  const std::regex circle("<circle cx=\"([0-9.]+)\" cy=\"[0-9.]+\" r=\"3\"");
  for (std::sregex_iterator it(svg.begin(), svg.end(), circle), end; it != end; ++it)
    cx.push_back(std::stod((*it)[1]));
  ASSERT_GE(cx.size(), 6u);
  EXPECT_LT(cx[0], cx[3]);  // self_model before model_free at hopper
  EXPECT_LT(cx[3], cx[1]);  // and both before ant
}

TEST(SvgPlot, CategoryNamesTooWideForTheirSlotAreTurned) {
  SvgPlotOptions o;
  for (int k = 0; k < 10; ++k) o.x_categories.push_back("half_cheetah_" + std::to_string(k) + "\n6 DoF");
  SvgSeries s{"", {0, 9}, {0, 1}, "", true};
  s.line = false;
  const std::string svg = svg_line_plot({s}, o);
  EXPECT_EQ(count(svg, "rotate(-35)\" text-anchor=\"end\">half_cheetah_"), 10u);
  EXPECT_NE(svg.find(">half_cheetah_9 6 DoF</text>"), std::string::npos);  // one line when turned
  // The plot leaves room below for them (sin 35° of the widest name) above the axis title.
  const Box frame = plot_frame(svg);
  EXPECT_LE(frame.y1 + 14 + 0.574 * svg_text_width("half_cheetah_9 6 DoF", 12), o.height - 24);
  // and to the left for the first one (cos 35° of it left of its slot's middle).
  const double slot = (frame.x1 - frame.x0) / 10;
  EXPECT_GE(frame.x0 + 0.5 * slot - 0.82 * svg_text_width("half_cheetah_0 6 DoF", 12), 0.0);
}

TEST(SvgPlot, SameInputSameBytes) {
  SvgPlotOptions o = edge_options();
  o.bands = {{"", {3, 17}, {0, -1}, {1, 0.5}, "", 0.15}};
  o.subtitle = "bars: 95% CI";
  o.legend_above = true;
  const std::string a = svg_line_plot({edge_points()}, o);
  EXPECT_EQ(a, svg_line_plot({edge_points()}, o));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("svg_plot_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_svg_line_plot(dir / "a.svg", {edge_points()}, o);
  write_svg_line_plot(dir / "b.svg", {edge_points()}, o);
  EXPECT_EQ(read_file(dir / "a.svg"), read_file(dir / "b.svg"));
  EXPECT_EQ(read_file(dir / "a.svg"), a);
  std::filesystem::remove_all(dir);
}

TEST(SvgPlot, BadInputIsRefusedOrLeftOut) {
  SvgPlotOptions o;
  // Empty series, NaN everywhere: a plot without NaN in it.
  SvgSeries empty{"empty", {}, {}, "", true};
  empty.line = false;
  empty.y_lo = {};
  SvgSeries nans{"undefined", {NAN, 1}, {0, NAN}, "", true};
  nans.y_lo = {NAN, NAN};
  nans.y_hi = {NAN, NAN};
  o.point_labels = {{NAN, 1, "nowhere"}};
  o.bands = {{"", {NAN}, {NAN}, {NAN}, "", 0.2}};
  o.x_categories = {};
  const std::string svg = svg_line_plot({empty, nans}, o);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("nowhere"), std::string::npos);
  EXPECT_EQ(error_bars(svg).size(), 0u);
  EXPECT_EQ(polygons(svg).size(), 0u);
  o.x_categories = {"a"};  // a category axis without data
  EXPECT_EQ(svg_line_plot({}, o).find("nan"), std::string::npos);
  // Error bars or bands of the wrong length throw.
  SvgSeries bad{"bad", {0, 1}, {0, 1}, "", false};
  bad.y_lo = {0};
  bad.y_hi = {1};
  EXPECT_THROW(svg_line_plot({bad}, SvgPlotOptions{}), std::invalid_argument);
  SvgPlotOptions bb;
  bb.bands = {{"b", {0, 1}, {0}, {1, 2}, "", 0.2}};
  EXPECT_THROW(svg_line_plot({}, bb), std::invalid_argument);
}

}  // namespace
}  // namespace selfmodel
