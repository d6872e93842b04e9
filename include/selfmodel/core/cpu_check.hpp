#pragma once
/// @file
/// The instruction-set level libselfmodel was compiled for, and the load-time check that the CPU
/// running it has that level (so an unsuitable CPU gets a clear message, not SIGILL).
#include <string>
#include <vector>

namespace selfmodel {

/// The `-march=` value libselfmodel was compiled with: "x86-64-v3" (the default), "native",
/// another level, or "" (the compiler's default).
std::string compiled_instruction_set();

/// Names of the CPU features that `level` ("x86-64", "x86-64-v2", "x86-64-v3" or "x86-64-v4")
/// needs and this CPU (with this OS) lacks, e.g. {"avx2", "fma"}; empty when the CPU has them.
/// Throws ConfigError for any other level name. Features named in the environment variable
/// SELFMODEL_CPU_CHECK_MASK (comma-separated; a test hook) are treated as absent.
std::vector<std::string> missing_cpu_features(const std::string& level);

}  // namespace selfmodel
