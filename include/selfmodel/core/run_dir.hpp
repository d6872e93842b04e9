#pragma once
/// @file
/// Run directories: every experiment run writes its resolved config, its provenance (seed, git
/// revision, library versions, command line, host, start time) and finally its summary into
/// one directory, all through atomic writes. summary.json is written last, so its presence
/// means "this run finished".
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace selfmodel {

/// Writes `value` as pretty-printed JSON (2-space indent, trailing newline) atomically.
/// Non-finite numbers, which JSON cannot hold, are written as null by nlohmann-json.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);
/// Reads a JSON file. Throws IoError if unreadable, FormatError naming the file and byte
/// position on a parse error.
nlohmann::json read_json(const std::filesystem::path& path);

/// Current UTC time as ISO 8601, e.g. "2024-05-01T12:34:56Z".
std::string utc_timestamp();
/// This machine's host name ("unknown" if unavailable).
std::string hostname();

/// The provenance record saved as run.json: {"seed", "git_revision", "version",
/// "library_versions", "command_line", "hostname", "start_time_utc"}.
nlohmann::json make_run_info(std::uint64_t seed, const std::vector<std::string>& command_line);

/// Where a program's run writes: its output (a run directory or a file), whether existing output
/// may be replaced, and the command line its provenance record (make_run_info) names. The
/// experiment entry points take one, so that an app only passes on its --out, --force and argv.
struct RunOutput {
  std::filesystem::path path;             ///< the run directory or output file
  bool force = false;                     ///< replace existing output (--force)
  std::vector<std::string> command_line;  ///< argv, for run.json or a file's provenance
};

/// Throws IoError "'<path>' exists; pass --force to overwrite it" if `path` exists and `force`
/// is false; does nothing otherwise.
void refuse_overwrite(const std::filesystem::path& path, bool force);

/// One run's output directory.
class RunDir {
 public:
  /// Creates `path` (and parents). Throws IoError if it exists and is not empty, unless
  /// `force`, in which case it is reused: files are overwritten as they are written, and a
  /// stale summary.json is removed at once so the run does not look finished. Refuses a path
  /// that is an existing regular file in any case.
  static RunDir create(const std::filesystem::path& path, bool force = false);
  /// create(out.path, out.force), then writes run.json (write_run_info with `seed` and
  /// out.command_line). Throws IoError as create.
  static RunDir create_with_run_info(const RunOutput& out, std::uint64_t seed);

  /// The directory.
  const std::filesystem::path& path() const { return path_; }
  /// path() / name.
  std::filesystem::path file(std::string_view name) const { return path_ / std::string(name); }

  /// Writes config.yaml (use to_yaml(options) from config.hpp to produce the text); a header
  /// comment says it is the resolved configuration.
  void write_config(std::string_view resolved_yaml) const;
  /// Writes run.json from make_run_info(seed, command_line), plus `extra` keys merged in.
  void write_run_info(std::uint64_t seed, const std::vector<std::string>& command_line,
                      const nlohmann::json& extra = nlohmann::json::object()) const;
  /// Writes summary.json (do this last).
  void write_summary(const nlohmann::json& summary) const;
  /// Writes any JSON file inside the run directory.
  void write_json_file(std::string_view name, const nlohmann::json& value) const;

 private:
  explicit RunDir(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

}  // namespace selfmodel
