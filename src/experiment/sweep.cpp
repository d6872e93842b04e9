// The DoF-versus-benefit sweep: cell enumeration, one cell's run, the parallel/sharded driver,
// merge (table, regression with bootstrap CIs, report, plots) and status.
#include "selfmodel/experiment/sweep.hpp"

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

constexpr double kPaperR2 = 0.90;  // Kwiatkowski et al. 2022, benefit vs DoF at |D| = 1000
const char* const kArms[] = {"self_model", "model_free", "random"};
const char* const kMetrics[] = {"improvement_pct", "diff_m", "normalised_gain"};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json num_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

std::string fmt(double x, int digits = 3) {
  if (!std::isfinite(x)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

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

fs::path cell_dir(const fs::path& out, const SweepCell& cell) { return out / "cells" / cell.key(); }

bool is_shipped(const std::string& robot) {
  const auto names = shipped_robot_names();
  return std::find(names.begin(), names.end(), robot) != names.end();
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

void SweepConfig::validate() const {
  selfmodel::validate(*this);
  if (robots.empty()) throw ConfigError("robots: expected at least one robot, found an empty list");
  if (data_sizes.empty()) throw ConfigError("data_sizes: expected at least one |D|, found an empty list");
  if (tasks.empty()) throw ConfigError("tasks: expected at least one task, found an empty list");
  if (arms.empty()) throw ConfigError("arms: expected at least one arm, found an empty list");
  check_unique(robots, "robots");
  check_unique(tasks, "tasks");
  check_unique(arms, "arms");
  {
    std::set<int> seen;
    for (int d : data_sizes)
      if (!seen.insert(d).second)
        throw ConfigError("data_sizes: " + std::to_string(d) + " is listed twice");
  }
  for (const auto& r : robots)
    if (!is_shipped(r))
      throw ConfigError("robots: expected a shipped robot name, found '" + r + "'");
  for (const auto& t : tasks)
    if (t != "walk" && t != "jump")
      throw ConfigError("tasks: expected walk or jump (tasks a self-model can score), found '" + t + "'");
  for (const auto& a : arms)
    if (a != "self_model" && a != "model_free" && a != "random")
      throw ConfigError("arms: expected self_model, model_free or random, found '" + a + "'");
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
  return robot + "/" + task + "/d" + std::to_string(data_size) + "/s" + std::to_string(seed) + "/" + arm;
}

std::vector<SweepCell> enumerate_cells(const SweepConfig& config) {
  std::vector<SweepCell> cells;
  for (const auto& robot : config.robots) {
    const int dof = load_robot(robot)->num_motors();
    for (const auto& task : config.tasks)
      for (int d : config.data_sizes)
        for (int s = 0; s < config.seeds; ++s)
          for (const auto& arm : config.arms) {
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

CellSeeds cell_seeds(const SweepConfig& config, const SweepCell& cell) {
  const Rng root(config.seed);
  CellSeeds s;
  s.data = root.derive("data").derive(cell.robot).derive(static_cast<std::uint64_t>(cell.seed)).next_u64();
  s.train = root.derive("train").derive(cell.key()).next_u64();
  s.eval = root.derive("eval").derive(cell.robot + "/" + cell.task + "/s" + std::to_string(cell.seed)).next_u64();
  return s;
}

nlohmann::json cell_config_json(const SweepConfig& config, const SweepCell& cell) {
  const CellSeeds s = cell_seeds(config, cell);
  nlohmann::json j;
  j["format"] = 1;
  // Bumped by hand when a code change alters what a cell computes with the same config (the
  // hash covers the config, not the code): 2 = session 3's joint-limit rows and merged fixed
  // links. Resuming a sweep directory from an older revision then reruns its cells.
  j["results_revision"] = kSweepResultsRevision;
  j["key"] = cell.key();
  j["robot"] = cell.robot;
  j["dof"] = cell.dof;
  j["task"] = to_json(cell_task_options(config, cell));
  j["data_size"] = cell.data_size;
  j["seed"] = cell.seed;
  j["arm"] = cell.arm;
  j["config_seed"] = config.seed;
  j["seeds"] = {{"data", s.data}, {"train", s.train}, {"eval", s.eval}};
  j["episode_steps"] = config.episode_steps;
  j["eval_episodes"] = config.eval_episodes;
  j["env"] = to_json(cell_env_options(config, config.eval_episodes));
  if (cell.arm == "self_model") {
    SelfModelOptions m = config.model;
    m.transitions = 0;
    j["model"] = to_json(m);
    j["dyna"] = to_json(config.dyna);
  } else if (cell.arm == "model_free") {
    j["model_free_num_envs"] = config.model_free.num_envs;
    j["ppo"] = to_json(ppo_options_for_budget(cell.data_size, config.model_free.num_envs));
  }
  return j;
}

std::string cell_config_hash(const SweepConfig& config, const SweepCell& cell) {
  return hex16(fnv1a64(cell_config_json(config, cell).dump()));
}

nlohmann::json run_cell(const SweepConfig& config, const SweepCell& cell, const fs::path& out_dir) {
  // Single-threaded inside: Eigen's GEMM blocking depends on its thread count. Eigen keeps that
  // count in a process-wide static and run_cell runs on several threads at once, so it is set
  // once (a thread-safe static; ThreadSanitizer reported the repeated writes as a data race).
  static const bool eigen_single_threaded = (Eigen::setNbThreads(1), true);
  (void)eigen_single_threaded;
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  const CellSeeds seeds = cell_seeds(config, cell);
  auto robot = load_robot(cell.robot);
  const BulletEnvOptions eval_env = cell_env_options(config, config.eval_episodes);
  const StateLayout layout(*robot, eval_env.state);
  const TaskOptions task_options = cell_task_options(config, cell);
  auto task = make_task(*robot, layout, eval_env.physics.control_dt, task_options);
  RealEvalOptions eval_options;
  eval_options.episodes = config.eval_episodes;
  eval_options.num_envs = config.eval_episodes;
  eval_options.threads = 1;
  eval_options.deterministic = true;

  nlohmann::json r;
  r["key"] = cell.key();
  r["config_hash"] = cell_config_hash(config, cell);
  r["robot"] = cell.robot;
  r["dof"] = cell.dof;
  r["task"] = cell.task;
  r["data_size"] = cell.data_size;
  r["seed"] = cell.seed;
  r["arm"] = cell.arm;
  PolicyEvaluation evaluation;
  std::int64_t real_steps = 0;
  if (cell.arm == "self_model") {
    CollectOptions co;
    co.steps = cell.data_size;
    co.episode_steps = config.episode_steps;
    co.threads = 1;
    co.state = eval_env.state;
    co.physics = eval_env.physics;
    co.reset_mode = eval_env.reset_mode;
    const Dataset data = collect_random_motion(robot, co, seeds.data);
    SelfModelOptions mo = config.model;
    mo.transitions = 0;
    FitSummary fit;
    SelfModel fitted = fit_self_model(data, mo, seeds.train, {}, &fit);
    auto model = std::make_shared<const SelfModel>(std::move(fitted));
    DynaResult dyna = train_dyna(robot, eval_env, task, model, model_env_data(data), config.dyna, seeds.train);
    evaluation = evaluate_in_real_env(robot, eval_env, task_options, dyna.ppo.policy, eval_options,
                                      seeds.eval)
                     .evaluation;
    real_steps = data.num_transitions();
    nlohmann::json fj = fit.to_json();
    fj.erase("seconds");
    fj.erase("cpu_seconds");
    r["fit"] = fj;
    nlohmann::json pj = dyna.ppo.summary.to_json();
    for (const char* k : {"wall_s", "env_s", "inference_s", "update_s"}) pj.erase(k);
    r["ppo"] = pj;
    r["imagined_eval"] = dyna.imagined_eval.to_json();
  } else if (cell.arm == "model_free") {
    const BulletEnvOptions train_env = cell_env_options(config, config.model_free.num_envs);
    BulletVecEnv env(robot, train_env, task);
    const PpoOptions ppo = ppo_options_for_budget(cell.data_size, config.model_free.num_envs);
    PpoResult res = train_ppo(env, ppo, seeds.train);
    if (res.summary.env_steps != cell.data_size)
      throw Error("model-free arm of " + cell.key() + " took " + std::to_string(res.summary.env_steps) +
                  " real steps, expected exactly |D| = " + std::to_string(cell.data_size));
    evaluation = evaluate_in_real_env(robot, eval_env, task_options, res.policy, eval_options, seeds.eval)
                     .evaluation;
    real_steps = res.summary.env_steps;
    nlohmann::json pj = res.summary.to_json();
    for (const char* k : {"wall_s", "env_s", "inference_s", "update_s"}) pj.erase(k);
    r["ppo"] = pj;
  } else {
    // Uniform random actions, on the same evaluation episodes (reset seeds) as the policies.
    evaluation = evaluate_baseline_in_real_env(robot, eval_env, task_options, Baseline::kRandom, eval_options,
                                               seeds.eval)
                     .evaluation;
  }
  r["real_training_steps"] = real_steps;
  r["mean_return"] = evaluation.ci.estimate;
  r["real_eval"] = evaluation.to_json();
  // Timing is kept apart from the results (it differs between runs).
  r["timing"] = {
      {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
      {"cpu_s", thread_cpu_seconds() - c0}};
  r["config"] = cell_config_json(config, cell);
  const fs::path dir = cell_dir(out_dir, cell);
  fs::create_directories(dir);
  std::error_code ec;
  fs::remove(dir / "error.txt", ec);
  // Provenance (git revision, library versions, host, time) apart from result.json, whose bytes
  // must not depend on when or where the cell ran.
  write_json(dir / "run.json", make_run_info(config.seed, {cell.key()}));
  write_json(dir / "result.json", r);  // last, atomically: its presence means "finished"
  return r;
}

CellState cell_state(const SweepConfig& config, const SweepCell& cell, const fs::path& out_dir) {
  const fs::path dir = cell_dir(out_dir, cell);
  if (fs::is_regular_file(dir / "result.json")) {
    try {
      const nlohmann::json r = read_json(dir / "result.json");
      if (r.value("config_hash", std::string()) == cell_config_hash(config, cell)) return CellState::kFinished;
    } catch (const Error&) {
    }
    return CellState::kStale;
  }
  if (fs::exists(dir / "error.txt")) return CellState::kFailed;
  return CellState::kMissing;
}

std::vector<SweepCell> shard_cells(const std::vector<SweepCell>& cells, int shard_index, int shard_count) {
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw ConfigError("--cells: expected i/n with 0 <= i < n, found " + std::to_string(shard_index) + "/" +
                      std::to_string(shard_count));
  std::vector<SweepCell> out;
  for (const auto& c : cells)
    if (static_cast<int>(c.index % static_cast<std::size_t>(shard_count)) == shard_index) out.push_back(c);
  auto rank = [](const std::string& arm) { return arm == "self_model" ? 0 : arm == "model_free" ? 1 : 2; };
  std::stable_sort(out.begin(), out.end(), [&](const SweepCell& a, const SweepCell& b) {
    if (rank(a.arm) != rank(b.arm)) return rank(a.arm) < rank(b.arm);
    if (a.data_size != b.data_size) return a.data_size > b.data_size;
    return a.dof > b.dof;
  });
  return out;
}

std::vector<SweepCell> prepare_sweep(const SweepConfig& config, const fs::path& out_dir, int shard_index,
                                     int shard_count, int* skipped) {
  config.validate();
  fs::create_directories(out_dir / "cells");
  SweepConfig resolved = config;
  resolved.reference_file.clear();  // its values are inlined in `reference`
  write_atomic(out_dir / "sweep.yaml", "# resolved sweep configuration (selfmodel-sweep)\n" + to_yaml(resolved));
  // Provenance of this invocation (each shard or rank rewrites it atomically; the cells keep
  // their own run.json).
  write_json(out_dir / "run.json", make_run_info(config.seed, {"shard", std::to_string(shard_index),
                                                               std::to_string(shard_count)}));
  std::vector<SweepCell> todo;
  int skip = 0;
  for (const auto& c : shard_cells(enumerate_cells(config), shard_index, shard_count)) {
    const CellState st = cell_state(config, c, out_dir);
    if (st == CellState::kFinished) {
      ++skip;
      continue;
    }
    if (st == CellState::kStale) log_warn("cell " + c.key() + ": result.json has another config hash; re-running it");
    todo.push_back(c);
  }
  if (skipped) *skipped = skip;
  return todo;
}

CellState run_cell_recorded(const SweepConfig& config, const SweepCell& cell, const fs::path& out_dir,
                            std::string* message) {
  try {
    run_cell(config, cell, out_dir);
    return CellState::kFinished;
  } catch (const std::exception& e) {
    if (message) *message = e.what();
    try {
      write_atomic(cell_dir(out_dir, cell) / "error.txt", std::string(e.what()) + "\n");
    } catch (const std::exception&) {
    }
    return CellState::kFailed;
  }
}

SweepRunSummary run_sweep(const SweepConfig& config, const fs::path& out_dir, const SweepRunOptions& options) {
  if (options.jobs < 1) throw ConfigError("--jobs: expected at least 1, found " + std::to_string(options.jobs));
  const auto t0 = std::chrono::steady_clock::now();
  SweepRunSummary summary;
  const std::vector<SweepCell> todo =
      prepare_sweep(config, out_dir, options.shard_index, options.shard_count, &summary.skipped);
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const SweepCell& c = todo[i];
      const auto c0 = std::chrono::steady_clock::now();
      std::string message;
      const CellState st = run_cell_recorded(config, c, out_dir, &message);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      std::lock_guard<std::mutex> lock(mu);
      if (st == CellState::kFinished) ++summary.finished;
      else ++summary.failed;
      if (options.on_cell) options.on_cell(c, st, secs, message);
    }
  };
  const int n = std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1)));
  if (n <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int k = 0; k < n; ++k) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

std::string sweep_status(const SweepConfig& config, const fs::path& out_dir) {
  std::ostringstream os;
  int counts[4] = {0, 0, 0, 0};
  const char* names[4] = {"missing", "finished", "stale", "failed"};
  for (const auto& c : enumerate_cells(config)) {
    const CellState st = cell_state(config, c, out_dir);
    ++counts[static_cast<int>(st)];
    os << names[static_cast<int>(st)] << " " << c.key();
    if (st == CellState::kFailed) {
      std::string msg = read_file(cell_dir(out_dir, c) / "error.txt");
      while (!msg.empty() && msg.back() == '\n') msg.pop_back();
      os << ": " << msg;
    }
    os << "\n";
  }
  os << counts[1] << " finished, " << counts[0] << " missing, " << counts[2] << " stale, " << counts[3]
     << " failed\n";
  return os.str();
}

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

BenefitFigures figures_for(const RobotRows& r, const SweepConfig& c, const std::vector<std::size_t>& idx) {
  auto arm = [&](const char* a) {
    auto it = r.per_seed.find(a);
    return it == r.per_seed.end() ? std::vector<double>(idx.size(), NAN) : pick(it->second, idx);
  };
  return benefit_figures(arm("self_model"), arm("model_free"), arm("random"), c.reference.get(r.robot));
}

LinearFit fit_metric(const std::vector<RobotRows>& robots, const SweepConfig& c,
                     const std::vector<std::size_t>& idx, const std::string& metric) {
  std::vector<double> x, y;
  for (const auto& r : robots) {
    const double v = metric_of(figures_for(r, c, idx), metric);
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

void error_bars(SvgSeries& s, double x, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  s.x.insert(s.x.end(), {x, x, NAN});
  s.y.insert(s.y.end(), {lo, hi, NAN});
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
  for (const auto& t : config.tasks)
    for (int d : config.data_sizes)
      for (const auto& robot : config.robots) {
        RobotRows rr;
        rr.robot = robot;
        for (const auto& a : config.arms) rr.per_seed[a] = std::vector<double>(n_seeds, NAN);
        groups[{t, d}].push_back(rr);
      }
  std::ostringstream timing;
  timing << "key,wall_s,cpu_s\n";
  for (const auto& c : cells) {
    if (cell_state(config, c, out_dir) != CellState::kFinished) {
      missing.push_back(c.key());
      continue;
    }
    const nlohmann::json r = read_json(cell_dir(out_dir, c) / "result.json");
    const nlohmann::json& e = r.at("real_eval");
    const double m = r.at("mean_return").is_number() ? r.at("mean_return").get<double>() : NAN;
    auto num = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%s,%d,%s,%d,%d,%s,%.17g,%.17g,%.17g,%.17g,%d,%lld,%s\n", c.key().c_str(),
                  c.robot.c_str(), c.dof, c.task.c_str(), c.data_size, c.seed, c.arm.c_str(), m,
                  num(e.at("ci95")[0]), num(e.at("ci95")[1]), num(e.at("stddev")), e.at("episodes").get<int>(),
                  static_cast<long long>(r.value("real_training_steps", std::int64_t{0})),
                  r.at("config_hash").get<std::string>().c_str());
    csv << line;
    if (r.contains("timing"))
      timing << c.key() << "," << num(r["timing"]["wall_s"]) << "," << num(r["timing"]["cpu_s"]) << "\n";
    for (auto& rr : groups[{c.task, c.data_size}])
      if (rr.robot == c.robot) {
        rr.dof = c.dof;
        rr.per_seed[c.arm][static_cast<std::size_t>(c.seed)] = m;
      }
  }
  for (auto& [k, rows] : groups)
    for (auto& rr : rows)
      if (rr.dof == 0) rr.dof = load_robot(rr.robot)->num_motors();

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
      return a.dof != b.dof ? a.dof < b.dof : a.robot < b.robot;
    });
    nlohmann::json g;
    g["task"] = task;
    g["data_size"] = d;
    g["robots"] = nlohmann::json::array();
    md << "## " << task << ", |D| = " << d << "\n\n"
       << "| robot | DoF | R_sm (95% CI) | R_mf (95% CI) | R_rand (95% CI) | R_ref | improvement % (95% CI) | R_sm − R_mf (m) | normalised gain |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, SvgSeries> metric_pts, metric_bars, arm_pts, arm_bars;
    for (const auto& rr : rows) {
      nlohmann::json rj;
      rj["robot"] = rr.robot;
      rj["dof"] = rr.dof;
      nlohmann::json arms = nlohmann::json::object();
      std::map<std::string, ConfidenceInterval> cis;
      for (const auto& [arm, xs] : rr.per_seed) {
        std::vector<double> f;
        for (double x : xs)
          if (std::isfinite(x)) f.push_back(x);
        ConfidenceInterval ci = f.empty() ? ConfidenceInterval{NAN, NAN, NAN, 0.95} : t_confidence_interval(f);
        cis[arm] = ci;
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
        const double v = metric_of(b, metric);
        if (std::isfinite(v)) {
          SvgSeries& ps = metric_pts[metric];
          ps.x.insert(ps.x.end(), {static_cast<double>(rr.dof), NAN});
          ps.y.insert(ps.y.end(), {v, NAN});
          error_bars(metric_bars[metric], rr.dof, mci.lo, mci.hi);
        }
      }
      const ConfidenceInterval& imp_ci = metric_ci["improvement_pct"];
      g["robots"].push_back(rj);
      auto cell_txt = [&](const std::string& a) {
        auto it = cis.find(a);
        if (it == cis.end()) return std::string("—");
        return fmt(it->second.estimate) + " (" + fmt(it->second.lo) + ", " + fmt(it->second.hi) + ")";
      };
      md << "| " << rr.robot << " | " << rr.dof << " | " << cell_txt("self_model") << " | " << cell_txt("model_free")
         << " | " << cell_txt("random") << " | " << (ref ? fmt(*ref) : std::string("n/a")) << " | "
         << fmt(b.improvement_pct, 1) << " (" << fmt(imp_ci.lo, 1) << ", " << fmt(imp_ci.hi, 1) << ") | "
         << fmt(b.diff_m) << " | " << fmt(b.normalised_gain) << " |\n";
      for (const auto& [arm, ci] : cis) {
        if (!std::isfinite(ci.estimate)) continue;
        SvgSeries& s = arm_pts[arm];
        s.label = arm;
        s.markers = true;
        s.x.push_back(rr.dof);
        s.y.push_back(ci.estimate);
        error_bars(arm_bars[arm], rr.dof, ci.lo, ci.hi);
      }
    }
    // Regression of each metric on DoF, with bootstrap CIs over seeds.
    nlohmann::json reg = nlohmann::json::object();
    md << "\nRegression of the benefit on DoF (bootstrap 95% CIs resampling seeds, " << config.bootstrap_resamples
       << " replicates):\n\n| metric | n | slope (95% CI) | intercept | R² (95% CI) | p-value | paper R² |\n|---|---|---|---|---|---|---|\n";
    std::map<std::string, LinearFit> fits;
    for (const char* metric : kMetrics) {
      const LinearFit f = fit_metric(rows, config, identity, metric);
      Rng r1 = boot_root.derive("regression").derive(task + "/d" + std::to_string(d));
      Rng r2 = r1;  // the same resamples for R² and slope
      const ConfidenceInterval r2ci = bootstrap_ci(
          n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(rows, config, idx, metric).r_squared; },
          r1, config.bootstrap_resamples);
      const ConfidenceInterval slci = bootstrap_ci(
          n_seeds, [&](const std::vector<std::size_t>& idx) { return fit_metric(rows, config, idx, metric).slope; }, r2,
          config.bootstrap_resamples);
      reg[metric] = {{"n", f.n},
                     {"slope", num_or_null(f.slope)},
                     {"intercept", num_or_null(f.intercept)},
                     {"r2", num_or_null(f.r_squared)},
                     {"p_value", num_or_null(f.p_value)},
                     {"slope_ci95", ci_json(slci)},
                     {"r2_ci95", ci_json(r2ci)}};
      md << "| " << metric << " | " << f.n << " | " << fmt(f.slope) << " (" << fmt(slci.lo) << ", " << fmt(slci.hi)
         << ") | " << fmt(f.intercept) << " | " << fmt(f.r_squared) << " (" << fmt(r2ci.lo) << ", " << fmt(r2ci.hi)
         << ") | " << fmt(f.p_value, 4) << " | " << (std::string(metric) == "improvement_pct" ? "0.90" : "—") << " |\n";
      fits[metric] = f;
    }
    g["regression"] = reg;
    summary["groups"].push_back(g);
    md << "\n";

    const std::string suffix = task + "_d" + std::to_string(d);
    for (const char* metric : kMetrics) {
      if (!metric_pts.count(metric)) continue;
      const std::string m = metric;
      SvgSeries pts = metric_pts[m], bars = metric_bars[m];
      pts.label = m == "improvement_pct" ? "improvement % (95% bootstrap CI over seeds)" : m + " (95% bootstrap CI over seeds)";
      pts.color = bars.color = "#1f77b4";
      pts.markers = true;
      std::vector<SvgSeries> series{pts, bars};
      const LinearFit& f = fits[m];
      if (std::isfinite(f.slope) && !rows.empty()) {
        const double x0 = rows.front().dof, x1 = rows.back().dof;
        series.push_back({"fit: R² = " + fmt(f.r_squared, 2) + (m == "improvement_pct" ? " (paper 0.90)" : ""),
                          {x0, x1},
                          {f.intercept + f.slope * x0, f.intercept + f.slope * x1},
                          "#d62728",
                          false});
      }
      SvgPlotOptions po;
      po.title = "Benefit of the self-model vs DoF (" + task + ", |D| = " + std::to_string(d) + ")";
      po.x_label = "degrees of freedom";
      po.y_label = m == "improvement_pct" ? "improvement over model-free PPO (%)"
                   : m == "diff_m"        ? "R_sm - R_mf (m)"
                                          : "(R_sm - R_mf) / (R_ref - R_rand)";
      po.hlines = {{0.0, "no benefit"}};
      const std::string name = m == "improvement_pct" ? "benefit_vs_dof_" : "benefit_" + m + "_vs_dof_";
      write_svg_line_plot(out_dir / (name + suffix + ".svg"), series, po);
    }
    std::vector<SvgSeries> rs;
    const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c"};
    int ci = 0;
    for (const char* arm : kArms) {
      if (!arm_pts.count(arm)) continue;
      SvgSeries p = arm_pts[arm], b = arm_bars[arm];
      p.color = b.color = colors[ci++ % 3];
      rs.push_back(p);
      rs.push_back(b);
    }
    SvgPlotOptions ro;
    ro.title = "Real return per arm (" + task + ", |D| = " + std::to_string(d) + "), mean over seeds, 95% CI";
    ro.x_label = "degrees of freedom";
    ro.y_label = "return (m walked)";
    write_svg_line_plot(out_dir / ("returns_" + suffix + ".svg"), rs, ro);
    md << "Plots: `benefit_vs_dof_" << suffix << ".svg` (improvement %), `benefit_diff_m_vs_dof_" << suffix
       << ".svg`, `returns_" << suffix << ".svg`.\n\n";
  }
  const nlohmann::json repro = repro_check(config, summary);
  summary["repro"] = repro;
  auto jnum = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
  md << "## Reproduction check\n\nMetric " << config.repro.metric << ": slope " << fmt(jnum(repro["slope"]))
     << ", R² " << fmt(jnum(repro["r2"])) << " (paper 0.90; claim: slope > " << config.repro.min_slope
     << " and R² ≥ " << config.repro.min_r2 << "): " << (repro["claim_met"].get<bool>() ? "met" : "NOT met")
     << (config.repro.enforce ? " (enforced)" : " (repro.enforce is false: reported only)") << ".\n";
  if (!missing.empty()) md << "\n" << missing.size() << " cells are missing; see summary.json \"missing\".\n";
  write_atomic(out_dir / "results.csv", csv.str());
  write_atomic(out_dir / "timing.csv", timing.str());
  write_json(out_dir / "summary.json", summary);
  write_atomic(out_dir / "report.md", md.str());
  return summary;
}

nlohmann::json repro_check(const SweepConfig& config, const nlohmann::json& summary) {
  nlohmann::json out;
  out["metric"] = config.repro.metric;
  out["paper_r2"] = kPaperR2;
  out["enforce"] = config.repro.enforce;
  out["min_r2"] = config.repro.min_r2;
  out["min_slope"] = config.repro.min_slope;
  double slope = NAN, r2 = NAN, p = NAN;
  if (summary.contains("groups") && !summary["groups"].empty()) {
    const nlohmann::json& g = summary["groups"][0];
    out["task"] = g["task"];
    out["data_size"] = g["data_size"];
    const nlohmann::json& m = g["regression"][config.repro.metric];
    auto num = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; };
    slope = num(m["slope"]);
    r2 = num(m["r2"]);
    p = num(m["p_value"]);
    out["r2_ci95"] = m["r2_ci95"];
    out["slope_ci95"] = m["slope_ci95"];
  }
  out["slope"] = num_or_null(slope);
  out["r2"] = num_or_null(r2);
  out["p_value"] = num_or_null(p);
  out["claim_met"] = std::isfinite(slope) && std::isfinite(r2) && slope > config.repro.min_slope &&
                     r2 >= config.repro.min_r2;
  return out;
}

}  // namespace selfmodel
