// selfmodel-plot-curves: plots columns of CSV files (e.g. ppo.csv learning curves of several
// seeds or robots) into one SVG with selfmodel's own SVG writer.
#include <fstream>
#include <iostream>
#include <sstream>

#include "app_common.hpp"
#include "selfmodel/core/svg_plot.hpp"

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-plot-curves", "Plots a column against another for one or more CSV files.",
               app::kVerbosity);
  std::vector<std::string> csvs, labels, hlines;
  std::string x = "env_steps", y = "episode_return", title, out, x_label, y_label;
  app.cli().add_option("--csv", csvs, "CSV file with a header row (repeatable)")->required();
  app.cli().add_option("--label", labels, "legend label per --csv (default: the file name)");
  app.cli().add_option("-x", x, "x column (default env_steps)");
  app.cli().add_option("-y", y, "y column (default episode_return)");
  app.cli().add_option("--title", title, "plot title");
  app.cli().add_option("--x-label", x_label, "x axis label (default: the column)");
  app.cli().add_option("--y-label", y_label, "y axis label (default: the column)");
  app.cli().add_option("--hline", hlines, "reference line VALUE:LABEL (repeatable)");
  app.cli().add_option("--out", out, "SVG file to write")->required();
  return app::run_app(argc, argv, app, [&](app::App&) {
    std::vector<SvgSeries> series;
    for (std::size_t f = 0; f < csvs.size(); ++f) {
      std::ifstream in(csvs[f]);
      if (!in) throw IoError("cannot read '" + csvs[f] + "'");
      std::string line;
      std::getline(in, line);
      const auto header = split(line);
      auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i)
          if (header[i] == name) return i;
        throw ConfigError("'" + csvs[f] + "': no column '" + name + "' (columns: " + line + ")");
      };
      const std::size_t xi = col(x), yi = col(y);
      SvgSeries s;
      s.label = f < labels.size() ? labels[f] : csvs[f];
      while (std::getline(in, line)) {
        const auto cells = split(line);
        if (cells.size() <= std::max(xi, yi)) continue;
        s.x.push_back(std::strtod(cells[xi].c_str(), nullptr));
        s.y.push_back(std::strtod(cells[yi].c_str(), nullptr));  // "nan" → NaN: a gap
      }
      series.push_back(std::move(s));
    }
    SvgPlotOptions o;
    o.title = title;
    o.x_label = x_label.empty() ? x : x_label;
    o.y_label = y_label.empty() ? y : y_label;
    for (const std::string& h : hlines) {
      const auto colon = h.find(':');
      o.hlines.emplace_back(std::stod(h.substr(0, colon)), colon == std::string::npos ? "" : h.substr(colon + 1));
    }
    write_svg_line_plot(out, series, o);
    std::cout << "wrote " << out << "\n";
    return 0;
  });
}
