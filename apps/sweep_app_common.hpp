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
#include "selfmodel/experiment/sweep_summary.hpp"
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

/// Prints the repro check's claim line: the checked regression against the paper's R² = 0.90
/// and every condition of the claim with whether it holds.
inline void print_repro_line(const SweepSummary& summary) { std::cout << summary.repro.claim_line() << "\n"; }

}  // namespace selfmodel::app
