#pragma once
/// @file
/// The sweep's merge as data. summarise_sweep reads the finished cells once and computes every
/// figure (per-robot returns and benefits with their CIs, the regressions on DoF, the per-arm
/// table of named arms, the repro check) into a SweepSummary; the writers (results.csv,
/// timing.csv, summary.json, report.md, the SVG figures), the repro test and the apps' claim
/// line all read that struct, none recomputes.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "selfmodel/core/stats.hpp"
#include "selfmodel/experiment/sweep.hpp"

namespace selfmodel {

/// A return difference in units of the span from random actions to the reference return:
/// difference / (R_ref − R_rand); NaN without R_ref or when the result is not finite. The one
/// normalisation of every table: the normalised gain is that of R_sm − R_mf, an arm's
/// normalised score that of R − R_rand.
double normalised_return(double difference, double r_rand, std::optional<double> r_ref);

/// Per-robot benefit figures from the seeds' mean returns (index = seed; NaN = missing).
struct BenefitFigures {
  double r_sm = 0, r_mf = 0, r_rand = 0;  ///< means over the seeds present
  double improvement_pct = 0;  ///< 100 (R_sm − R_mf) / |R_mf|
  double diff_m = 0;           ///< R_sm − R_mf (m)
  double normalised_gain = 0;  ///< normalised_return(R_sm − R_mf); NaN without R_ref
  /// The figure of `metric`.
  double of(BenefitMetric metric) const;
};
/// The benefit figures of one robot from per-seed returns of the three arms (equal length; NaN
/// entries are skipped) and R_ref (nullopt: normalised gain NaN).
BenefitFigures benefit_figures(const std::vector<double>& sm, const std::vector<double>& mf,
                               const std::vector<double>& rand, std::optional<double> r_ref);

/// One arm's real return on one robot over the seeds.
struct ArmReturns {
  std::vector<double> per_seed;  ///< seed i's mean return (NaN: the cell is missing)
  ConfidenceInterval ci;         ///< mean over the seeds present, 95 % Student-t CI (NaN: none)
  int seeds = 0;                 ///< seeds present
};

/// One robot's figures in one (task, |D|) group.
struct RobotSummary {
  std::string robot;
  int dof = 0;  ///< from the robot's results (0: no finished cell)
  std::optional<double> reference;      ///< R_ref (config.reference)
  std::map<std::string, ArmReturns> arms;  ///< by arm name, every arm of the config
  BenefitFigures figures;               ///< self_model against model_free and random
  /// Self-model arm name → metric → benefit over model_free (estimate) with its 95 % bootstrap
  /// CI over seeds (paired: the same seed resamples for every arm and metric). "self_model" is
  /// always present; the other self-model arms of the config too.
  std::map<std::string, std::map<BenefitMetric, ConfidenceInterval>> benefit;
};

/// A regression of a benefit metric on DoF with its bootstrap figures.
struct RegressionFit {
  LinearFit fit;
  ConfidenceInterval slope_ci, r2_ci;  ///< bootstrap 95 % CIs (the same resamples of the seeds)
  /// (intercept, slope) of each bootstrap replicate with a finite fit (the figures' bands).
  std::vector<std::pair<double, double>> replicates;
};

/// The regressions of one self-model arm's benefit on DoF over one set of robots.
struct RegressionSummary {
  std::string arm;                   ///< self-model arm name
  RobotAxis axis = RobotAxis::kAll;  ///< which robots
  std::vector<std::string> robots;   ///< the robots regressed (with or without results)
  std::map<BenefitMetric, RegressionFit> by_metric;  ///< every metric
};

/// One arm's row of the per-arm table (the transfer benchmark's): real return, normalised
/// score and paired differences, each a mean over seeds with its 95 % Student-t half-width.
struct ArmRow {
  std::string robot;
  std::string arm;
  int seeds = 0;  ///< seeds with a result
  ConfidenceInterval real;        ///< real return over seeds
  ConfidenceInterval normalised;  ///< per seed normalised_return(R − mean R_rand) (NaN: no R_ref/random)
  ConfidenceInterval minus_random, minus_model_free, minus_self_model;  ///< paired, per seed (NaN: n/a)
  ConfidenceInterval imagined;    ///< imagined return (self-model arms)
  ConfidenceInterval imagined_minus_real;  ///< paired, per seed
  ConfidenceInterval imagined_over_real;   ///< per seed, only if every seed's real return > 0
};

/// What the merge found for one (task, |D|).
struct GroupSummary {
  TaskName task = TaskName::kWalk;
  int transitions = 0;
  std::vector<RobotSummary> robots;  ///< by DoF, then name; robots without results last
  /// regressions[0]: self_model on every robot (the paper's); then each further self-model arm
  /// on every robot, then every self-model arm on each axis of config.axes.
  std::vector<RegressionSummary> regressions;
  /// The per-arm table (robots in name order, then arms in config order); filled only for
  /// configs with named arm variants.
  std::vector<ArmRow> arm_rows;
  /// The regression of `arm` over `axis`, nullptr if the merge made none.
  const RegressionSummary* regression(const std::string& arm, RobotAxis axis) const;
};

/// One sanity claim of the repro check (ReproOptions::above_random): `arm` against random
/// actions on the first (task, |D|).
struct SanityResult {
  std::string arm;
  int robots = 0;  ///< robots with both arms
  /// Per seed, the mean over those robots of R_arm − R_random (NaN if a robot lacks the seed).
  std::vector<double> per_seed;
  /// Mean over the complete seeds with its bootstrap 95 % CI (resampling seeds; NaN: none).
  ConfidenceInterval ci{NAN, NAN, NAN, 0.95};
  bool met = false;  ///< ci.lo > 0
};

/// The repro check: the claim on one regression of the first (task, |D|) and each condition.
struct ReproResult {
  ReproOptions options;  ///< the config's repro section (metric, arm, axis, thresholds)
  TaskName task = TaskName::kWalk;
  int transitions = 0;
  bool has_group = false;  ///< false: no group, no figures
  LinearFit fit;           ///< the checked regression (NaN: none)
  ConfidenceInterval slope_ci{NAN, NAN, NAN, 0.95}, r2_ci{NAN, NAN, NAN, 0.95};
  bool slope_ok = false;     ///< slope > min_slope
  bool r2_ok = false;        ///< R² ≥ min_r2
  bool slope_ci_ok = false;  ///< the slope's CI lies above min_slope (checked if slope_ci_above)
  bool claim_met = false;    ///< every checked condition holds
  std::vector<SanityResult> sanity;  ///< one per arm of options.above_random, in that order
  bool sanity_met = true;            ///< every sanity claim holds
  /// summary.json's "repro" object.
  nlohmann::json to_json() const;
  /// One line naming the checked regression, its figures and every condition of the claim
  /// with whether it holds, e.g. "benefit (improvement_pct) vs DoF: slope 1.2 (...), ...;
  /// claim: slope > 0 (yes), R^2 >= 0.8 (no): NOT met (not enforced)".
  std::string claim_line() const;
};

/// Everything the merge computed.
struct SweepSummary {
  int seeds = 0;
  std::size_t cells = 0;              ///< cells of the config
  std::vector<std::string> missing;   ///< keys of the cells not finished (this build's hash and revision)
  std::size_t stale = 0;              ///< of those, cells with a result.json of another hash or revision
  std::vector<CellResult> rows;       ///< the finished cells, in enumerate_cells order
  std::vector<GroupSummary> groups;   ///< (task, |D|) in name, then size order
  ReproResult repro;
  /// Cells finished (cells − missing).
  std::size_t finished() const { return cells - missing.size(); }
  /// summary.json's content.
  nlohmann::json to_json(const SweepConfig& config) const;
  /// What the sweep ran and found, as the apps print it after a merge: a line naming the
  /// protocol (`protocol`, e.g. the config file; robots with DoF, seeds, |D|, tasks, arms,
  /// imagined steps), then per (task, |D|) and regression (self-model arm × robot axis) every
  /// metric's slope and R² with their bootstrap 95 % CIs and p, then repro.claim_line() last.
  std::string brief_report(const SweepConfig& config, const std::string& protocol) const;
};

/// Reads the finished cells of `config` in out_dir and computes the summary (no file written).
/// Each robot's DoF is the `dof` its results record (URDFs are not read for it). Throws
/// ConfigError for an invalid config, FormatError naming the file for a finished cell's
/// unreadable result.json, one without a positive integer `dof`, or two results of a robot
/// that disagree on it.
SweepSummary summarise_sweep(const SweepConfig& config, const std::filesystem::path& out_dir);

/// The repro check of config.repro on `groups` (the first group's regression). Pure.
ReproResult repro_check(const SweepConfig& config, const std::vector<GroupSummary>& groups);

/// Writes the report of `summary` into out_dir: results.csv, timing.csv, summary.json,
/// report.md and, for every group, then for each axis of config.axes (suffix _<axis>),
/// benefit_vs_dof_<task>_d<|D|>.svg (improvement %), benefit_diff_m_vs_dof_…,
/// benefit_normalised_gain_vs_dof_… (each self-model arm against DoF; left out without a
/// finite value) and returns_<task>_d<|D|>.svg. Each file atomically. IoError if a file cannot
/// be written.
void write_sweep_report(const SweepConfig& config, const SweepSummary& summary,
                        const std::filesystem::path& out_dir);

/// summarise_sweep, then write_sweep_report; returns the summary. Refuses (IoError, nothing
/// written) to replace out_dir/summary.json of a merge with finished cells by a merge of none
/// (e.g. a build of another results revision, which sees every cell as stale).
SweepSummary merge_sweep(const SweepConfig& config, const std::filesystem::path& out_dir);

}  // namespace selfmodel
