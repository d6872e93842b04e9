#include "selfmodel/core/log.hpp"

#include <atomic>
#include <memory>
#include <mutex>

#include "selfmodel/core/error.hpp"

namespace selfmodel {
namespace {

struct LoggerState {
  // A recursive mutex serialises sink calls and tolerates a sink that itself logs.
  std::recursive_mutex mutex;
  LogSink sink;
  std::atomic<bool> has_sink{false};
  std::atomic<int> level{static_cast<int>(LogLevel::kInfo)};
};

LoggerState& state() {
  static LoggerState* s = new LoggerState();  // never destroyed: usable during static teardown
  return *s;
}

}  // namespace

LogSink set_log_sink(LogSink sink) {
  auto& s = state();
  std::lock_guard<std::recursive_mutex> lock(s.mutex);
  LogSink previous = std::move(s.sink);
  s.sink = std::move(sink);
  s.has_sink.store(static_cast<bool>(s.sink));
  return previous;
}

void set_log_level(LogLevel level) { state().level.store(static_cast<int>(level)); }

LogLevel log_level() { return static_cast<LogLevel>(state().level.load()); }

bool log_enabled(LogLevel level) {
  const auto& s = state();
  return level != LogLevel::kOff && s.has_sink.load() &&
         static_cast<int>(level) >= s.level.load();
}

void log(LogLevel level, std::string_view message) {
  if (!log_enabled(level)) return;
  auto& s = state();
  std::lock_guard<std::recursive_mutex> lock(s.mutex);
  if (!s.sink) return;
  try {
    s.sink(level, message);
  } catch (...) {
    // Logging must never change the library's control flow.
  }
}

std::string_view to_string(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
    case LogLevel::kOff: return "off";
  }
  return "?";
}

LogLevel parse_log_level(std::string_view name) {
  if (name == "debug") return LogLevel::kDebug;
  if (name == "info") return LogLevel::kInfo;
  if (name == "warn" || name == "warning") return LogLevel::kWarn;
  if (name == "error") return LogLevel::kError;
  if (name == "off") return LogLevel::kOff;
  throw ConfigError("expected a log level (debug, info, warn, error, off), found '" +
                    std::string(name) + "'");
}

}  // namespace selfmodel
