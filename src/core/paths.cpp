#include "selfmodel/core/paths.hpp"

#include <cstdlib>
#include <string>

#include "selfmodel/core/error.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

namespace {

bool is_data_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "configs", ec) || fs::is_directory(p / "robots", ec);
}

std::string env_data_dir() {
  const char* v = std::getenv("SELFMODEL_DATA_DIR");
  return v ? std::string(v) : std::string();
}

}  // namespace

fs::path executable_path() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

std::vector<fs::path> data_dir_candidates() {
  std::vector<fs::path> c;
  const std::string env = env_data_dir();
  if (!env.empty()) c.emplace_back(env);
  const fs::path exe = executable_path();
  if (!exe.empty()) c.push_back((exe.parent_path() / ".." / "share" / "selfmodel").lexically_normal());
#ifdef SELFMODEL_SOURCE_DIR
  c.emplace_back(SELFMODEL_SOURCE_DIR);
#endif
#ifdef SELFMODEL_INSTALL_DATADIR
  c.emplace_back(SELFMODEL_INSTALL_DATADIR);
#endif
  return c;
}

fs::path data_dir() {
  const std::string env = env_data_dir();
  if (!env.empty()) {
    // An explicit setting that is wrong is an error, not a reason to look elsewhere.
    if (!is_data_dir(env))
      throw IoError("SELFMODEL_DATA_DIR='" + env +
                    "' is not a selfmodel data directory (expected it to contain configs/ or "
                    "robots/)");
    return env;
  }
  std::string tried;
  for (const auto& p : data_dir_candidates()) {
    if (is_data_dir(p)) return p;
    tried += (tried.empty() ? "" : ", ") + p.string();
  }
  throw IoError("cannot find the selfmodel data directory (configs/, robots/); looked in: " +
                tried + "; set SELFMODEL_DATA_DIR");
}

fs::path resolve_data_file(const fs::path& relative) {
  std::error_code ec;
  if (relative.is_absolute()) {
    if (fs::exists(relative, ec)) return relative;
    throw IoError("data file '" + relative.string() + "' does not exist");
  }
  if (fs::exists(relative, ec)) return relative;
  std::string tried = fs::absolute(relative, ec).string();
  const std::string env = env_data_dir();
  std::vector<fs::path> roots;
  if (!env.empty()) {
    data_dir();  // throws with a clear message if SELFMODEL_DATA_DIR is wrong
    roots.emplace_back(env);
  } else {
    roots = data_dir_candidates();
  }
  for (const auto& root : roots) {
    const fs::path p = root / relative;
    if (is_data_dir(root) && fs::exists(p, ec)) return p;
    tried += ", " + p.string();
  }
  throw IoError("cannot find data file '" + relative.string() + "'; looked in: " + tried);
}

}  // namespace selfmodel
