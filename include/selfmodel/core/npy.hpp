#pragma once
/// @file
/// NumPy .npy and .npz files, so that Python users read selfmodel's datasets with numpy.load.
///
/// Writing: .npy format version 1.0, little-endian, C (row-major) order; .npz is an
/// uncompressed zip of "<name>.npy" members (like numpy.savez), with fixed timestamps so the
/// same arrays always give the same bytes. Both are written atomically (write_atomic).
/// Reading: .npy versions 1.0–3.0; .npz stored (uncompressed) members, CRC-checked. Supported
/// dtypes: f4, f8, i4, i8, u1, b1. Everything malformed throws FormatError naming the file
/// (and the member, for .npz) and what was expected.
/// Limits: members and archives below 4 GiB (no zip64 writing); numpy.savez_compressed files
/// (deflate) are refused with a clear message. Assumes a little-endian host (x86-64, ARM).
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

/// dtype code of a supported element type: float "f4", double "f8", int32 "i4", int64 "i8",
/// uint8 "u1", bool "b1".
template <class T>
constexpr const char* npy_dtype_of() {
  if constexpr (std::is_same_v<T, float>) return "f4";
  else if constexpr (std::is_same_v<T, double>) return "f8";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "i4";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "i8";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "u1";
  else if constexpr (std::is_same_v<T, bool>) return "b1";
  else static_assert(sizeof(T) == 0, "unsupported npy element type");
}

/// Bytes per element of a dtype code; throws FormatError for an unknown code.
std::size_t npy_item_size(std::string_view dtype);

/// An n-dimensional array as stored in a .npy file.
struct NpyArray {
  std::string dtype = "f8";          ///< "f4", "f8", "i4", "i8", "u1" or "b1"
  std::vector<std::int64_t> shape;   ///< C order; empty = a 0-d scalar
  std::vector<char> data;            ///< little-endian elements, row-major, size()·item_size() bytes

  /// Number of elements (product of shape; 1 for a scalar).
  std::int64_t size() const {
    std::int64_t n = 1;
    for (auto d : shape) n *= d;
    return n;
  }
  /// Bytes per element.
  std::size_t item_size() const { return npy_item_size(dtype); }

  /// An array of `shape` holding `values` (row-major, size() elements) of type T.
  template <class T>
  static NpyArray from(std::vector<std::int64_t> shape, const T* values) {
    NpyArray a;
    a.dtype = npy_dtype_of<T>();
    a.shape = std::move(shape);
    const auto n = static_cast<std::size_t>(a.size());
    a.data.resize(n * sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {
      for (std::size_t i = 0; i < n; ++i) a.data[i] = values[i] ? 1 : 0;
    } else if (n > 0) {
      const char* bytes = reinterpret_cast<const char*>(values);
      std::copy(bytes, bytes + n * sizeof(T), a.data.begin());
    }
    return a;
  }
  /// A 1-d array of `values`.
  template <class T>
  static NpyArray from(const std::vector<T>& values) {
    if constexpr (std::is_same_v<T, bool>) {
      std::vector<char> tmp(values.begin(), values.end());
      NpyArray a;
      a.dtype = "b1";
      a.shape = {static_cast<std::int64_t>(values.size())};
      a.data = std::move(tmp);
      return a;
    } else {
      return from<T>({static_cast<std::int64_t>(values.size())}, values.data());
    }
  }
  /// The elements as T (row-major). Throws FormatError if dtype is not exactly T's.
  template <class T>
  std::vector<T> values() const {
    if (dtype != npy_dtype_of<T>())
      throw FormatError(std::string("npy array: expected dtype ") + npy_dtype_of<T>() +
                        ", found " + dtype);
    const auto n = static_cast<std::size_t>(size());
    if (data.size() != n * sizeof(T))
      throw FormatError("npy array: data size " + std::to_string(data.size()) +
                        " does not match shape (" + std::to_string(n) + " elements)");
    std::vector<T> out(n);
    if constexpr (std::is_same_v<T, bool>) {
      for (std::size_t i = 0; i < n; ++i) out[i] = data[i] != 0;
    } else if (n > 0) {
      std::memcpy(out.data(), data.data(), n * sizeof(T));
    }
    return out;
  }
};

/// A matrix as a 2-d f8 array of shape (rows, cols), converted to row-major.
NpyArray to_npy(const Eigen::MatrixXd& m);
/// A matrix as a 2-d f4 array of shape (rows, cols), converted to row-major.
NpyArray to_npy(const Eigen::MatrixXf& m);
/// A vector as a 1-d f8 array of shape (n,).
NpyArray to_npy(const Eigen::VectorXd& v);
/// A vector as a 1-d f4 array of shape (n,).
NpyArray to_npy(const Eigen::VectorXf& v);
/// Any numeric array of 0, 1 or 2 dimensions as a double matrix: (r, c) → r×c,
/// (n,) → n×1, scalar → 1×1. Throws FormatError for more dimensions.
Eigen::MatrixXd to_matrix_d(const NpyArray& a);
/// As to_matrix_d, in single precision.
Eigen::MatrixXf to_matrix_f(const NpyArray& a);

/// The complete .npy file bytes of `a` (format 1.0). Throws FormatError if the data size does
/// not match the shape or the header would exceed 65535 bytes.
std::string encode_npy(const NpyArray& a);
/// Parses .npy bytes; `where` names the source in error messages (e.g. "x.npz:obs.npy").
NpyArray decode_npy(std::string_view bytes, const std::string& where);

/// Writes one array to a .npy file atomically.
void write_npy(const std::filesystem::path& path, const NpyArray& a);
/// Reads a .npy file. FormatError (naming the file) on a bad or truncated file.
NpyArray read_npy(const std::filesystem::path& path);

/// Writes named arrays (member "<name>.npy" each, in the given order) to an .npz file
/// atomically. Names must be non-empty and unique.
void write_npz(const std::filesystem::path& path,
               const std::vector<std::pair<std::string, NpyArray>>& members);
/// Overload for a map (members in key order).
void write_npz(const std::filesystem::path& path, const std::map<std::string, NpyArray>& members);
/// Reads an .npz file into name → array (names without ".npy"). FormatError naming the file
/// and member on a truncated archive, bad signature, CRC mismatch, compressed member or bad
/// .npy content.
std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path);

}  // namespace selfmodel
