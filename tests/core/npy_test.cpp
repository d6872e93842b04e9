#include "selfmodel/core/npy.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "selfmodel/core/io.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("selfmodel_npy_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string format_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(no FormatError)";
}

#define EXPECT_CONTAINS(s, part) \
  EXPECT_NE(std::string(s).find(part), std::string::npos) << "message: " << (s)

Eigen::MatrixXd sample_matrix() {
  Eigen::MatrixXd m(2, 3);
  m << 1.5, -2.0, 3.25, 4.0, 5.0, 1e-300;
  return m;
}

std::vector<std::pair<std::string, NpyArray>> sample_members() {
  std::vector<std::pair<std::string, NpyArray>> v;
  v.emplace_back("obs", to_npy(sample_matrix()));
  Eigen::MatrixXf f(3, 2);
  f << 1, 2, 3, 4, 5, 6;
  v.emplace_back("act", to_npy(f));
  const std::int32_t i4[] = {-1, 2, 2147483647};
  v.emplace_back("i4", NpyArray::from<std::int32_t>({3}, i4));
  v.emplace_back("i8", NpyArray::from(std::vector<std::int64_t>{-9000000000LL, 7}));
  v.emplace_back("u1", NpyArray::from(std::vector<std::uint8_t>{0, 255, 7, 8}));
  v.emplace_back("starts", NpyArray::from(std::vector<bool>{true, false, true}));
  const double scalar = 42.0;
  v.emplace_back("scalar", NpyArray::from<double>({}, &scalar));
  v.emplace_back("empty", NpyArray::from<double>({0, 3}, &scalar));  // 0 elements read
  return v;
}

}  // namespace

TEST(Npy, HeaderLayoutMatchesNumpy) {
  const std::string bytes = encode_npy(to_npy(sample_matrix()));
  ASSERT_GE(bytes.size(), 64u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(bytes[6], '\x01');
  EXPECT_EQ(bytes[7], '\x00');
  const std::size_t header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  EXPECT_EQ((10 + header_len) % 64, 0u);
  const std::string header = bytes.substr(10, header_len);
  EXPECT_EQ(header.rfind("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u) << header;
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(bytes.size(), 10 + header_len + 6 * 8);
  // Row-major: the second stored element is m(0, 1).
  double second;
  std::memcpy(&second, bytes.data() + 10 + header_len + 8, 8);
  EXPECT_EQ(second, -2.0);
  EXPECT_NE(encode_npy(NpyArray::from(std::vector<double>{1.0})).find("'shape': (1,)"), std::string::npos);
}

TEST(Npy, RoundTripNpyAllDtypes) {
  const fs::path dir = temp_dir();
  for (const auto& [name, a] : sample_members()) {
    const fs::path p = dir / (name + ".npy");
    write_npy(p, a);
    const NpyArray b = read_npy(p);
    EXPECT_EQ(b.dtype, a.dtype) << name;
    EXPECT_EQ(b.shape, a.shape) << name;
    EXPECT_EQ(b.data, a.data) << name;
  }
  const Eigen::MatrixXd back = to_matrix_d(read_npy(dir / "obs.npy"));
  EXPECT_EQ(back, sample_matrix());
  EXPECT_EQ(read_npy(dir / "starts.npy").values<bool>(), (std::vector<bool>{true, false, true}));
  EXPECT_EQ(read_npy(dir / "i8.npy").values<std::int64_t>()[0], -9000000000LL);
  EXPECT_THROW(read_npy(dir / "i8.npy").values<double>(), FormatError);
  const Eigen::MatrixXf act = to_matrix_f(read_npy(dir / "act.npy"));
  EXPECT_EQ(act.rows(), 3);
  EXPECT_EQ(act(2, 1), 6.0f);
  EXPECT_EQ(to_matrix_d(read_npy(dir / "i4.npy")).rows(), 3);  // 1-d → column
  EXPECT_EQ(to_matrix_d(read_npy(dir / "scalar.npy"))(0, 0), 42.0);
}

TEST(Npy, RoundTripNpzAndDeterministicBytes) {
  const fs::path p = temp_dir() / "data.npz";
  const auto members = sample_members();
  write_npz(p, members);
  const std::string first = read_file(p);
  write_npz(p, members);
  EXPECT_EQ(read_file(p), first);  // fixed timestamps: same arrays, same bytes
  const auto back = read_npz(p);
  ASSERT_EQ(back.size(), members.size());
  for (const auto& [name, a] : members) {
    ASSERT_TRUE(back.count(name)) << name;
    EXPECT_EQ(back.at(name).dtype, a.dtype);
    EXPECT_EQ(back.at(name).shape, a.shape);
    EXPECT_EQ(back.at(name).data, a.data);
  }
  const std::vector<std::pair<std::string, NpyArray>> dup{{"a", to_npy(sample_matrix())},
                                                          {"a", to_npy(sample_matrix())}};
  EXPECT_THROW(write_npz(p, dup), FormatError);
}

TEST(Npy, RefusesCorruptNpy) {
  const fs::path dir = temp_dir();
  const std::string good = encode_npy(to_npy(sample_matrix()));
  const fs::path p = dir / "bad.npy";
  write_atomic(p, good.substr(0, good.size() - 5));
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), p.string() + ": truncated data: expected 48 bytes");
  write_atomic(p, good.substr(0, 20));
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "truncated .npy header");
  write_atomic(p, "\x93NUMPX" + good.substr(6));
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "bad magic");
  std::string wrong_dtype = good;
  wrong_dtype.replace(wrong_dtype.find("<f8"), 3, "<c8");
  write_atomic(p, wrong_dtype);
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "unsupported dtype '<c8'");
  std::string big_endian = good;
  big_endian.replace(big_endian.find("<f8"), 3, ">f8");
  write_atomic(p, big_endian);
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "big-endian");
  std::string fortran = good;
  fortran.replace(fortran.find("False"), 5, "True ");
  write_atomic(p, fortran);
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "Fortran-order");
  write_atomic(p, good + "xx");
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "2 unexpected bytes after the data");
  std::string bad_shape = good;
  bad_shape.replace(bad_shape.find("(2, 3)"), 6, "(2, x)");
  write_atomic(p, bad_shape);
  EXPECT_CONTAINS(format_error_of([&] { read_npy(p); }), "bad .npy header");
  // Encoding refuses a data/shape mismatch too.
  NpyArray a = to_npy(sample_matrix());
  a.shape = {4, 4};
  EXPECT_CONTAINS(format_error_of([&] { encode_npy(a); }), "expected 128 for dtype f8 and shape (4, 4)");
  a.dtype = "f2";
  EXPECT_CONTAINS(format_error_of([&] { encode_npy(a); }), "unknown npy dtype 'f2'");
}

TEST(Npy, RefusesCorruptNpz) {
  const fs::path dir = temp_dir();
  const fs::path p = dir / "c.npz";
  write_npz(p, sample_members());
  const std::string good = read_file(p);
  // Bit flip inside the first member's data → CRC error naming the member.
  std::string flipped = good;
  const std::size_t data_pos = good.find("obs.npy") + 7 + 128 + 3;
  flipped[data_pos] = static_cast<char>(flipped[data_pos] ^ 0x10);
  const fs::path q = dir / "flipped.npz";
  write_atomic(q, flipped);
  const std::string crc_msg = format_error_of([&] { read_npz(q); });
  EXPECT_CONTAINS(crc_msg, q.string() + ":obs.npy: CRC-32 mismatch");
  // Truncations at several places.
  for (std::size_t cut : {good.size() - 1, good.size() / 2, std::size_t{10}}) {
    write_atomic(q, good.substr(0, cut));
    const std::string msg = format_error_of([&] { read_npz(q); });
    EXPECT_CONTAINS(msg, q.string());
    EXPECT_NE(msg, "(no FormatError)") << cut;
  }
  // A compressed member (method 8) is refused with a hint.
  std::string deflated = good;
  const std::size_t cd = good.rfind(std::string("PK\x01\x02", 4));
  ASSERT_NE(cd, std::string::npos);
  deflated[cd + 10] = 8;
  write_atomic(q, deflated);
  EXPECT_CONTAINS(format_error_of([&] { read_npz(q); }), "savez_compressed");
}

// The first of $SELFMODEL_PYTHON, python3 on PATH and /usr/bin/python3 that imports numpy
// (PATH may hold e.g. a pyenv python without numpy while Debian's python3-numpy is installed).
std::string python_with_numpy() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SELFMODEL_PYTHON")) candidates.emplace_back(env);
  candidates.emplace_back("python3");
  candidates.emplace_back("/usr/bin/python3");
  for (const auto& py : candidates)
    if (std::system(("'" + py + "' -c 'import numpy' > /dev/null 2>&1").c_str()) == 0) return py;
  return "";
}

TEST(Npy, NumpyCrossCheck) {
  const std::string python = python_with_numpy();
  // numpy is a test dependency (scripts/install-deps.sh installs python3-numpy): without it the
  // evidence that numpy reads our files is missing, which is a failure, not a skip.
  ASSERT_FALSE(python.empty()) << "expected a python3 that imports numpy (tried $SELFMODEL_PYTHON, python3, "
                                  "/usr/bin/python3), found none: apt-get install python3-numpy "
                                  "(scripts/install-deps.sh)";
  const fs::path dir = temp_dir();
  const fs::path ours = dir / "ours.npz", theirs = dir / "theirs.npz", theirs_npy = dir / "theirs.npy";
  write_npz(ours, sample_members());
  write_npy(dir / "ours.npy", to_npy(sample_matrix()));
  const fs::path script = dir / "check.py";
  std::ofstream(script) << R"PY(
import sys, numpy as np
d = sys.argv[1]
z = np.load(d + "/ours.npz")
assert sorted(z.files) == sorted(["obs", "act", "i4", "i8", "u1", "starts", "scalar", "empty"]), z.files
assert z["obs"].dtype == np.float64 and z["obs"].shape == (2, 3)
assert np.array_equal(z["obs"], np.array([[1.5, -2.0, 3.25], [4.0, 5.0, 1e-300]]))
assert z["act"].dtype == np.float32 and np.array_equal(z["act"], np.arange(1, 7, dtype=np.float32).reshape(3, 2))
assert z["i4"].dtype == np.int32 and list(z["i4"]) == [-1, 2, 2147483647]
assert z["i8"].dtype == np.int64 and list(z["i8"]) == [-9000000000, 7]
assert z["u1"].dtype == np.uint8 and list(z["u1"]) == [0, 255, 7, 8]
assert z["starts"].dtype == np.bool_ and list(z["starts"]) == [True, False, True]
assert z["scalar"].shape == () and float(z["scalar"]) == 42.0
assert z["empty"].shape == (0, 3)
assert np.array_equal(np.load(d + "/ours.npy"), z["obs"])
np.savez(d + "/theirs.npz", a=np.arange(12, dtype=np.float64).reshape(3, 4), b=np.array([1, 0, 1], dtype=bool),
         c=np.arange(5, dtype=np.int32))
np.save(d + "/theirs.npy", np.arange(6, dtype=np.float32).reshape(2, 3))
print("ok")
)PY";
  const std::string cmd = "'" + python + "' '" + script.string() + "' '" + dir.string() + "' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int rc = ::pclose(pipe);
  ASSERT_EQ(rc, 0) << output;
  EXPECT_EQ(output, "ok\n");
  // numpy-written files read back here (numpy.savez writes zip64 local extra fields).
  const auto z = read_npz(theirs);
  ASSERT_EQ(z.size(), 3u);
  const Eigen::MatrixXd a = to_matrix_d(z.at("a"));
  EXPECT_EQ(a.rows(), 3);
  EXPECT_EQ(a(1, 2), 6.0);
  EXPECT_EQ(z.at("b").values<bool>(), (std::vector<bool>{true, false, true}));
  EXPECT_EQ(z.at("c").values<std::int32_t>(), (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
  const NpyArray t = read_npy(theirs_npy);
  EXPECT_EQ(t.dtype, "f4");
  EXPECT_EQ(to_matrix_f(t)(1, 0), 3.0f);
}
