#pragma once
/// @file
/// Shared by selfmodel-sweep and selfmodel-sweep-mpi (apps only): loading the sweep config from
/// --config / --set or, without --config, from the embedded copy of configs/ci.yaml, and the
/// one-line R² report.
#include <iostream>
#include <string>
#include <vector>

#include "app_common.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/sweep_embedded_configs.hpp"

namespace selfmodel::app {

/// Default output directory of the no-argument (CI-scale) run.
inline constexpr const char* kDefaultSweepOut = "runs/sweep-ci";

/// The sweep config from --config (or the embedded configs/ci.yaml) and the --set overrides.
inline SweepConfig load_sweep_from_flags(const CommonFlags& flags) {
  if (!flags.config_file.empty()) return load_sweep_config(flags.config_file, flags.sets);
  return load_sweep_config_text(embedded::kCiYaml, "configs/ci.yaml (embedded)", embedded::kReferenceYaml,
                                flags.sets);
}

/// Prints the primary regression against the paper's R² = 0.90.
inline void print_repro_line(const nlohmann::json& summary) {
  const nlohmann::json& r = summary.at("repro");
  auto num = [](const nlohmann::json& j) { return j.is_number() ? std::to_string(j.get<double>()) : std::string("n/a"); };
  auto ci = [&](const char* key) { return r.contains(key) && !r[key].is_null() ? r[key].dump() : std::string("n/a"); };
  // Which regression is checked: the arm and robot axis when the config names them (protocol v2).
  std::string which;
  if (r.contains("arm")) which += ", arm " + r["arm"].get<std::string>();
  if (r.contains("axis") && !r["axis"].get<std::string>().empty()) which += ", axis " + r["axis"].get<std::string>();
  std::cout << "benefit (" << r.value("metric", std::string()) << which << ") vs DoF: slope " << num(r["slope"])
            << " (bootstrap 95% CI " << ci("slope_ci95") << "), R^2 " << num(r["r2"]) << " (bootstrap 95% CI "
            << ci("r2_ci95") << "), p " << num(r["p_value"]) << "; paper R^2 = 0.90; claim (slope > "
            << r["min_slope"].dump() << ", R^2 >= " << r["min_r2"].dump() << ") "
            << (r["claim_met"].get<bool>() ? "met" : "NOT met") << (r.value("enforce", true) ? "" : " (not enforced)")
            << "\n";
}

}  // namespace selfmodel::app
