#pragma once
// Private: what the sweep's three files share. sweep.cpp: config, cells (enumerate, seeds,
// resolved config and hash); sweep_run.cpp: one cell's run, the parallel/sharded driver, status;
// sweep_merge.cpp: merge (statistics on the rows), report (markdown, CSV, SVG), repro check.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "selfmodel/core/error.hpp"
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

/// The task options of a cell (its task name, the sweep's episode length).
TaskOptions cell_task_options(const SweepConfig& c, const SweepCell& cell);
/// The Bullet env options of a cell with `num_envs` envs, single-threaded.
BulletEnvOptions cell_env_options(const SweepConfig& c, int num_envs);

}  // namespace selfmodel::sweep_detail
