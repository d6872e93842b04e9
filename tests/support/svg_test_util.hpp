#pragma once
// Readers of the SVG that core/svg_plot.hpp writes, for tests of its layout: the plot frame,
// error bars, point labels (with the boxes the writer reserves for them), band polygons and
// polylines, and a point-in-polygon test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel::svg_test {

/// An axis-aligned box in pixels.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
struct Point {
  double x = 0, y = 0;
};
/// One error bar: x, its two ends and the half-width of its caps.
struct ErrorBar {
  double x = 0, y0 = 0, y1 = 0, cap = 0;
};
/// One point label: its text, anchor and the box it occupies (height 13 px about its middle).
struct Label {
  std::string text, anchor;
  Box box;
};

/// Occurrences of `needle` in `s`.
inline std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1)) ++n;
  return n;
}

/// The first match of `re` in `s` (empty if none).
inline std::smatch first_match(const std::string& s, const std::regex& re) {
  std::smatch m;
  std::regex_search(s, m, re);
  return m;
}

/// The plot area: the black-framed rect.
inline Box plot_frame(const std::string& svg) {
  const std::smatch m = first_match(
      svg, std::regex("<rect x=\"([-0-9.e]+)\" y=\"([-0-9.e]+)\" width=\"([-0-9.e]+)\" height=\"([-0-9.e]+)\" "
                      "fill=\"none\" stroke=\"black\"/>"));
  EXPECT_FALSE(m.empty()) << "no plot frame";
  if (m.empty()) return {};
  const double x = std::stod(m[1]), y = std::stod(m[2]);
  return {x, y, x + std::stod(m[3]), y + std::stod(m[4])};
}

/// Every error bar (class "error-bar": d = "Mx,loVhiMx-c,loHx+c...").
inline std::vector<ErrorBar> error_bars(const std::string& svg) {
  std::vector<ErrorBar> out;
  const std::regex re("class=\"error-bar\"[^>]*d=\"M([-0-9.e]+),([-0-9.e]+)V([-0-9.e]+)M([-0-9.e]+),");
  for (std::sregex_iterator it(svg.begin(), svg.end(), re), end; it != end; ++it) {
    const double x = std::stod((*it)[1]);
    out.push_back({x, std::stod((*it)[2]), std::stod((*it)[3]), x - std::stod((*it)[4])});
  }
  return out;
}

/// Every point label, in document order.
inline std::vector<Label> point_labels(const std::string& svg) {
  std::vector<Label> out;
  const std::regex re(
      "<text class=\"point-label\" x=\"([-0-9.e]+)\" y=\"([-0-9.e]+)\" text-anchor=\"(start|end)\" font-size=\"11\">([^<]*)</text>");
  for (std::sregex_iterator it(svg.begin(), svg.end(), re), end; it != end; ++it) {
    Label l;
    l.text = (*it)[4];
    l.anchor = (*it)[3];
    const double x = std::stod((*it)[1]), cy = std::stod((*it)[2]) - 4, w = svg_text_width(l.text, 11);
    l.box = {l.anchor == "start" ? x : x - w, cy - 6.5, l.anchor == "start" ? x + w : x, cy + 6.5};
    out.push_back(l);
  }
  return out;
}

inline std::vector<Point> parse_points(const std::string& pts) {
  std::vector<Point> out;
  std::istringstream in(pts);
  std::string pair;
  while (in >> pair) {
    const std::size_t c = pair.find(',');
    out.push_back({std::stod(pair.substr(0, c)), std::stod(pair.substr(c + 1))});
  }
  return out;
}

/// The points of every band polygon.
inline std::vector<std::vector<Point>> polygons(const std::string& svg) {
  std::vector<std::vector<Point>> out;
  const std::regex re("<polygon class=\"band\"[^>]* points=\"([^\"]*)\"");
  for (std::sregex_iterator it(svg.begin(), svg.end(), re), end; it != end; ++it) out.push_back(parse_points((*it)[1]));
  return out;
}

/// The points of every polyline.
inline std::vector<std::vector<Point>> polylines(const std::string& svg) {
  std::vector<std::vector<Point>> out;
  const std::regex re("<polyline [^>]*points=\"([^\"]*)\"");
  for (std::sregex_iterator it(svg.begin(), svg.end(), re), end; it != end; ++it) out.push_back(parse_points((*it)[1]));
  return out;
}

/// Whether p lies inside the polygon (even-odd rule).
inline bool inside(const std::vector<Point>& poly, const Point& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

}  // namespace selfmodel::svg_test
