// The sweep report's figures (write_sweep_plots): for each axis, the benefit of every self-model
// arm against DoF (one figure per metric) and the real returns per arm per robot, drawn from the
// GroupSummary that the merge computed. Pure functions of that data: same results, same bytes.
#include "experiment/sweep_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <system_error>

#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel::sweep_detail {
namespace {

namespace fs = std::filesystem;

const char* const kArmColors[] = {"#1f77b4", "#9467bd", "#ff7f0e", "#2ca02c"};  // enum_names(Arm) order
constexpr int kBandPoints = 41;        // x samples of a fitted line's band
constexpr double kPadding = 0.06;      // of the data range at each end: no bar or label at the edge
constexpr double kBenefitDodge = 0.025;  // x offset between the points at one DoF, of the DoF span
constexpr double kReturnsDodge = 0.16;   // x offset between the arms of one robot (categories 1 apart)

// A slope or CI bound for the legend: 3 decimals from 1 up, else 3 significant digits (a
// normalised gain's slope is often ~1e-4, which 3 decimals would show as 0.000).
std::string legend_num(double x) {
  if (!std::isfinite(x) || x == 0 || std::abs(x) >= 1) return fmt(x);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

const char* const kVariantColors[] = {"#d62728", "#8c564b", "#e377c2", "#17becf", "#bcbd22"};  // c.variants order

std::string arm_color(const SweepConfig& c, const std::string& arm) {
  const EnumNames<Arm>& names = enum_names(Arm{});
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].second == arm) return kArmColors[i % std::size(kArmColors)];
  for (std::size_t i = 0; i < c.variants.size(); ++i)
    if (c.variants[i].name == arm) return kVariantColors[i % std::size(kVariantColors)];
  return "#7f7f7f";
}

RobotAxis axis_of(const std::string& axis) {
  return axis == "morphology" ? RobotAxis::kMorphology : axis == "same_body" ? RobotAxis::kSameBody : RobotAxis::kAll;
}

// The robots of an axis (members empty: every robot) that have results, in the group's order.
std::vector<const RobotSummary*> axis_robots(const GroupSummary& g, const std::vector<std::string>& members) {
  std::vector<const RobotSummary*> out;
  for (const RobotSummary& r : g.robots)
    if (r.dof > 0 && (members.empty() || std::find(members.begin(), members.end(), r.robot) != members.end()))
      out.push_back(&r);
  return out;
}

std::string metric_y_label(BenefitMetric m) {
  return m == BenefitMetric::kImprovementPct ? "improvement over model-free PPO (%)"
         : m == BenefitMetric::kDiffM        ? "R_sm - R_mf (m)"
                                             : "(R_sm - R_mf) / (R_ref - R_rand)";
}

std::string benefit_file(BenefitMetric metric, const std::string& stem) {
  return (metric == BenefitMetric::kImprovementPct ? "benefit_vs_dof_" : "benefit_" + enum_to_string(metric) + "_vs_dof_") +
         stem + ".svg";
}

std::string group_title(const GroupSummary& g, const std::string& axis) {
  return enum_to_string(g.task) + ", |D| = " + std::to_string(g.transitions) + (axis == "all" ? "" : ", " + axis + " axis");
}

// The pointwise 95 % band of the fitted line at each x: the fitted value ± 1.96 bootstrap
// standard errors, the standard deviation of the replicates' lines intercept + slope·x there.
// Symmetric about the line, so it always contains it (a percentile band need not: with a few
// seeds and a ratio metric the replicates' lines can all lie on one side). NaN with fewer than
// 2 replicates.
void fit_band(const LinearFit& fit, const std::vector<std::pair<double, double>>& reps,
              const std::vector<double>& xs, std::vector<double>& lo, std::vector<double>& hi) {
  constexpr double kZ = 1.959963984540054;  // the standard normal's 97.5 % quantile
  lo.assign(xs.size(), NAN);
  hi.assign(xs.size(), NAN);
  if (reps.size() < 2) return;
  std::vector<double> at(reps.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    for (std::size_t r = 0; r < reps.size(); ++r) at[r] = reps[r].first + reps[r].second * xs[k];
    const double y = fit.intercept + fit.slope * xs[k], se = sample_stddev(at);
    lo[k] = y - kZ * se;
    hi[k] = y + kZ * se;
  }
}

// Benefit of each self-model arm against DoF for one axis and metric; false (nothing written)
// if no robot of the axis has a finite value.
bool benefit_plot(const SweepConfig& c, const GroupSummary& g, const std::string& axis,
                  const std::vector<const RobotSummary*>& robots, BenefitMetric metric, const fs::path& file) {
  const std::vector<std::string> arms = c.self_model_arms();
  auto value = [&](const RobotSummary& r, const std::string& arm) {
    auto a = r.benefit.find(arm);
    if (a == r.benefit.end()) return ConfidenceInterval{NAN, NAN, NAN, 0.95};
    auto m = a->second.find(metric);
    return m == a->second.end() ? ConfidenceInterval{NAN, NAN, NAN, 0.95} : m->second;
  };
  // The robots with a point, and how many share each DoF (their points are set side by side).
  std::vector<const RobotSummary*> shown;
  for (const RobotSummary* r : robots)
    if (std::any_of(arms.begin(), arms.end(), [&](const std::string& a) { return std::isfinite(value(*r, a).estimate); }))
      shown.push_back(r);
  if (shown.empty()) return false;
  const double span = std::max(4.0, static_cast<double>(shown.back()->dof - shown.front()->dof));
  const double dodge = kBenefitDodge * span;
  std::vector<SvgSeries> series;
  SvgPlotOptions po;
  std::vector<std::pair<double, double>> label_at(shown.size(), {NAN, NAN});  // the rightmost point of each robot
  for (std::size_t a = 0; a < arms.size(); ++a) {
    SvgSeries s;
    s.label = arms[a] + " (95% bootstrap CI over seeds)";
    s.color = arm_color(c, arms[a]);
    s.markers = true;
    s.line = false;
    double xa = INFINITY, xb = -INFINITY;  // the DoF range of this arm's points: the fit's
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const RobotSummary& r = *shown[i];
      const ConfidenceInterval v = value(r, arms[a]);
      if (!std::isfinite(v.estimate)) continue;
      std::size_t same = 0, before = 0;  // robots at this DoF, and those of them listed before r
      for (std::size_t j = 0; j < shown.size(); ++j)
        if (shown[j]->dof == r.dof) {
          ++same;
          before += j < i;
        }
      const double slots = static_cast<double>(same * arms.size());
      const double slot = static_cast<double>(before * arms.size() + a);
      const double x = r.dof + (slot - 0.5 * (slots - 1)) * dodge;
      s.x.push_back(x);
      s.y.push_back(v.estimate);
      s.y_lo.push_back(v.lo);
      s.y_hi.push_back(v.hi);
      label_at[i] = {x, v.estimate};
      xa = std::min(xa, static_cast<double>(r.dof));
      xb = std::max(xb, static_cast<double>(r.dof));
    }
    series.push_back(s);
    const RegressionSummary* reg = g.regression(arms[a], axis_of(axis));
    if (!reg || !std::isfinite(reg->by_metric.at(metric).fit.slope) || !(xb > xa)) continue;
    const RegressionFit& pf = reg->by_metric.at(metric);
    std::vector<double> xs(kBandPoints), lo, hi;
    for (int k = 0; k < kBandPoints; ++k) xs[k] = xa + (xb - xa) * k / (kBandPoints - 1);
    fit_band(pf.fit, pf.replicates, xs, lo, hi);
    po.bands.push_back({"", xs, lo, hi, s.color, 0.15});
    series.push_back({arms[a] + " fit: slope " + legend_num(pf.fit.slope) + " per DoF (95% CI " +
                          legend_num(pf.slope_ci.lo) + ", " + legend_num(pf.slope_ci.hi) + "), R² " +
                          fmt(pf.fit.r_squared, 2) +
                          (metric == BenefitMetric::kImprovementPct ? " (paper 0.90)" : ""),
                      {xa, xb},
                      {pf.fit.intercept + pf.fit.slope * xa, pf.fit.intercept + pf.fit.slope * xb},
                      s.color,
                      false});
  }
  for (std::size_t i = 0; i < shown.size(); ++i)
    po.point_labels.push_back({label_at[i].first, label_at[i].second, shown[i]->robot});
  po.title = "Benefit of the self-model vs DoF (" + group_title(g, axis) + ")";
  po.subtitle = "bars: 95% bootstrap CI over seeds; shaded: fit ± 1.96 bootstrap SE (the slope CI's resamples)";
  po.x_label = "degrees of freedom";
  po.y_label = metric_y_label(metric);
  po.hlines = {{0.0, "no benefit"}};
  po.width = 720;
  po.height = 480;
  po.x_padding = po.y_padding = kPadding;
  po.legend_above = true;
  write_svg_line_plot(file, series, po);
  return true;
}

// Real returns per arm (side by side) per robot (categories in DoF order).
void returns_plot(const SweepConfig& c, const GroupSummary& g, const std::string& axis,
                  const std::vector<const RobotSummary*>& robots, const fs::path& file) {
  std::vector<std::string> arms;  // enum order, as the colours, then the variants in config order
  for (const auto& [arm, name] : enum_names(Arm{}))
    if (std::find(c.arms.begin(), c.arms.end(), name) != c.arms.end()) arms.push_back(name);
  for (const auto& a : c.arms)
    if (c.variant(a)) arms.push_back(a);
  SvgPlotOptions po;
  for (const RobotSummary* r : robots) po.x_categories.push_back(r->robot + "\n" + std::to_string(r->dof) + " DoF");
  std::vector<SvgSeries> series;
  for (std::size_t a = 0; a < arms.size(); ++a) {
    SvgSeries s;
    s.label = arms[a];
    s.color = arm_color(c, arms[a]);
    s.markers = true;
    s.line = false;
    const double off = (static_cast<double>(a) - 0.5 * static_cast<double>(arms.size() - 1)) * kReturnsDodge;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      auto it = robots[k]->arms.find(arms[a]);
      const ConfidenceInterval ci = it == robots[k]->arms.end() ? ConfidenceInterval{NAN, NAN, NAN, 0.95} : it->second.ci;
      s.x.push_back(static_cast<double>(k) + off);
      s.y.push_back(ci.estimate);
      s.y_lo.push_back(ci.lo);
      s.y_hi.push_back(ci.hi);
    }
    series.push_back(s);
  }
  po.title = "Real return per arm (" + group_title(g, axis) + ")";
  po.subtitle = "mean over seeds of each policy's mean return; bars: 95% Student-t CI over seeds";
  po.x_label = "robot (in order of DoF)";
  po.y_label = "return (m walked)";
  po.width = std::max(640, 110 + 95 * static_cast<int>(robots.size()));
  po.height = 440;
  po.y_padding = kPadding;
  po.legend_above = true;
  write_svg_line_plot(file, series, po);
}

}  // namespace

std::string write_sweep_plots(const SweepConfig& config, const GroupSummary& group, const fs::path& out_dir) {
  std::vector<std::pair<std::string, std::vector<std::string>>> axes{{"all", {}}};
  for (const auto& a : config.axes.named()) axes.push_back(a);
  std::ostringstream md;
  md << "Figures, one set per axis. Benefit vs DoF: each self-model arm's benefit over model_free, every point "
        "labelled by its robot (points at one DoF side by side), bars the 95% bootstrap CI over seeds, the "
        "least-squares line on DoF with its pointwise 95% band: at each DoF the fitted value ± 1.96 bootstrap "
        "standard errors, the standard deviation of the lines fitted to the same bootstrap resamples of the seeds "
        "as the slope's CI. Returns: the mean real return "
        "per arm per robot, robots in order of DoF, bars the 95% Student-t CI over seeds.\n\n"
     << "| axis | robots | benefit vs DoF | returns |\n|---|---|---|---|\n";
  const std::string stem = enum_to_string(group.task) + "_d" + std::to_string(group.transitions);
  for (const auto& [axis, members] : axes) {
    const std::vector<const RobotSummary*> robots = axis_robots(group, members);
    const std::string axis_stem = stem + (axis == "all" ? "" : "_" + axis);
    std::string names, benefit;
    for (const RobotSummary* r : robots) names += (names.empty() ? "" : ", ") + r->robot;
    for (const auto& [metric, metric_name] : enum_names(BenefitMetric{})) {
      const std::string f = benefit_file(metric, axis_stem);
      if (benefit_plot(config, group, axis, robots, metric, out_dir / f)) {
        benefit += (benefit.empty() ? "`" : ", `") + f + "` (" + metric_name + ")";
      } else {  // not a figure of these results: one left by an earlier merge would mislead
        std::error_code ignored;
        fs::remove(out_dir / f, ignored);
      }
    }
    const std::string rf = "returns_" + axis_stem + ".svg";
    returns_plot(config, group, axis, robots, out_dir / rf);
    md << "| " << axis << " | " << (names.empty() ? "none with results" : names) << " | "
       << (benefit.empty() ? "no finite benefit" : benefit) << " | `" << rf << "` |\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace selfmodel::sweep_detail
