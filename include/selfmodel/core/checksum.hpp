#pragma once
/// @file
/// Checksums for file formats (the zip/npz container and selfmodel's binary model files).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace selfmodel {

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zip and zlib use), continuing from
/// `crc` (pass 0 to start). crc32("123456789") == 0xCBF43926.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);
/// Convenience overload for a byte string.
inline std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0) {
  return crc32(bytes.data(), bytes.size(), crc);
}

}  // namespace selfmodel
