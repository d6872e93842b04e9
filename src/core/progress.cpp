#include "selfmodel/core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>

namespace selfmodel {

bool stderr_is_tty() { return ::isatty(STDERR_FILENO) == 1; }

ProgressCallback rename_stage(const ProgressCallback& callback, std::string stage) {
  if (!callback) return {};
  return [callback, stage = std::move(stage)](const ProgressEvent& e) {
    ProgressEvent r = e;
    r.stage = stage;
    callback(r);
  };
}

ProgressCallback prefix_stage(const ProgressCallback& callback, std::string prefix) {
  if (!callback) return {};
  return [callback, prefix = std::move(prefix)](const ProgressEvent& e) {
    ProgressEvent r = e;
    r.stage = prefix + e.stage;
    callback(r);
  };
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

struct ProgressPrinter::Impl {
  std::ostream& out;
  Options opt;
  Clock clock;
  std::mutex mutex;
  // Current stage.
  std::string stage;
  bool has_stage = false;
  double t_start = 0, last_print = 0;
  std::int64_t done_start = 0;
  bool finished = false;
  bool line_open = false;  // TTY: a bar is drawn without a trailing newline

  Impl(std::ostream& o, Options op, Clock c) : out(o), opt(op), clock(std::move(c)) {}

  std::string metrics_text(const ProgressEvent& e) const {
    std::string m;
    for (const auto& [name, value] : e.metrics) m += fmt::format(" {}={:.4g}", name, value);
    return m;
  }

  std::string line(const ProgressEvent& e, double now, bool final) const {
    const double elapsed = now - t_start;
    const double rate = elapsed > 0 ? static_cast<double>(e.done - done_start) / elapsed : NAN;
    const std::string unit = e.unit.empty() ? "it" : e.unit;
    const std::string rate_text = std::isfinite(rate) ? fmt::format("{:.4g} {}/s", rate, unit)
                                                      : fmt::format("? {}/s", unit);
    const bool known = e.total > 0;
    const double frac =
        known ? std::min(1.0, std::max(0.0, static_cast<double>(e.done) / e.total)) : 0.0;
    const double eta = (known && rate > 0) ? static_cast<double>(e.total - e.done) / rate : NAN;
    std::string s;
    if (opt.tty) {
      s = e.stage;
      if (known) {
        const int filled = static_cast<int>(frac * opt.bar_width);
        s += " [" + std::string(static_cast<std::size_t>(filled), '#') +
             std::string(static_cast<std::size_t>(opt.bar_width - filled), '-') + "]";
        s += fmt::format(" {:5.1f}% {}/{}", 100.0 * frac, e.done, e.total);
      } else {
        s += fmt::format(" {}", e.done);
      }
      s += " " + rate_text;
      s += final ? " in " + format_duration(elapsed) : (known ? " ETA " + format_duration(eta) : "");
    } else if (final) {
      s = fmt::format("{}: done {}/{} in {} ({})", e.stage, e.done, e.total,
                      format_duration(elapsed), rate_text);
    } else {
      s = known ? fmt::format("{}: {}/{} ({:.1f}%), {}, ETA {}", e.stage, e.done, e.total,
                              100.0 * frac, rate_text, format_duration(eta))
                : fmt::format("{}: {}, {}", e.stage, e.done, rate_text);
    }
    return s + metrics_text(e);
  }

  void update(const ProgressEvent& e) {
    std::lock_guard<std::mutex> lock(mutex);
    const double now = clock();
    const bool new_stage = !has_stage || e.stage != stage || e.done < done_start;
    if (new_stage) {
      if (line_open) {
        out << "\n";
        line_open = false;
      }
      stage = e.stage;
      has_stage = true;
      t_start = now;
      done_start = e.done;
      finished = false;
    }
    const bool final = e.total > 0 && e.done >= e.total;
    if (final && finished) return;  // the final line is printed once
    if (!final) finished = false;
    const double gap = opt.tty ? opt.redraw_s : opt.interval_s;
    if (!new_stage && !final && now - last_print < gap) return;
    last_print = now;
    if (opt.tty) {
      out << "\r" << line(e, now, final) << "\033[K";
      if (final) {
        out << "\n";
        line_open = false;
      } else {
        line_open = true;
      }
    } else {
      out << line(e, now, final) << "\n";
    }
    out.flush();
    if (final) finished = true;
  }

  void finish() {
    std::lock_guard<std::mutex> lock(mutex);
    if (line_open) {
      out << "\n";
      out.flush();
      line_open = false;
    }
  }
};

ProgressPrinter::ProgressPrinter(std::ostream& out, Options options, Clock clock) {
  if (!clock) {
    const auto t0 = std::chrono::steady_clock::now();
    clock = [t0] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
  }
  impl_ = std::make_unique<Impl>(out, options, std::move(clock));
}

std::unique_ptr<ProgressPrinter> ProgressPrinter::for_stderr(double interval_s) {
  Options o;
  o.tty = stderr_is_tty();
  o.interval_s = interval_s;
  return std::make_unique<ProgressPrinter>(std::cerr, o);
}

ProgressPrinter::~ProgressPrinter() { finish(); }

void ProgressPrinter::update(const ProgressEvent& event) { impl_->update(event); }

ProgressCallback ProgressPrinter::callback() {
  return [this](const ProgressEvent& e) { update(e); };
}

void ProgressPrinter::finish() { impl_->finish(); }

}  // namespace selfmodel
