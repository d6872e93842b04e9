#pragma once
/// @file
/// Shared by selfmodel-sweep and selfmodel-sweep-mpi (apps only): loading the sweep config from
/// --config / --set or, without --config, from the embedded copy of configs/ci_v2.yaml, and the
/// brief report printed after a merge.
#include <iostream>
#include <string>
#include <vector>

#include "app_common.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/experiment/sweep_summary.hpp"
#include "selfmodel/sweep_embedded_configs.hpp"

namespace selfmodel::app {

/// Default output directory of the no-argument run (the main job: protocol v2 at CI scale).
inline constexpr const char* kDefaultSweepOut = "runs/sweep-ci-v2";

/// The sweep config from --config (or the embedded configs/ci_v2.yaml) and the --set overrides.
inline SweepConfig load_sweep_from_flags(const CommonFlags& flags) {
  if (!flags.config_file.empty()) return load_sweep_config(flags.config_file, flags.sets);
  return load_sweep_config_text(embedded::kMainJobYaml, "configs/ci_v2.yaml (embedded)", embedded::kReferenceYaml,
                                flags.sets);
}

/// The protocol's name in the brief report: the --config file, or the embedded configs/ci_v2.yaml.
inline std::string protocol_name(const CommonFlags& flags) {
  return flags.config_file.empty() ? std::string("configs/ci_v2.yaml (embedded; protocol v2 at CI scale)")
                                   : flags.config_file;
}

/// Prints the merge's brief report (SweepSummary::brief_report): the protocol, every
/// regression's slope and R² with their CIs, and last the repro check's claim line.
inline void print_repro_line(const SweepSummary& summary, const SweepConfig& config, const CommonFlags& flags) {
  std::cout << summary.brief_report(config, protocol_name(flags));
}

}  // namespace selfmodel::app
