#pragma once
/// @file
/// The DoF-versus-benefit sweep (the paper's headline, docs/results.md): cells robot × task ×
/// |D| × seed × arm, each run on its own (collect → fit → Dyna → real evaluation for the
/// self-model arm; PPO on exactly |D| real steps for the model-free arm; uniform random actions
/// for the reference), each writing cells/<key>/result.json last and atomically, then merged into
/// results.csv, summary.json, report.md and SVG plots.
///
/// Determinism: every random stream of a cell is derived by name from the config seed and the
/// cell's key parts (see cell_seeds), and a cell runs single-threaded, so results do not depend on
/// --jobs, shards, MPI ranks or on a resume.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/experiment/arms.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/rl/ppo.hpp"

namespace selfmodel {

/// Reference returns R_ref per robot: model-free PPO at 1M real steps (walk task, the sweep's
/// episode length), produced by scripts/reference_returns.sh and stored in
/// configs/reference_returns.yaml. A robot without one (absent or null in the file): the
/// normalised gain is reported as unavailable.
struct ReferenceReturns {
  std::map<std::string, double> values;  ///< R_ref (m per episode) by robot name
  /// R_ref of `robot` (a robot name as the sweep's cells name it), or nullopt if it has none.
  std::optional<double> get(const std::string& robot) const;
};

/// A benefit of a self-model arm over model_free, per robot (see BenefitFigures).
enum class BenefitMetric {
  kImprovementPct,  ///< improvement_pct: 100 (R_sm − R_mf) / |R_mf|
  kDiffM,           ///< diff_m: R_sm − R_mf (m)
  kNormalisedGain,  ///< normalised_gain: (R_sm − R_mf) / (R_ref − R_rand)
};
/// YAML/JSON names of the metrics, in report order: improvement_pct, diff_m, normalised_gain.
inline const EnumNames<BenefitMetric>& enum_names(BenefitMetric) {
  static const EnumNames<BenefitMetric> names{{BenefitMetric::kImprovementPct, "improvement_pct"},
                                              {BenefitMetric::kDiffM, "diff_m"},
                                              {BenefitMetric::kNormalisedGain, "normalised_gain"}};
  return names;
}

/// The robots of a regression on DoF: every robot of the sweep, or an axis of AxesOptions.
enum class RobotAxis {
  kAll,         ///< every robot ("" in repro.axis, "all" in files)
  kMorphology,  ///< axes.morphology
  kSameBody,    ///< axes.same_body
};
/// Names of the axes: "" (and "all") for every robot, morphology, same_body. The first name of
/// a value is the one written to YAML; axis_name gives the one written to reports.
inline const EnumNames<RobotAxis>& enum_names(RobotAxis) {
  static const EnumNames<RobotAxis> names{{RobotAxis::kAll, ""},
                                          {RobotAxis::kAll, "all"},
                                          {RobotAxis::kMorphology, "morphology"},
                                          {RobotAxis::kSameBody, "same_body"}};
  return names;
}
/// "all", "morphology" or "same_body": the axis as reports, summary.json and file names write it.
std::string axis_name(RobotAxis axis);

/// The CI reproduction check of the paper's claim on the primary metric.
struct ReproOptions {
  /// true: the repro test fails unless the claim holds; false: it only prints.
  bool enforce = true;
  double min_r2 = 0.8;     ///< the claim: R² of the benefit on DoF at least this
  double min_slope = 0.0;  ///< the claim: slope strictly above this
  BenefitMetric metric = BenefitMetric::kImprovementPct;  ///< the benefit checked
  /// The self-model arm whose benefit over model_free is checked (self_model or
  /// self_model_iterative; it must be in `arms`).
  Arm arm = Arm::kSelfModel;
  /// The robots of the regression: every robot of the sweep, or an axis of `axes`.
  RobotAxis axis = RobotAxis::kAll;
  /// true: the claim also needs the slope's bootstrap 95 % CI to lie above min_slope.
  bool slope_ci_above = false;
  /// Sanity claims, enforced by the repro test whatever `enforce` says: for each arm listed,
  /// R_arm − R_random per seed, averaged over the robots of the first (task, |D|) group (both
  /// arms are evaluated on the same start states of a (robot, seed)), has a bootstrap 95 % CI
  /// over seeds wholly above 0. Each must be a name in `arms` (a variant's too), and so must
  /// random.
  std::vector<std::string> above_random;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("enforce", enforce, "fail the repro test when the claim is not met (false: report only)");
    v("min_r2", min_r2, "R^2 threshold of the claim", Range::closed(0.0, 1.0));
    v("min_slope", min_slope, "the slope must be strictly above this");
    v("metric", metric, "benefit metric checked: improvement_pct, diff_m or normalised_gain",
      EnumStyle::kQuoted);
    v("arm", arm, "self-model arm whose benefit is checked: self_model or self_model_iterative",
      EnumStyle::kQuoted);
    v("axis", axis, "robots of the checked regression: empty (all), morphology or same_body",
      EnumStyle::kQuoted);
    v("slope_ci_above", slope_ci_above, "the slope's bootstrap 95% CI must also lie above min_slope");
    v("above_random", above_random,
      "sanity claims: arms whose return minus random's (mean over robots, per seed) has a bootstrap CI above 0");
  }
};

/// Subsets of the sweep's robots with a regression of the benefit on DoF of their own (merge):
/// `morphology`, robots of different bodies (the paper's axis), and `same_body`, one body with
/// its DoF varied (quadruped4/8/12), which separates DoF from morphology. Empty: not reported.
struct AxesOptions {
  std::vector<std::string> morphology;  ///< robot names, at least 2 if given
  std::vector<std::string> same_body;   ///< robot names, at least 2 if given
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("morphology", morphology, "robots of different bodies (the paper's DoF axis)");
    v("same_body", same_body, "robots of one body with its DoF varied");
  }
  /// The axes that are set, as (name, robots) in the order morphology, same_body.
  std::vector<std::pair<std::string, std::vector<std::string>>> named() const;
  /// The robots of `axis` (kAll: empty, meaning every robot).
  const std::vector<std::string>& members(RobotAxis axis) const;
};

/// Model-free arm: PPO on BulletVecEnv with ppo_options_for_budget(|D|, num_envs).
struct ModelFreeOptions {
  int num_envs = 4;  ///< real environments stepped together (|D| must be a multiple)
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("num_envs", num_envs, "real envs of the model-free PPO (|D| must be a multiple)",
      Range::at_least(1));
  }
};

/// A named arm of a sweep: a base arm run with overlays of the config's env, task, model, dyna
/// and model_free sections. YAML: `variants: {halt: {arm: self_model, set:
/// {dyna.model_env.halt_threshold: 0.5}}}` (keys of `set` dotted or nested), then `halt` in
/// `arms`. Its cells are keyed, seeded and reported by its name.
struct ArmVariant {
  std::string name;           ///< the arm's name in `arms`, keys, files and tables
  Arm arm = Arm::kSelfModel;  ///< the base arm it runs
  /// Overlays "dotted.key=value" under env, task, model, dyna or model_free, applied in order
  /// (as --set) over the config's sections.
  std::vector<std::string> set;
};

/// The option sections an arm runs with: the config's, with a variant's overlays applied.
struct ArmSettings {
  BulletEnvOptions env;
  TaskOptions task;
  SelfModelOptions model;
  DynaOptions dyna;
  ModelFreeOptions model_free;
};

/// The whole sweep (config file root).
struct SweepConfig {
  std::uint64_t seed = 0;  ///< root seed; every cell's streams derive from it and the cell key
  /// Robots: shipped names (configs/robots/<name>.yaml) or paths to a robot .yaml or .urdf
  /// file (relative to the config file), named in keys, tables and `reference` by robot_label;
  /// DoF is taken from each robot's motor count.
  std::vector<std::string> robots = {"hopper", "walker2d", "half_cheetah", "ant", "quadruped12",
                                     "humanoid"};
  int seeds = 5;                       ///< seeds 0..n−1 per (robot, task, |D|)
  /// |D| values: random-motion transitions (YAML `transitions`; the deprecated `data_sizes` is
  /// read with a warning).
  std::vector<int> transitions = {1000};
  std::vector<TaskName> tasks = {TaskName::kWalk};  ///< tasks (walk, jump: a self-model can score them)
  /// Arm names: self_model (the paper's Dyna), self_model_iterative (dyna.iterative with its
  /// rounds under the same |D|), model_free, random, or a name of `variants`.
  std::vector<std::string> arms = {"self_model", "model_free", "random"};
  int episode_steps = 100;  ///< steps per episode: collection, training and evaluation
  int eval_episodes = 10;   ///< deterministic real episodes per policy
  BulletEnvOptions env;     ///< real env (state, physics, reset); num_envs/threads set per use
  TaskOptions task;         ///< task options (name and episode_steps are set per cell)
  SelfModelOptions model;   ///< self-model fit (transitions is set to |D|)
  /// Self-model arms: PPO in the self-model. dyna.iterative is used by self_model_iterative
  /// only (self_model is always plain Dyna).
  DynaOptions dyna;
  ModelFreeOptions model_free;
  /// File holding a `reference:` section (relative to the config file; empty: none); loaded
  /// before the config's own `reference` values, which win.
  std::string reference_file;
  /// R_ref per robot (YAML `reference`, a mapping robot: R_ref or null; not visited: the
  /// reflection has no maps).
  ReferenceReturns reference;
  ReproOptions repro;
  AxesOptions axes;                ///< robot subsets with their own regression on DoF
  int bootstrap_resamples = 2000;  ///< bootstrap replicates of the regression CIs
  /// Named arms (YAML `variants`, a mapping; not visited: the reflection has no maps). Empty in
  /// the shipped sweeps of the paper's protocol.
  std::vector<ArmVariant> variants;
  /// Throws ConfigError naming the bad field (unknown robot/arm/task, duplicates, |D| not a
  /// multiple of model_free.num_envs, a variant overlay that does not load, ...).
  void validate() const;
  /// The base arm of `name` (a base arm's name or a variant's). Throws ConfigError otherwise.
  Arm arm_kind(const std::string& name) const;
  /// The variant called `name`, or nullptr for a base arm's name.
  const ArmVariant* variant(const std::string& name) const;
  /// The sections arm `name` runs with: the config's, with a variant's overlays. Throws
  /// ConfigError naming the variant and key for an overlay that does not load or validate.
  ArmSettings arm_settings(const std::string& name) const;
  /// robot_label of each of `robots`, in order.
  std::vector<std::string> robot_names() const;
  /// The names in `arms` whose base arm trains in a self-model, in config order.
  std::vector<std::string> self_model_arms() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root seed of the sweep");
    v("robots", robots, "robot names (DoF = motor count)");
    v("seeds", seeds, "seeds 0..n-1 per robot", Range::at_least(1));
    v("transitions", transitions, "|D| values: random-motion transitions", Range::at_least(1));
    v("tasks", tasks, "task names: walk, jump", EnumStyle::kQuoted);
    // (The help text is as before variants: sweep.yaml, which carries it, keeps its bytes.)
    v("arms", arms, "arms: self_model, self_model_iterative, model_free, random");
    v("episode_steps", episode_steps, "steps per episode (collection, training, evaluation)",
      Range::at_least(1));
    v("eval_episodes", eval_episodes, "deterministic real evaluation episodes per policy",
      Range::at_least(1));
    v.section("env", env, "the real env (num_envs and threads are set per use)");
    v.section("task", task, "task options (name and episode_steps set per cell)");
    v.section("model", model, "self-model fit (transitions = |D|)");
    v.section("dyna", dyna, "self-model arm: PPO inside the self-model");
    v.section("model_free", model_free, "model-free arm: PPO on |D| real steps");
    v("reference_file", reference_file, "YAML file with a reference: section (relative to this file)");
    v.section("repro", repro, "the CI reproduction check");
    v.section("axes", axes, "robot subsets with their own regression on DoF");
    v("bootstrap_resamples", bootstrap_resamples, "bootstrap replicates of the regression CIs",
      Range::at_least(10));
  }
};

/// Whether an entry of SweepConfig::robots is a path to a robot file (it contains '/' or ends
/// in .yaml, .yml or .urdf) rather than a shipped robot's name.
bool is_robot_path(const std::string& entry);
/// The name an entry of SweepConfig::robots goes by in cell keys, files, tables and
/// `reference`: a shipped robot's name, or a path's file name without its extension
/// ("robots/mybot.yaml" → "mybot").
std::string robot_label(const std::string& entry);

/// The `variants` section as YAML (empty for no variants), the form load_sweep_config reads;
/// sweep.yaml appends it to to_yaml(config).
std::string variants_yaml(const std::vector<ArmVariant>& variants);
/// The `reference` section as YAML (robots in name order, values to 17 significant digits;
/// empty for no values), the form load_sweep_config reads.
std::string reference_yaml(const ReferenceReturns& reference);
/// The whole config as YAML, as sweep.yaml holds it: to_yaml(config) (with reference_file
/// cleared: its values are in `reference`), then reference_yaml and variants_yaml. Loading it
/// back gives `config`.
std::string sweep_yaml(const SweepConfig& config);

/// Loads a sweep config: the YAML file (empty path: defaults), then `overrides` (--set). The
/// `reference_file` (relative to the config file) is read first into the `reference` section;
/// values in the config and overrides win. Throws ConfigError with file:line and key on bad
/// input (the result is validated), IoError if a file cannot be read.
SweepConfig load_sweep_config(const std::filesystem::path& path,
                              const std::vector<std::string>& overrides = {});
/// As load_sweep_config for YAML text (`source_name` in messages); `reference_yaml` (may be
/// empty) stands in for the reference file. Throws ConfigError as load_sweep_config.
SweepConfig load_sweep_config_text(std::string_view yaml, std::string_view source_name,
                                   std::string_view reference_yaml,
                                   const std::vector<std::string>& overrides = {});

/// One cell of the sweep.
struct SweepCell {
  std::size_t index = 0;  ///< position in enumerate_cells order
  std::string robot;      ///< the robot's name (robot_label of its SweepConfig::robots entry)
  /// A robot given by path: its file (as in SweepConfig::robots); empty for a shipped robot.
  std::string robot_file;
  /// A robot given by path: 16 hex digits of FNV-1a over its YAML and URDF contents (in the
  /// plan, so editing the files changes the cell's hash and resume reruns it); empty otherwise.
  std::string robot_digest;
  /// What load_robot takes: robot_file, or the shipped name `robot`.
  const std::string& robot_source() const;
  int dof = 0;            ///< the robot's motor count
  TaskName task = TaskName::kWalk;  ///< the task (its name in keys and files: enum_to_string)
  int transitions = 0;    ///< |D| (real transitions)
  int seed = 0;           ///< seed index 0..n−1
  Arm arm = Arm::kSelfModel;  ///< the base arm it runs
  /// The arm's name in the sweep (a variant's name; empty: arm_name(arm)).
  std::string arm_label;
  /// The arm's name in keys, files and tables: arm_label, or arm_name(arm) if that is empty.
  const std::string& label() const;
  /// "robot/task/d<|D|>/s<seed>/<label>", e.g. "ant/walk/d1000/s3/self_model".
  std::string key() const;
};

/// All cells in a fixed order: robots × tasks × data sizes × seeds × arms, as listed in the
/// config. Loads each robot once for its DoF. Throws RobotError if a robot cannot be loaded;
/// the config must be valid (SweepConfig::validate).
std::vector<SweepCell> enumerate_cells(const SweepConfig& config);

/// The seeds a cell uses, all derived by name from config.seed:
/// data  = Rng(seed).derive("data").derive(robot).derive(seed index)      (collection; shared by
///         every |D| and arm, so a smaller |D| is a prefix of a larger one's collection),
/// train = Rng(seed).derive("train").derive(key)                          (fit, Dyna, PPO, random actions),
/// eval  = Rng(seed).derive("eval").derive(robot/task/seed index)         (evaluation resets, shared
///         by the arms so they face the same start states).
struct CellSeeds {
  std::uint64_t data = 0, train = 0, eval = 0;
};
/// See CellSeeds.
CellSeeds cell_seeds(const SweepConfig& config, const SweepCell& cell);

/// Everything one cell runs with, resolved once from the config and the cell's arm (a
/// variant's overlays applied): cell_config_hash is the hash of its JSON and run_cell executes
/// it, so what is hashed is what runs.
struct CellPlan {
  SweepCell cell;
  CellSeeds seeds;
  std::uint64_t config_seed = 0;  ///< SweepConfig::seed
  int episode_steps = 0;          ///< steps per episode (collection, training, evaluation)
  int eval_episodes = 0;          ///< deterministic real evaluation episodes
  BulletEnvOptions eval_env;      ///< the evaluation env: eval_episodes envs, single-threaded
  TaskOptions task;               ///< the cell's task with the sweep's episode length
  /// Self-model arms: the random-motion collection of exactly |D| transitions in eval_env's
  /// state, physics and resets.
  CollectOptions collect;
  SelfModelOptions model;         ///< self-model arms: the fit (transitions 0: all of |D|)
  DynaOptions dyna;               ///< self-model arms (self_model: dyna.iterative at defaults)
  /// The env the arm trains in: self_model_iterative 1 env, model_free model_free.num_envs.
  BulletEnvOptions train_env;
  PpoOptions ppo;                 ///< model_free: ppo_options_for_budget(|D|, num_envs)
  /// The plan as JSON (the cell's resolved configuration; what result.json keeps as `config`).
  nlohmann::json to_json() const;
};
/// The plan of `cell` (one of enumerate_cells(config)). Throws ConfigError for an arm name
/// the config does not define or a variant overlay that does not load.
CellPlan cell_plan(const SweepConfig& config, const SweepCell& cell);

/// cell_plan(config, cell).to_json().
nlohmann::json cell_config_json(const SweepConfig& config, const SweepCell& cell);
/// 16 hex digits: FNV-1a 64 of cell_config_json(...).dump().
std::string cell_config_hash(const SweepConfig& config, const SweepCell& cell);

/// Wall and CPU time of one cell (differs between runs of the same cell; kept apart from the
/// results).
struct CellTiming {
  double wall_s = NAN;  ///< wall-clock seconds
  double cpu_s = NAN;   ///< CPU seconds of the cell's thread
};

/// A cell's evaluation on the real robot, with the figures result.json keeps (the JSON of
/// PolicyEvaluation::to_json; non-finite numbers are null there, NaN here).
struct CellEvaluation {
  int episodes = 0;              ///< evaluation episodes
  double mean_return = NAN;      ///< mean return
  double ci95_lo = NAN;          ///< 95 % Student-t interval of the mean (NaN if < 2 episodes)
  double ci95_hi = NAN;          ///< upper end of it
  double stddev = NAN;           ///< sample standard deviation of the returns
  std::vector<double> returns;   ///< one per episode (empty in files that carry none)
  std::vector<int> lengths;      ///< steps per episode
  /// The figures of `evaluation` (stddev = sample_stddev of its returns).
  static CellEvaluation of(const PolicyEvaluation& evaluation);
};

/// The result of one cell, as cells/<key>/result.json holds it (run_cell writes it, merge_sweep
/// reads it back).
struct CellResult {
  SweepCell cell;                        ///< robot, dof, task, |D|, seed index, arm (index unused)
  std::string config_hash;               ///< cell_config_hash when it ran
  double mean_return = NAN;              ///< mean real return of the evaluation episodes
  CellEvaluation real_eval;              ///< the deterministic evaluation on the real robot
  std::int64_t real_training_steps = 0;  ///< real env steps the arm trained on (|D|; 0 for random)
  /// The arm's details as JSON: self_model: fit, ppo, imagined_eval; model_free: ppo (both
  /// without timings).
  nlohmann::json details = nlohmann::json::object();
  std::optional<CellTiming> timing;      ///< absent in result files that carry none
  nlohmann::json config;                 ///< cell_config_json when it ran
  /// The result.json object: key, config_hash, robot, dof, task, transitions, seed, arm,
  /// real_training_steps, mean_return, real_eval, timing, config and the details' keys.
  nlohmann::json to_json() const;
  /// Reads a result.json object: config_hash, mean_return and real_eval (episodes,
  /// mean_return, ci95, stddev) are required; the cell's identity, returns, lengths,
  /// real_training_steps, timing and config are read when present; other keys go to details.
  /// Throws FormatError naming the missing or mistyped key.
  static CellResult from_json(const nlohmann::json& j);
};

/// The cell of `config` whose key (SweepCell::key) is `key`. Throws ConfigError naming the key
/// and the form of a valid one, RobotError if a robot cannot be loaded.
SweepCell find_cell(const SweepConfig& config, const std::string& key);

/// What the arm of `plan` runs with: the robot, the task (plan.task on plan.eval_env's state
/// layout) and the final evaluation (plan.eval_episodes deterministic episodes, one env each,
/// one thread, reset seed plan.seeds.eval). Hooks (callbacks, verbose) are left empty for the
/// caller. Throws RobotError if the robot cannot be loaded.
ArmContext cell_arm_context(const CellPlan& plan);
/// Runs the arm of `plan` in `context` (cell_arm_context, hooks may be set; they do not change
/// the results), single-threaded (Eigen and OpenMP set to one thread): the self-model arms
/// collect plan.collect with seeds.data first, every training step uses seeds.train. run_cell
/// and selfmodel-train-policy --cell both run a cell through this. Throws as the arm steps of
/// experiment/arms.hpp, Error if an arm used other than exactly |D| real steps.
ArmResult run_cell_arm(const CellPlan& plan, const ArmContext& context);
/// The CellResult of `arm` run from `plan` (config = plan.to_json(), its hash, the figures
/// without timings; `timing` unset). Throws std::invalid_argument if arm.real_eval is unset.
CellResult cell_result(const CellPlan& plan, const ArmResult& arm);

/// Runs one cell and writes out_dir/cells/<key>/result.json (atomically, last). The arm runs
/// through the steps of experiment/arms.hpp with the cell's seeds; its ArmResult becomes the
/// CellResult. Returns the result JSON (CellResult::to_json): {key, config_hash, robot, dof,
/// task, transitions, seed, arm, mean_return, real_eval, timing, config, ...arm details}.
/// Single-threaded. On failure nothing but possibly run.json is written and it throws:
/// ConfigError or RobotError for a bad config or robot, IoError if a file cannot be written,
/// Error if an arm used other than exactly |D| real steps.
nlohmann::json run_cell(const SweepConfig& config, const SweepCell& cell,
                        const std::filesystem::path& out_dir);

/// A cell's state on disk.
enum class CellState { kMissing, kFinished, kStale, kFailed };
/// kFinished if result.json exists with the cell's config hash, kStale if its hash differs,
/// kFailed if only error.txt exists, else kMissing.
CellState cell_state(const SweepConfig& config, const SweepCell& cell,
                     const std::filesystem::path& out_dir);

/// How run_sweep spreads the cells.
struct SweepRunOptions {
  int jobs = 1;         ///< cells run at once (threads; each cell is single-threaded)
  int shard_index = 0;  ///< this shard, 0 ≤ shard_index < shard_count
  int shard_count = 1;  ///< shards: cell i belongs to shard i mod shard_count
  /// Called after each cell (key, state after the attempt, seconds, error message or "").
  std::function<void(const SweepCell&, CellState, double, const std::string&)> on_cell;
};

/// What run_sweep did.
struct SweepRunSummary {
  int skipped = 0;   ///< already finished (matching hash)
  int finished = 0;  ///< run now
  int failed = 0;    ///< threw (their error.txt written)
  double wall_s = 0;
};

/// Writes out_dir/sweep.yaml (the resolved config) and runs every missing or stale (other
/// config hash) cell of this shard, `jobs` at a time. Finished cells are skipped (resume). A
/// failing cell writes cells/<key>/error.txt and the others go on. Throws ConfigError for
/// jobs < 1, a bad shard or an invalid config, IoError if out_dir cannot be written.
SweepRunSummary run_sweep(const SweepConfig& config, const std::filesystem::path& out_dir,
                          const SweepRunOptions& options = {});

/// Creates out_dir/cells, writes out_dir/sweep.yaml (the resolved config, reference values
/// inlined) and returns the cells of shard i of n that are missing, stale or failed, in run order.
/// Throws ConfigError for an invalid config or shard, IoError if out_dir cannot be written.
std::vector<SweepCell> prepare_sweep(const SweepConfig& config, const std::filesystem::path& out_dir,
                                     int shard_index = 0, int shard_count = 1, int* skipped = nullptr);

/// run_cell, but a failure is recorded (cells/<key>/error.txt, `message`) instead of thrown.
/// Returns kFinished or kFailed; does not throw.
CellState run_cell_recorded(const SweepConfig& config, const SweepCell& cell,
                            const std::filesystem::path& out_dir, std::string* message = nullptr);

/// The cells of shard i of n (cell.index mod n == i), in the order run_sweep runs them
/// (the costly self-model cells of the largest robots first). Throws ConfigError unless
/// 0 <= shard_index < shard_count.
std::vector<SweepCell> shard_cells(const std::vector<SweepCell>& cells, int shard_index,
                                   int shard_count);

/// One line per cell of `config`: "state key" (state = missing, finished, stale, failed), and a
/// final count line. Throws IoError if a failed cell's error.txt cannot be read.
std::string sweep_status(const SweepConfig& config, const std::filesystem::path& out_dir);

}  // namespace selfmodel
