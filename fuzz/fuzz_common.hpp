#pragma once
// Shared by the libFuzzer harnesses (fuzz/*.cpp): every harness feeds one input to one reader of
// untrusted files. A selfmodel::Error (a clear rejection) is the expected outcome of a bad
// input; anything else escaping (another exception, a crash, a sanitizer report, a hang) is a
// finding. The same harness sources are linked with replay_main.cpp in the normal build, where
// ctest replays the regression corpus (fuzz/regression/<harness>/).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "selfmodel/core/error.hpp"

namespace selfmodel::fuzz {

/// The input as bytes.
inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A per-process scratch directory (created once).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path d = [] {
    auto p = std::filesystem::temp_directory_path() / ("selfmodel_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

/// Writes `content` to scratch()/name and returns the path.
inline std::filesystem::path write_file(const std::string& name, std::string_view content) {
  const auto p = scratch() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return p;
}

/// Runs `f`, treating a selfmodel::Error as the expected rejection of a bad input.
template <class F>
int run_one(F&& f) {
  try {
    f();
  } catch (const selfmodel::Error&) {
  }
  return 0;
}

}  // namespace selfmodel::fuzz
