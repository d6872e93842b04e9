#pragma once
/// @file
/// Progress reporting. Library code reports through a ProgressCallback (it never prints); apps
/// turn events into terminal output with ProgressPrinter: a redrawn bar with percent, rate and
/// ETA on a TTY, or plain lines at most every N seconds (plus the final line) in logs and CI.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace selfmodel {

/// One progress report of a long-running stage.
struct ProgressEvent {
  std::string stage;        ///< short stage name, e.g. "collect", "fit", "ppo"
  std::int64_t done = 0;    ///< items finished so far (steps, epochs, cells)
  std::int64_t total = 0;   ///< items in the stage; 0 if unknown
  std::string unit;         ///< name of an item for the rate ("steps"); empty: "it"
  /// Named scalar metrics to show, in order (e.g. {"loss", 0.12}, {"return", 35.0}).
  std::vector<std::pair<std::string, double>> metrics;
};

/// Receives progress events; an empty function means "nobody is listening".
using ProgressCallback = std::function<void(const ProgressEvent&)>;

/// Calls `callback` with `event` if a callback is installed.
inline void report_progress(const ProgressCallback& callback, const ProgressEvent& event) {
  if (callback) callback(event);
}

/// A callback that forwards every event to `callback` with its stage renamed to `stage` (e.g.
/// PPO's "ppo" reported as "imagined PPO" inside the self-model); empty if `callback` is.
ProgressCallback rename_stage(const ProgressCallback& callback, std::string stage);

/// A callback that forwards every event to `callback` with `prefix` put before its stage (e.g.
/// "round 2/3: "), so that each phase of a multi-phase run is its own stage, named, with its
/// rate measured against its own time; empty if `callback` is.
ProgressCallback prefix_stage(const ProgressCallback& callback, std::string prefix);

/// Whether standard error is a terminal (isatty(2)).
bool stderr_is_tty();

/// Turns ProgressEvents into terminal output. Thread-safe (events may come from any thread).
class ProgressPrinter {
 public:
  /// Monotonic clock in seconds (injectable for tests).
  using Clock = std::function<double()>;
  /// How the printer draws (TTY line or plain lines) and how often.
  struct Options {
    bool tty = false;             ///< redraw one line in place (else: plain lines)
    double interval_s = 10.0;     ///< plain mode: minimum seconds between lines
    double redraw_s = 0.1;        ///< TTY mode: minimum seconds between redraws
    int bar_width = 24;           ///< TTY mode: characters in the bar
  };

  /// Prints to `out` (which must outlive the printer). An empty clock uses steady_clock.
  explicit ProgressPrinter(std::ostream& out, Options options, Clock clock = {});
  /// Prints to std::cerr, TTY mode iff stderr is a terminal.
  static std::unique_ptr<ProgressPrinter> for_stderr(double interval_s = 10.0);
  /// Ends a partly drawn TTY line.
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  /// Handles one event: prints or redraws if due. The first event of a stage and the event
  /// with done == total (total > 0) are always printed.
  void update(const ProgressEvent& event);
  /// A callback forwarding to update(); valid while this printer lives.
  ProgressCallback callback();
  /// Terminates the current TTY line (if any) so that other output starts on a fresh line.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// "1:02:03" / "2:03" style duration for seconds >= 0; "?" for non-finite.
std::string format_duration(double seconds);

}  // namespace selfmodel
