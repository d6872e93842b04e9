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


// "a, b, c".
std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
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

// The `variants` mapping: name → {arm: <base arm>, set: {dotted.key: value, ...}}.
std::vector<ArmVariant> read_variants(const Config& cfg) {
  std::vector<ArmVariant> out;
  if (!cfg.has("variants")) return out;
  if (!cfg.is_section("variants"))
    throw ConfigError("variants: expected a mapping of arm names to {arm, set}, at " + cfg.origin("variants").describe());
  const std::vector<Config::Entry> entries = cfg.entries();
  for (const auto& name : cfg.keys("variants")) {
    const std::string p = "variants." + name;
    if (!cfg.is_section(p))
      throw ConfigError(p + ": expected {arm: <base arm>, set: {key: value}}, at " + cfg.origin(p).describe());
    cfg.check_keys(p, {"arm", "set"});
    if (!cfg.has(p + ".arm"))
      throw ConfigError(p + ".arm: expected the base arm (self_model, self_model_iterative, model_free or random), "
                        "found none, at " + cfg.origin(p).describe());
    ArmVariant v;
    v.name = name;
    const std::string base = cfg.scalar(p + ".arm");
    const std::optional<Arm> arm = sweep_detail::arm_of(base);
    if (!arm) throw ConfigError(p + ".arm: " + sweep_detail::bad_arm_message(base) + ", at " + cfg.origin(p + ".arm").describe());
    v.arm = *arm;
    if (cfg.has(p + ".set") && !cfg.is_section(p + ".set"))
      throw ConfigError(p + ".set: expected a mapping of dotted keys to values, at " + cfg.origin(p + ".set").describe());
    const std::string prefix = p + ".set.";
    for (const auto& e : entries)
      if (e.path.compare(0, prefix.size(), prefix) == 0) v.set.push_back(e.path.substr(prefix.size()) + "=" + e.value);
    out.push_back(std::move(v));
  }
  return out;
}

// The `reference` mapping (robot: R_ref or null) of `cfg` into `out`: a number sets the
// robot's R_ref, null removes it.
void read_reference(const Config& cfg, ReferenceReturns& out) {
  if (!cfg.has("reference")) return;
  if (!cfg.is_section("reference"))
    throw ConfigError("reference: expected a mapping of robot names to R_ref (or null), at " +
                      cfg.origin("reference").describe());
  detail::OptionLoader loader(cfg, "reference");
  for (const std::string& robot : cfg.keys("reference")) {
    std::optional<double> value;
    loader(robot, value, "R_ref of the robot (null: unavailable)");
    if (value) out.values[robot] = *value;
    else out.values.erase(robot);
  }
}

// |D| was `data_sizes` in the sweep configs of earlier builds (and in sweep.yaml files they
// wrote): the file's key and --set data_sizes=... are read as `transitions`, with a warning.
void read_deprecated_keys(Config& cfg, const std::vector<std::string>& overrides) {
  cfg.rename_deprecated("data_sizes", "transitions");
  for (const std::string& a : overrides) {
    const std::string key = a.substr(0, a.find('='));
    if (key != "data_sizes") {
      cfg.set(a);
      continue;
    }
    log_warn("--set " + a + ": 'data_sizes' is deprecated, read as 'transitions' (rename it)");
    cfg.set("transitions" + a.substr(key.size()), "--set " + a);
  }
}

// `robot_base`: the directory relative robot paths are taken from (the config file's).
SweepConfig load_from(Config cfg, const std::vector<std::string>& overrides, const fs::path& robot_base,
                      const std::function<Config(const std::string&)>& load_reference) {
  // The reference file fills `reference` first; the config's own values and --set win.
  read_deprecated_keys(cfg, overrides);
  SweepConfig out;
  if (cfg.has("reference_file")) {
    const std::string f = cfg.scalar("reference_file");
    if (!f.empty()) {
      const Config ref = load_reference(f);
      ref.check_keys("", {"reference"});
      read_reference(ref, out.reference);
    }
  }
  read_reference(cfg, out.reference);
  cfg.erase("reference");  // read above: the reflection has no mappings
  std::vector<ArmVariant> variants = read_variants(cfg);
  cfg.erase("variants");  // read above: the reflection has no mappings
  load_options(cfg, "", out);
  out.variants = std::move(variants);
  for (std::string& r : out.robots)
    if (is_robot_path(r) && fs::path(r).is_relative()) r = fs::absolute(robot_base / r).lexically_normal().string();
  for (std::size_t i = 0; i < out.arms.size(); ++i)  // named here, where the file position is known
    if (!sweep_detail::arm_of(out.arms[i]) && !out.variant(out.arms[i]))
      throw ConfigError("arms[" + std::to_string(i) +
                        "]: expected one of {self_model, self_model_iterative, model_free, random} or a name of "
                        "variants, found \"" + out.arms[i] + "\" at " + cfg.origin("arms").describe());
  out.validate();
  return out;
}

// The sections an arm may overlay.
constexpr const char* kArmSections[] = {"env", "task", "model", "dyna", "model_free"};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Config

std::optional<double> ReferenceReturns::get(const std::string& robot) const {
  const auto it = values.find(robot);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::string reference_yaml(const ReferenceReturns& reference) {
  if (reference.values.empty()) return "";
  std::string out = "\n# R_ref per robot: model-free PPO at 1M real steps (a robot absent: unavailable)\nreference:\n";
  for (const auto& [robot, value] : reference.values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    out += "  " + robot + ": " + buf + "\n";
  }
  return out;
}

std::string sweep_yaml(const SweepConfig& config) {
  SweepConfig resolved = config;
  resolved.reference_file.clear();  // its values are inlined in `reference`
  return to_yaml(resolved) + reference_yaml(resolved.reference) + variants_yaml(resolved.variants);
}

std::vector<std::pair<std::string, std::vector<std::string>>> AxesOptions::named() const {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  if (!morphology.empty()) out.emplace_back("morphology", morphology);
  if (!same_body.empty()) out.emplace_back("same_body", same_body);
  return out;
}

const std::vector<std::string>& AxesOptions::members(RobotAxis axis) const {
  static const std::vector<std::string> kEvery;
  return axis == RobotAxis::kMorphology ? morphology : axis == RobotAxis::kSameBody ? same_body : kEvery;
}

std::string axis_name(RobotAxis axis) {
  return axis == RobotAxis::kMorphology ? "morphology" : axis == RobotAxis::kSameBody ? "same_body" : "all";
}

const ArmVariant* SweepConfig::variant(const std::string& name) const {
  for (const auto& v : variants)
    if (v.name == name) return &v;
  return nullptr;
}

Arm SweepConfig::arm_kind(const std::string& name) const {
  if (const std::optional<Arm> a = sweep_detail::arm_of(name)) return *a;
  if (const ArmVariant* v = variant(name)) return v->arm;
  throw ConfigError("arms: '" + name + "' is neither a base arm (self_model, self_model_iterative, model_free, "
                    "random) nor a name of `variants`");
}

ArmSettings SweepConfig::arm_settings(const std::string& name) const {
  ArmSettings s{env, task, model, dyna, model_free};
  const ArmVariant* v = variant(name);
  if (!v || v->set.empty()) return s;
  // The overlays go through the config machinery (as --set would), so that a variant's values
  // are parsed, range-checked and refused with the key's name exactly as the config's own.
  const std::string where = "variants." + name + ".set";
  Config c = Config::from_string(to_yaml(env, "env") + to_yaml(task, "task") + to_yaml(model, "model") +
                                     to_yaml(dyna, "dyna") + to_yaml(model_free, "model_free"),
                                 where);
  for (const auto& a : v->set) {
    const std::string key = a.substr(0, a.find('='));
    const std::string section = key.substr(0, key.find('.'));
    if (std::find(std::begin(kArmSections), std::end(kArmSections), section) == std::end(kArmSections) ||
        key == section)
      throw ConfigError(where + ": '" + key + "' is not a per-arm setting (expected a key under env, task, model, "
                        "dyna or model_free)");
    c.set(a, where + " (" + a + ")");
  }
  load_options(c, "env", s.env);
  load_options(c, "task", s.task);
  load_options(c, "model", s.model);
  load_options(c, "dyna", s.dyna);
  load_options(c, "model_free", s.model_free);
  try {
    s.env.validate();
    s.model.validate();
    s.dyna.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(where + ": " + e.what());
  }
  return s;
}

std::vector<std::string> SweepConfig::self_model_arms() const {
  std::vector<std::string> out;
  for (const auto& a : arms)
    if (is_self_model_arm(arm_kind(a))) out.push_back(a);
  return out;
}

std::string variants_yaml(const std::vector<ArmVariant>& variants) {
  if (variants.empty()) return "";
  std::string out =
      "\n# Named arms: a base arm run with overlays (dotted keys) of env, task, model, dyna, model_free\nvariants:\n";
  for (const auto& v : variants) {
    out += "  " + v.name + ":\n    arm: " + arm_name(v.arm) + "\n    set:" + (v.set.empty() ? " {}\n" : "\n");
    for (const auto& a : v.set) {
      const std::size_t eq = a.find('=');
      out += "      " + a.substr(0, eq) + ": " + a.substr(eq + 1) + "\n";
    }
  }
  return out;
}

namespace {

bool valid_arm_name(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!(std::islower(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '_'))
      return false;
  return true;
}

// The arms and variants of a config: names, base arms, settings per arm.
void validate_arms(const SweepConfig& c) {
  if (c.arms.empty()) throw ConfigError("arms: expected at least one arm, found an empty list");
  check_unique(c.arms, "arms");
  std::set<std::string> names;
  for (const auto& v : c.variants) {
    if (!valid_arm_name(v.name))
      throw ConfigError("variants: expected an arm name of lower-case letters, digits and '_', found '" + v.name + "'");
    if (sweep_detail::arm_of(v.name))
      throw ConfigError("variants." + v.name + ": the name of a base arm cannot name a variant");
    if (!names.insert(v.name).second) throw ConfigError("variants: '" + v.name + "' is defined twice");
  }
  for (const auto& a : c.arms) {
    const Arm kind = c.arm_kind(a);  // throws for an unknown name
    const ArmSettings s = c.arm_settings(a);
    if (kind == Arm::kSelfModelIterative && s.dyna.iterative.rounds < 1)
      throw ConfigError("dyna.iterative.rounds: the arm " + a + " (self_model_iterative) needs at least 1 round, found " +
                        std::to_string(s.dyna.iterative.rounds));
    if (kind != Arm::kModelFree) continue;
    for (int d : c.transitions)
      if (d % s.model_free.num_envs != 0)
        throw ConfigError("transitions: |D| = " + std::to_string(d) + " is not a multiple of model_free.num_envs = " +
                          std::to_string(s.model_free.num_envs) + (a == "model_free" ? "" : " of arm " + a) +
                          " (the model-free arm takes exactly |D| real steps)");
  }
}

}  // namespace

void SweepConfig::validate() const {
  selfmodel::validate(*this);
  if (robots.empty()) throw ConfigError("robots: expected at least one robot, found an empty list");
  if (transitions.empty()) throw ConfigError("transitions: expected at least one |D|, found an empty list");
  if (tasks.empty()) throw ConfigError("tasks: expected at least one task, found an empty list");
  check_unique(robots, "robots");
  check_unique(names_of(tasks), "tasks");
  {
    std::set<int> seen;
    for (int d : transitions)
      if (!seen.insert(d).second)
        throw ConfigError("transitions: " + std::to_string(d) + " is listed twice");
  }
  check_unique(robot_names(), "robots (by name)");
  for (const auto& r : robots) {
    if (is_robot_path(r) ? !fs::is_regular_file(r) : !shipped_robot_file(r))
      throw ConfigError("robots: expected a shipped robot name (one of " + join_names(shipped_robot_names()) +
                        ") or the path of a robot .yaml or .urdf file, found '" + r + "'" +
                        (is_robot_path(r) ? " (no such file)" : ""));
  }
  for (TaskName t : tasks)
    if (t != TaskName::kWalk && t != TaskName::kJump)
      throw ConfigError("tasks: expected walk or jump (tasks a self-model can score), found '" +
                        enum_to_string(t) + "'");
  for (const auto& [name, members] : axes.named()) {
    if (members.size() < 2)
      throw ConfigError("axes." + name + ": expected at least 2 robots for a regression, found " +
                        std::to_string(members.size()));
    check_unique(members, "axes." + name);
    for (const auto& r : members)
      if (const std::vector<std::string> names = robot_names(); std::find(names.begin(), names.end(), r) == names.end())
        throw ConfigError("axes." + name + ": '" + r + "' is not one of the sweep's robots");
  }
  validate_arms(*this);
  if (!is_self_model_arm(repro.arm))
    throw ConfigError("repro.arm: expected self_model or self_model_iterative, found '" + arm_name(repro.arm) + "'");
  // (A sweep without the self_model arm stays valid: its paper check then reports no figures.)
  if (repro.arm != Arm::kSelfModel && std::find(arms.begin(), arms.end(), arm_name(repro.arm)) == arms.end())
    throw ConfigError("repro.arm: '" + arm_name(repro.arm) + "' is not one of the sweep's arms");
  for (const std::string& a : repro.above_random) {
    if (a == "random") throw ConfigError("repro.above_random: 'random' cannot be compared with itself");
    for (const std::string& need : {a, std::string("random")})
      if (std::find(arms.begin(), arms.end(), need) == arms.end())
        throw ConfigError("repro.above_random: '" + need + "' is not one of the sweep's arms");
  }
  if (repro.axis != RobotAxis::kAll && axes.members(repro.axis).empty())
    throw ConfigError("repro.axis: '" + axis_name(repro.axis) + "' names an axis that axes." + axis_name(repro.axis) +
                      " does not set");
  for (int d : transitions)
    if (d < 2 * episode_steps)
      throw ConfigError("transitions: |D| = " + std::to_string(d) + " gives fewer than 2 episodes of " +
                        std::to_string(episode_steps) + " steps (the self-model needs a hold-out episode)");
  env.validate();
  model.validate();
  dyna.validate();
}

SweepConfig load_sweep_config(const fs::path& path, const std::vector<std::string>& overrides) {
  const Config cfg = path.empty() ? Config() : Config::from_file(path);
  const fs::path base = path.empty() ? fs::current_path() : path.parent_path();
  return load_from(cfg, overrides, base, [&](const std::string& f) {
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
  return load_from(cfg, overrides, fs::current_path(), [&](const std::string& f) {
    if (ref.empty()) throw ConfigError("reference_file '" + f + "': no embedded reference returns");
    return Config::from_string(ref, f);
  });
}

// ---------------------------------------------------------------------------------------------
// Cells

const std::string& SweepCell::robot_source() const { return robot_file.empty() ? robot : robot_file; }

bool is_robot_path(const std::string& entry) {
  const std::string ext = fs::path(entry).extension().string();
  return entry.find('/') != std::string::npos || ext == ".yaml" || ext == ".yml" || ext == ".urdf";
}

std::string robot_label(const std::string& entry) {
  return is_robot_path(entry) ? fs::path(entry).stem().string() : entry;
}

std::vector<std::string> SweepConfig::robot_names() const {
  std::vector<std::string> out;
  for (const auto& r : robots) out.push_back(robot_label(r));
  return out;
}

const std::string& SweepCell::label() const { return arm_label.empty() ? arm_name(arm) : arm_label; }

std::string SweepCell::key() const {
  return robot + "/" + enum_to_string(task) + "/d" + std::to_string(transitions) + "/s" + std::to_string(seed) + "/" + label();
}

namespace {

// FNV-1a of a robot's files (the YAML, if any, then the URDF), each preceded by its size, so
// that a path robot's cells change hash when its files change. (Meshes are not covered.)
std::string robot_files_digest(const RobotModel& robot) {
  std::string bytes;
  for (const fs::path& f : {robot.yaml_path(), robot.urdf_path()}) {
    if (f.empty()) continue;
    const std::string text = read_file(f);
    bytes += std::to_string(text.size()) + ":" + text;
  }
  return hex16(fnv1a64(bytes));
}

}  // namespace

std::vector<SweepCell> enumerate_cells(const SweepConfig& config) {
  std::vector<SweepCell> cells;
  for (const auto& entry : config.robots) {
    SweepCell of_robot;
    of_robot.robot = robot_label(entry);
    if (is_robot_path(entry)) of_robot.robot_file = entry;
    const std::shared_ptr<const RobotModel> robot = load_robot(of_robot.robot_source());
    of_robot.dof = robot->num_motors();
    if (!of_robot.robot_file.empty()) of_robot.robot_digest = robot_files_digest(*robot);
    for (TaskName task : config.tasks)
      for (int d : config.transitions)
        for (int s = 0; s < config.seeds; ++s)
          for (const std::string& arm : config.arms) {
            SweepCell c = of_robot;
            c.index = cells.size();
            c.task = task;
            c.transitions = d;
            c.seed = s;
            c.arm = config.arm_kind(arm);
            c.arm_label = arm;
            cells.push_back(c);
          }
  }
  return cells;
}

CellSeeds cell_seeds(const SweepConfig& config, const SweepCell& cell) {
  const Rng root(config.seed);
  CellSeeds s;
  s.data = root.derive("data").derive(cell.robot).derive(static_cast<std::uint64_t>(cell.seed)).next_u64();
  s.train = root.derive("train").derive(cell.key()).next_u64();
  s.eval = root.derive("eval").derive(cell.robot + "/" + enum_to_string(cell.task) + "/s" + std::to_string(cell.seed)).next_u64();
  return s;
}

CellPlan cell_plan(const SweepConfig& config, const SweepCell& cell) {
  const ArmSettings arm = config.arm_settings(cell.label());
  CellPlan p;
  p.cell = cell;
  p.seeds = cell_seeds(config, cell);
  p.config_seed = config.seed;
  p.episode_steps = config.episode_steps;
  p.eval_episodes = config.eval_episodes;
  auto env_with = [&](int num_envs) {
    BulletEnvOptions e = arm.env;
    e.num_envs = num_envs;
    e.threads = 1;  // a cell is single-threaded: results must not depend on the machine's load
    return e;
  };
  p.eval_env = env_with(config.eval_episodes);
  p.task = arm.task;
  p.task.name = cell.task;
  p.task.walk.episode_steps = config.episode_steps;
  p.task.jump.episode_steps = config.episode_steps;
  // The random-motion collection: exactly |D| transitions in the evaluation env's state,
  // physics and resets, single-threaded.
  p.collect.steps = cell.transitions;
  p.collect.episode_steps = config.episode_steps;
  p.collect.threads = 1;
  p.collect.state = p.eval_env.state;
  p.collect.physics = p.eval_env.physics;
  p.collect.reset_mode = p.eval_env.reset_mode;
  p.model = arm.model;
  p.model.transitions = 0;  // the cell's collection is exactly |D|
  p.dyna = arm.dyna;
  if (cell.arm == Arm::kSelfModel) p.dyna.iterative = IterativeOptions();  // plain Dyna ignores it
  if (cell.arm == Arm::kSelfModelIterative) p.train_env = env_with(1);
  if (cell.arm == Arm::kModelFree) {
    p.train_env = env_with(arm.model_free.num_envs);
    p.ppo = ppo_options_for_budget(cell.transitions, arm.model_free.num_envs);
  }
  return p;
}

nlohmann::json CellPlan::to_json() const {
  // The keys of the first format (|D| renamed `transitions`; plan_hash hashes the first
  // spelling); a named variant adds `base_arm` (its key and `arm` carry its name). The
  // collection and train env are functions of what is listed, so not listed.
  nlohmann::json j;
  j["format"] = 1;
  j["key"] = cell.key();
  j["robot"] = cell.robot;
  if (!cell.robot_file.empty()) {  // a robot given by path: its file and what the files hold
    j["robot_file"] = cell.robot_file;
    j["robot_files_digest"] = cell.robot_digest;
  }
  j["dof"] = cell.dof;
  j["task"] = selfmodel::to_json(task);
  j["transitions"] = cell.transitions;
  j["seed"] = cell.seed;
  j["arm"] = cell.label();
  if (cell.label() != arm_name(cell.arm)) j["base_arm"] = arm_name(cell.arm);
  j["config_seed"] = config_seed;
  j["seeds"] = {{"data", seeds.data}, {"train", seeds.train}, {"eval", seeds.eval}};
  j["episode_steps"] = episode_steps;
  j["eval_episodes"] = eval_episodes;
  j["env"] = selfmodel::to_json(eval_env);
  if (is_self_model_arm(cell.arm)) {
    j["model"] = selfmodel::to_json(model);
    j["dyna"] = selfmodel::to_json(dyna);
  } else if (cell.arm == Arm::kModelFree) {
    j["model_free_num_envs"] = train_env.num_envs;
    j["ppo"] = selfmodel::to_json(ppo);
  }
  return j;
}

nlohmann::json cell_config_json(const SweepConfig& config, const SweepCell& cell) {
  return cell_plan(config, cell).to_json();
}

std::string sweep_detail::plan_hash(const nlohmann::json& plan) {
  // The hash is of the plan as the first format spelled it (|D| as `data_size`), so that the
  // key's rename left every cell's hash, and so every finished cell, as it was.
  if (!plan.is_object() || !plan.contains("transitions")) return hex16(fnv1a64(plan.dump()));
  nlohmann::json first = plan;
  first["data_size"] = first["transitions"];
  first.erase("transitions");
  return hex16(fnv1a64(first.dump()));
}

std::string cell_config_hash(const SweepConfig& config, const SweepCell& cell) {
  return sweep_detail::plan_hash(cell_config_json(config, cell));
}

}  // namespace selfmodel
