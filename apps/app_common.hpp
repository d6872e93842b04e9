#pragma once
/// @file
/// Shared scaffolding of the selfmodel-* programs (header-only; apps only, not library API).
/// Every app: common flags, one run_app() wrapper that turns exceptions into a one-line message
/// and a distinct exit code (see ExitCode), and spdlog as the library's log sink.
///
/// @code
///   int main(int argc, char** argv) {
///     selfmodel::app::App app("selfmodel-train", "Trains a policy.");
///     std::string robot;
///     app.cli().add_option("--robot", robot, "robot name")->required();
///     return selfmodel::app::run_app(argc, argv, app, [&](selfmodel::app::App& a) {
///       TrainOptions opts;
///       selfmodel::load_options(a.load_config(), "", opts);
///       const auto result = train_to_dir(opts, a.run_output(), a.progress());  // experiment/
///       std::cout << ... result ...;
///       return 0;
///     });
///   }
/// @endcode
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/core/version.hpp"

namespace selfmodel::app {

/// Which common flags an app offers (bit set).
enum CommonFlag : unsigned {
  kConfigFile = 1u << 0,  ///< --config FILE
  kSet = 1u << 1,         ///< --set key.path=value (repeatable, later wins)
  kSeed = 1u << 2,        ///< --seed N
  kOut = 1u << 3,         ///< --out PATH and --force
  kVerbosity = 1u << 4,   ///< --quiet, --verbose, --progress-interval
  kAllFlags = kConfigFile | kSet | kSeed | kOut | kVerbosity,
};

/// Values of the common flags after parsing.
struct CommonFlags {
  std::string config_file;          ///< --config (empty: none, defaults only)
  std::vector<std::string> sets;    ///< --set assignments in command-line order
  bool has_seed = false;            ///< whether --seed was given
  std::uint64_t seed = 0;           ///< --seed
  std::string out;                  ///< --out run directory
  bool force = false;               ///< --force: reuse a non-empty --out
  bool quiet = false;               ///< --quiet: warnings and errors only, no progress
  bool verbose = false;             ///< --verbose: debug messages
  double progress_interval = 10.0;  ///< seconds between plain progress lines (not on a TTY)
};

/// One command-line program: its CLI11 parser with the common flags, plus helpers.
class App {
 public:
  /// `name` is used as the prefix of error messages; `flags` selects the common flags.
  App(std::string name, std::string description, unsigned flags = kAllFlags)
      : name_(std::move(name)), cli_(std::move(description), name_) {
    cli_.set_version_flag("--version", version_line());
    if (flags & kConfigFile)
      cli_.add_option("--config", flags_.config_file, "YAML configuration file")
          ->check(CLI::ExistingFile);
    if (flags & kSet)
      cli_.add_option("--set", flags_.sets,
                      "override a key: --set a.b.c=value (YAML value; repeatable, later wins)")
          ->take_all()
          ->allow_extra_args(false);
    if (flags & kSeed) seed_opt_ = cli_.add_option("--seed", flags_.seed, "root random seed");
    if (flags & kOut) {
      cli_.add_option("--out", flags_.out, "run directory to create");
      cli_.add_flag("--force", flags_.force, "reuse a non-empty run directory");
    }
    if (flags & kVerbosity) {
      auto* q = cli_.add_flag("-q,--quiet", flags_.quiet, "only warnings and errors, no progress");
      cli_.add_flag("-v,--verbose", flags_.verbose, "debug messages")->excludes(q);
      cli_.add_option("--progress-interval", flags_.progress_interval,
                      "seconds between progress lines when stderr is not a terminal")
          ->check(CLI::PositiveNumber);
    }
  }

  /// The CLI11 parser, to add app-specific options before run_app().
  CLI::App& cli() { return cli_; }
  /// The parsed common flags (valid inside the run_app body).
  const CommonFlags& flags() const { return flags_; }
  /// The program name.
  const std::string& name() const { return name_; }
  /// Whether option `name` (e.g. "--steps") was given on the command line. A value the user typed
  /// always overrides the config, even when it equals the variable's "unset" value (0, "", -1):
  /// apps test this, never the value, so a typed `--steps 0` reaches the range check and is
  /// refused instead of being replaced by a default.
  bool given(const std::string& name) const { return cli_.count(name) > 0; }
  /// If option `flag` was given, sets config key `key` to `value` (YAML text); messages about the
  /// value then name the flag ("collect.steps = 0 is out of range (must be >= 1) at --steps 0").
  void override_if_given(Config& config, const std::string& flag, const std::string& key,
                         const std::string& value) const {
    if (given(flag)) config.set(key + "=" + value, flag + " " + value);
  }
  /// argv as strings (for run.json).
  const std::vector<std::string>& command_line() const { return command_line_; }

  /// The configuration: --config file (if any), then each --set in order, then --seed as an
  /// override of `seed_key` (if given and seed_key is non-empty), so --seed wins.
  Config load_config(std::string_view seed_key = "seed") const {
    Config c = Config::from_file_and_overrides(flags_.config_file, flags_.sets);
    if (flags_.has_seed && !seed_key.empty())
      c.set(std::string(seed_key) + "=" + std::to_string(flags_.seed));
    return c;
  }

  /// --out, --force and the command line, for an experiment entry point that creates the run
  /// directory. ConfigError if --out is missing.
  RunOutput run_output() const {
    if (flags_.out.empty()) throw ConfigError("expected --out PATH (the run directory)");
    return {flags_.out, flags_.force, command_line_};
  }

  /// A progress callback printing to stderr (bar on a TTY, plain lines otherwise); empty with
  /// --quiet. Valid while this App lives.
  ProgressCallback progress() {
    if (flags_.quiet) return {};
    if (!printer_) printer_ = ProgressPrinter::for_stderr(flags_.progress_interval);
    return printer_->callback();
  }

  /// "<name> <version> (git <revision>)".
  std::string version_line() const {
    return name_ + " " + selfmodel::version() + " (git " + selfmodel::git_revision() + ")";
  }

 private:
  friend int run_app(int argc, char** argv, App& app, const std::function<int(App&)>& body);
  std::string name_;
  CLI::App cli_;
  CommonFlags flags_;
  CLI::Option* seed_opt_ = nullptr;
  std::vector<std::string> command_line_;
  std::unique_ptr<ProgressPrinter> printer_;
};

namespace detail {

/// Routes the library's log messages to an spdlog logger on stderr.
inline void install_spdlog_sink(LogLevel level) {
  auto logger = std::make_shared<spdlog::logger>(
      "selfmodel", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  logger->set_level(spdlog::level::trace);  // filtering happens in the library logger
  set_log_level(level);
  set_log_sink([logger](LogLevel l, std::string_view message) {
    spdlog::level::level_enum sl = spdlog::level::info;
    switch (l) {
      case LogLevel::kDebug: sl = spdlog::level::debug; break;
      case LogLevel::kInfo: sl = spdlog::level::info; break;
      case LogLevel::kWarn: sl = spdlog::level::warn; break;
      case LogLevel::kError: sl = spdlog::level::err; break;
      case LogLevel::kOff: return;
    }
    logger->log(sl, "{}", message);
  });
}

/// One line: newlines in exception messages become "; ".
inline std::string one_line(std::string s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\n') {
      if (i + 1 < s.size()) out += "; ";
    } else if (s[i] != '\r') {
      out += s[i];
    }
  }
  return out;
}

inline int fail(const App& app, const char* kind, const std::exception& e, ExitCode code) {
  std::cerr << app.name() << ": " << kind << ": " << one_line(e.what()) << std::endl;
  return static_cast<int>(code);
}

}  // namespace detail

/// Parses argv, installs the log sink (--quiet/--verbose), runs `body` and returns its exit
/// code. Exceptions become one line on stderr and an exit code: bad flags and ConfigError → 2,
/// RobotError → 3, FormatError → 4, IoError → 5, anything else → 1. --help and --version
/// print and return 0.
inline int run_app(int argc, char** argv, App& app, const std::function<int(App&)>& body) {
  int rc = static_cast<int>(ExitCode::kInternal);
  try {
    app.command_line_.assign(argv, argv + argc);
    try {
      app.cli_.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.cli_.exit(e);  // --help, --version
      std::cerr << app.name() << ": error: " << detail::one_line(e.what())
                << " (run with --help for usage)" << std::endl;
      return static_cast<int>(ExitCode::kConfig);
    }
    app.flags_.has_seed = app.seed_opt_ && app.seed_opt_->count() > 0;
    detail::install_spdlog_sink(app.flags_.verbose ? LogLevel::kDebug
                                : app.flags_.quiet ? LogLevel::kWarn
                                                   : LogLevel::kInfo);
    rc = body(app);
  } catch (const ConfigError& e) {
    rc = detail::fail(app, "config error", e, ExitCode::kConfig);
  } catch (const RobotError& e) {
    rc = detail::fail(app, "robot error", e, ExitCode::kRobot);
  } catch (const FormatError& e) {
    rc = detail::fail(app, "data file error", e, ExitCode::kFormat);
  } catch (const IoError& e) {
    rc = detail::fail(app, "I/O error", e, ExitCode::kIo);
  } catch (const std::bad_alloc& e) {
    rc = detail::fail(app, "out of memory", e, ExitCode::kInternal);
  } catch (const std::exception& e) {
    rc = detail::fail(app, "internal error", e, ExitCode::kInternal);
  } catch (...) {
    std::cerr << app.name() << ": internal error: unknown exception" << std::endl;
    rc = static_cast<int>(ExitCode::kInternal);
  }
  if (app.printer_) app.printer_->finish();
  set_log_sink({});
  return rc;
}

}  // namespace selfmodel::app
