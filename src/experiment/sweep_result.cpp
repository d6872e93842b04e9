// A cell's result as result.json holds it: CellEvaluation from a policy evaluation, and
// CellResult to and from JSON (run_cell writes it, merge_sweep and resume read it back).
#include <cmath>
#include <set>
#include <string>

#include "experiment/sweep_internal.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/experiment/sweep.hpp"

namespace selfmodel {

CellEvaluation CellEvaluation::of(const PolicyEvaluation& evaluation) {
  CellEvaluation e;
  e.episodes = static_cast<int>(evaluation.returns.size());
  e.mean_return = evaluation.ci.estimate;
  e.ci95_lo = evaluation.ci.lo;
  e.ci95_hi = evaluation.ci.hi;
  e.stddev = sample_stddev(evaluation.returns);
  e.returns = evaluation.returns;
  e.lengths = evaluation.lengths;
  return e;
}

namespace {

// result.json writes a non-finite number as null (as PolicyEvaluation::to_json) and reads it
// back as NaN.
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
double number_or_nan(const nlohmann::json& x) { return x.is_number() ? x.get<double>() : NAN; }

}  // namespace

nlohmann::json CellResult::to_json() const {
  nlohmann::json r = details.is_object() ? details : nlohmann::json::object();
  r["key"] = cell.key();
  r["config_hash"] = config_hash;
  r["robot"] = cell.robot;
  r["dof"] = cell.dof;
  r["task"] = enum_to_string(cell.task);
  r["transitions"] = cell.transitions;
  r["seed"] = cell.seed;
  r["arm"] = cell.label();
  if (cell.label() != arm_name(cell.arm)) r["base_arm"] = arm_name(cell.arm);  // a named variant
  r["real_training_steps"] = real_training_steps;
  r["mean_return"] = mean_return;
  r["real_eval"] = {{"episodes", real_eval.episodes},
                    {"mean_return", finite_or_null(real_eval.mean_return)},
                    {"ci95", {finite_or_null(real_eval.ci95_lo), finite_or_null(real_eval.ci95_hi)}},
                    {"stddev", finite_or_null(real_eval.stddev)},
                    {"returns", real_eval.returns},
                    {"lengths", real_eval.lengths}};
  if (timing) r["timing"] = {{"wall_s", timing->wall_s}, {"cpu_s", timing->cpu_s}};
  r["config"] = config;
  return r;
}

CellResult CellResult::from_json(const nlohmann::json& j) {
  static const std::set<std::string> kKnown = {"key", "config_hash", "robot", "dof", "task", "transitions",
                                               "data_size", "seed",
                                               "arm", "base_arm", "real_training_steps", "mean_return",
                                               "real_eval", "timing", "config"};
  CellResult c;
  try {
    c.cell.robot = j.value("robot", std::string());
    c.cell.dof = j.value("dof", 0);
    if (j.contains("task")) {
      const std::string name = j["task"].get<std::string>();
      try {
        c.cell.task = enum_from_string<TaskName>(name);
      } catch (const ConfigError& e) {
        throw FormatError(std::string("cell result: task: ") + e.what());
      }
    }
    // |D| was `data_size` in the result files of earlier builds.
    c.cell.transitions = j.contains("transitions") ? j["transitions"].get<int>() : j.value("data_size", 0);
    c.cell.seed = j.value("seed", 0);
    if (j.contains("arm")) {
      // A named variant keeps its name in `arm` and the arm it runs in `base_arm`.
      const std::string name = j["arm"].get<std::string>();
      const bool variant = j.contains("base_arm");
      const std::string base = variant ? j["base_arm"].get<std::string>() : name;
      const std::optional<Arm> arm = sweep_detail::arm_of(base);
      if (!arm)
        throw FormatError(std::string("cell result: ") + (variant ? "base_arm: " : "arm: ") +
                          sweep_detail::bad_arm_message(base));
      c.cell.arm = *arm;
      c.cell.arm_label = name;
    }
    c.config_hash = j.at("config_hash").get<std::string>();
    c.mean_return = number_or_nan(j.at("mean_return"));
    const nlohmann::json& e = j.at("real_eval");
    c.real_eval.episodes = e.at("episodes").get<int>();
    c.real_eval.mean_return = number_or_nan(e.at("mean_return"));
    c.real_eval.ci95_lo = number_or_nan(e.at("ci95").at(0));
    c.real_eval.ci95_hi = number_or_nan(e.at("ci95").at(1));
    c.real_eval.stddev = number_or_nan(e.at("stddev"));
    if (e.contains("returns")) c.real_eval.returns = e["returns"].get<std::vector<double>>();
    if (e.contains("lengths")) c.real_eval.lengths = e["lengths"].get<std::vector<int>>();
    c.real_training_steps = j.value("real_training_steps", std::int64_t{0});
    if (j.contains("timing"))
      c.timing = CellTiming{number_or_nan(j["timing"].at("wall_s")), number_or_nan(j["timing"].at("cpu_s"))};
    if (j.contains("config")) c.config = j["config"];
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!kKnown.count(it.key())) c.details[it.key()] = it.value();
  } catch (const nlohmann::json::exception& ex) {
    throw FormatError(std::string("cell result: ") + ex.what());
  }
  return c;
}

}  // namespace selfmodel
