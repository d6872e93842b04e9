#include "selfmodel/core/binary_io.hpp"

#include <cstdio>
#include <cstring>

#include "selfmodel/core/checksum.hpp"
#include "selfmodel/core/error.hpp"

namespace selfmodel {
namespace {

// The formats are little-endian on disk; every supported target is little-endian too, which
// this check makes explicit instead of byte-swapping silently on a platform we never test.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "selfmodel's binary formats assume a little-endian host"
#endif
static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE-754 float/double expected");

template <typename T>
void put_le(std::string& buf, T v) {
  unsigned char b[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  buf.append(reinterpret_cast<const char*>(b), sizeof(T));
}

template <typename T>
T get_le(const char* p) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    v |= static_cast<T>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

}  // namespace

void BinaryWriter::u8(std::uint8_t v) { buf_.push_back(static_cast<char>(v)); }
void BinaryWriter::u32(std::uint32_t v) { put_le(buf_, v); }
void BinaryWriter::u64(std::uint64_t v) { put_le(buf_, v); }
void BinaryWriter::i64(std::int64_t v) { put_le(buf_, static_cast<std::uint64_t>(v)); }
void BinaryWriter::f32(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  put_le(buf_, u);
}
void BinaryWriter::f64(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  put_le(buf_, u);
}
void BinaryWriter::str(std::string_view s) {
  u64(s.size());
  buf_.append(s.data(), s.size());
}
void BinaryWriter::bytes(const void* data, std::size_t size) {
  buf_.append(static_cast<const char*>(data), size);
}
void BinaryWriter::f32_array(const float* data, std::size_t n) {
  // Little-endian host: the in-memory representation is the on-disk one.
  bytes(data, n * sizeof(float));
}
void BinaryWriter::f64_array(const double* data, std::size_t n) {
  bytes(data, n * sizeof(double));
}

BinaryReader::BinaryReader(std::string_view data, std::string source)
    : data_(data), source_(std::move(source)) {}

void BinaryReader::fail(const std::string& message) const {
  throw FormatError(source_ + ": " + message + " (at offset " + std::to_string(pos_) + ")");
}

void BinaryReader::need(std::size_t n, const char* what) const {
  if (remaining() < n)
    fail(std::string("truncated: expected ") + std::to_string(n) + " bytes for " + what +
         ", found " + std::to_string(remaining()));
}

std::uint8_t BinaryReader::u8(const char* what) {
  need(1, what);
  return static_cast<std::uint8_t>(data_[pos_++]);
}
std::uint32_t BinaryReader::u32(const char* what) {
  need(4, what);
  const auto v = get_le<std::uint32_t>(data_.data() + pos_);
  pos_ += 4;
  return v;
}
std::uint64_t BinaryReader::u64(const char* what) {
  need(8, what);
  const auto v = get_le<std::uint64_t>(data_.data() + pos_);
  pos_ += 8;
  return v;
}
std::int64_t BinaryReader::i64(const char* what) { return static_cast<std::int64_t>(u64(what)); }
float BinaryReader::f32(const char* what) {
  const std::uint32_t u = u32(what);
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}
double BinaryReader::f64(const char* what) {
  const std::uint64_t u = u64(what);
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}
std::string BinaryReader::str(const char* what, std::size_t max_len) {
  const std::uint64_t n = u64(what);
  if (n > max_len)
    fail(std::string("implausible length ") + std::to_string(n) + " for " + what +
         " (limit " + std::to_string(max_len) + ")");
  return std::string(view(static_cast<std::size_t>(n), what));
}
void BinaryReader::bytes(void* out, std::size_t size, const char* what) {
  need(size, what);
  std::memcpy(out, data_.data() + pos_, size);
  pos_ += size;
}
void BinaryReader::f32_array(float* out, std::size_t n, const char* what) {
  if (n > remaining() / sizeof(float))
    fail(std::string("truncated: expected ") + std::to_string(n) + " float values for " + what +
         ", found " + std::to_string(remaining()) + " bytes");
  bytes(out, n * sizeof(float), what);
}
void BinaryReader::f64_array(double* out, std::size_t n, const char* what) {
  if (n > remaining() / sizeof(double))
    fail(std::string("truncated: expected ") + std::to_string(n) + " double values for " + what +
         ", found " + std::to_string(remaining()) + " bytes");
  bytes(out, n * sizeof(double), what);
}
std::string_view BinaryReader::view(std::size_t size, const char* what) {
  need(size, what);
  const std::string_view v = data_.substr(pos_, size);
  pos_ += size;
  return v;
}
void BinaryReader::expect_end() const {
  if (remaining() != 0)
    fail(std::to_string(remaining()) + " unexpected trailing bytes");
}

std::string seal_envelope(std::string_view magic, std::uint32_t version, std::string_view payload) {
  if (magic.size() != 8) throw std::invalid_argument("seal_envelope: magic must be 8 bytes");
  BinaryWriter w;
  w.bytes(magic.data(), magic.size());
  w.u32(version);
  w.u64(payload.size());
  w.bytes(payload.data(), payload.size());
  w.u32(crc32(payload));
  return w.take();
}

std::string_view open_envelope(std::string_view bytes, const std::string& source,
                               std::string_view magic, std::uint32_t version,
                               const std::string& kind) {
  if (magic.size() != 8) throw std::invalid_argument("open_envelope: magic must be 8 bytes");
  BinaryReader head(bytes, source);
  if (bytes.size() < magic.size() || bytes.substr(0, magic.size()) != magic)
    head.fail("not a selfmodel " + kind + " file (bad magic)");
  if (bytes.size() < magic.size() + 4 + 8 + 4)
    head.fail("truncated " + kind + " file (" + std::to_string(bytes.size()) +
              " bytes, too short for the 24-byte envelope)");
  head.view(magic.size(), "magic");
  const std::uint32_t found = head.u32("format version");
  if (found != version)
    head.fail("unsupported " + kind + " format version " + std::to_string(found) + " (expected " +
              std::to_string(version) + ")");
  const std::uint64_t len = head.u64("payload length");
  if (len > head.remaining() || head.remaining() - len != 4)
    head.fail("truncated or padded " + kind + " file: header announces a " + std::to_string(len) +
              "-byte payload plus a 4-byte CRC, found " + std::to_string(head.remaining()) +
              " bytes");
  const std::string_view payload = head.view(static_cast<std::size_t>(len), "payload");
  const std::uint32_t stored = head.u32("CRC-32");
  const std::uint32_t actual = crc32(payload);
  if (stored != actual) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "checksum mismatch: stored CRC-32 %08x, computed %08x",
                  static_cast<unsigned>(stored), static_cast<unsigned>(actual));
    head.fail(std::string(buf) + " (corrupt " + kind + " file)");
  }
  return payload;
}

}  // namespace selfmodel
