#pragma once
// Private: what the sweep's files share. sweep.cpp: config, cells (enumerate, seeds, resolved
// config and hash); sweep_run.cpp: one cell's run, the parallel/sharded driver, status;
// sweep_merge.cpp: merge (statistics on the rows), report (markdown, CSV), repro check;
// sweep_plots.cpp: the report's SVG figures, drawn from a PlotGroup the merge fills.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/experiment/sweep.hpp"

namespace selfmodel::sweep_detail {

inline constexpr double kPaperR2 = 0.90;  // Kwiatkowski et al. 2022, benefit vs DoF at |D| = 1000
/// The arm named `name` (arm_name), or nullopt if no arm has that name.
inline std::optional<Arm> arm_of(std::string_view name) {
  for (const auto& [arm, n] : enum_names(Arm{}))
    if (n == name) return arm;
  return std::nullopt;
}
/// "expected self_model, self_model_iterative, model_free or random, found '<name>'" (the
/// names of enum_names(Arm)), for the messages about a bad arm name.
inline std::string bad_arm_message(std::string_view name) {
  const EnumNames<Arm>& names = enum_names(Arm{});
  std::string m = "expected ";
  for (std::size_t i = 0; i < names.size(); ++i)
    m += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i].second;
  return m + ", found '" + std::string(name) + "'";
}
inline const char* const kMetrics[] = {"improvement_pct", "diff_m", "normalised_gain"};

/// A number as JSON, or null if it is not finite.
inline nlohmann::json num_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

/// `x` with `digits` decimals, "n/a" if not finite (report tables).
inline std::string fmt(double x, int digits = 3) {
  if (!std::isfinite(x)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

/// out/cells/<key>: the directory of one cell's files.
inline std::filesystem::path cell_dir(const std::filesystem::path& out, const SweepCell& cell) {
  return out / "cells" / cell.key();
}

/// One robot's figures in the plots of one (task, |D|) group.
struct PlotRobot {
  std::string robot;
  int dof = 0;  ///< from the robot's results (0: no finished cell, not drawn)
  /// arm → mean real return over seeds with its 95 % Student-t CI (NaN: none)
  std::map<std::string, ConfidenceInterval> returns;
  /// self-model arm → metric (kMetrics) → benefit over model_free, 95 % bootstrap CI over seeds
  std::map<std::string, std::map<std::string, ConfidenceInterval>> benefit;
};

/// One regression of a benefit metric on DoF as the plots draw it: the fit, its bootstrap
/// figures (as in summary.json) and the (intercept, slope) of each bootstrap replicate with a
/// finite fit, from the same resamples of the seeds as slope_ci.
struct PlotFit {
  LinearFit fit;
  ConfidenceInterval slope_ci, r2_ci;
  std::vector<std::pair<double, double>> replicates;
};

/// What the figures of one (task, |D|) group show.
struct PlotGroup {
  std::string task;
  int data_size = 0;
  std::vector<PlotRobot> robots;  ///< ordered by DoF, then name; robots without results last
  /// (arm, axis, metric) → the regression; axis "all" (every robot) or a name of config.axes.
  std::map<std::tuple<std::string, std::string, std::string>, PlotFit> fits;
};

/// Writes the figures of `group` into out_dir, for each axis ("all", then config.axes.named()):
/// benefit of every self-model arm against DoF per metric (labelled points, CI bars, the fitted
/// line with its pointwise bootstrap band) and the real returns per arm per robot (grouped
/// points). A benefit figure without a finite value is not written (and one of that name left by
/// an earlier merge is removed). Returns the report's paragraph naming the files. IoError if a
/// file cannot be written.
std::string write_sweep_plots(const SweepConfig& config, const PlotGroup& group,
                              const std::filesystem::path& out_dir);

/// The task options of a cell (its task name, the sweep's episode length).
TaskOptions cell_task_options(const SweepConfig& c, const SweepCell& cell);
/// The Bullet env options of a cell with `num_envs` envs, single-threaded.
BulletEnvOptions cell_env_options(const SweepConfig& c, int num_envs);

}  // namespace selfmodel::sweep_detail
