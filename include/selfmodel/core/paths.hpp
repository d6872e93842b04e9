#pragma once
/// @file
/// Locating the shipped data (configs/ and robots/). Search order:
///   1. the environment variable SELFMODEL_DATA_DIR (an error if set but not a data dir),
///   2. <directory of the running executable>/../share/selfmodel (an installed tree),
///   3. the source tree the library was built from (development builds),
///   4. the install prefix's share/selfmodel compiled into the library.
/// A data dir is a directory containing configs/ or robots/.
#include <filesystem>
#include <vector>

namespace selfmodel {

/// The candidate data directories in search order (existing or not), for messages.
std::vector<std::filesystem::path> data_dir_candidates();
/// The first valid data directory. Throws IoError listing every place it looked.
std::filesystem::path data_dir();
/// Resolves `relative` (e.g. "robots/ant.urdf") against each valid data directory in search
/// order; an absolute path, or a relative one that exists from the working directory, is
/// returned as is. Throws IoError listing every path tried.
std::filesystem::path resolve_data_file(const std::filesystem::path& relative);
/// Absolute path of the running executable (empty if unknown).
std::filesystem::path executable_path();

}  // namespace selfmodel
