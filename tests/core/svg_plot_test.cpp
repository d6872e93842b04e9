#include <gtest/gtest.h>

#include <cmath>

#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel {
namespace {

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
  std::size_t n = 0;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++n;
  EXPECT_EQ(n, 3u);
  EXPECT_THROW(svg_line_plot({SvgSeries{"bad", {0, 1}, {0}, "", false}}, o), std::invalid_argument);
}

TEST(SvgPlot, EmptyAndConstantDataDoNotProduceNaN) {
  SvgPlotOptions o;
  o.equal_aspect = true;
  const std::string svg = svg_line_plot({SvgSeries{"c", {1, 1}, {2, 2}, "", false}}, o);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg_line_plot({}, o).find("nan"), std::string::npos);
}

}  // namespace
}  // namespace selfmodel
