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

std::string escape(const std::string& s) {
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

}  // namespace

std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgPlotOptions& opt) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const SvgSeries& s : series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("svg_line_plot: series '" + s.label + "' has x and y of different lengths");
    for (std::size_t k = 0; k < s.x.size(); ++k)
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) {
        x0 = std::min(x0, s.x[k]); x1 = std::max(x1, s.x[k]);
        y0 = std::min(y0, s.y[k]); y1 = std::max(y1, s.y[k]);
      }
  }
  for (const auto& h : opt.hlines)
    if (std::isfinite(h.first)) { y0 = std::min(y0, h.first); y1 = std::max(y1, h.first); }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  auto widen = [](double& lo, double& hi) {
    if (hi - lo < 1e-12) { const double d = std::max(1e-6, std::abs(lo) * 0.1 + 0.5); lo -= d; hi += d; }
  };
  widen(x0, x1);
  widen(y0, y1);
  const double ml = 70, mr = 20, mt = 36, mb = 50;  // margins (px)
  const double pw = opt.width - ml - mr, ph = opt.height - mt - mb;
  if (opt.equal_aspect) {  // grow the tighter axis so one unit is the same length on both
    const double s = std::max((x1 - x0) / pw, (y1 - y0) / ph);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * s * pw; x1 = cx + 0.5 * s * pw;
    y0 = cy - 0.5 * s * ph; y1 = cy + 0.5 * s * ph;
  }
  auto X = [&](double x) { return ml + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return mt + ph - (y - y0) / (y1 - y0) * ph; };

  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << opt.width << "\" height=\"" << opt.height
    << "\" viewBox=\"0 0 " << opt.width << ' ' << opt.height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!opt.title.empty())
    o << "<text x=\"" << opt.width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << escape(opt.title) << "</text>\n";
  // Grid and ticks.
  const double xs = nice_step(x0, x1, 6), ys = nice_step(y0, y1, 6);
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-9 * xs; v += xs)
    o << "<line x1=\"" << X(v) << "\" y1=\"" << mt << "\" x2=\"" << X(v) << "\" y2=\"" << mt + ph
      << "\" stroke=\"#e5e5e5\"/><text x=\"" << X(v) << "\" y=\"" << mt + ph + 16
      << "\" text-anchor=\"middle\">" << fmt(v) << "</text>\n";
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-9 * ys; v += ys)
    o << "<line x1=\"" << ml << "\" y1=\"" << Y(v) << "\" x2=\"" << ml + pw << "\" y2=\"" << Y(v)
      << "\" stroke=\"#e5e5e5\"/><text x=\"" << ml - 6 << "\" y=\"" << Y(v) + 4
      << "\" text-anchor=\"end\">" << fmt(v) << "</text>\n";
  o << "<rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  if (!opt.x_label.empty())
    o << "<text x=\"" << ml + pw / 2 << "\" y=\"" << opt.height - 12 << "\" text-anchor=\"middle\">" << escape(opt.x_label) << "</text>\n";
  if (!opt.y_label.empty())
    o << "<text transform=\"translate(16," << mt + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << escape(opt.y_label) << "</text>\n";
  for (const auto& h : opt.hlines) {
    if (!std::isfinite(h.first)) continue;
    o << "<line x1=\"" << ml << "\" y1=\"" << Y(h.first) << "\" x2=\"" << ml + pw << "\" y2=\"" << Y(h.first)
      << "\" stroke=\"black\" stroke-dasharray=\"6,4\"/><text x=\"" << ml + pw - 4 << "\" y=\"" << Y(h.first) - 4
      << "\" text-anchor=\"end\">" << escape(h.second) << "</text>\n";
  }
  // Series, clipped to the plot area.
  o << "<clipPath id=\"plot\"><rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << pw << "\" height=\"" << ph << "\"/></clipPath>\n<g clip-path=\"url(#plot)\">\n";
  std::size_t pal = 0;
  std::vector<std::pair<std::string, std::string>> legend;
  for (const SvgSeries& s : series) {
    const std::string color = s.color.empty() ? kPalette[pal++ % 10] : s.color;
    if (!s.label.empty()) legend.emplace_back(s.label, color);
    std::string pts;
    auto flush = [&]() {
      if (!pts.empty()) o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.5\" points=\"" << pts << "\"/>\n";
      pts.clear();
    };
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) { flush(); continue; }
      std::ostringstream p;
      p.precision(6);
      p << X(s.x[k]) << ',' << Y(s.y[k]) << ' ';
      pts += p.str();
      if (s.markers) o << "<circle cx=\"" << X(s.x[k]) << "\" cy=\"" << Y(s.y[k]) << "\" r=\"2.5\" fill=\"" << color << "\"/>\n";
    }
    flush();
  }
  o << "</g>\n";
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double ly = mt + 14 + 16.0 * static_cast<double>(k);
    o << "<line x1=\"" << ml + 10 << "\" y1=\"" << ly - 4 << "\" x2=\"" << ml + 30 << "\" y2=\"" << ly - 4
      << "\" stroke=\"" << legend[k].second << "\" stroke-width=\"2\"/><text x=\"" << ml + 36 << "\" y=\"" << ly
      << "\">" << escape(legend[k].first) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_svg_line_plot(const std::filesystem::path& path, const std::vector<SvgSeries>& series,
                         const SvgPlotOptions& options) {
  write_atomic(path, svg_line_plot(series, options));
}

}  // namespace selfmodel
