// The sweep's merge: the finished cells' rows, per-robot benefit with bootstrap CIs, the
// regression on DoF, and the report (results.csv, summary.json, report.md; the SVG figures are
// drawn by sweep_plots.cpp from the PlotGroup filled here).
#include "selfmodel/experiment/sweep.hpp"
#include "experiment/sweep_internal.hpp"

#include <time.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/stats.hpp"

namespace selfmodel {

namespace fs = std::filesystem;

using namespace sweep_detail;

// ---------------------------------------------------------------------------------------------
// Merge

BenefitFigures benefit_figures(const std::vector<double>& sm, const std::vector<double>& mf,
                               const std::vector<double>& rand, std::optional<double> r_ref) {
  auto finite_mean = [](const std::vector<double>& xs) {
    std::vector<double> f;
    for (double x : xs)
      if (std::isfinite(x)) f.push_back(x);
    return f.empty() ? NAN : mean(f);
  };
  BenefitFigures b;
  b.r_sm = finite_mean(sm);
  b.r_mf = finite_mean(mf);
  b.r_rand = finite_mean(rand);
  b.diff_m = b.r_sm - b.r_mf;
  b.improvement_pct = 100.0 * b.diff_m / std::abs(b.r_mf);
  b.normalised_gain = r_ref ? b.diff_m / (*r_ref - b.r_rand) : NAN;
  if (!std::isfinite(b.improvement_pct)) b.improvement_pct = NAN;
  if (!std::isfinite(b.normalised_gain)) b.normalised_gain = NAN;
  return b;
}

namespace {

double metric_of(const BenefitFigures& b, const std::string& m) {
  if (m == "improvement_pct") return b.improvement_pct;
  if (m == "diff_m") return b.diff_m;
  return b.normalised_gain;
}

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
                     const std::vector<std::size_t>& idx, const std::string& metric,
                     const std::string& sm_arm = "self_model") {
  std::vector<double> x, y;
  for (const auto& r : robots) {
    const double v = metric_of(figures_for(r, c, idx, sm_arm), metric);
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

nlohmann::json ci_json(const ConfidenceInterval& ci) { return {num_or_null(ci.lo), num_or_null(ci.hi)}; }

// A regression of one metric of `sm_arm`'s benefit on DoF over `robots`, with bootstrap CIs of
// its slope and R² (the same resamples of the seeds for both, drawn from `rng`).
struct Regression {
  LinearFit fit;
  ConfidenceInterval slope_ci, r2_ci;
  nlohmann::json to_json() const {
    return {{"n", fit.n},
            {"slope", num_or_null(fit.slope)},
            {"intercept", num_or_null(fit.intercept)},
            {"r2", num_or_null(fit.r_squared)},
            {"p_value", num_or_null(fit.p_value)},
            {"slope_ci95", ci_json(slope_ci)},
            {"r2_ci95", ci_json(r2_ci)}};
  }
};

// With `plot`, also the fit, its CIs and the (intercept, slope) of each replicate of the slope's
// bootstrap (the same resamples, replayed from the same stream) for the figure's band.
Regression regress(const std::vector<RobotRows>& robots, const SweepConfig& c, const std::string& metric,
                   const std::string& sm_arm, Rng rng, PlotFit* plot = nullptr) {
  const std::size_t n_seeds = static_cast<std::size_t>(c.seeds);
  std::vector<std::size_t> identity(n_seeds);
  for (std::size_t i = 0; i < n_seeds; ++i) identity[i] = i;
  Regression out;
  out.fit = fit_metric(robots, c, identity, metric, sm_arm);
  Rng r2 = rng;  // the same resamples for R² and slope
  if (plot) {
    Rng r3 = rng;
    for_each_bootstrap_resample(n_seeds, r3, c.bootstrap_resamples, [&](const std::vector<std::size_t>& idx) {
      const LinearFit f = fit_metric(robots, c, idx, metric, sm_arm);
      if (std::isfinite(f.slope) && std::isfinite(f.intercept)) plot->replicates.emplace_back(f.intercept, f.slope);
    });
  }
  out.r2_ci = bootstrap_ci(
      n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(robots, c, idx, metric, sm_arm).r_squared; },
      rng, c.bootstrap_resamples);
  out.slope_ci = bootstrap_ci(
      n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(robots, c, idx, metric, sm_arm).slope; },
      r2, c.bootstrap_resamples);
  if (plot) {
    plot->fit = out.fit;
    plot->slope_ci = out.slope_ci;
    plot->r2_ci = out.r2_ci;
  }
  return out;
}

// The regressions beyond the paper's (self_model on every robot): each further self-model arm
// on every robot, and every self-model arm on each axis of c.axes. Empty if there are none.
// Each regression's fit and replicates also go to plots.fits.
nlohmann::json further_regressions(const std::vector<RobotRows>& rows, const SweepConfig& c,
                                   const Rng& group_rng, std::ostringstream& md, PlotGroup& plots) {
  std::vector<std::pair<std::string, std::vector<std::string>>> subsets{{"", {}}};
  for (const auto& a : c.axes.named()) subsets.push_back(a);
  nlohmann::json out = nlohmann::json::array();
  for (Arm a : c.arms) {
    if (!is_self_model_arm(a)) continue;
    const std::string& arm = arm_name(a);
    for (const auto& [axis, members] : subsets) {
      if (arm == "self_model" && axis.empty()) continue;  // the paper's regression, reported above
      const std::string axis_name = axis.empty() ? "all" : axis;
      std::vector<RobotRows> sub;
      for (const auto& r : rows)
        if (axis.empty() || std::find(members.begin(), members.end(), r.robot) != members.end()) sub.push_back(r);
      nlohmann::json e;
      e["arm"] = arm;
      e["axis"] = axis_name;
      nlohmann::json robots = nlohmann::json::array();
      for (const auto& r : sub) robots.push_back(r.robot);
      e["robots"] = robots;
      for (const char* metric : kMetrics) {
        const Regression g = regress(sub, c, metric, arm, group_rng.derive(arm + "/" + axis_name),
                                     &plots.fits[{arm, axis_name, metric}]);
        e[metric] = g.to_json();
        md << "| " << arm << " | " << axis_name << " | " << metric << " | " << g.fit.n << " | "
           << fmt(g.fit.slope) << " (" << fmt(g.slope_ci.lo) << ", " << fmt(g.slope_ci.hi) << ") | "
           << fmt(g.fit.r_squared) << " (" << fmt(g.r2_ci.lo) << ", " << fmt(g.r2_ci.hi) << ") | "
           << fmt(g.fit.p_value, 4) << " |\n";
      }
      out.push_back(e);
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

}  // namespace

nlohmann::json merge_sweep(const SweepConfig& config, const fs::path& out_dir) {
  config.validate();
  const std::vector<SweepCell> cells = enumerate_cells(config);
  std::ostringstream csv;
  csv << "key,robot,dof,task,data_size,seed,arm,mean_return,ci95_lo,ci95_hi,stddev,episodes,real_training_steps,config_hash\n";
  nlohmann::json missing = nlohmann::json::array();
  // (task, |D|) → robot → rows
  std::map<std::pair<std::string, int>, std::vector<RobotRows>> groups;
  const std::size_t n_seeds = static_cast<std::size_t>(config.seeds);
  for (TaskName task : config.tasks)
    for (int d : config.data_sizes)
      for (const auto& robot : config.robots) {
        RobotRows rr;
        rr.robot = robot;
        for (Arm a : config.arms) rr.per_seed[arm_name(a)] = std::vector<double>(n_seeds, NAN);
        groups[{enum_to_string(task), d}].push_back(rr);  // keyed by name: the report's order
      }
  std::ostringstream timing;
  timing << "key,wall_s,cpu_s\n";
  std::map<std::string, std::pair<int, fs::path>> dof_source;  // robot → (DoF, the first result giving it)
  for (const auto& c : cells) {
    if (cell_state(config, c, out_dir) != CellState::kFinished) {
      missing.push_back(c.key());
      continue;
    }
    const fs::path file = cell_dir(out_dir, c) / "result.json";
    const CellResult r = read_cell_result(file);
    const double m = r.mean_return;
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%s,%d,%s,%d,%d,%s,%.17g,%.17g,%.17g,%.17g,%d,%lld,%s\n", c.key().c_str(),
                  c.robot.c_str(), r.cell.dof, enum_to_string(c.task).c_str(), c.data_size, c.seed, arm_name(c.arm).c_str(), m,
                  r.real_eval.ci95_lo, r.real_eval.ci95_hi, r.real_eval.stddev, r.real_eval.episodes,
                  static_cast<long long>(r.real_training_steps), r.config_hash.c_str());
    csv << line;
    if (r.timing) timing << c.key() << "," << r.timing->wall_s << "," << r.timing->cpu_s << "\n";
    auto known = dof_source.emplace(c.robot, std::make_pair(r.cell.dof, file));
    if (known.first->second.first != r.cell.dof)
      throw FormatError(file.string() + ": key 'dof': " + std::to_string(r.cell.dof) + ", but " +
                        known.first->second.second.string() + " has " + std::to_string(known.first->second.first) +
                        " for robot " + c.robot);
    for (auto& rr : groups[{enum_to_string(c.task), c.data_size}])
      if (rr.robot == c.robot) rr.per_seed[arm_name(c.arm)][static_cast<std::size_t>(c.seed)] = m;
  }
  // Each robot's DoF from its results (every group: the robot is the same body in each).
  for (auto& [k, rows] : groups)
    for (auto& rr : rows) {
      auto it = dof_source.find(rr.robot);
      if (it != dof_source.end()) rr.dof = it->second.first;
    }

  std::vector<std::size_t> identity(n_seeds);
  for (std::size_t i = 0; i < n_seeds; ++i) identity[i] = i;
  const Rng boot_root = Rng(config.seed).derive("bootstrap");

  nlohmann::json summary;
  summary["paper_r2"] = kPaperR2;
  summary["seeds"] = config.seeds;
  summary["cells"] = cells.size();
  summary["finished"] = cells.size() - missing.size();
  summary["missing"] = missing;
  summary["groups"] = nlohmann::json::array();
  std::ostringstream md;
  md << "# DoF-versus-benefit sweep\n\n"
     << "Seeds 0.." << config.seeds - 1 << ", " << config.eval_episodes
     << " deterministic real evaluation episodes per policy, " << config.episode_steps
     << "-step episodes. Benefit = improvement % = 100 (R_sm − R_mf) / |R_mf| with R the mean real "
        "return over seeds (the paper's \"performance as a percentage of the baseline\"). "
     << (cells.size() - missing.size()) << " of " << cells.size() << " cells finished.\n\n";

  for (auto& group : groups) {
    // Not a structured binding: lambdas below capture `rows` (C++17 forbids capturing a binding;
    // clang rejects it, which the fuzzing build needs).
    const auto& gk = group.first;
    auto& rows = group.second;
    const std::string& task = gk.first;
    const int d = gk.second;
    std::sort(rows.begin(), rows.end(), [](const RobotRows& a, const RobotRows& b) {
      if ((a.dof == 0) != (b.dof == 0)) return b.dof == 0;  // robots without results last
      return a.dof != b.dof ? a.dof < b.dof : a.robot < b.robot;
    });
    PlotGroup plots;
    plots.task = task;
    plots.data_size = d;
    nlohmann::json g;
    g["task"] = task;
    g["data_size"] = d;
    g["robots"] = nlohmann::json::array();
    md << "## " << task << ", |D| = " << d << "\n\n"
       << "| robot | DoF | R_sm (95% CI) | R_mf (95% CI) | R_rand (95% CI) | R_ref | improvement % (95% CI) | R_sm − R_mf (m) | normalised gain |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& rr : rows) {
      nlohmann::json rj;
      rj["robot"] = rr.robot;
      rj["dof"] = rr.dof > 0 ? nlohmann::json(rr.dof) : nlohmann::json();  // null: no result gave it
      PlotRobot& pr = plots.robots.emplace_back();
      pr.robot = rr.robot;
      pr.dof = rr.dof;
      nlohmann::json arms = nlohmann::json::object();
      std::map<std::string, ConfidenceInterval> cis;
      for (const auto& [arm, xs] : rr.per_seed) {
        std::vector<double> f;
        for (double x : xs)
          if (std::isfinite(x)) f.push_back(x);
        ConfidenceInterval ci = f.empty() ? ConfidenceInterval{NAN, NAN, NAN, 0.95} : t_confidence_interval(f);
        cis[arm] = ci;
        pr.returns[arm] = ci;
        nlohmann::json per = nlohmann::json::array();
        for (double x : xs) per.push_back(num_or_null(x));
        arms[arm] = {{"mean", num_or_null(ci.estimate)}, {"ci95", ci_json(ci)}, {"seeds", f.size()}, {"per_seed", per}};
      }
      rj["arms"] = arms;
      const BenefitFigures b = figures_for(rr, config, identity);
      const std::optional<double> ref = config.reference.get(rr.robot);
      rj["reference_return"] = ref ? nlohmann::json(*ref) : nlohmann::json();
      rj["improvement_pct"] = num_or_null(b.improvement_pct);
      rj["diff_m"] = num_or_null(b.diff_m);
      rj["normalised_gain"] = num_or_null(b.normalised_gain);
      // Per-robot bootstrap over seeds (paired: the same seed indices for every arm).
      const Rng rb = boot_root.derive("robot").derive(rr.robot + "/" + task + "/d" + std::to_string(d));
      std::map<std::string, ConfidenceInterval> metric_ci;
      for (const char* metric : kMetrics) {
        Rng r = rb;  // the same resamples for every metric
        const ConfidenceInterval mci = bootstrap_ci(
            n_seeds, [&](const std::vector<std::size_t>& idx) { return metric_of(figures_for(rr, config, idx), metric); },
            r, config.bootstrap_resamples);
        metric_ci[metric] = mci;
        rj[std::string(metric) + "_ci95"] = ci_json(mci);
        pr.benefit["self_model"][metric] = {metric_of(b, metric), mci.lo, mci.hi, 0.95};
      }
      const ConfidenceInterval& imp_ci = metric_ci["improvement_pct"];
      // The benefit of each further self-model arm (the same seed resamples as above).
      nlohmann::json further = nlohmann::json::object();
      for (Arm a : config.arms) {
        if (!is_self_model_arm(a) || a == Arm::kSelfModel) continue;
        const std::string& arm = arm_name(a);
        const BenefitFigures fb = figures_for(rr, config, identity, arm);
        nlohmann::json fj;
        for (const char* metric : kMetrics) {
          Rng r = rb;
          const ConfidenceInterval mci = bootstrap_ci(
              n_seeds, [&](const std::vector<std::size_t>& idx) { return metric_of(figures_for(rr, config, idx, arm), metric); },
              r, config.bootstrap_resamples);
          fj[metric] = num_or_null(metric_of(fb, metric));
          fj[std::string(metric) + "_ci95"] = ci_json(mci);
          pr.benefit[arm][metric] = {metric_of(fb, metric), mci.lo, mci.hi, 0.95};
        }
        further[arm] = fj;
      }
      if (!further.empty()) rj["benefit_by_arm"] = further;
      g["robots"].push_back(rj);
      auto cell_txt = [&](const std::string& a) {
        auto it = cis.find(a);
        if (it == cis.end()) return std::string("—");
        return fmt(it->second.estimate) + " (" + fmt(it->second.lo) + ", " + fmt(it->second.hi) + ")";
      };
      md << "| " << rr.robot << " | " << (rr.dof > 0 ? std::to_string(rr.dof) : std::string("n/a")) << " | "
         << cell_txt("self_model") << " | " << cell_txt("model_free")
         << " | " << cell_txt("random") << " | " << (ref ? fmt(*ref) : std::string("n/a")) << " | "
         << fmt(b.improvement_pct, 1) << " (" << fmt(imp_ci.lo, 1) << ", " << fmt(imp_ci.hi, 1) << ") | "
         << fmt(b.diff_m) << " | " << fmt(b.normalised_gain) << " |\n";
    }
    // Regression of each metric on DoF, with bootstrap CIs over seeds.
    nlohmann::json reg = nlohmann::json::object();
    md << "\nRegression of the benefit on DoF (bootstrap 95% CIs resampling seeds, " << config.bootstrap_resamples
       << " replicates):\n\n| metric | n | slope (95% CI) | intercept | R² (95% CI) | p-value | paper R² |\n|---|---|---|---|---|---|---|\n";
    const Rng group_rng = boot_root.derive("regression").derive(task + "/d" + std::to_string(d));
    for (const char* metric : kMetrics) {
      const Regression rg = regress(rows, config, metric, "self_model", group_rng,
                                    &plots.fits[{"self_model", "all", metric}]);
      const LinearFit& f = rg.fit;
      reg[metric] = rg.to_json();
      md << "| " << metric << " | " << f.n << " | " << fmt(f.slope) << " (" << fmt(rg.slope_ci.lo) << ", "
         << fmt(rg.slope_ci.hi) << ") | " << fmt(f.intercept) << " | " << fmt(f.r_squared) << " (" << fmt(rg.r2_ci.lo)
         << ", " << fmt(rg.r2_ci.hi) << ") | " << fmt(f.p_value, 4) << " | "
         << (std::string(metric) == "improvement_pct" ? "0.90" : "—") << " |\n";
    }
    g["regression"] = reg;
    {
      std::ostringstream further_md;
      const nlohmann::json further = further_regressions(rows, config, group_rng, further_md, plots);
      if (!further.empty()) {
        g["regressions"] = further;
        md << "\nFurther regressions on DoF (each self-model arm against model_free; axes of `axes`):\n\n"
           << "| arm | robots | metric | n | slope (95% CI) | R² (95% CI) | p-value |\n|---|---|---|---|---|---|---|\n"
           << further_md.str();
      }
    }
    summary["groups"].push_back(g);
    md << "\n";

    md << write_sweep_plots(config, plots, out_dir);
  }
  const nlohmann::json repro = repro_check(config, summary);
  summary["repro"] = repro;
  auto jnum = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
  md << "## Reproduction check\n\nMetric " << config.repro.metric << ": slope " << fmt(jnum(repro["slope"]))
     << ", R² " << fmt(jnum(repro["r2"])) << " (paper 0.90; claim: slope > " << config.repro.min_slope
     << " and R² ≥ " << config.repro.min_r2 << "): " << (repro["claim_met"].get<bool>() ? "met" : "NOT met")
     << (config.repro.enforce ? " (enforced)" : " (repro.enforce is false: reported only)") << ".\n";
  for (const nlohmann::json& e : repro["sanity"])
    md << "\nSanity claim (always enforced): " << e["arm"].get<std::string>()
       << " above random actions: R_arm − R_rand, mean over robots and seeds, " << fmt(jnum(e["mean_diff"]))
       << ", bootstrap 95% CI over seeds (" << fmt(jnum(e["ci95"][0])) << ", " << fmt(jnum(e["ci95"][1])) << "): "
       << (e["met"].get<bool>() ? "met" : "NOT met") << ".\n";
  if (!missing.empty()) md << "\n" << missing.size() << " cells are missing; see summary.json \"missing\".\n";
  write_atomic(out_dir / "results.csv", csv.str());
  write_atomic(out_dir / "timing.csv", timing.str());
  write_json(out_dir / "summary.json", summary);
  write_atomic(out_dir / "report.md", md.str());
  return summary;
}

namespace {

// One sanity claim of repro_check: `arm` against random actions, per seed the mean over the
// group's robots of the difference of their mean real returns (paired: the same start states).
nlohmann::json above_random_check(const SweepConfig& config, const nlohmann::json& group, const std::string& arm) {
  const std::size_t n_seeds = static_cast<std::size_t>(config.seeds);
  std::vector<double> sum(n_seeds, 0.0);
  int robots = 0;
  auto value = [](const nlohmann::json& per, std::size_t s) {
    return s < per.size() && per[s].is_number() ? per[s].get<double>() : NAN;
  };
  for (const nlohmann::json& r : group["robots"]) {
    if (!r["arms"].contains(arm) || !r["arms"].contains("random")) continue;
    ++robots;
    for (std::size_t s = 0; s < n_seeds; ++s)
      sum[s] += value(r["arms"][arm]["per_seed"], s) - value(r["arms"]["random"]["per_seed"], s);
  }
  nlohmann::json per = nlohmann::json::array();
  std::vector<double> complete;
  for (double x : sum) {
    const double d = robots > 0 ? x / robots : NAN;
    per.push_back(num_or_null(d));
    if (std::isfinite(d)) complete.push_back(d);
  }
  Rng rng = Rng(config.seed).derive("bootstrap").derive("sanity").derive(arm);
  const ConfidenceInterval ci =
      complete.empty() ? ConfidenceInterval{NAN, NAN, NAN, 0.95}
                       : bootstrap_ci(complete, [](const std::vector<double>& xs) { return mean(xs); }, rng,
                                      config.bootstrap_resamples);
  return {{"arm", arm},          {"versus", "random"},        {"robots", robots},
          {"per_seed", per},     {"mean_diff", num_or_null(ci.estimate)},
          {"ci95", ci_json(ci)}, {"met", std::isfinite(ci.lo) && ci.lo > 0.0}};
}

}  // namespace

nlohmann::json repro_check(const SweepConfig& config, const nlohmann::json& summary) {
  nlohmann::json out;
  out["metric"] = config.repro.metric;
  out["paper_r2"] = kPaperR2;
  out["enforce"] = config.repro.enforce;
  out["min_r2"] = config.repro.min_r2;
  out["min_slope"] = config.repro.min_slope;
  double slope = NAN, r2 = NAN, p = NAN, slope_lo = NAN;
  if (summary.contains("groups") && !summary["groups"].empty()) {
    const nlohmann::json& g = summary["groups"][0];
    out["task"] = g["task"];
    out["data_size"] = g["data_size"];
    nlohmann::json m = nlohmann::json::object();
    const std::string axis = config.repro.axis.empty() ? "all" : config.repro.axis;
    const std::string& repro_arm = arm_name(config.repro.arm);
    if (config.repro.arm == Arm::kSelfModel && axis == "all") {
      m = g["regression"][config.repro.metric];
    } else if (g.contains("regressions")) {
      for (const nlohmann::json& e : g["regressions"])
        if (e["arm"] == repro_arm && e["axis"] == axis) m = e[config.repro.metric];
    }
    if (config.repro.arm != Arm::kSelfModel || axis != "all") {  // the paper's check keeps its keys
      out["arm"] = repro_arm;
      out["axis"] = axis;
    }
    auto num = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
    slope = num(m["slope"]);
    r2 = num(m["r2"]);
    p = num(m["p_value"]);
    out["r2_ci95"] = m.value("r2_ci95", nlohmann::json());
    out["slope_ci95"] = m.value("slope_ci95", nlohmann::json());
    if (m.contains("slope_ci95") && m["slope_ci95"].is_array() && m["slope_ci95"][0].is_number())
      slope_lo = m["slope_ci95"][0].get<double>();
  }
  out["slope"] = num_or_null(slope);
  out["r2"] = num_or_null(r2);
  out["p_value"] = num_or_null(p);
  out["claim_met"] = std::isfinite(slope) && std::isfinite(r2) && slope > config.repro.min_slope &&
                     r2 >= config.repro.min_r2 &&
                     (!config.repro.slope_ci_above || (std::isfinite(slope_lo) && slope_lo > config.repro.min_slope));
  nlohmann::json sanity = nlohmann::json::array();
  bool sanity_met = true;
  const bool has_group = summary.contains("groups") && !summary["groups"].empty();
  for (Arm a : config.repro.above_random) {
    const nlohmann::json e =
        has_group ? above_random_check(config, summary["groups"][0], arm_name(a))
                  : nlohmann::json{{"arm", arm_name(a)}, {"versus", "random"}, {"robots", 0}, {"per_seed", nlohmann::json::array()},
                                   {"mean_diff", nullptr}, {"ci95", {nullptr, nullptr}}, {"met", false}};
    sanity_met = sanity_met && e["met"].get<bool>();
    sanity.push_back(e);
  }
  out["sanity"] = sanity;
  out["sanity_met"] = sanity_met;
  return out;
}

}  // namespace selfmodel
