#include "selfmodel/core/run_dir.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/version.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

void write_json(const fs::path& path, const nlohmann::json& value) {
  // Replace invalid UTF-8 instead of throwing: a run's output must not be lost to one bad byte.
  write_atomic(path, value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

nlohmann::json read_json(const fs::path& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw FormatError(path.string() + ": invalid JSON at byte " + std::to_string(e.byte) + ": " +
                      e.what());
  }
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string hostname() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "unknown";
  return buf;
}

nlohmann::json make_run_info(std::uint64_t seed, const std::vector<std::string>& command_line) {
  nlohmann::json j;
  j["seed"] = seed;
  j["version"] = version();
  j["git_revision"] = git_revision();
  j["library_versions"] = library_versions();
  j["command_line"] = command_line;
  j["hostname"] = hostname();
  j["start_time_utc"] = utc_timestamp();
  return j;
}

void refuse_overwrite(const fs::path& path, bool force) {
  if (!force && fs::exists(path)) throw IoError("'" + path.string() + "' exists; pass --force to overwrite it");
}

RunDir RunDir::create_with_run_info(const RunOutput& out, std::uint64_t seed) {
  RunDir run = create(out.path, out.force);
  run.write_run_info(seed, out.command_line);
  return run;
}

RunDir RunDir::create(const fs::path& path, bool force) {
  if (path.empty()) throw IoError("run directory: expected a path, got an empty one");
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw IoError("run directory '" + path.string() + "' exists and is not a directory");
    if (!fs::is_empty(path, ec)) {
      if (!force)
        throw IoError("run directory '" + path.string() +
                      "' exists and is not empty; choose another --out or pass --force to reuse it");
      fs::remove(path / "summary.json", ec);
      if (ec)
        throw IoError("cannot remove stale '" + (path / "summary.json").string() +
                      "': " + ec.message());
    }
  } else {
    fs::create_directories(path, ec);
    if (ec) throw IoError("cannot create run directory '" + path.string() + "': " + ec.message());
  }
  return RunDir(path);
}

void RunDir::write_config(std::string_view resolved_yaml) const {
  std::string text =
      "# Resolved configuration of this run: every option, defaults included.\n"
      "# Re-run with: --config " + file("config.yaml").string() + "\n\n";
  text += resolved_yaml;
  write_atomic(file("config.yaml"), text);
}

void RunDir::write_run_info(std::uint64_t seed, const std::vector<std::string>& command_line,
                            const nlohmann::json& extra) const {
  nlohmann::json j = make_run_info(seed, command_line);
  if (extra.is_object())
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_json(file("run.json"), j);
}

void RunDir::write_summary(const nlohmann::json& summary) const {
  write_json(file("summary.json"), summary);
}

void RunDir::write_json_file(std::string_view name, const nlohmann::json& value) const {
  write_json(file(name), value);
}

}  // namespace selfmodel
