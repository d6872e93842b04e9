#pragma once
// Private: what the sweep's files share. sweep.cpp: config, arms and variants, cells
// (enumerate, seeds, plan and hash); sweep_run.cpp: one cell's run, the parallel/sharded
// driver, status; sweep_merge.cpp: the summary (statistics on the rows), repro check;
// sweep_arm_table.cpp: the per-arm table; sweep_report.cpp: the writers (CSV, JSON, Markdown,
// claim line); sweep_plots.cpp: the report's SVG figures, drawn from the summary.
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
#include "selfmodel/experiment/sweep_summary.hpp"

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

/// The finite entries of `xs`, in order.
inline std::vector<double> finite_only(const std::vector<double>& xs) {
  std::vector<double> f;
  for (double x : xs)
    if (std::isfinite(x)) f.push_back(x);
  return f;
}
/// The mean of the finite entries of `xs` (NaN if none).
inline double finite_mean(const std::vector<double>& xs) {
  const std::vector<double> f = finite_only(xs);
  return f.empty() ? NAN : mean(f);
}

/// Writes the figures of `group` into out_dir, for each axis ("all", then config.axes.named()):
/// benefit of every self-model arm against DoF per metric (labelled points, CI bars, the fitted
/// line with its pointwise bootstrap band) and the real returns per arm per robot (grouped
/// points). A benefit figure without a finite value is not written (and one of that name left by
/// an earlier merge is removed). Returns the report's paragraph naming the files. IoError if a
/// file cannot be written.
std::string write_sweep_plots(const SweepConfig& config, const GroupSummary& group,
                              const std::filesystem::path& out_dir);

/// The per-arm table of `group` from the finished cells `rows` (sweep_arm_table.cpp): for each
/// robot (name order) and arm (config order) the real return, normalised score, paired
/// differences against random, model_free and self_model, imagined return and its gap.
std::vector<ArmRow> arm_table(const SweepConfig& config, const GroupSummary& group,
                              const std::vector<CellResult>& rows);
/// The per-arm table as Markdown (rows, then the mean normalised score per arm over robots).
std::string arm_table_markdown(const GroupSummary& group);
/// The per-arm table as JSON (one object per row).
nlohmann::json arm_table_json(const GroupSummary& group);

/// 16 hex digits: FNV-1a 64 of a plan's JSON text (cell_config_hash).
std::string plan_hash(const nlohmann::json& plan);

}  // namespace selfmodel::sweep_detail
