#include "selfmodel/core/npy.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <ostream>
#include <set>

#include "selfmodel/core/checksum.hpp"
#include "selfmodel/core/io.hpp"

namespace selfmodel {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicLen = 6;

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

void require_little_endian_host() {
  if (!host_is_little_endian())
    throw FormatError("npy: this build supports little-endian hosts only");
}

std::string descr_of(const std::string& dtype) {
  npy_item_size(dtype);  // validates
  return (dtype == "u1" || dtype == "b1" ? "|" : "<") + dtype;
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

std::size_t checked_bytes(const std::vector<std::int64_t>& shape, std::size_t item,
                          const std::string& where) {
  std::size_t n = item;
  for (auto d : shape) {
    if (d < 0) throw FormatError(where + ": negative dimension in shape " + shape_text(shape));
    if (d != 0 && n > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(d))
      throw FormatError(where + ": shape " + shape_text(shape) + " is too large");
    n *= static_cast<std::size_t>(d);
  }
  return n;
}

std::string header_of(const NpyArray& a) {
  std::string dict = "{'descr': '" + descr_of(a.dtype) +
                     "', 'fortran_order': False, 'shape': " + shape_text(a.shape) + ", }";
  // numpy pads with spaces so that magic + version + length + header is a multiple of 64.
  const std::size_t unpadded = kMagicLen + 2 + 2 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw FormatError("npy: header too long for format 1.0");
  std::string h(kMagic, kMagicLen);
  h += '\x01';
  h += '\x00';
  h += static_cast<char>(dict.size() & 0xFF);
  h += static_cast<char>((dict.size() >> 8) & 0xFF);
  return h + dict;
}

void check_data_size(const NpyArray& a, const std::string& where) {
  const std::size_t expected = checked_bytes(a.shape, a.item_size(), where);
  if (a.data.size() != expected)
    throw FormatError(where + ": data has " + std::to_string(a.data.size()) +
                      " bytes, expected " + std::to_string(expected) + " for dtype " + a.dtype +
                      " and shape " + shape_text(a.shape));
}

// --- a small parser for the header dict (a Python literal) -------------------------------

struct HeaderParser {
  std::string_view s;
  std::size_t i = 0;
  const std::string& where;

  [[noreturn]] void fail(const std::string& what) const {
    throw FormatError(where + ": bad .npy header (" + what + " at offset " + std::to_string(i) +
                      "): " + std::string(s));
  }
  void ws() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool eat(char c) {
    ws();
    if (i < s.size() && s[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  std::string str() {
    ws();
    if (i >= s.size() || (s[i] != '\'' && s[i] != '"')) fail("expected a quoted string");
    const char q = s[i++];
    const std::size_t end = s.find(q, i);
    if (end == std::string_view::npos) fail("unterminated string");
    std::string out(s.substr(i, end - i));
    i = end + 1;
    return out;
  }
  bool boolean() {
    ws();
    if (s.substr(i, 4) == "True") {
      i += 4;
      return true;
    }
    if (s.substr(i, 5) == "False") {
      i += 5;
      return false;
    }
    fail("expected True or False");
  }
  std::vector<std::int64_t> tuple() {
    std::vector<std::int64_t> out;
    expect('(');
    while (true) {
      if (eat(')')) return out;
      ws();
      std::size_t j = i;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j == i) fail("expected a dimension");
      if (j - i > 18) fail("dimension too large");
      out.push_back(std::stoll(std::string(s.substr(i, j - i))));
      i = j;
      if (i < s.size() && s[i] == 'L') ++i;  // Python 2 long suffix
      if (!eat(',')) {
        expect(')');
        return out;
      }
    }
  }
};

NpyArray parse_header_and_data(std::string_view bytes, const std::string& where) {
  if (bytes.size() < kMagicLen + 2 || bytes.substr(0, kMagicLen) != std::string_view(kMagic, kMagicLen))
    throw FormatError(where + ": not a .npy file (bad magic; expected \\x93NUMPY)");
  const auto major = static_cast<unsigned char>(bytes[kMagicLen]);
  std::size_t header_len = 0, pos = 0;
  const auto byte = [&](std::size_t k) { return static_cast<std::size_t>(static_cast<unsigned char>(bytes[k])); };
  if (major == 1) {
    if (bytes.size() < 10) throw FormatError(where + ": truncated .npy header");
    header_len = byte(8) | (byte(9) << 8);
    pos = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw FormatError(where + ": truncated .npy header");
    header_len = byte(8) | (byte(9) << 8) | (byte(10) << 16) | (byte(11) << 24);
    pos = 12;
  } else {
    throw FormatError(where + ": unsupported .npy format version " + std::to_string(major) +
                      " (expected 1, 2 or 3)");
  }
  if (bytes.size() - pos < header_len)
    throw FormatError(where + ": truncated .npy header (expected " + std::to_string(header_len) +
                      " header bytes, file has " + std::to_string(bytes.size() - pos) + ")");
  const std::string_view header = bytes.substr(pos, header_len);
  pos += header_len;

  HeaderParser p{header, 0, where};
  std::string descr;
  bool fortran = false, have_descr = false, have_order = false, have_shape = false;
  NpyArray a;
  p.expect('{');
  while (!p.eat('}')) {
    const std::string key = p.str();
    p.expect(':');
    if (key == "descr") {
      descr = p.str();
      have_descr = true;
    } else if (key == "fortran_order") {
      fortran = p.boolean();
      have_order = true;
    } else if (key == "shape") {
      a.shape = p.tuple();
      have_shape = true;
    } else {
      p.fail("unexpected key '" + key + "'");
    }
    if (!p.eat(',')) {
      p.expect('}');
      break;
    }
  }
  if (!have_descr || !have_order || !have_shape)
    p.fail("missing one of 'descr', 'fortran_order', 'shape'");
  if (fortran)
    throw FormatError(where + ": Fortran-order arrays are not supported (save with C order, "
                      "e.g. numpy.ascontiguousarray)");
  // Accept '<' (little), '|' (not applicable) and '=' (native, little on supported hosts).
  std::string code = descr;
  if (!code.empty() && (code[0] == '<' || code[0] == '|' || code[0] == '=')) code = code.substr(1);
  else if (!code.empty() && code[0] == '>')
    throw FormatError(where + ": big-endian dtype '" + descr + "' is not supported");
  if (code == "?") code = "b1";
  static const std::set<std::string> known{"f4", "f8", "i4", "i8", "u1", "b1"};
  if (!known.count(code))
    throw FormatError(where + ": unsupported dtype '" + descr +
                      "' (expected one of <f4, <f8, <i4, <i8, |u1, |b1)");
  a.dtype = code;
  const std::size_t expected = checked_bytes(a.shape, a.item_size(), where);
  const std::size_t have = bytes.size() - pos;
  if (have < expected)
    throw FormatError(where + ": truncated data: expected " + std::to_string(expected) +
                      " bytes for dtype " + a.dtype + " and shape " + shape_text(a.shape) +
                      ", found " + std::to_string(have));
  if (have > expected)
    throw FormatError(where + ": " + std::to_string(have - expected) +
                      " unexpected bytes after the data (shape " + shape_text(a.shape) +
                      " needs " + std::to_string(expected) + ")");
  a.data.assign(bytes.data() + pos, bytes.data() + bytes.size());
  return a;
}

// --- zip helpers --------------------------------------------------------------------------

void put16(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>((v >> 8) & 0xFF);
}
void put32(std::string& s, std::uint32_t v) {
  put16(s, v & 0xFFFF);
  put16(s, v >> 16);
}
std::uint32_t get16(std::string_view s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 8);
}
std::uint32_t get32(std::string_view s, std::size_t at) {
  return get16(s, at) | (get16(s, at + 2) << 16);
}
std::uint64_t get64(std::string_view s, std::size_t at) {
  return static_cast<std::uint64_t>(get32(s, at)) |
         (static_cast<std::uint64_t>(get32(s, at + 4)) << 32);
}

constexpr std::uint32_t kLocalSig = 0x04034b50, kCentralSig = 0x02014b50, kEndSig = 0x06054b50;
constexpr std::uint32_t kDosTime = 0, kDosDate = (0u << 9) | (1u << 5) | 1u;  // 1980-01-01 00:00

template <class T>
NpyArray from_matrix(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m) {
  // Eigen is column-major by default; .npy C order is row-major.
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  return NpyArray::from<T>({static_cast<std::int64_t>(m.rows()), static_cast<std::int64_t>(m.cols())},
                           rm.data());
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> to_matrix(const NpyArray& a) {
  check_data_size(a, "npy array");
  Eigen::Index rows = 1, cols = 1;
  if (a.shape.size() == 1) {
    rows = a.shape[0];
  } else if (a.shape.size() == 2) {
    rows = a.shape[0];
    cols = a.shape[1];
  } else if (!a.shape.empty()) {
    throw FormatError("npy array: expected at most 2 dimensions for a matrix, found shape " +
                      shape_text(a.shape));
  }
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(rows, cols);
  const auto n = static_cast<std::size_t>(rows * cols);
  const auto fill = [&](auto tag) {
    using S = decltype(tag);
    for (std::size_t k = 0; k < n; ++k) {
      S v;
      std::memcpy(&v, a.data.data() + k * sizeof(S), sizeof(S));
      m(static_cast<Eigen::Index>(k) / cols, static_cast<Eigen::Index>(k) % cols) = static_cast<T>(v);
    }
  };
  if (a.dtype == "f8") fill(double{});
  else if (a.dtype == "f4") fill(float{});
  else if (a.dtype == "i4") fill(std::int32_t{});
  else if (a.dtype == "i8") fill(std::int64_t{});
  else if (a.dtype == "u1") fill(std::uint8_t{});
  else if (a.dtype == "b1") {
    for (std::size_t k = 0; k < n; ++k)
      m(static_cast<Eigen::Index>(k) / cols, static_cast<Eigen::Index>(k) % cols) = a.data[k] != 0 ? T(1) : T(0);
  }
  return m;
}

}  // namespace

std::size_t npy_item_size(std::string_view dtype) {
  if (dtype == "f8" || dtype == "i8") return 8;
  if (dtype == "f4" || dtype == "i4") return 4;
  if (dtype == "u1" || dtype == "b1") return 1;
  throw FormatError("unknown npy dtype '" + std::string(dtype) +
                    "' (expected f4, f8, i4, i8, u1 or b1)");
}

NpyArray to_npy(const Eigen::MatrixXd& m) { return from_matrix<double>(m); }
NpyArray to_npy(const Eigen::MatrixXf& m) { return from_matrix<float>(m); }
NpyArray to_npy(const Eigen::VectorXd& v) {
  return NpyArray::from<double>({static_cast<std::int64_t>(v.size())}, v.data());
}
NpyArray to_npy(const Eigen::VectorXf& v) {
  return NpyArray::from<float>({static_cast<std::int64_t>(v.size())}, v.data());
}
Eigen::MatrixXd to_matrix_d(const NpyArray& a) { return to_matrix<double>(a); }
Eigen::MatrixXf to_matrix_f(const NpyArray& a) { return to_matrix<float>(a); }

std::string encode_npy(const NpyArray& a) {
  require_little_endian_host();
  check_data_size(a, "encode_npy");
  std::string out = header_of(a);
  out.append(a.data.data(), a.data.size());
  return out;
}

NpyArray decode_npy(std::string_view bytes, const std::string& where) {
  require_little_endian_host();
  return parse_header_and_data(bytes, where);
}

void write_npy(const std::filesystem::path& path, const NpyArray& a) {
  require_little_endian_host();
  check_data_size(a, path.string());
  const std::string header = header_of(a);
  write_atomic(path, [&](std::ostream& out) {
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(a.data.data(), static_cast<std::streamsize>(a.data.size()));
  });
}

NpyArray read_npy(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  return decode_npy(bytes, path.string());
}

void write_npz(const std::filesystem::path& path,
               const std::vector<std::pair<std::string, NpyArray>>& members) {
  require_little_endian_host();
  std::set<std::string> seen;
  struct Prepared {
    std::string name, header;
    const NpyArray* array;
    std::uint32_t crc;
    std::uint64_t size;
  };
  std::vector<Prepared> prepared;
  for (const auto& [name, array] : members) {
    if (name.empty()) throw FormatError(path.string() + ": npz member names must be non-empty");
    if (!seen.insert(name).second)
      throw FormatError(path.string() + ": duplicate npz member '" + name + "'");
    check_data_size(array, path.string() + ":" + name + ".npy");
    Prepared p{name + ".npy", header_of(array), &array, 0, 0};
    p.crc = crc32(array.data.data(), array.data.size(), crc32(p.header));
    p.size = p.header.size() + array.data.size();
    if (p.size >= 0xFFFFFFFFull)
      throw FormatError(path.string() + ": member '" + p.name +
                        "' exceeds 4 GiB; zip64 is not supported");
    prepared.push_back(std::move(p));
  }
  write_atomic(path, [&](std::ostream& out) {
    std::uint64_t offset = 0;
    std::string central;
    for (const auto& p : prepared) {
      if (offset >= 0xFFFFFFFFull)
        throw FormatError(path.string() + ": archive exceeds 4 GiB; zip64 is not supported");
      std::string local;
      put32(local, kLocalSig);
      put16(local, 20);  // version needed to extract: 2.0
      put16(local, 0);   // flags
      put16(local, 0);   // method: stored
      put16(local, kDosTime);
      put16(local, kDosDate);
      put32(local, p.crc);
      put32(local, static_cast<std::uint32_t>(p.size));  // compressed size
      put32(local, static_cast<std::uint32_t>(p.size));  // uncompressed size
      put16(local, static_cast<std::uint32_t>(p.name.size()));
      put16(local, 0);  // extra length
      local += p.name;
      out.write(local.data(), static_cast<std::streamsize>(local.size()));
      out.write(p.header.data(), static_cast<std::streamsize>(p.header.size()));
      out.write(p.array->data.data(), static_cast<std::streamsize>(p.array->data.size()));

      put32(central, kCentralSig);
      put16(central, 20);  // version made by
      put16(central, 20);  // version needed
      put16(central, 0);
      put16(central, 0);
      put16(central, kDosTime);
      put16(central, kDosDate);
      put32(central, p.crc);
      put32(central, static_cast<std::uint32_t>(p.size));
      put32(central, static_cast<std::uint32_t>(p.size));
      put16(central, static_cast<std::uint32_t>(p.name.size()));
      put16(central, 0);  // extra
      put16(central, 0);  // comment
      put16(central, 0);  // disk number
      put16(central, 0);  // internal attributes
      put32(central, 0);  // external attributes
      put32(central, static_cast<std::uint32_t>(offset));
      central += p.name;
      offset += local.size() + p.size;
    }
    if (offset + central.size() >= 0xFFFFFFFFull || prepared.size() >= 0xFFFF)
      throw FormatError(path.string() + ": archive exceeds zip limits; zip64 is not supported");
    std::string end;
    put32(end, kEndSig);
    put16(end, 0);
    put16(end, 0);
    put16(end, static_cast<std::uint32_t>(prepared.size()));
    put16(end, static_cast<std::uint32_t>(prepared.size()));
    put32(end, static_cast<std::uint32_t>(central.size()));
    put32(end, static_cast<std::uint32_t>(offset));
    put16(end, 0);  // comment length
    out.write(central.data(), static_cast<std::streamsize>(central.size()));
    out.write(end.data(), static_cast<std::streamsize>(end.size()));
  });
}

void write_npz(const std::filesystem::path& path, const std::map<std::string, NpyArray>& members) {
  std::vector<std::pair<std::string, NpyArray>> v(members.begin(), members.end());
  write_npz(path, v);
}

std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path) {
  const std::string file = read_file(path);
  const std::string_view s(file);
  const std::string where = path.string();
  // The end-of-central-directory record is the last 22 bytes plus a comment of <= 65535.
  if (s.size() < 22) throw FormatError(where + ": truncated .npz (too short for a zip archive)");
  std::size_t eocd = std::string_view::npos;
  const std::size_t lowest = s.size() >= 22 + 65535 ? s.size() - 22 - 65535 : 0;
  for (std::size_t at = s.size() - 22 + 1; at-- > lowest;) {
    if (get32(s, at) == kEndSig && at + 22 + get16(s, at + 20) == s.size()) {
      eocd = at;
      break;
    }
  }
  if (eocd == std::string_view::npos)
    throw FormatError(where + ": not a zip archive or truncated (no end-of-central-directory record)");
  const std::uint32_t entries = get16(s, eocd + 10);
  const std::uint32_t cd_size = get32(s, eocd + 12);
  const std::uint32_t cd_offset = get32(s, eocd + 16);
  if (entries == 0xFFFF || cd_size == 0xFFFFFFFF || cd_offset == 0xFFFFFFFF)
    throw FormatError(where + ": zip64 archives (> 65535 members or > 4 GiB) are not supported");
  if (static_cast<std::uint64_t>(cd_offset) + cd_size > eocd)
    throw FormatError(where + ": truncated .npz (central directory out of bounds)");

  std::map<std::string, NpyArray> out;
  std::size_t at = cd_offset;
  for (std::uint32_t k = 0; k < entries; ++k) {
    if (at + 46 > eocd || get32(s, at) != kCentralSig)
      throw FormatError(where + ": corrupt central directory (entry " + std::to_string(k) + ")");
    const std::uint32_t flags = get16(s, at + 8);
    const std::uint32_t method = get16(s, at + 10);
    const std::uint32_t crc = get32(s, at + 16);
    std::uint64_t csize = get32(s, at + 20);
    std::uint64_t usize = get32(s, at + 24);
    const std::uint32_t nlen = get16(s, at + 28), xlen = get16(s, at + 30), clen = get16(s, at + 32);
    std::uint64_t local = get32(s, at + 42);
    if (at + 46 + nlen + xlen + clen > eocd)
      throw FormatError(where + ": corrupt central directory (entry " + std::to_string(k) + ")");
    const std::string name(s.substr(at + 46, nlen));
    const std::string mwhere = where + ":" + name;
    // Zip64 extra field (id 1) holds the real sizes/offset when the 32-bit ones are 0xFFFFFFFF.
    for (std::size_t x = at + 46 + nlen; x + 4 <= at + 46 + nlen + xlen;) {
      const std::uint32_t id = get16(s, x), len = get16(s, x + 2);
      std::size_t f = x + 4;
      if (id == 1) {
        if (usize == 0xFFFFFFFF && f + 8 <= x + 4 + len) { usize = get64(s, f); f += 8; }
        if (csize == 0xFFFFFFFF && f + 8 <= x + 4 + len) { csize = get64(s, f); f += 8; }
        if (local == 0xFFFFFFFF && f + 8 <= x + 4 + len) { local = get64(s, f); f += 8; }
      }
      x += 4 + len;
    }
    at += 46 + nlen + xlen + clen;
    if (flags & 1u) throw FormatError(mwhere + ": encrypted members are not supported");
    if (method != 0)
      throw FormatError(mwhere + ": compressed member (zip method " + std::to_string(method) +
                        "); only uncompressed .npz files (numpy.savez, not savez_compressed) "
                        "are supported");
    if (csize != usize) throw FormatError(mwhere + ": stored member with differing sizes");
    if (local + 30 > s.size() || get32(s, static_cast<std::size_t>(local)) != kLocalSig)
      throw FormatError(mwhere + ": bad local header (truncated or corrupt archive)");
    const std::size_t data_at = static_cast<std::size_t>(local) + 30 +
                                get16(s, static_cast<std::size_t>(local) + 26) +
                                get16(s, static_cast<std::size_t>(local) + 28);
    if (data_at > s.size() || s.size() - data_at < usize)
      throw FormatError(mwhere + ": truncated member data (expected " + std::to_string(usize) +
                        " bytes)");
    const std::string_view member = s.substr(data_at, static_cast<std::size_t>(usize));
    const std::uint32_t actual = crc32(member);
    if (actual != crc) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "stored 0x%08x, computed 0x%08x", crc, actual);
      throw FormatError(mwhere + ": CRC-32 mismatch (" + buf + "); the file is corrupt");
    }
    if (name.size() < 5 || name.compare(name.size() - 4, 4, ".npy") != 0)
      throw FormatError(mwhere + ": unexpected member (expected only <name>.npy members)");
    const std::string key = name.substr(0, name.size() - 4);
    if (out.count(key)) throw FormatError(mwhere + ": duplicate member");
    out.emplace(key, decode_npy(member, mwhere));
  }
  return out;
}

}  // namespace selfmodel
