#include "selfmodel/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "selfmodel/core/io.hpp"

namespace selfmodel {
namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

constexpr double kLabelFont = 11;   // px, point labels
constexpr double kLabelHeight = 13;  // px, the box a point label occupies
constexpr double kLabelGap = 8;      // px between a point and its label (clear of marker and cap)
constexpr double kCap = 4;           // px, half-width of an error bar's cap

// Tick step 1, 2 or 5 × 10^k giving about `target` ticks over [lo, hi].
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << (std::abs(v) < 1e-12 ? 0.0 : v);
  return o.str();
}

// The lines of a category name ('\n' separates them).
std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == '\n') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
  }
};

void check_sizes(const std::vector<SvgSeries>& series, const std::vector<SvgBand>& bands) {
  for (const SvgSeries& s : series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("svg_line_plot: series '" + s.label + "' has x and y of different lengths");
    if ((!s.y_lo.empty() || !s.y_hi.empty()) && (s.y_lo.size() != s.x.size() || s.y_hi.size() != s.x.size()))
      throw std::invalid_argument("svg_line_plot: series '" + s.label + "' has error bars of another length than x");
  }
  for (const SvgBand& b : bands)
    if (b.lo.size() != b.x.size() || b.hi.size() != b.x.size())
      throw std::invalid_argument("svg_line_plot: band '" + b.label + "' has x, lo and hi of different lengths");
}

// A legend entry: what its glyph shows.
struct LegendEntry {
  std::string label, color;
  enum Kind { kLine, kPoint, kBand } kind = kLine;
  bool bars = false;  // a point with error bars
  double opacity = 1;
};

void legend_glyph(std::ostream& o, const LegendEntry& e, double x, double y) {  // glyph from x to x + 20
  if (e.kind == LegendEntry::kBand) {
    o << "<rect x=\"" << x << "\" y=\"" << y - 9 << "\" width=\"20\" height=\"10\" fill=\"" << e.color
      << "\" fill-opacity=\"" << e.opacity << "\"/>";
  } else if (e.kind == LegendEntry::kPoint) {
    if (e.bars)
      o << "<line x1=\"" << x + 10 << "\" y1=\"" << y - 10 << "\" x2=\"" << x + 10 << "\" y2=\"" << y + 2
        << "\" stroke=\"" << e.color << "\" stroke-width=\"1.2\"/>";
    o << "<circle cx=\"" << x + 10 << "\" cy=\"" << y - 4 << "\" r=\"3\" fill=\"" << e.color << "\"/>";
  } else {
    o << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 20 << "\" y2=\"" << y - 4
      << "\" stroke=\"" << e.color << "\" stroke-width=\"2\"/>";
  }
}

// A placed point label: its box [x0, x1] × [cy − h/2, cy + h/2] in pixels.
struct PlacedLabel {
  double x0, x1, cy;
};

bool overlaps(const PlacedLabel& a, const PlacedLabel& b) {
  return a.x0 < b.x1 + 1 && b.x0 < a.x1 + 1 && std::abs(a.cy - b.cy) < kLabelHeight;
}

// The plot's frame: the data ranges shown, the margins and plot area (px), and the maps from
// data to pixels.
struct Frame {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double ml = 70, mr = 20, mt = 36, mb = 50;  // margins
  double pw = 0, ph = 0;                      // plot area
  bool categorical = false;
  bool rotate = false;                                 // category names turned by 35°
  std::vector<std::pair<double, double>> legend_pos;  // top legend: (x, baseline y) per entry
  double X(double x) const { return ml + (x - x0) / (x1 - x0) * pw; }
  double Y(double y) const { return mt + ph - (y - y0) / (y1 - y0) * ph; }
};

// The data ranges of the series, bands, point labels and reference lines, widened when empty
// and padded as the options say.
void data_ranges(const std::vector<SvgSeries>& series, const SvgPlotOptions& opt, Frame& f) {
  Range xr, yr;
  for (const SvgSeries& s : series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k])) continue;
      if (std::isfinite(s.y[k])) { xr.add(s.x[k]); yr.add(s.y[k]); }
      if (!s.y_lo.empty() && std::isfinite(s.y_lo[k]) && std::isfinite(s.y_hi[k])) {
        xr.add(s.x[k]); yr.add(s.y_lo[k]); yr.add(s.y_hi[k]);
      }
    }
  for (const SvgBand& b : opt.bands)
    for (std::size_t k = 0; k < b.x.size(); ++k)
      if (std::isfinite(b.x[k]) && std::isfinite(b.lo[k]) && std::isfinite(b.hi[k])) {
        xr.add(b.x[k]); yr.add(b.lo[k]); yr.add(b.hi[k]);
      }
  for (const SvgPointLabel& l : opt.point_labels)
    if (std::isfinite(l.x) && std::isfinite(l.y)) { xr.add(l.x); yr.add(l.y); }
  for (const auto& h : opt.hlines) yr.add(h.first);
  double x0 = xr.lo, x1 = xr.hi, y0 = yr.lo, y1 = yr.hi;
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; }
  if (!std::isfinite(y0)) { y0 = 0; y1 = 1; }
  f.categorical = !opt.x_categories.empty();
  if (f.categorical) {
    x0 = -0.5;
    x1 = static_cast<double>(opt.x_categories.size()) - 0.5;
  }
  auto widen = [](double& lo, double& hi) {
    if (hi - lo < 1e-12) { const double d = std::max(1e-6, std::abs(lo) * 0.1 + 0.5); lo -= d; hi += d; }
  };
  widen(x0, x1);
  widen(y0, y1);
  if (!f.categorical && opt.x_padding > 0) {
    const double d = (x1 - x0) * opt.x_padding;
    x0 -= d; x1 += d;
  }
  if (opt.y_padding > 0) {
    const double d = (y1 - y0) * opt.y_padding;
    y0 -= d; y1 += d;
  }
  f.x0 = x0; f.x1 = x1; f.y0 = y0; f.y1 = y1;
}

// Legend entries: the series, then the bands; `colors` gets each series' colour.
std::vector<LegendEntry> legend_entries(const std::vector<SvgSeries>& series, const SvgPlotOptions& opt,
                                        std::vector<std::string>& colors) {
  std::size_t pal = 0;
  std::vector<LegendEntry> legend;
  for (const SvgSeries& s : series) {
    colors.push_back(s.color.empty() ? kPalette[pal++ % 10] : s.color);
    if (s.label.empty()) continue;
    LegendEntry e{s.label, colors.back()};
    if (s.markers && !s.line) e.kind = LegendEntry::kPoint;
    e.bars = !s.y_lo.empty();
    legend.push_back(e);
  }
  for (const SvgBand& b : opt.bands)
    if (!b.label.empty()) {
      LegendEntry e{b.label, b.color.empty() ? "#1f77b4" : b.color};
      e.kind = LegendEntry::kBand;
      e.opacity = b.opacity;
      legend.push_back(e);
    }
  return legend;
}

// Margins (px): the subtitle, a legend above and rotated category names take room; then the
// plot area, and with equal_aspect the tighter axis grown.
void layout(const SvgPlotOptions& opt, const std::vector<LegendEntry>& legend, Frame& f) {
  double ml = 70, mr = 20, mt = 36, mb = 50;
  if (!opt.subtitle.empty()) mt += 14;
  const double pw0 = opt.width - ml - mr;
  if (opt.legend_above && !legend.empty()) {
    double cx = ml, row = 0;
    for (const LegendEntry& e : legend) {
      const double w = 26 + svg_text_width(e.label, 12) + 16;
      if (cx > ml && cx + w > ml + pw0) { cx = ml; row += 1; }
      f.legend_pos.emplace_back(cx, mt + 2 + 16 * row);
      cx += w;
    }
    mt += 16 * (row + 1) + 6;
  }
  double cat_lines = 1;
  if (f.categorical) {
    double widest = 0;                 // a line of a name
    std::vector<double> joined_width;  // each whole name on one line (as turned)
    for (const std::string& c : opt.x_categories) {
      const std::vector<std::string> lines = split_lines(c);
      cat_lines = std::max(cat_lines, static_cast<double>(lines.size()));
      double joined = svg_text_width(" ", 12) * static_cast<double>(lines.size() - 1);
      for (const std::string& l : lines) {
        widest = std::max(widest, svg_text_width(l, 12));
        joined += svg_text_width(l, 12);
      }
      joined_width.push_back(joined);
    }
    const double n = static_cast<double>(opt.x_categories.size());
    f.rotate = widest > pw0 / n - 6;
    if (f.rotate) {  // turned by 35° they reach down sin 35° ≈ 0.57 and left cos 35° ≈ 0.82 of their width
      mb += *std::max_element(joined_width.begin(), joined_width.end()) * 0.6;
      for (int pass = 0; pass < 2; ++pass) {  // a wider left margin narrows the slots: settle it twice
        const double slot = (opt.width - ml - mr) / n;
        for (std::size_t k = 0; k < joined_width.size(); ++k)
          ml = std::max(ml, 0.82 * joined_width[k] + 4 - (static_cast<double>(k) + 0.5) * slot);
      }
    } else {
      mb += 14 * (cat_lines - 1);
    }
  }
  const double pw = opt.width - ml - mr, ph = opt.height - mt - mb;
  if (opt.equal_aspect) {  // grow the tighter axis so one unit is the same length on both
    const double s = std::max((f.x1 - f.x0) / pw, (f.y1 - f.y0) / ph);
    const double cx = 0.5 * (f.x0 + f.x1), cy = 0.5 * (f.y0 + f.y1);
    f.x0 = cx - 0.5 * s * pw; f.x1 = cx + 0.5 * s * pw;
    f.y0 = cy - 0.5 * s * ph; f.y1 = cy + 0.5 * s * ph;
  }
  f.ml = ml; f.mr = mr; f.mt = mt; f.mb = mb; f.pw = pw; f.ph = ph;
}

// Title, subtitle, grid and ticks (or category names), the plot's box, axis labels and the
// reference lines.
void draw_axes(std::ostream& o, const SvgPlotOptions& opt, const Frame& f) {
  const double ml = f.ml, mt = f.mt, pw = f.pw, ph = f.ph;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  if (!opt.title.empty())
    o << "<text x=\"" << opt.width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(opt.title) << "</text>\n";
  if (!opt.subtitle.empty())
    o << "<text x=\"" << opt.width / 2 << "\" y=\"38\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">"
      << xml_escape(opt.subtitle) << "</text>\n";
  const double ys = nice_step(f.y0, f.y1, 6);
  if (f.categorical) {
    for (std::size_t k = 0; k < opt.x_categories.size(); ++k) {
      const double xk = static_cast<double>(k);
      if (k > 0)  // a light line between two categories
        o << "<line x1=\"" << X(xk - 0.5) << "\" y1=\"" << mt << "\" x2=\"" << X(xk - 0.5) << "\" y2=\"" << mt + ph
          << "\" stroke=\"#e5e5e5\"/>";
      const std::vector<std::string> lines = split_lines(opt.x_categories[k]);
      if (f.rotate) {
        o << "<text class=\"category\" transform=\"translate(" << X(xk) << ',' << mt + ph + 14
          << ") rotate(-35)\" text-anchor=\"end\">" << xml_escape(lines[0]);
        for (std::size_t l = 1; l < lines.size(); ++l) o << ' ' << xml_escape(lines[l]);
        o << "</text>\n";
      } else {
        o << "<text class=\"category\" x=\"" << X(xk) << "\" y=\"" << mt + ph + 16 << "\" text-anchor=\"middle\">";
        for (std::size_t l = 0; l < lines.size(); ++l)
          o << "<tspan x=\"" << X(xk) << "\" dy=\"" << (l == 0 ? 0 : 14) << "\">" << xml_escape(lines[l]) << "</tspan>";
        o << "</text>\n";
      }
    }
  } else {
    const double xs = nice_step(f.x0, f.x1, 6);
    for (double v = std::ceil(f.x0 / xs) * xs; v <= f.x1 + 1e-9 * xs; v += xs)
      o << "<line x1=\"" << X(v) << "\" y1=\"" << mt << "\" x2=\"" << X(v) << "\" y2=\"" << mt + ph
        << "\" stroke=\"#e5e5e5\"/><text x=\"" << X(v) << "\" y=\"" << mt + ph + 16
        << "\" text-anchor=\"middle\">" << fmt(v) << "</text>\n";
  }
  for (double v = std::ceil(f.y0 / ys) * ys; v <= f.y1 + 1e-9 * ys; v += ys)
    o << "<line x1=\"" << ml << "\" y1=\"" << Y(v) << "\" x2=\"" << ml + pw << "\" y2=\"" << Y(v)
      << "\" stroke=\"#e5e5e5\"/><text x=\"" << ml - 6 << "\" y=\"" << Y(v) + 4
      << "\" text-anchor=\"end\">" << fmt(v) << "</text>\n";
  o << "<rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  if (!opt.x_label.empty())
    o << "<text x=\"" << ml + pw / 2 << "\" y=\"" << opt.height - 12 << "\" text-anchor=\"middle\">" << xml_escape(opt.x_label) << "</text>\n";
  if (!opt.y_label.empty())
    o << "<text transform=\"translate(16," << mt + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(opt.y_label) << "</text>\n";
  for (const auto& h : opt.hlines) {
    if (!std::isfinite(h.first)) continue;
    o << "<line x1=\"" << ml << "\" y1=\"" << Y(h.first) << "\" x2=\"" << ml + pw << "\" y2=\"" << Y(h.first)
      << "\" stroke=\"black\" stroke-dasharray=\"6,4\"/><text x=\"" << ml + pw - 4 << "\" y=\"" << Y(h.first) - 4
      << "\" text-anchor=\"end\">" << xml_escape(h.second) << "</text>\n";
  }
}

// Bands and series (lines, markers, error bars), clipped to the plot area.
void draw_data(std::ostream& o, const std::vector<SvgSeries>& series, const std::vector<std::string>& colors,
               const SvgPlotOptions& opt, const Frame& f) {
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  o << "<clipPath id=\"plot\"><rect x=\"" << f.ml << "\" y=\"" << f.mt << "\" width=\"" << f.pw << "\" height=\"" << f.ph << "\"/></clipPath>\n<g clip-path=\"url(#plot)\">\n";
  for (const SvgBand& b : opt.bands) {
    const std::string color = b.color.empty() ? "#1f77b4" : b.color;
    std::size_t k = 0;
    while (k < b.x.size()) {  // one polygon per run of finite points: lo forwards, hi backwards
      auto ok = [&](std::size_t i) { return std::isfinite(b.x[i]) && std::isfinite(b.lo[i]) && std::isfinite(b.hi[i]); };
      if (!ok(k)) { ++k; continue; }
      std::size_t e = k;
      while (e < b.x.size() && ok(e)) ++e;
      std::ostringstream p;
      p.precision(6);
      for (std::size_t i = k; i < e; ++i) p << X(b.x[i]) << ',' << Y(b.lo[i]) << ' ';
      for (std::size_t i = e; i-- > k;) p << X(b.x[i]) << ',' << Y(b.hi[i]) << ' ';
      o << "<polygon class=\"band\" fill=\"" << color << "\" fill-opacity=\"" << b.opacity << "\" stroke=\"none\" points=\""
        << p.str() << "\"/>\n";
      k = e;
    }
  }
  for (std::size_t si = 0; si < series.size(); ++si) {
    const SvgSeries& s = series[si];
    const std::string& color = colors[si];
    std::string pts;
    auto flush = [&]() {
      if (!pts.empty()) o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.5\" points=\"" << pts << "\"/>\n";
      pts.clear();
    };
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!s.y_lo.empty() && std::isfinite(s.x[k]) && std::isfinite(s.y_lo[k]) && std::isfinite(s.y_hi[k])) {
        const double px = X(s.x[k]), lo = Y(s.y_lo[k]), hi = Y(s.y_hi[k]);
        o << "<path class=\"error-bar\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.2\" d=\"M" << px << ','
          << lo << 'V' << hi << 'M' << px - kCap << ',' << lo << 'H' << px + kCap << 'M' << px - kCap << ',' << hi
          << 'H' << px + kCap << "\"/>\n";
      }
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) { flush(); continue; }
      if (s.line) {
        std::ostringstream p;
        p.precision(6);
        p << X(s.x[k]) << ',' << Y(s.y[k]) << ' ';
        pts += p.str();
      }
      if (s.markers) o << "<circle cx=\"" << X(s.x[k]) << "\" cy=\"" << Y(s.y[k]) << "\" r=\"" << (s.line ? 2.5 : 3)
                       << "\" fill=\"" << color << "\"/>\n";
    }
    flush();
  }
  o << "</g>\n";
}

// Point labels: right of the point or else left of it, at the nearest height (in half-label
// steps) where the label overlaps no marker, no reference line's text and no label placed
// before it.
void draw_point_labels(std::ostream& o, const std::vector<SvgSeries>& series, const SvgPlotOptions& opt,
                       const Frame& f) {
  const double ml = f.ml, mt = f.mt, pw = f.pw, ph = f.ph;
  auto X = [&](double x) { return f.X(x); };
  auto Y = [&](double y) { return f.Y(y); };
  std::vector<PlacedLabel> taken;
  for (const SvgSeries& s : series)
    if (s.markers)
      for (std::size_t k = 0; k < s.x.size(); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) {
          const double cx = X(s.x[k]);  // a marker as a box of one label height (a little more than it)
          taken.push_back({cx - 4, cx + 4, Y(s.y[k])});
        }
  for (const auto& h : opt.hlines)
    if (std::isfinite(h.first))
      taken.push_back({ml + pw - 4 - svg_text_width(h.second, 12), ml + pw - 4, Y(h.first) - 8});
  for (const SvgPointLabel& l : opt.point_labels) {
    if (!std::isfinite(l.x) || !std::isfinite(l.y)) continue;
    const double w = svg_text_width(l.text, kLabelFont), px = X(l.x), py = Y(l.y);
    // The sides that keep the label inside the plot (if neither, the right one pushed inside).
    std::vector<std::pair<bool, PlacedLabel>> sides;
    if (px + kLabelGap + w <= ml + pw - 2) sides.push_back({true, {px + kLabelGap, px + kLabelGap + w, py}});
    if (px - kLabelGap - w >= ml + 2) sides.push_back({false, {px - kLabelGap - w, px - kLabelGap, py}});
    if (sides.empty()) sides.push_back({true, {ml + pw - 2 - w, ml + pw - 2, py}});
    const double top = mt + kLabelHeight / 2, bottom = mt + ph - kLabelHeight / 2;
    const double start = std::min(std::max(py, top), bottom);
    std::pair<bool, PlacedLabel> best = sides[0];
    best.second.cy = start;
    bool found = false;
    for (int k = 0; k <= 2 * static_cast<int>(ph / kLabelHeight) + 2 && !found; ++k) {
      const double off = 0.5 * kLabelHeight * ((k + 1) / 2) * (k % 2 == 1 ? 1 : -1);
      if (start + off < top - 1e-9 || start + off > bottom + 1e-9) continue;
      for (const auto& side : sides) {
        PlacedLabel c = side.second;
        c.cy = start + off;
        if (std::none_of(taken.begin(), taken.end(), [&](const PlacedLabel& q) { return overlaps(c, q); })) {
          best = {side.first, c};
          found = true;
          break;
        }
      }
    }
    const bool right = best.first;
    const PlacedLabel& p = best.second;
    taken.push_back(p);
    if (std::abs(p.cy - py) > 0.75 * kLabelHeight)  // moved away: a leader line to its point
      o << "<line class=\"leader\" x1=\"" << px << "\" y1=\"" << py << "\" x2=\"" << (right ? p.x0 - 2 : p.x1 + 2)
        << "\" y2=\"" << p.cy << "\" stroke=\"#999\" stroke-width=\"0.8\"/>\n";
    o << "<text class=\"point-label\" x=\"" << (right ? p.x0 : p.x1) << "\" y=\"" << p.cy + 4 << "\" text-anchor=\""
      << (right ? "start" : "end") << "\" font-size=\"" << kLabelFont << "\">" << xml_escape(l.text) << "</text>\n";
  }
}

// The legend: above the plot at layout's positions, or inside its top-left corner.
void draw_legend(std::ostream& o, const std::vector<LegendEntry>& legend, const Frame& f) {
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const LegendEntry& e = legend[k];
    if (!f.legend_pos.empty()) {
      legend_glyph(o, e, f.legend_pos[k].first, f.legend_pos[k].second);
      o << "<text x=\"" << f.legend_pos[k].first + 26 << "\" y=\"" << f.legend_pos[k].second << "\">" << xml_escape(e.label)
        << "</text>\n";
      continue;
    }
    const double ly = f.mt + 14 + 16.0 * static_cast<double>(k);
    legend_glyph(o, e, f.ml + 10, ly);
    o << "<text x=\"" << f.ml + 36 << "\" y=\"" << ly << "\">" << xml_escape(e.label) << "</text>\n";
  }
}

}  // namespace

double svg_text_width(const std::string& text, double font_size) {
  // 0.62 em per character is a little wider than the average sans-serif glyph, so estimates err
  // towards more room; bytes after the first of a UTF-8 sequence (0b10xxxxxx) add nothing.
  double n = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) n += 1;
  return 0.62 * font_size * n;
}

std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgPlotOptions& opt) {
  check_sizes(series, opt.bands);
  Frame f;
  data_ranges(series, opt, f);
  std::vector<std::string> colors;
  const std::vector<LegendEntry> legend = legend_entries(series, opt, colors);
  layout(opt, legend, f);
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << opt.width << "\" height=\"" << opt.height
    << "\" viewBox=\"0 0 " << opt.width << ' ' << opt.height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  draw_axes(o, opt, f);
  draw_data(o, series, colors, opt, f);
  draw_point_labels(o, series, opt, f);
  draw_legend(o, legend, f);
  o << "</svg>\n";
  return o.str();
}

void write_svg_line_plot(const std::filesystem::path& path, const std::vector<SvgSeries>& series,
                         const SvgPlotOptions& options) {
  write_atomic(path, svg_line_plot(series, options));
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace selfmodel
