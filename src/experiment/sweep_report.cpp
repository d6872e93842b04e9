// The sweep report's writers: results.csv, timing.csv, summary.json, report.md and the repro
// claim line, each a function of the SweepSummary the merge computed (sweep_merge.cpp); the
// figures are drawn by sweep_plots.cpp from the same summary.
#include "selfmodel/experiment/sweep_summary.hpp"
#include "experiment/sweep_internal.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/run_dir.hpp"

namespace selfmodel {

namespace fs = std::filesystem;

using namespace sweep_detail;

namespace {

nlohmann::json ci_json(const ConfidenceInterval& ci) { return {num_or_null(ci.lo), num_or_null(ci.hi)}; }

nlohmann::json regression_json(const RegressionFit& g) {
  return {{"n", g.fit.n},
          {"slope", num_or_null(g.fit.slope)},
          {"intercept", num_or_null(g.fit.intercept)},
          {"r2", num_or_null(g.fit.r_squared)},
          {"p_value", num_or_null(g.fit.p_value)},
          {"slope_ci95", ci_json(g.slope_ci)},
          {"r2_ci95", ci_json(g.r2_ci)}};
}

nlohmann::json robot_json(const RobotSummary& r) {
  nlohmann::json rj;
  rj["robot"] = r.robot;
  rj["dof"] = r.dof > 0 ? nlohmann::json(r.dof) : nlohmann::json();  // null: no result gave it
  nlohmann::json arms = nlohmann::json::object();
  for (const auto& [arm, a] : r.arms) {
    nlohmann::json per = nlohmann::json::array();
    for (double x : a.per_seed) per.push_back(num_or_null(x));
    arms[arm] = {{"mean", num_or_null(a.ci.estimate)}, {"ci95", ci_json(a.ci)}, {"seeds", a.seeds}, {"per_seed", per}};
  }
  rj["arms"] = arms;
  rj["reference_return"] = r.reference ? nlohmann::json(*r.reference) : nlohmann::json();
  nlohmann::json further = nlohmann::json::object();
  for (const auto& [arm, by_metric] : r.benefit) {
    nlohmann::json fj;
    for (const auto& [metric, ci] : by_metric) {
      const std::string name = enum_to_string(metric);
      if (arm == "self_model") {
        rj[name] = num_or_null(ci.estimate);
        rj[name + "_ci95"] = ci_json(ci);
      } else {
        fj[name] = num_or_null(ci.estimate);
        fj[name + "_ci95"] = ci_json(ci);
      }
    }
    if (arm != "self_model") further[arm] = fj;
  }
  if (!further.empty()) rj["benefit_by_arm"] = further;
  return rj;
}

nlohmann::json group_json(const GroupSummary& g) {
  nlohmann::json j;
  j["task"] = enum_to_string(g.task);
  j["transitions"] = g.transitions;
  j["robots"] = nlohmann::json::array();
  for (const auto& r : g.robots) j["robots"].push_back(robot_json(r));
  nlohmann::json paper = nlohmann::json::object(), further = nlohmann::json::array();
  for (std::size_t i = 0; i < g.regressions.size(); ++i) {
    const RegressionSummary& r = g.regressions[i];
    if (i == 0) {  // the paper's: self_model on every robot
      for (const auto& [metric, fit] : r.by_metric) paper[enum_to_string(metric)] = regression_json(fit);
      continue;
    }
    nlohmann::json e;
    e["arm"] = r.arm;
    e["axis"] = axis_name(r.axis);
    e["robots"] = r.robots;
    for (const auto& [metric, fit] : r.by_metric) e[enum_to_string(metric)] = regression_json(fit);
    further.push_back(e);
  }
  j["regression"] = paper;
  if (!further.empty()) j["regressions"] = further;
  if (!g.arm_rows.empty()) j["arm_table"] = arm_table_json(g);
  return j;
}

std::string results_csv(const SweepSummary& s) {
  std::ostringstream csv;
  csv << "key,robot,dof,task,transitions,seed,arm,mean_return,ci95_lo,ci95_hi,stddev,episodes,real_training_steps,config_hash\n";
  for (const CellResult& r : s.rows) {
    const SweepCell& c = r.cell;
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%s,%d,%s,%d,%d,%s,%.17g,%.17g,%.17g,%.17g,%d,%lld,%s\n", c.key().c_str(),
                  c.robot.c_str(), c.dof, enum_to_string(c.task).c_str(), c.transitions, c.seed, c.label().c_str(),
                  r.mean_return, r.real_eval.ci95_lo, r.real_eval.ci95_hi, r.real_eval.stddev, r.real_eval.episodes,
                  static_cast<long long>(r.real_training_steps), r.config_hash.c_str());
    csv << line;
  }
  return csv.str();
}

std::string timing_csv(const SweepSummary& s) {
  std::ostringstream timing;
  timing << "key,wall_s,cpu_s\n";
  for (const CellResult& r : s.rows)
    if (r.timing) timing << r.cell.key() << "," << r.timing->wall_s << "," << r.timing->cpu_s << "\n";
  return timing.str();
}

// The Markdown of one (task, |D|): the per-robot table, the regressions, the per-arm table.
void group_markdown(const SweepConfig& config, const GroupSummary& g, std::ostringstream& md) {
  md << "## " << enum_to_string(g.task) << ", |D| = " << g.transitions << "\n\n"
     << "| robot | DoF | R_sm (95% CI) | R_mf (95% CI) | R_rand (95% CI) | R_ref | improvement % (95% CI) | R_sm − R_mf (m) | normalised gain |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const RobotSummary& r : g.robots) {
    auto cell_txt = [&](const std::string& a) {
      auto it = r.arms.find(a);
      if (it == r.arms.end()) return std::string("—");
      const ConfidenceInterval& ci = it->second.ci;
      return fmt(ci.estimate) + " (" + fmt(ci.lo) + ", " + fmt(ci.hi) + ")";
    };
    const BenefitFigures& b = r.figures;
    const ConfidenceInterval& imp_ci = r.benefit.at("self_model").at(BenefitMetric::kImprovementPct);
    md << "| " << r.robot << " | " << (r.dof > 0 ? std::to_string(r.dof) : std::string("n/a")) << " | "
       << cell_txt("self_model") << " | " << cell_txt("model_free") << " | " << cell_txt("random") << " | "
       << (r.reference ? fmt(*r.reference) : std::string("n/a")) << " | " << fmt(b.improvement_pct, 1) << " ("
       << fmt(imp_ci.lo, 1) << ", " << fmt(imp_ci.hi, 1) << ") | " << fmt(b.diff_m) << " | " << fmt(b.normalised_gain)
       << " |\n";
  }
  md << "\nRegression of the benefit on DoF (bootstrap 95% CIs resampling seeds, " << config.bootstrap_resamples
     << " replicates):\n\n| metric | n | slope (95% CI) | intercept | R² (95% CI) | p-value | paper R² |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [metric, rg] : g.regressions.front().by_metric) {
    const LinearFit& f = rg.fit;
    md << "| " << enum_to_string(metric) << " | " << f.n << " | " << fmt(f.slope) << " (" << fmt(rg.slope_ci.lo)
       << ", " << fmt(rg.slope_ci.hi) << ") | " << fmt(f.intercept) << " | " << fmt(f.r_squared) << " ("
       << fmt(rg.r2_ci.lo) << ", " << fmt(rg.r2_ci.hi) << ") | " << fmt(f.p_value, 4) << " | "
       << (metric == BenefitMetric::kImprovementPct ? "0.90" : "—") << " |\n";
  }
  if (g.regressions.size() > 1) {
    md << "\nFurther regressions on DoF (each self-model arm against model_free; axes of `axes`):\n\n"
       << "| arm | robots | metric | n | slope (95% CI) | R² (95% CI) | p-value |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 1; i < g.regressions.size(); ++i) {
      const RegressionSummary& r = g.regressions[i];
      for (const auto& [metric, rg] : r.by_metric)
        md << "| " << r.arm << " | " << axis_name(r.axis) << " | " << enum_to_string(metric) << " | " << rg.fit.n
           << " | " << fmt(rg.fit.slope) << " (" << fmt(rg.slope_ci.lo) << ", " << fmt(rg.slope_ci.hi) << ") | "
           << fmt(rg.fit.r_squared) << " (" << fmt(rg.r2_ci.lo) << ", " << fmt(rg.r2_ci.hi) << ") | "
           << fmt(rg.fit.p_value, 4) << " |\n";
    }
  }
  if (!g.arm_rows.empty()) md << "\n" << arm_table_markdown(g);
  md << "\n";
}

// The claim's conditions as report.md's sentence states them.
std::string claim_text(const ReproOptions& o) {
  std::ostringstream os;
  os << "slope > " << o.min_slope << " and R² ≥ " << o.min_r2;
  if (o.slope_ci_above) os << " and the slope's 95% CI above " << o.min_slope;
  return os.str();
}

}  // namespace

nlohmann::json ReproResult::to_json() const {
  nlohmann::json out;
  out["metric"] = enum_to_string(options.metric);
  out["paper_r2"] = kPaperR2;
  out["enforce"] = options.enforce;
  out["min_r2"] = options.min_r2;
  out["min_slope"] = options.min_slope;
  if (has_group) {
    out["task"] = enum_to_string(task);
    out["transitions"] = transitions;
    out["r2_ci95"] = ci_json(r2_ci);
    out["slope_ci95"] = ci_json(slope_ci);
    if (options.arm != Arm::kSelfModel || options.axis != RobotAxis::kAll) {  // the paper's check keeps its keys
      out["arm"] = arm_name(options.arm);
      out["axis"] = axis_name(options.axis);
    }
  }
  out["slope"] = num_or_null(fit.slope);
  out["r2"] = num_or_null(fit.r_squared);
  out["p_value"] = num_or_null(fit.p_value);
  out["claim_met"] = claim_met;
  nlohmann::json sanity_json = nlohmann::json::array();
  for (const SanityResult& s : sanity) {
    nlohmann::json per = nlohmann::json::array();
    for (double x : s.per_seed) per.push_back(num_or_null(x));
    sanity_json.push_back({{"arm", s.arm},
                           {"versus", "random"},
                           {"robots", s.robots},
                           {"per_seed", per},
                           {"mean_diff", num_or_null(s.ci.estimate)},
                           {"ci95", ci_json(s.ci)},
                           {"met", s.met}});
  }
  out["sanity"] = sanity_json;
  out["sanity_met"] = sanity_met;
  return out;
}

std::string ReproResult::claim_line() const {
  auto num = [](double x) { return std::isfinite(x) ? std::to_string(x) : std::string("n/a"); };
  auto ci = [&](const ConfidenceInterval& c) {
    return has_group ? "[" + num(c.lo) + ", " + num(c.hi) + "]" : std::string("n/a");
  };
  auto yes = [](bool ok) { return ok ? " (yes)" : " (no)"; };
  std::ostringstream os;
  os << "benefit (" << enum_to_string(options.metric);
  if (options.arm != Arm::kSelfModel || options.axis != RobotAxis::kAll)
    os << ", arm " << arm_name(options.arm) << ", axis " << axis_name(options.axis);
  os << ") vs DoF";
  if (has_group) os << " (" << enum_to_string(task) << ", |D| = " << transitions << ")";
  os << ": slope " << num(fit.slope) << " (bootstrap 95% CI " << ci(slope_ci) << "), R^2 " << num(fit.r_squared)
     << " (bootstrap 95% CI " << ci(r2_ci) << "), p " << num(fit.p_value) << "; paper R^2 = 0.90; claim: slope > "
     << options.min_slope << yes(slope_ok) << ", R^2 >= " << options.min_r2 << yes(r2_ok);
  if (options.slope_ci_above) os << ", slope's 95% CI above " << options.min_slope << yes(slope_ci_ok);
  os << ": " << (claim_met ? "met" : "NOT met") << (options.enforce ? "" : " (not enforced)");
  return os.str();
}

nlohmann::json SweepSummary::to_json(const SweepConfig& /*config*/) const {
  nlohmann::json summary;
  summary["paper_r2"] = kPaperR2;
  summary["seeds"] = seeds;
  summary["cells"] = cells;
  summary["finished"] = finished();
  summary["missing"] = missing;
  summary["groups"] = nlohmann::json::array();
  for (const auto& g : groups) summary["groups"].push_back(group_json(g));
  summary["repro"] = repro.to_json();
  return summary;
}

std::string SweepSummary::brief_report(const SweepConfig& config, const std::string& protocol) const {
  auto g4 = [](double x) {
    if (!std::isfinite(x)) return std::string("n/a");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return std::string(buf);
  };
  auto ci = [&](const ConfidenceInterval& c) { return "[" + g4(c.lo) + ", " + g4(c.hi) + "]"; };
  std::ostringstream os;
  os << "protocol: " << protocol << ": ";
  std::map<std::string, int> dof;  // from the results, as the merge reads it
  for (const CellResult& r : rows) dof[r.cell.robot] = r.cell.dof;
  const std::vector<std::string> robots = config.robot_names();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    os << (i ? ", " : "") << robots[i];
    if (dof.count(robots[i])) os << " (" << dof[robots[i]] << ")";
  }
  os << "; seeds " << config.seeds << "; |D|";
  for (int d : config.transitions) os << " " << d;
  os << "; tasks";
  for (TaskName t : config.tasks) os << " " << enum_to_string(t);
  os << "; arms";
  for (const std::string& a : config.arms) os << " " << a;
  os << "; " << config.dyna.ppo.total_steps << " imagined steps; " << finished() << " of " << cells
     << " cells finished\n";
  for (const GroupSummary& g : groups)
    for (const RegressionSummary& rg : g.regressions) {
      os << "benefit of " << rg.arm << " over model_free vs DoF (" << enum_to_string(g.task) << ", |D| = " << g.transitions
         << ", robots: " << axis_name(rg.axis) << ")\n";
      for (const auto& [metric, f] : rg.by_metric)
        os << "  " << enum_to_string(metric) << ": slope " << g4(f.fit.slope) << " " << ci(f.slope_ci) << ", R^2 "
           << g4(f.fit.r_squared) << " " << ci(f.r2_ci) << ", p " << g4(f.fit.p_value) << "\n";
    }
  os << "claim: " << repro.claim_line() << "\n";
  return os.str();
}

void write_sweep_report(const SweepConfig& config, const SweepSummary& s, const fs::path& out_dir) {
  std::ostringstream md;
  md << "# DoF-versus-benefit sweep\n\n"
     << "Seeds 0.." << config.seeds - 1 << ", " << config.eval_episodes
     << " deterministic real evaluation episodes per policy, " << config.episode_steps
     << "-step episodes. Benefit = improvement % = 100 (R_sm − R_mf) / |R_mf| with R the mean real "
        "return over seeds (the paper's \"performance as a percentage of the baseline\"). "
     << s.finished() << " of " << s.cells << " cells finished.\n\n";
  fs::create_directories(out_dir);
  for (const GroupSummary& g : s.groups) {
    group_markdown(config, g, md);
    md << write_sweep_plots(config, g, out_dir);
  }
  const ReproResult& repro = s.repro;
  md << "## Reproduction check\n\nMetric " << enum_to_string(config.repro.metric) << ": slope " << fmt(repro.fit.slope)
     << ", R² " << fmt(repro.fit.r_squared) << " (paper 0.90; claim: " << claim_text(config.repro)
     << "): " << (repro.claim_met ? "met" : "NOT met")
     << (config.repro.enforce ? " (enforced)" : " (repro.enforce is false: reported only)") << ".\n";
  for (const SanityResult& e : repro.sanity)
    md << "\nSanity claim (always enforced): " << e.arm << " above random actions: R_arm − R_rand, mean over "
       << "robots and seeds, " << fmt(e.ci.estimate) << ", bootstrap 95% CI over seeds (" << fmt(e.ci.lo) << ", "
       << fmt(e.ci.hi) << "): " << (e.met ? "met" : "NOT met") << ".\n";
  if (!s.missing.empty()) md << "\n" << s.missing.size() << " cells are missing; see summary.json \"missing\".\n";
  write_atomic(out_dir / "results.csv", results_csv(s));
  write_atomic(out_dir / "timing.csv", timing_csv(s));
  write_json(out_dir / "summary.json", s.to_json(config));
  write_atomic(out_dir / "report.md", md.str());
}

}  // namespace selfmodel
