// The sweep's runs: one cell (collect → fit → Dyna → real evaluation, or model-free PPO, or
// random actions), the parallel/sharded driver with resume, and status.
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
#include "selfmodel/core/version.hpp"
#include "selfmodel/experiment/arms.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

namespace fs = std::filesystem;

using namespace sweep_detail;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

ArmContext cell_arm_context(const CellPlan& plan) {
  auto robot = load_robot(plan.cell.robot_source());
  const StateLayout layout(*robot, plan.eval_env.state);
  ArmContext context;
  context.robot = robot;
  context.task = make_task(*robot, layout, plan.eval_env.physics.control_dt, plan.task);
  ArmEvaluation& ev = context.evaluation.emplace();
  ev.env = plan.eval_env;
  ev.task = plan.task;
  ev.options.episodes = plan.eval_episodes;
  ev.options.num_envs = plan.eval_episodes;
  ev.options.threads = 1;
  ev.options.deterministic = true;
  ev.seed = plan.seeds.eval;
  return context;
}

ArmResult run_cell_arm(const CellPlan& plan, const ArmContext& context) {
  // Single-threaded inside: Eigen's GEMM blocking depends on its thread count. Eigen keeps that
  // count in a process-wide static and cells run on several threads at once, so it is set
  // once (a thread-safe static; ThreadSanitizer reported the repeated writes as a data race).
  static const bool eigen_single_threaded = (Eigen::setNbThreads(1), true);
  (void)eigen_single_threaded;
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  const SweepCell& cell = plan.cell;
  switch (cell.arm) {
    case Arm::kSelfModel: {
      const Dataset data = collect_random_motion(context.robot, plan.collect, plan.seeds.data);
      return run_self_model_arm(context, plan.eval_env, data, plan.model, plan.dyna, plan.seeds.train);
    }
    case Arm::kSelfModelIterative: {
      // The same |D| random-motion data as the self_model arm (seeds.data); the iterative mode
      // uses its first share and spends the rest on real episodes of its policy.
      const Dataset data = collect_random_motion(context.robot, plan.collect, plan.seeds.data);
      ArmResult r = run_iterative_arm(context, plan.train_env, data, cell.transitions, plan.model, plan.dyna,
                                      plan.seeds.train);
      if (r.real_transitions != cell.transitions)
        throw Error("self_model_iterative arm of " + cell.key() + " used " + std::to_string(r.real_transitions) +
                    " real transitions, expected exactly |D| = " + std::to_string(cell.transitions));
      return r;
    }
    case Arm::kModelFree: {
      ArmResult r = run_model_free_arm(context, plan.train_env, plan.ppo, plan.seeds.train);
      if (r.real_transitions != cell.transitions)
        throw Error("model-free arm of " + cell.key() + " took " + std::to_string(r.real_transitions) +
                    " real steps, expected exactly |D| = " + std::to_string(cell.transitions));
      return r;
    }
    case Arm::kRandom:
      // Uniform random actions, on the same evaluation episodes (reset seeds) as the policies.
      return run_random_arm(context);
  }
  throw std::invalid_argument("run_cell_arm: the cell's arm is not an Arm value");
}

CellResult cell_result(const CellPlan& plan, const ArmResult& arm) {
  const SweepCell& cell = plan.cell;
  CellResult result;
  result.cell = cell;
  result.config = plan.to_json();
  result.config_hash = plan_hash(result.config);
  result.real_training_steps = arm.real_transitions;
  nlohmann::json& r = result.details;
  // The code that computed it (core/version.hpp): kept out of config_hash, so results.csv
  // stays byte-identical across changes that leave the results alone, yet checked on resume.
  r["results_revision"] = results_revision();
  // The arm's own figures, without timings (they differ between runs of the same cell).
  if (arm.fit) {
    nlohmann::json fj = arm.fit->to_json();
    fj.erase("seconds");
    fj.erase("cpu_seconds");
    r["fit"] = fj;
  }
  if (arm.ppo && cell.arm != Arm::kSelfModelIterative) {
    nlohmann::json pj = arm.ppo->summary.to_json();
    // learner_share is a ratio of timings too: kept, result.json's bytes would depend on the load.
    for (const char* k : {"wall_s", "env_s", "inference_s", "update_s", "learner_share"}) pj.erase(k);
    r["ppo"] = pj;
  }
  if (cell.arm == Arm::kSelfModelIterative) r["rounds"] = iterative_rounds_json(arm.rounds);
  if (arm.imagined_eval) r["imagined_eval"] = arm.imagined_eval->to_json();
  if (!arm.real_eval) throw std::invalid_argument("cell_result: the arm of " + cell.key() + " has no real evaluation");
  result.mean_return = arm.real_eval->ci.estimate;
  result.real_eval = CellEvaluation::of(*arm.real_eval);
  return result;
}

SweepCell find_cell(const SweepConfig& config, const std::string& key) {
  const std::vector<SweepCell> cells = enumerate_cells(config);
  for (const SweepCell& c : cells)
    if (c.key() == key) return c;
  throw ConfigError("--cell: expected the key of one of the sweep's " + std::to_string(cells.size()) +
                    " cells (robot/task/d<|D|>/s<seed>/<arm>, e.g. '" + (cells.empty() ? std::string() : cells.front().key()) +
                    "'), found '" + key + "'");
}

nlohmann::json run_cell(const SweepConfig& config, const SweepCell& cell, const fs::path& out_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  const CellPlan plan = cell_plan(config, cell);  // what is hashed is what runs
  const ArmResult arm = run_cell_arm(plan, cell_arm_context(plan));
  CellResult result = cell_result(plan, arm);
  // Timing is kept apart from the results (it differs between runs).
  result.timing = CellTiming{std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                             thread_cpu_seconds() - c0};
  const nlohmann::json rj = result.to_json();
  const fs::path dir = cell_dir(out_dir, cell);
  fs::create_directories(dir);
  std::error_code ec;
  fs::remove(dir / "error.txt", ec);
  // Provenance (git revision, library versions, host, time) apart from result.json, whose bytes
  // must not depend on when or where the cell ran.
  write_json(dir / "run.json", make_run_info(config.seed, {cell.key()}));
  write_json(dir / "result.json", rj);  // last, atomically: its presence means "finished"
  return rj;
}

CellState cell_state(const SweepConfig& config, const SweepCell& cell, const fs::path& out_dir) {
  const fs::path dir = cell_dir(out_dir, cell);
  if (fs::is_regular_file(dir / "result.json")) {
    try {
      const nlohmann::json r = read_json(dir / "result.json");
      if (r.value("config_hash", std::string()) == cell_config_hash(config, cell) &&
          r.value("results_revision", std::string()) == results_revision())
        return CellState::kFinished;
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
  auto rank = [](Arm arm) { return is_self_model_arm(arm) ? 0 : arm == Arm::kModelFree ? 1 : 2; };
  std::stable_sort(out.begin(), out.end(), [&](const SweepCell& a, const SweepCell& b) {
    if (rank(a.arm) != rank(b.arm)) return rank(a.arm) < rank(b.arm);
    if (a.transitions != b.transitions) return a.transitions > b.transitions;
    return a.dof > b.dof;
  });
  return out;
}

std::vector<SweepCell> prepare_sweep(const SweepConfig& config, const fs::path& out_dir, int shard_index,
                                     int shard_count, int* skipped) {
  config.validate();
  fs::create_directories(out_dir / "cells");
  write_atomic(out_dir / "sweep.yaml", "# resolved sweep configuration (selfmodel-sweep)\n" + sweep_yaml(config));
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

}  // namespace selfmodel
