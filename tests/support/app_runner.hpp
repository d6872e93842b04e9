#pragma once
// Test support: runs one of the built selfmodel-* programs and captures its exit code, stdout
// and stderr. Header-only, shared by every app smoke test.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace selfmodel::test_support {

/// Exit code (-1 if killed by a signal) and captured output of one program run.
struct AppResult {
  int code = -1;
  std::string out, err;
};

/// A fresh scratch directory unique to this process and `tag`.
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("selfmodel_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

/// Whole file as a string ("" if missing).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Path of a built app (SELFMODEL_BINARY_DIR/apps/<name>).
inline std::filesystem::path app_binary(const std::string& name) {
  return std::filesystem::path(SELFMODEL_BINARY_DIR) / "apps" / name;
}

/// `p` in single quotes, as one shell word for run_app_binary's `args`.
inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Runs `name args` through the shell (args are shell words, quote paths yourself).
inline AppResult run_app_binary(const std::string& name, const std::string& args) {
  const auto d = scratch_dir("app_run");
  const std::string cmd = "'" + app_binary(name).string() + "' " + args + " > '" +
                          (d / "out.txt").string() + "' 2> '" + (d / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  AppResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(d / "out.txt");
  r.err = slurp(d / "err.txt");
  return r;
}

/// Number of '\n' in a string.
inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace selfmodel::test_support
