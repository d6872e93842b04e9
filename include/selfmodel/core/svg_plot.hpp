#pragma once
/// @file
/// A small SVG line-plot writer (no plotting library is available): axes with "nice" ticks,
/// labelled series, a legend. Used for trajectories, learning curves and sweep plots.
#include <filesystem>
#include <string>
#include <vector>

namespace selfmodel {

/// One polyline: points (x[k], y[k]); non-finite points break the line.
struct SvgSeries {
  std::string label;   ///< legend text (empty: not in the legend)
  std::vector<double> x, y;
  std::string color;   ///< CSS colour; empty: the next colour of a built-in palette
  bool markers = false;  ///< draw a dot at each point as well
};

/// Figure settings.
struct SvgPlotOptions {
  std::string title, x_label, y_label;
  int width = 640, height = 420;  ///< pixels
  bool equal_aspect = false;      ///< same scale on both axes (e.g. a path seen from above)
  /// Extra horizontal reference lines (value, label), drawn dashed (e.g. a published score).
  std::vector<std::pair<double, std::string>> hlines;
};

/// The plot as an SVG document. Series with x.size() != y.size() throw std::invalid_argument.
std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgPlotOptions& options);
/// Writes svg_line_plot(...) atomically to `path` (IoError on failure).
void write_svg_line_plot(const std::filesystem::path& path, const std::vector<SvgSeries>& series,
                         const SvgPlotOptions& options);

}  // namespace selfmodel
