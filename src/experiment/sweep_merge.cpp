// The sweep's merge as data (experiment/sweep_summary.hpp): the finished cells' rows, per-robot
// returns and benefits with bootstrap CIs, the regressions on DoF, the per-arm table and the
// repro check, computed once. The writers are in sweep_report.cpp and sweep_plots.cpp.
#include "selfmodel/experiment/sweep_summary.hpp"
#include "experiment/sweep_internal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/core/version.hpp"

namespace selfmodel {

namespace fs = std::filesystem;

using namespace sweep_detail;

double normalised_return(double difference, double r_rand, std::optional<double> r_ref) {
  if (!r_ref) return NAN;
  const double v = difference / (*r_ref - r_rand);
  return std::isfinite(v) ? v : NAN;
}

double BenefitFigures::of(BenefitMetric metric) const {
  switch (metric) {
    case BenefitMetric::kImprovementPct: return improvement_pct;
    case BenefitMetric::kDiffM: return diff_m;
    case BenefitMetric::kNormalisedGain: return normalised_gain;
  }
  return NAN;
}

BenefitFigures benefit_figures(const std::vector<double>& sm, const std::vector<double>& mf,
                               const std::vector<double>& rand, std::optional<double> r_ref) {
  BenefitFigures b;
  b.r_sm = finite_mean(sm);
  b.r_mf = finite_mean(mf);
  b.r_rand = finite_mean(rand);
  b.diff_m = b.r_sm - b.r_mf;
  b.improvement_pct = 100.0 * b.diff_m / std::abs(b.r_mf);
  b.normalised_gain = normalised_return(b.diff_m, b.r_rand, r_ref);
  if (!std::isfinite(b.improvement_pct)) b.improvement_pct = NAN;
  return b;
}

const RegressionSummary* GroupSummary::regression(const std::string& arm, RobotAxis axis) const {
  for (const auto& r : regressions)
    if (r.arm == arm && r.axis == axis) return &r;
  return nullptr;
}

namespace {

struct RobotRows {
  std::string robot;
  int dof = 0;
  std::map<std::string, std::vector<double>> per_seed;  // arm → seed → mean return (NaN: missing)
};

std::vector<double> pick(const std::vector<double>& xs, const std::vector<std::size_t>& idx) {
  std::vector<double> out;
  out.reserve(idx.size());
  for (std::size_t i : idx) out.push_back(xs[i]);
  return out;
}

std::vector<std::size_t> identity(std::size_t n) {
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  return idx;
}

// The benefit of self-model arm `sm_arm` over model_free on the seeds `idx`.
BenefitFigures figures_for(const RobotRows& r, const SweepConfig& c, const std::vector<std::size_t>& idx,
                           const std::string& sm_arm = "self_model") {
  auto arm = [&](const std::string& a) {
    auto it = r.per_seed.find(a);
    return it == r.per_seed.end() ? std::vector<double>(idx.size(), NAN) : pick(it->second, idx);
  };
  return benefit_figures(arm(sm_arm), arm("model_free"), arm("random"), c.reference.get(r.robot));
}

LinearFit fit_metric(const std::vector<RobotRows>& robots, const SweepConfig& c,
                     const std::vector<std::size_t>& idx, BenefitMetric metric, const std::string& sm_arm) {
  std::vector<double> x, y;
  for (const auto& r : robots) {
    const double v = figures_for(r, c, idx, sm_arm).of(metric);
    if (std::isfinite(v)) {
      x.push_back(r.dof);
      y.push_back(v);
    }
  }
  if (x.size() < 2) {
    LinearFit f;
    f.intercept = f.slope = f.r_squared = f.p_value = NAN;
    f.n = x.size();
    return f;
  }
  return linear_fit(x, y);
}

// A regression of one metric of `sm_arm`'s benefit on DoF over `robots`, with bootstrap CIs of
// its slope and R² (the same resamples of the seeds for both, drawn from `rng`), and the
// (intercept, slope) of each replicate of the slope's bootstrap (the same resamples, replayed
// from the same stream) for the figures' bands.
RegressionFit regress(const std::vector<RobotRows>& robots, const SweepConfig& c, BenefitMetric metric,
                      const std::string& sm_arm, Rng rng) {
  const std::size_t n_seeds = static_cast<std::size_t>(c.seeds);
  RegressionFit out;
  out.fit = fit_metric(robots, c, identity(n_seeds), metric, sm_arm);
  Rng r2 = rng;  // the same resamples for R² and slope
  Rng r3 = rng;
  for_each_bootstrap_resample(n_seeds, r3, c.bootstrap_resamples, [&](const std::vector<std::size_t>& idx) {
    const LinearFit f = fit_metric(robots, c, idx, metric, sm_arm);
    if (std::isfinite(f.slope) && std::isfinite(f.intercept)) out.replicates.emplace_back(f.intercept, f.slope);
  });
  out.r2_ci = bootstrap_ci(
      n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(robots, c, idx, metric, sm_arm).r_squared; },
      rng, c.bootstrap_resamples);
  out.slope_ci = bootstrap_ci(
      n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(robots, c, idx, metric, sm_arm).slope; },
      r2, c.bootstrap_resamples);
  return out;
}

// Every regression of a group: self_model on every robot first (the paper's), then each
// further self-model arm on every robot and every self-model arm on each axis of c.axes.
std::vector<RegressionSummary> group_regressions(const std::vector<RobotRows>& rows, const SweepConfig& c,
                                                 const Rng& group_rng) {
  std::vector<RegressionSummary> out;
  RegressionSummary& paper = out.emplace_back();
  paper.arm = "self_model";
  for (const auto& r : rows) paper.robots.push_back(r.robot);
  for (const auto& [metric, name] : enum_names(BenefitMetric{}))
    paper.by_metric[metric] = regress(rows, c, metric, "self_model", group_rng);
  std::vector<RobotAxis> axes{RobotAxis::kAll};
  if (!c.axes.morphology.empty()) axes.push_back(RobotAxis::kMorphology);
  if (!c.axes.same_body.empty()) axes.push_back(RobotAxis::kSameBody);
  for (const std::string& arm : c.self_model_arms())
    for (RobotAxis axis : axes) {
      if (arm == "self_model" && axis == RobotAxis::kAll) continue;  // the paper's, above
      const std::vector<std::string>& members = c.axes.members(axis);
      std::vector<RobotRows> sub;
      for (const auto& r : rows)
        if (axis == RobotAxis::kAll || std::find(members.begin(), members.end(), r.robot) != members.end())
          sub.push_back(r);
      RegressionSummary& g = out.emplace_back();
      g.arm = arm;
      g.axis = axis;
      for (const auto& r : sub) g.robots.push_back(r.robot);
      for (const auto& [metric, name] : enum_names(BenefitMetric{}))
        g.by_metric[metric] = regress(sub, c, metric, arm, group_rng.derive(arm + "/" + axis_name(axis)));
    }
  return out;
}

// One robot's returns per arm and benefits per self-model arm with their bootstrap CIs (paired:
// the same seed resamples, from `rb`, for every arm and metric).
RobotSummary robot_summary(const RobotRows& rr, const SweepConfig& c, const Rng& rb) {
  const std::size_t n_seeds = static_cast<std::size_t>(c.seeds);
  RobotSummary out;
  out.robot = rr.robot;
  out.dof = rr.dof;
  out.reference = c.reference.get(rr.robot);
  for (const auto& [arm, xs] : rr.per_seed) {
    ArmReturns& a = out.arms[arm];
    a.per_seed = xs;
    const std::vector<double> f = finite_only(xs);
    a.ci = f.empty() ? ConfidenceInterval{NAN, NAN, NAN, 0.95} : t_confidence_interval(f);
    a.seeds = static_cast<int>(f.size());
  }
  out.figures = figures_for(rr, c, identity(n_seeds));
  std::vector<std::string> arms{"self_model"};  // always reported (NaN without the arm)
  for (const std::string& a : c.self_model_arms())
    if (a != "self_model") arms.push_back(a);
  for (const std::string& arm : arms) {
    const BenefitFigures b = figures_for(rr, c, identity(n_seeds), arm);
    for (const auto& [metric, name] : enum_names(BenefitMetric{})) {
      Rng r = rb;  // the same resamples for every arm and metric
      const ConfidenceInterval ci = bootstrap_ci(
          n_seeds, [&](const std::vector<std::size_t>& idx) { return figures_for(rr, c, idx, arm).of(metric); }, r,
          c.bootstrap_resamples);
      out.benefit[arm][metric] = {b.of(metric), ci.lo, ci.hi, 0.95};
    }
  }
  return out;
}

// A finished cell's result.json, whose `dof` (the robot's motor count, which the report takes
// from the results only) must be a positive integer: else FormatError naming the file and key.
CellResult read_cell_result(const fs::path& file) {
  const nlohmann::json j = read_json(file);
  const nlohmann::json* dof = j.is_object() && j.contains("dof") ? &j["dof"] : nullptr;
  if (!dof || !dof->is_number_integer() || dof->get<long long>() < 1 || dof->get<long long>() > std::numeric_limits<int>::max())
    throw FormatError(file.string() + ": key 'dof': expected a positive integer (the robot's motor count), found " +
                      (dof ? dof->dump() : std::string("no such key")));
  try {
    return CellResult::from_json(j);
  } catch (const FormatError& e) {
    throw FormatError(file.string() + ": " + e.what());
  }
}

using GroupRows = std::map<std::pair<std::string, int>, std::vector<RobotRows>>;  // (task, |D|) → robots

// The finished cells' results into `s` (rows, missing, stale) and `groups` (per-seed returns).
void read_cells(const SweepConfig& config, const fs::path& out_dir, SweepSummary& s, GroupRows& groups) {
  const std::vector<SweepCell> cells = enumerate_cells(config);
  s.cells = cells.size();
  const std::size_t n_seeds = static_cast<std::size_t>(config.seeds);
  for (TaskName task : config.tasks)
    for (int d : config.transitions)
      for (const auto& robot : config.robot_names()) {
        RobotRows rr;
        rr.robot = robot;
        for (const auto& a : config.arms) rr.per_seed[a] = std::vector<double>(n_seeds, NAN);
        groups[{enum_to_string(task), d}].push_back(rr);  // keyed by name: the report's order
      }
  std::map<std::string, std::pair<int, fs::path>> dof_source;  // robot → (DoF, the first result giving it)
  for (const auto& c : cells) {
    const CellState state = cell_state(config, c, out_dir);
    if (state != CellState::kFinished) {
      s.missing.push_back(c.key());
      if (state == CellState::kStale) ++s.stale;
      continue;
    }
    const fs::path file = cell_dir(out_dir, c) / "result.json";
    CellResult r = read_cell_result(file);
    auto known = dof_source.emplace(c.robot, std::make_pair(r.cell.dof, file));
    if (known.first->second.first != r.cell.dof)
      throw FormatError(file.string() + ": key 'dof': " + std::to_string(r.cell.dof) + ", but " +
                        known.first->second.second.string() + " has " + std::to_string(known.first->second.first) +
                        " for robot " + c.robot);
    for (auto& rr : groups[{enum_to_string(c.task), c.transitions}])
      if (rr.robot == c.robot) rr.per_seed[c.label()][static_cast<std::size_t>(c.seed)] = r.mean_return;
    const int dof = r.cell.dof;
    r.cell = c;  // the enumerated identity, with the DoF the result records
    r.cell.dof = dof;
    s.rows.push_back(std::move(r));
  }
  // Each robot's DoF from its results (every group: the robot is the same body in each).
  for (auto& [k, rows] : groups)
    for (auto& rr : rows) {
      auto it = dof_source.find(rr.robot);
      if (it != dof_source.end()) rr.dof = it->second.first;
    }
}

}  // namespace

SweepSummary summarise_sweep(const SweepConfig& config, const fs::path& out_dir) {
  config.validate();
  SweepSummary s;
  s.seeds = config.seeds;
  GroupRows groups;
  read_cells(config, out_dir, s, groups);
  const Rng boot_root = Rng(config.seed).derive("bootstrap");
  for (auto& [gk, rows] : groups) {
    const std::string& task = gk.first;
    const int d = gk.second;
    std::sort(rows.begin(), rows.end(), [](const RobotRows& a, const RobotRows& b) {
      if ((a.dof == 0) != (b.dof == 0)) return b.dof == 0;  // robots without results last
      return a.dof != b.dof ? a.dof < b.dof : a.robot < b.robot;
    });
    GroupSummary& g = s.groups.emplace_back();
    g.task = enum_from_string<TaskName>(task);
    g.transitions = d;
    const std::string stem = task + "/d" + std::to_string(d);
    for (const auto& rr : rows)
      g.robots.push_back(robot_summary(rr, config, boot_root.derive("robot").derive(rr.robot + "/" + stem)));
    g.regressions = group_regressions(rows, config, boot_root.derive("regression").derive(stem));
    if (!config.variants.empty()) g.arm_rows = arm_table(config, g, s.rows);
  }
  s.repro = repro_check(config, s.groups);
  return s;
}

namespace {

// One sanity claim of repro_check: `arm` against random actions, per seed the mean over the
// group's robots of the difference of their mean real returns (paired: the same start states).
SanityResult above_random_check(const SweepConfig& config, const GroupSummary& g, const std::string& arm) {
  SanityResult out;
  out.arm = arm;
  const std::size_t n_seeds = static_cast<std::size_t>(config.seeds);
  std::vector<double> sum(n_seeds, 0.0);
  for (const RobotSummary& r : g.robots) {
    auto a = r.arms.find(arm), rnd = r.arms.find("random");
    if (a == r.arms.end() || rnd == r.arms.end()) continue;
    ++out.robots;
    for (std::size_t s = 0; s < n_seeds; ++s) {
      auto at = [s](const std::vector<double>& xs) { return s < xs.size() ? xs[s] : NAN; };
      sum[s] += at(a->second.per_seed) - at(rnd->second.per_seed);
    }
  }
  std::vector<double> complete;
  for (double x : sum) {
    out.per_seed.push_back(out.robots > 0 ? x / out.robots : NAN);
    if (std::isfinite(out.per_seed.back())) complete.push_back(out.per_seed.back());
  }
  if (!complete.empty()) {
    Rng rng = Rng(config.seed).derive("bootstrap").derive("sanity").derive(arm);
    out.ci = bootstrap_ci(complete, [](const std::vector<double>& xs) { return mean(xs); }, rng,
                          config.bootstrap_resamples);
  }
  out.met = std::isfinite(out.ci.lo) && out.ci.lo > 0.0;
  return out;
}

}  // namespace

ReproResult repro_check(const SweepConfig& config, const std::vector<GroupSummary>& groups) {
  ReproResult out;
  out.options = config.repro;
  out.fit.intercept = out.fit.slope = out.fit.r_squared = out.fit.p_value = NAN;
  if (!groups.empty()) {
    const GroupSummary& g = groups.front();
    out.has_group = true;
    out.task = g.task;
    out.transitions = g.transitions;
    if (const RegressionSummary* r = g.regression(arm_name(config.repro.arm), config.repro.axis)) {
      const RegressionFit& f = r->by_metric.at(config.repro.metric);
      out.fit = f.fit;
      out.slope_ci = f.slope_ci;
      out.r2_ci = f.r2_ci;
    }
  }
  const ReproOptions& o = config.repro;
  out.slope_ok = std::isfinite(out.fit.slope) && out.fit.slope > o.min_slope;
  out.r2_ok = std::isfinite(out.fit.r_squared) && out.fit.r_squared >= o.min_r2;
  out.slope_ci_ok = std::isfinite(out.slope_ci.lo) && out.slope_ci.lo > o.min_slope;
  out.claim_met = out.slope_ok && out.r2_ok && (!o.slope_ci_above || out.slope_ci_ok);
  for (const std::string& arm : o.above_random) {
    SanityResult s = groups.empty() ? SanityResult{} : above_random_check(config, groups.front(), arm);
    s.arm = arm;
    out.sanity_met = out.sanity_met && s.met;
    out.sanity.push_back(std::move(s));
  }
  return out;
}

SweepSummary merge_sweep(const SweepConfig& config, const fs::path& out_dir) {
  SweepSummary s = summarise_sweep(config, out_dir);
  const fs::path previous = out_dir / "summary.json";
  if (s.finished() == 0 && fs::is_regular_file(previous)) {
    std::size_t before = 0;
    try {
      const nlohmann::json j = read_json(previous);
      if (j.is_object() && j.contains("finished") && j["finished"].is_number_unsigned())
        before = j["finished"].get<std::size_t>();
    } catch (const Error&) {
    }
    if (before > 0)
      throw IoError("merge: 0 of the " + std::to_string(s.cells) + " cells of this config are finished in " +
                    out_dir.string() + " (" + std::to_string(s.stale) +
                    " have a result.json of another config hash or results revision; this build's revision is " +
                    results_revision() + "), but " + previous.string() + " is a merge of " + std::to_string(before) +
                    " finished cells: refusing to replace it with an empty merge (nothing written). Merge with the "
                    "build and config that ran the cells, or run them with this one.");
  }
  write_sweep_report(config, s, out_dir);
  return s;
}

}  // namespace selfmodel
