// selfmodel-sweep: the DoF-versus-benefit sweep (docs/results.md, docs/cluster.md).
//   selfmodel-sweep [run|merge|status] --config FILE --out DIR [--jobs N] [--set k=v] [--cells i/n]
//   selfmodel-sweep status --hashes --config FILE   (each cell's key and config hash)
// With no arguments (the main job): runs protocol v2 at CI scale, the embedded configs/ci_v2.yaml,
// into runs/sweep-ci-v2, merges it and prints what it ran and found: the protocol, every
// metric's slope and R² with their CIs, then the claim line. `run` skips finished cells (resume) and, when it ran the
// whole sweep (no shard), merges at the end. A shard comes from --cells i/n or
// from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (minus SLURM_ARRAY_TASK_MIN).
#include <cstdlib>
#include <iostream>
#include <thread>

#include "sweep_app_common.hpp"

namespace {

// "i/n" → (i, n); ConfigError otherwise.
std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int i = std::stoi(s.substr(0, slash), &a);
      const int n = std::stoi(s.substr(slash + 1), &b);
      if (a == slash && b == s.size() - slash - 1 && n >= 1 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw selfmodel::ConfigError("--cells: expected i/n with 0 <= i < n (e.g. 0/4), found '" + s + "'");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-sweep",
               "The DoF-versus-benefit sweep: runs, merges or lists the cells robot x task x |D| x seed x arm. "
               "Without arguments runs protocol v2 at CI scale (embedded configs/ci_v2.yaml) into runs/sweep-ci-v2.",
               app::kConfigFile | app::kSet | app::kOut | app::kVerbosity);
  std::string command = "run";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string cells;
  bool hashes = false;
  app.cli().add_option("command", command, "run (default), merge or status")
      ->check(CLI::IsMember({"run", "merge", "status"}));
  app.cli().add_option("--jobs", jobs, "cells run at once (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  app.cli().add_option("--cells", cells, "run only shard i of n (cell index mod n == i), e.g. 0/4");
  app.cli().add_flag("--hashes", hashes, "status: print each cell's key and config hash instead of its state");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    const SweepConfig config = app::load_sweep_from_flags(a.flags());
    const std::filesystem::path out = a.flags().out.empty() ? app::kDefaultSweepOut : a.flags().out;
    if (command == "status") {
      if (!hashes) {
        std::cout << sweep_status(config, out);
        return 0;
      }
      for (const SweepCell& c : enumerate_cells(config)) std::cout << c.key() << " " << cell_config_hash(config, c) << "\n";
      return 0;
    }
    if (command == "merge") {
      const SweepSummary summary = merge_sweep(config, out);
      std::cout << "wrote " << out.string() << "/{results.csv,summary.json,report.md,*.svg}\n";
      app::print_repro_line(summary, config, a.flags());
      return 0;
    }
    SweepRunOptions ro;
    ro.jobs = jobs;
    if (!cells.empty()) {
      std::tie(ro.shard_index, ro.shard_count) = parse_shard(cells);
    } else if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID")) {
      const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
      const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
      if (!count) throw ConfigError("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
      const int i = std::atoi(id) - (min ? std::atoi(min) : 0);
      std::tie(ro.shard_index, ro.shard_count) = parse_shard(std::to_string(i) + "/" + count);
    }
    const std::size_t total = shard_cells(enumerate_cells(config), ro.shard_index, ro.shard_count).size();
    std::size_t done = 0;
    ro.on_cell = [&](const SweepCell& c, CellState st, double secs, const std::string& msg) {
      ++done;
      if (a.flags().quiet && st != CellState::kFailed) return;
      std::cerr << "[" << done << "] " << c.key() << (st == CellState::kFinished ? " finished" : " FAILED") << " in "
                << secs << " s" << (msg.empty() ? "" : ": " + msg) << "\n";
    };
    std::cerr << "sweep: " << total << " cells in shard " << ro.shard_index << "/" << ro.shard_count << ", "
              << ro.jobs << " jobs, out " << out.string() << "\n";
    const SweepRunSummary s = run_sweep(config, out, ro);
    std::cout << "ran " << s.finished << " cells, skipped " << s.skipped << " finished, " << s.failed
              << " failed, in " << s.wall_s << " s\n";
    if (ro.shard_count == 1) {
      const SweepSummary summary = merge_sweep(config, out);
      std::cout << "wrote " << out.string() << "/{results.csv,summary.json,report.md,*.svg}\n";
      app::print_repro_line(summary, config, a.flags());
    } else {
      std::cout << "shard done; run `selfmodel-sweep merge` with the same --config and --out when all shards are\n";
    }
    return s.failed > 0 ? 1 : 0;
  });
}
