#pragma once
/// @file
/// Little-endian binary encoding helpers shared by selfmodel's file formats (models, policies,
/// checkpoints). A BinaryWriter appends to a byte string; a BinaryReader walks a byte string and
/// throws FormatError naming the source (a file name or "<memory>"), the offset and what it was
/// reading when the data runs out or does not match.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace selfmodel {

/// Appends fixed-width little-endian values to a byte string.
class BinaryWriter {
 public:
  /// Appends one byte.
  void u8(std::uint8_t v);
  /// Appends a 32-bit unsigned integer (4 bytes, little-endian).
  void u32(std::uint32_t v);
  /// Appends a 64-bit unsigned integer (8 bytes, little-endian).
  void u64(std::uint64_t v);
  /// Appends a 64-bit signed integer (8 bytes, two's complement, little-endian).
  void i64(std::int64_t v);
  /// Appends an IEEE-754 binary32 value (4 bytes).
  void f32(float v);
  /// Appends an IEEE-754 binary64 value (8 bytes).
  void f64(double v);
  /// Appends a length-prefixed string (u64 length, then the bytes).
  void str(std::string_view s);
  /// Appends raw bytes without a length prefix.
  void bytes(const void* data, std::size_t size);
  /// Appends `n` floats (4 bytes each) / doubles (8 bytes each), no length prefix.
  void f32_array(const float* data, std::size_t n);
  /// Appends `n` doubles (8 bytes each), no length prefix.
  void f64_array(const double* data, std::size_t n);

  /// The bytes written so far.
  const std::string& data() const { return buf_; }
  /// Moves the bytes out (the writer is empty afterwards).
  std::string take() { return std::move(buf_); }
  /// Number of bytes written so far.
  std::size_t size() const { return buf_.size(); }

 private:
  std::string buf_;
};

/// Reads fixed-width little-endian values from a byte string it does not own (the string must
/// outlive the reader). Every read checks the remaining length first.
class BinaryReader {
 public:
  /// `source` names the data in error messages (a file path or "<memory>").
  BinaryReader(std::string_view data, std::string source);

  /// Reads one byte; `what` names the field in the FormatError thrown on truncation (so do all readers below).
  std::uint8_t u8(const char* what);
  /// Reads a little-endian unsigned 32-bit integer.
  std::uint32_t u32(const char* what);
  /// Reads a little-endian unsigned 64-bit integer.
  std::uint64_t u64(const char* what);
  /// Reads a little-endian signed 64-bit integer.
  std::int64_t i64(const char* what);
  /// Reads an IEEE-754 binary32 value (4 bytes).
  float f32(const char* what);
  /// Reads an IEEE-754 binary64 value (8 bytes).
  double f64(const char* what);
  /// A length-prefixed string; refuses lengths above `max_len` bytes.
  std::string str(const char* what, std::size_t max_len = 1u << 20);
  /// Copies `size` raw bytes into `out`.
  void bytes(void* out, std::size_t size, const char* what);
  /// Reads `n` floats / doubles into `out`.
  void f32_array(float* out, std::size_t n, const char* what);
  /// Reads `n` doubles (8 bytes each) into `out`.
  void f64_array(double* out, std::size_t n, const char* what);
  /// A view of the next `size` bytes, advancing past them.
  std::string_view view(std::size_t size, const char* what);

  /// Bytes not yet read.
  std::size_t remaining() const { return data_.size() - pos_; }
  /// Current offset from the start of the data.
  std::size_t offset() const { return pos_; }
  /// The name given at construction.
  const std::string& source() const { return source_; }
  /// Throws FormatError unless every byte has been consumed.
  void expect_end() const;
  /// Throws FormatError "<source>: <message> (at offset N)".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void need(std::size_t n, const char* what) const;
  std::string_view data_;
  std::size_t pos_ = 0;
  std::string source_;
};

/// selfmodel's checksummed file envelope, shared by the MLP, policy and self-model formats:
/// 8-byte magic, u32 format version, u64 payload length, the payload, u32 CRC-32 of the payload.
/// `magic` must be exactly 8 bytes.
std::string seal_envelope(std::string_view magic, std::uint32_t version, std::string_view payload);

/// Checks an envelope written by seal_envelope and returns a view of its payload. Throws
/// FormatError naming `source` and `kind` (e.g. "MLP", "policy", "self-model") for a wrong magic,
/// an unsupported version ("version N (expected M)"), a truncated or padded file, or a checksum
/// (CRC-32) mismatch.
std::string_view open_envelope(std::string_view bytes, const std::string& source,
                               std::string_view magic, std::uint32_t version,
                               const std::string& kind);

}  // namespace selfmodel
