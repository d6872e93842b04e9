#pragma once
/// @file
/// Atomic file output: every result, model and dataset is written to a temporary file in the
/// destination's directory, flushed and fsync'ed, then renamed over the destination. A crash or
/// an exception mid-write therefore never leaves a half-written or truncated file behind, and an
/// existing file is either fully replaced or untouched.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace selfmodel {

/// Writes `bytes` to `path` atomically. Creates missing parent directories.
/// Throws IoError naming the path on any failure; the destination is then unchanged.
void write_atomic(const std::filesystem::path& path, std::string_view bytes);

/// Streams into `path` atomically: `writer` fills a binary ostream that goes to a temporary
/// file; if `writer` throws, the temporary is removed, the destination is unchanged and the
/// exception propagates.
void write_atomic(const std::filesystem::path& path,
                  const std::function<void(std::ostream&)>& writer);

/// Reads a whole file into a string. Throws IoError naming the path if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace selfmodel
