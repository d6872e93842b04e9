// The DoF-versus-benefit sweep's configuration and cells: loading and validation, enumeration,
// seeds, each cell's resolved config and hash. The runs are in sweep_run.cpp, the merge and
// report in sweep_merge.cpp.
#include "selfmodel/experiment/sweep.hpp"
#include "experiment/sweep_internal.hpp"

#include <time.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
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
#include "selfmodel/core/svg_plot.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

namespace fs = std::filesystem;

namespace {

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool is_shipped(const std::string& robot) {
  const auto names = shipped_robot_names();
  return std::find(names.begin(), names.end(), robot) != names.end();
}

// The names of enum values, for check_unique.
template <class E>
std::vector<std::string> names_of(const std::vector<E>& values) {
  std::vector<std::string> out;
  for (E v : values) out.push_back(enum_to_string(v));
  return out;
}

void check_unique(const std::vector<std::string>& xs, const std::string& field) {
  std::set<std::string> seen;
  for (const auto& x : xs)
    if (!seen.insert(x).second) throw ConfigError(field + ": '" + x + "' is listed twice");
}

SweepConfig load_from(Config cfg, const std::vector<std::string>& overrides,
                      const std::function<Config(const std::string&)>& load_reference) {
  // The reference file fills `reference` first; the config's own values and --set win.
  cfg.set_all(overrides);
  SweepConfig out;
  if (cfg.has("reference_file")) {
    const std::string f = cfg.scalar("reference_file");
    if (!f.empty()) {
      const Config ref = load_reference(f);
      ref.check_keys("", {"reference"});
      load_options(ref, "reference", out.reference);
    }
  }
  load_options(cfg, "", out);
  out.validate();
  return out;
}

}  // namespace

namespace sweep_detail {

TaskOptions cell_task_options(const SweepConfig& c, const SweepCell& cell) {
  TaskOptions t = c.task;
  t.name = cell.task;
  t.walk.episode_steps = c.episode_steps;
  t.jump.episode_steps = c.episode_steps;
  return t;
}

BulletEnvOptions cell_env_options(const SweepConfig& c, int num_envs) {
  BulletEnvOptions e = c.env;
  e.num_envs = num_envs;
  e.threads = 1;  // a cell is single-threaded: results must not depend on the machine's load
  return e;
}

}  // namespace sweep_detail

using sweep_detail::cell_env_options;
using sweep_detail::cell_task_options;

// ---------------------------------------------------------------------------------------------
// Config

std::optional<double> ReferenceReturns::get(const std::string& robot) const {
  if (robot == "hopper") return hopper;
  if (robot == "walker2d") return walker2d;
  if (robot == "half_cheetah") return half_cheetah;
  if (robot == "ant") return ant;
  if (robot == "quadruped4") return quadruped4;
  if (robot == "quadruped8") return quadruped8;
  if (robot == "quadruped12") return quadruped12;
  if (robot == "humanoid") return humanoid;
  return std::nullopt;
}

std::vector<std::pair<std::string, std::vector<std::string>>> AxesOptions::named() const {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  if (!morphology.empty()) out.emplace_back("morphology", morphology);
  if (!same_body.empty()) out.emplace_back("same_body", same_body);
  return out;
}

void SweepConfig::validate() const {
  selfmodel::validate(*this);
  if (robots.empty()) throw ConfigError("robots: expected at least one robot, found an empty list");
  if (data_sizes.empty()) throw ConfigError("data_sizes: expected at least one |D|, found an empty list");
  if (tasks.empty()) throw ConfigError("tasks: expected at least one task, found an empty list");
  if (arms.empty()) throw ConfigError("arms: expected at least one arm, found an empty list");
  check_unique(robots, "robots");
  check_unique(names_of(tasks), "tasks");
  check_unique(names_of(arms), "arms");
  {
    std::set<int> seen;
    for (int d : data_sizes)
      if (!seen.insert(d).second)
        throw ConfigError("data_sizes: " + std::to_string(d) + " is listed twice");
  }
  for (const auto& r : robots)
    if (!is_shipped(r))
      throw ConfigError("robots: expected a shipped robot name, found '" + r + "'");
  for (TaskName t : tasks)
    if (t != TaskName::kWalk && t != TaskName::kJump)
      throw ConfigError("tasks: expected walk or jump (tasks a self-model can score), found '" +
                        enum_to_string(t) + "'");
  const bool iterative_arm = std::find(arms.begin(), arms.end(), Arm::kSelfModelIterative) != arms.end();
  if (iterative_arm && dyna.iterative.rounds < 1)
    throw ConfigError("dyna.iterative.rounds: the arm self_model_iterative needs at least 1 round, found " +
                      std::to_string(dyna.iterative.rounds));
  for (const auto& [name, members] : axes.named()) {
    if (members.size() < 2)
      throw ConfigError("axes." + name + ": expected at least 2 robots for a regression, found " +
                        std::to_string(members.size()));
    check_unique(members, "axes." + name);
    for (const auto& r : members)
      if (std::find(robots.begin(), robots.end(), r) == robots.end())
        throw ConfigError("axes." + name + ": '" + r + "' is not one of the sweep's robots");
  }
  if (!is_self_model_arm(repro.arm))
    throw ConfigError("repro.arm: expected self_model or self_model_iterative, found '" + arm_name(repro.arm) + "'");
  // (A sweep without the self_model arm stays valid: its paper check then reports no figures.)
  if (repro.arm != Arm::kSelfModel && std::find(arms.begin(), arms.end(), repro.arm) == arms.end())
    throw ConfigError("repro.arm: '" + arm_name(repro.arm) + "' is not one of the sweep's arms");
  for (Arm a : repro.above_random) {
    if (a == Arm::kRandom) throw ConfigError("repro.above_random: 'random' cannot be compared with itself");
    for (Arm need : {a, Arm::kRandom})
      if (std::find(arms.begin(), arms.end(), need) == arms.end())
        throw ConfigError("repro.above_random: '" + arm_name(need) + "' is not one of the sweep's arms");
  }
  if (!repro.axis.empty()) {
    if (repro.axis != "morphology" && repro.axis != "same_body")
      throw ConfigError("repro.axis: expected empty, morphology or same_body, found '" + repro.axis + "'");
    const auto& members = repro.axis == "morphology" ? axes.morphology : axes.same_body;
    if (members.empty())
      throw ConfigError("repro.axis: '" + repro.axis + "' names an axis that axes." + repro.axis + " does not set");
  }
  for (int d : data_sizes) {
    if (d % model_free.num_envs != 0)
      throw ConfigError("data_sizes: |D| = " + std::to_string(d) +
                        " is not a multiple of model_free.num_envs = " +
                        std::to_string(model_free.num_envs) + " (the model-free arm takes exactly |D| real steps)");
    if (d < 2 * episode_steps)
      throw ConfigError("data_sizes: |D| = " + std::to_string(d) + " gives fewer than 2 episodes of " +
                        std::to_string(episode_steps) + " steps (the self-model needs a hold-out episode)");
  }
  if (repro.metric != "improvement_pct" && repro.metric != "diff_m" && repro.metric != "normalised_gain")
    throw ConfigError("repro.metric: expected improvement_pct, diff_m or normalised_gain, found '" +
                      repro.metric + "'");
  env.validate();
  model.validate();
  dyna.validate();
}

SweepConfig load_sweep_config(const fs::path& path, const std::vector<std::string>& overrides) {
  const Config cfg = path.empty() ? Config() : Config::from_file(path);
  const fs::path base = path.empty() ? fs::current_path() : path.parent_path();
  return load_from(cfg, overrides, [&](const std::string& f) {
    const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : base / f;
    if (!fs::exists(p))
      throw ConfigError("reference_file: expected an existing file, found '" + p.string() + "'");
    return Config::from_file(p);
  });
}

SweepConfig load_sweep_config_text(std::string_view yaml, std::string_view source_name,
                                   std::string_view reference_yaml,
                                   const std::vector<std::string>& overrides) {
  const Config cfg = Config::from_string(yaml, source_name);
  const std::string ref(reference_yaml);
  return load_from(cfg, overrides, [&](const std::string& f) {
    if (ref.empty()) throw ConfigError("reference_file '" + f + "': no embedded reference returns");
    return Config::from_string(ref, f);
  });
}

// ---------------------------------------------------------------------------------------------
// Cells

std::string SweepCell::key() const {
  return robot + "/" + enum_to_string(task) + "/d" + std::to_string(data_size) + "/s" + std::to_string(seed) + "/" + arm_name(arm);
}

std::vector<SweepCell> enumerate_cells(const SweepConfig& config) {
  std::vector<SweepCell> cells;
  for (const auto& robot : config.robots) {
    const int dof = load_robot(robot)->num_motors();
    for (TaskName task : config.tasks)
      for (int d : config.data_sizes)
        for (int s = 0; s < config.seeds; ++s)
          for (Arm arm : config.arms) {
            SweepCell c;
            c.index = cells.size();
            c.robot = robot;
            c.dof = dof;
            c.task = task;
            c.data_size = d;
            c.seed = s;
            c.arm = arm;
            cells.push_back(c);
          }
  }
  return cells;
}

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
  r["data_size"] = cell.data_size;
  r["seed"] = cell.seed;
  r["arm"] = arm_name(cell.arm);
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
  static const std::set<std::string> kKnown = {"key", "config_hash", "robot", "dof", "task", "data_size", "seed",
                                               "arm", "real_training_steps", "mean_return", "real_eval",
                                               "timing", "config"};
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
    c.cell.data_size = j.value("data_size", 0);
    c.cell.seed = j.value("seed", 0);
    if (j.contains("arm")) {
      const std::string name = j["arm"].get<std::string>();
      const std::optional<Arm> arm = sweep_detail::arm_of(name);
      if (!arm)
        throw FormatError("cell result: arm: " + sweep_detail::bad_arm_message(name));
      c.cell.arm = *arm;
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

CellSeeds cell_seeds(const SweepConfig& config, const SweepCell& cell) {
  const Rng root(config.seed);
  CellSeeds s;
  s.data = root.derive("data").derive(cell.robot).derive(static_cast<std::uint64_t>(cell.seed)).next_u64();
  s.train = root.derive("train").derive(cell.key()).next_u64();
  s.eval = root.derive("eval").derive(cell.robot + "/" + enum_to_string(cell.task) + "/s" + std::to_string(cell.seed)).next_u64();
  return s;
}

nlohmann::json cell_config_json(const SweepConfig& config, const SweepCell& cell) {
  const CellSeeds s = cell_seeds(config, cell);
  nlohmann::json j;
  j["format"] = 1;
  j["key"] = cell.key();
  j["robot"] = cell.robot;
  j["dof"] = cell.dof;
  j["task"] = to_json(cell_task_options(config, cell));
  j["data_size"] = cell.data_size;
  j["seed"] = cell.seed;
  j["arm"] = arm_name(cell.arm);
  j["config_seed"] = config.seed;
  j["seeds"] = {{"data", s.data}, {"train", s.train}, {"eval", s.eval}};
  j["episode_steps"] = config.episode_steps;
  j["eval_episodes"] = config.eval_episodes;
  j["env"] = to_json(cell_env_options(config, config.eval_episodes));
  if (is_self_model_arm(cell.arm)) {
    SelfModelOptions m = config.model;
    m.transitions = 0;
    j["model"] = to_json(m);
    DynaOptions dyna = config.dyna;
    if (cell.arm == Arm::kSelfModel) dyna.iterative = IterativeOptions();  // plain Dyna ignores it
    j["dyna"] = to_json(dyna);
  } else if (cell.arm == Arm::kModelFree) {
    j["model_free_num_envs"] = config.model_free.num_envs;
    j["ppo"] = to_json(ppo_options_for_budget(cell.data_size, config.model_free.num_envs));
  }
  return j;
}

std::string cell_config_hash(const SweepConfig& config, const SweepCell& cell) {
  return hex16(fnv1a64(cell_config_json(config, cell).dump()));
}

}  // namespace selfmodel
