#pragma once
/// @file
/// A small SVG plot writer (no plotting library is available): axes with "nice" ticks or
/// categories, labelled series with optional error bars, shaded bands, text labels beside
/// points, a legend. Used for trajectories, learning curves and the sweep's figures. The output
/// is a pure function of the input (same input, same bytes).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace selfmodel {

/// One series: points (x[k], y[k]), joined by a polyline unless `line` is false; non-finite
/// points break the line and are not drawn.
struct SvgSeries {
  std::string label;   ///< legend text (empty: not in the legend)
  std::vector<double> x, y;
  std::string color;   ///< CSS colour; empty: the next colour of a built-in palette
  bool markers = false;  ///< draw a dot at each point as well
  /// Error bars (with caps) from y_lo[k] to y_hi[k]: empty, or the size of x; a bar with a
  /// non-finite end, or at a non-finite x, is not drawn.
  std::vector<double> y_lo = {}, y_hi = {};
  bool line = true;  ///< join the points (false: points and error bars only)
};

/// A shaded band between lo(x) and hi(x) (e.g. the confidence band of a fitted line), drawn
/// under every series: one polygon per run of points whose x, lo and hi are all finite.
struct SvgBand {
  std::string label;              ///< legend text (empty: not in the legend)
  std::vector<double> x, lo, hi;  ///< equal sizes, x in increasing order
  std::string color;              ///< CSS fill colour; empty: "#1f77b4"
  double opacity = 0.2;           ///< fill opacity in [0, 1]
};

/// Text beside the data point (x, y), e.g. the robot of a point. Placed right of the point, or
/// left of it, inside the plot, at the nearest height (in half-label steps, labels in the order
/// given) where it overlaps no marker, no reference line's text and no other label; a label
/// moved away from its point gets a thin leader line. Labels at non-finite points are not drawn.
struct SvgPointLabel {
  double x = 0, y = 0;  ///< the point, in data units
  std::string text;
};

/// Figure settings.
struct SvgPlotOptions {
  std::string title, x_label, y_label;
  std::string subtitle;  ///< a smaller grey line under the title (empty: none)
  int width = 640, height = 420;  ///< pixels
  bool equal_aspect = false;      ///< same scale on both axes (e.g. a path seen from above)
  /// Extra horizontal reference lines (value, label), drawn dashed (e.g. a published score).
  std::vector<std::pair<double, std::string>> hlines;
  std::vector<SvgBand> bands;               ///< shaded bands (under the series)
  std::vector<SvgPointLabel> point_labels;  ///< text beside points (above the series)
  /// A categorical x axis: category k sits at x = k, its tick is labelled with the name (a '\n'
  /// splits it over two lines), and x spans [−0.5, n − 0.5]. Empty: a numeric x axis.
  std::vector<std::string> x_categories;
  /// Fraction of the data range added at both ends of the numeric x axis and of the y axis, so
  /// that markers, error bars and labels at the edge are not cut (0: the data range).
  double x_padding = 0, y_padding = 0;
  /// true: the legend in rows between the title and the plot; false: inside it, top left.
  bool legend_above = false;
};

/// `s` with <, >, & and " replaced by XML entities (for SVG and HTML text and attributes).
std::string xml_escape(const std::string& s);

/// The plot as an SVG document. Throws std::invalid_argument for a series with x.size() !=
/// y.size() or error bars of another size than x, or a band whose x, lo and hi differ in size.
std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgPlotOptions& options);
/// Writes svg_line_plot(...) atomically to `path` (IoError on failure; std::invalid_argument as
/// svg_line_plot).
void write_svg_line_plot(const std::filesystem::path& path, const std::vector<SvgSeries>& series,
                         const SvgPlotOptions& options);

/// The width in pixels that the writer assumes for `text` at `font_size` px (a fixed
/// per-character estimate for sans-serif, so layout is deterministic): used to keep labels and
/// legends apart and inside the figure.
double svg_text_width(const std::string& text, double font_size);

}  // namespace selfmodel
