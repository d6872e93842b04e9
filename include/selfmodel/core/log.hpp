#pragma once
/// @file
/// The library's logger. selfmodel is silent unless the application installs a sink: library
/// code calls log_info(...) etc., and the app decides where messages go (the apps forward them
/// to spdlog). Thread-safe: messages may be logged from any thread; calls into the sink are
/// serialised, so a sink need not be thread-safe itself.
#include <functional>
#include <string>
#include <string_view>

namespace selfmodel {

/// Severity of a log message, in increasing order; kOff as a level disables everything.
enum class LogLevel : int { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

/// Receives every message at or above the current level. Must not throw (exceptions from a
/// sink are swallowed so that logging never changes control flow).
using LogSink = std::function<void(LogLevel, std::string_view)>;

/// Installs `sink` (an empty function restores silence). Returns the previous sink.
LogSink set_log_sink(LogSink sink);
/// Sets the minimum level that reaches the sink (default kInfo).
void set_log_level(LogLevel level);
/// The current minimum level.
LogLevel log_level();
/// Whether a message at `level` would reach a sink (cheap; use it to skip expensive formatting).
bool log_enabled(LogLevel level);

/// Logs `message` at `level`.
void log(LogLevel level, std::string_view message);
/// Logs at kDebug.
inline void log_debug(std::string_view message) { log(LogLevel::kDebug, message); }
/// Logs at kInfo.
inline void log_info(std::string_view message) { log(LogLevel::kInfo, message); }
/// Logs at kWarn.
inline void log_warn(std::string_view message) { log(LogLevel::kWarn, message); }
/// Logs at kError.
inline void log_error(std::string_view message) { log(LogLevel::kError, message); }

/// "debug", "info", "warn", "error" or "off".
std::string_view to_string(LogLevel level);
/// Parses the names of to_string (also "warning"); throws ConfigError otherwise.
LogLevel parse_log_level(std::string_view name);

}  // namespace selfmodel
