// selfmodel-plot-curves: plots columns of CSV files (e.g. ppo.csv learning curves of several
// seeds or robots) into one SVG with selfmodel's own SVG writer. Every CSV is read by
// read_csv_log's rule: a last line without its newline is a torn row (a run still writing, or
// killed) and is left out with a warning; any other malformed line or cell is an error naming
// the file, line and column.
#include <filesystem>
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/core/csv_log.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/svg_plot.hpp"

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
  bool force = false;
  app.cli().add_flag("--force", force, "overwrite an existing SVG file");
  return app::run_app(argc, argv, app, [&](app::App&) {
    refuse_overwrite(out, force);
    std::vector<SvgSeries> series;
    for (std::size_t f = 0; f < csvs.size(); ++f) {
      const CsvLog log = read_csv_log(csvs[f]);
      auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < log.header.size(); ++i)
          if (log.header[i] == name) return i;
        std::string columns;
        for (const std::string& h : log.header) columns += (columns.empty() ? "" : ",") + h;
        throw ConfigError("'" + csvs[f] + "': no column '" + name + "' (columns: " + columns + ")");
      };
      const std::size_t xi = col(x), yi = col(y);
      if (!log.torn_tail.empty())
        log_warn("'" + csvs[f] + "': ignoring its unfinished last line (" +
                 std::to_string(log.torn_tail.size()) + " bytes without a newline: a torn row)");
      SvgSeries s;
      s.label = f < labels.size() ? labels[f] : csvs[f];
      for (std::size_t r = 0; r < log.rows.size(); ++r) {
        const std::string where = csvs[f] + ":" + std::to_string(r + 2) + ", column ";
        s.x.push_back(parse_csv_number(log.rows[r][xi], where + x));
        s.y.push_back(parse_csv_number(log.rows[r][yi], where + y));  // "nan" → NaN: a gap
      }
      series.push_back(std::move(s));
    }
    SvgPlotOptions o;
    o.title = title;
    o.x_label = x_label.empty() ? x : x_label;
    o.y_label = y_label.empty() ? y : y_label;
    for (const std::string& h : hlines) {
      const auto colon = h.find(':');
      double value = 0.0;
      try {
        value = parse_csv_number(h.substr(0, colon), "--hline " + h);
      } catch (const FormatError& e) {
        throw ConfigError(std::string(e.what()) + " before the ':' (VALUE:LABEL)");
      }
      o.hlines.emplace_back(value, colon == std::string::npos ? "" : h.substr(colon + 1));
    }
    write_svg_line_plot(out, series, o);
    std::cout << "wrote " << out << "\n";
    return 0;
  });
}
