// The per-arm table of a sweep with named arm variants (the transfer benchmark's and the Dyna
// results' table): for each robot and arm the real return over seeds, the normalised score, the
// paired differences against random actions, model-free PPO and plain Dyna, and the imagined
// return with its gap to the real one; each a mean over seeds with its 95 % Student-t interval
// (core/stats), the normalisation normalised_return.
#include "selfmodel/experiment/sweep_summary.hpp"
#include "experiment/sweep_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace selfmodel {
namespace sweep_detail {
namespace {

constexpr ConfidenceInterval kNone{NAN, NAN, NAN, 0.95};

ConfidenceInterval t_ci(const std::vector<double>& xs) {
  if (xs.empty()) return kNone;
  return t_confidence_interval(xs);
}

// seed → value of one (robot, arm) of the group.
using PerSeed = std::map<int, double>;

// Per seed a − b over the seeds both have.
std::vector<double> paired(const PerSeed& a, const PerSeed& b) {
  std::vector<double> d;
  for (const auto& [seed, x] : a) {
    auto it = b.find(seed);
    if (it != b.end()) d.push_back(x - it->second);
  }
  return d;
}

std::vector<double> values(const PerSeed& xs) {
  std::vector<double> v;
  for (const auto& [seed, x] : xs) v.push_back(x);
  return v;
}

// "m ± h" with 3 decimals (h the interval's half-width), "m" without an interval, "–" without m.
std::string pm(const ConfidenceInterval& ci) {
  char buf[96];
  if (!std::isfinite(ci.estimate)) return "–";
  const double h = 0.5 * (ci.hi - ci.lo);
  if (!std::isfinite(h)) {
    std::snprintf(buf, sizeof buf, "%.3f", ci.estimate);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f ± %.3f", ci.estimate, h);
  }
  return buf;
}

nlohmann::json ci_json(const ConfidenceInterval& ci) {
  return {{"mean", num_or_null(ci.estimate)}, {"ci95", {num_or_null(ci.lo), num_or_null(ci.hi)}}};
}

}  // namespace

std::vector<ArmRow> arm_table(const SweepConfig& config, const GroupSummary& group, const std::vector<CellResult>& rows) {
  // (robot, arm) → seed → real return, imagined return.
  std::map<std::pair<std::string, std::string>, PerSeed> real, imagined;
  for (const CellResult& r : rows) {
    if (r.cell.task != group.task || r.cell.transitions != group.transitions || !std::isfinite(r.mean_return)) continue;
    const auto k = std::make_pair(r.cell.robot, r.cell.label());
    real[k][r.cell.seed] = r.mean_return;
    const nlohmann::json* ie = r.details.contains("imagined_eval") ? &r.details["imagined_eval"] : nullptr;
    if (ie && ie->is_object() && ie->contains("mean_return") && (*ie)["mean_return"].is_number())
      imagined[k][r.cell.seed] = (*ie)["mean_return"].get<double>();
  }
  std::vector<std::string> robots = config.robot_names();
  std::sort(robots.begin(), robots.end());
  std::vector<ArmRow> out;
  for (const std::string& robot : robots) {
    const PerSeed& rnd = real[{robot, "random"}];
    const PerSeed& mf = real[{robot, "model_free"}];
    const PerSeed& plain = real[{robot, "self_model"}];
    const double r_rand = rnd.empty() ? NAN : mean(values(rnd));
    const std::optional<double> r_ref = config.reference.get(robot);
    for (const std::string& arm : config.arms) {
      const PerSeed& xs = real[{robot, arm}];
      if (xs.empty()) continue;
      const Arm kind = config.arm_kind(arm);
      ArmRow row;
      row.robot = robot;
      row.arm = arm;
      row.seeds = static_cast<int>(xs.size());
      row.real = t_ci(values(xs));
      std::vector<double> norm;
      if (!rnd.empty())
        for (const auto& [seed, x] : xs) norm.push_back(normalised_return(x - r_rand, r_rand, r_ref));
      row.normalised = r_ref && !rnd.empty() ? t_ci(norm) : kNone;
      row.minus_random = arm != "random" ? t_ci(paired(xs, rnd)) : kNone;
      row.minus_model_free = arm != "random" && arm != "model_free" ? t_ci(paired(xs, mf)) : kNone;
      row.minus_self_model =
          arm != "random" && arm != "model_free" && arm != "self_model" ? t_ci(paired(xs, plain)) : kNone;
      row.imagined = row.imagined_minus_real = row.imagined_over_real = kNone;
      if (is_self_model_arm(kind)) {
        const PerSeed& im = imagined[{robot, arm}];
        row.imagined = t_ci(values(im));
        row.imagined_minus_real = t_ci(paired(im, xs));
        std::vector<double> ratio;  // only where every seed has an imagined and a positive real return
        for (const auto& [seed, x] : xs) {
          auto it = im.find(seed);
          if (it != im.end() && x > 0) ratio.push_back(it->second / x);
        }
        if (!ratio.empty() && ratio.size() == xs.size()) row.imagined_over_real = t_ci(ratio);
      }
      out.push_back(row);
    }
  }
  return out;
}

std::string arm_table_markdown(const GroupSummary& g) {
  std::ostringstream md;
  md << "Per arm (robots by name; mean over seeds ± the 95% Student-t half-width; normalised score = (R − R_rand) / "
        "(R_ref − R_rand) per seed with R_rand the random arm's mean; differences paired by seed; imagined / real only "
        "where every seed's real return is positive):\n\n"
     << "| robot | \\|D\\| | arm | seeds | real return | normalised score | − random (paired) | − model_free (paired) | "
        "− self_model (paired) | imagined / real | imagined return | imagined − real (paired) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, std::vector<std::pair<std::string, double>>> by_arm;  // arm → (robot, mean normalised)
  std::vector<std::string> arm_order;
  for (const ArmRow& r : g.arm_rows) {
    md << "| " << r.robot << " | " << g.transitions << " | " << r.arm << " | " << r.seeds << " | " << pm(r.real) << " | "
       << pm(r.normalised) << " | " << pm(r.minus_random) << " | " << pm(r.minus_model_free) << " | "
       << pm(r.minus_self_model) << " | " << pm(r.imagined_over_real) << " | " << pm(r.imagined) << " | "
       << pm(r.imagined_minus_real) << " |\n";
    if (!std::isfinite(r.normalised.estimate)) continue;
    if (!by_arm.count(r.arm)) arm_order.push_back(r.arm);
    by_arm[r.arm].emplace_back(r.robot, r.normalised.estimate);
  }
  if (by_arm.empty()) return md.str();
  // Each arm's mean over robots of the robot's mean normalised score, best first.
  std::vector<std::pair<std::string, double>> ranked;
  for (const auto& a : arm_order) {
    double sum = 0;
    for (const auto& [robot, v] : by_arm[a]) sum += v;
    ranked.emplace_back(a, sum / static_cast<double>(by_arm[a].size()));
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  md << "\n| \\|D\\| | arm | mean normalised score over robots | robots |\n|---|---|---|---|\n";
  for (const auto& [arm, v] : ranked) {
    std::string names;
    for (const auto& [robot, x] : by_arm[arm]) names += (names.empty() ? "" : ", ") + robot;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    md << "| " << g.transitions << " | " << arm << " | " << buf << " | " << names << " |\n";
  }
  return md.str();
}

nlohmann::json arm_table_json(const GroupSummary& g) {
  nlohmann::json out = nlohmann::json::array();
  for (const ArmRow& r : g.arm_rows)
    out.push_back({{"robot", r.robot},
                   {"arm", r.arm},
                   {"seeds", r.seeds},
                   {"real", ci_json(r.real)},
                   {"normalised", ci_json(r.normalised)},
                   {"minus_random", ci_json(r.minus_random)},
                   {"minus_model_free", ci_json(r.minus_model_free)},
                   {"minus_self_model", ci_json(r.minus_self_model)},
                   {"imagined", ci_json(r.imagined)},
                   {"imagined_minus_real", ci_json(r.imagined_minus_real)},
                   {"imagined_over_real", ci_json(r.imagined_over_real)}});
  return out;
}

}  // namespace sweep_detail
}  // namespace selfmodel
