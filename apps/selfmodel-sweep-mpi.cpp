// selfmodel-sweep-mpi: the sweep over MPI ranks (built only when CMake finds MPI).
//   mpirun -np N selfmodel-sweep-mpi --config FILE --out DIR [--set k=v]
// Rank 0 hands out the pending cells one at a time to ranks 1..N−1 (whoever asks first gets
// the next), then merges and prints the R². With one rank, rank 0 runs every cell itself. Every
// rank enumerates the same cells from the same config, so only cell indices travel. Results are
// identical to selfmodel-sweep's whatever N (each cell's randomness comes from its key).
#include <mpi.h>

#include <iostream>

#include "sweep_app_common.hpp"

namespace {
constexpr int kTagRequest = 1;  // worker → master: {last cell index or −1, its state}
constexpr int kTagWork = 2;     // master → worker: next cell index or −1 (stop)
}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  app::App app("selfmodel-sweep-mpi",
               "The DoF-versus-benefit sweep over MPI ranks: rank 0 hands out cells, then merges. "
               "Without --config runs the embedded configs/ci_v2.yaml into runs/sweep-ci-v2.",
               app::kConfigFile | app::kSet | app::kOut | app::kVerbosity);
  const int rc = app::run_app(argc, argv, app, [&](app::App& a) {
    const SweepConfig config = app::load_sweep_from_flags(a.flags());
    const std::filesystem::path out = a.flags().out.empty() ? app::kDefaultSweepOut : a.flags().out;
    const std::vector<SweepCell> cells = enumerate_cells(config);
    int failed = 0;
    if (rank == 0) {
      int skipped = 0;
      const std::vector<SweepCell> todo = prepare_sweep(config, out, 0, 1, &skipped);
      std::cerr << "sweep-mpi: " << todo.size() << " cells to run (" << skipped << " finished), " << size - 1
                << " worker ranks\n";
      if (size == 1) {
        for (const auto& c : todo) failed += run_cell_recorded(config, c, out) == CellState::kFailed;
      } else {
        std::size_t next = 0;
        int active = size - 1;
        while (active > 0) {
          int msg[2];
          MPI_Status st;
          MPI_Recv(msg, 2, MPI_INT, MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &st);
          if (msg[0] >= 0) {
            const bool ok = msg[1] == static_cast<int>(CellState::kFinished);
            failed += !ok;
            if (!a.flags().quiet || !ok)
              std::cerr << "rank " << st.MPI_SOURCE << ": " << cells[static_cast<std::size_t>(msg[0])].key()
                        << (ok ? " finished" : " FAILED") << "\n";
          }
          int idx = -1;
          if (next < todo.size()) idx = static_cast<int>(todo[next++].index);
          MPI_Send(&idx, 1, MPI_INT, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
          if (idx < 0) --active;
        }
      }
      const SweepSummary summary = merge_sweep(config, out);
      std::cout << "wrote " << out.string() << "/{results.csv,summary.json,report.md,*.svg}\n";
      app::print_repro_line(summary, config, a.flags());
    } else {
      int msg[2] = {-1, 0};
      for (;;) {
        MPI_Send(msg, 2, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
        int idx = -1;
        MPI_Recv(&idx, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (idx < 0) break;
        msg[0] = idx;
        msg[1] = static_cast<int>(run_cell_recorded(config, cells[static_cast<std::size_t>(idx)], out));
      }
    }
    return failed > 0 ? 1 : 0;
  });
  // A config error on one rank is the same on all (same inputs), so every rank gets here.
  MPI_Finalize();
  return rc;
}
