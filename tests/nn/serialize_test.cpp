
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/serialize.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() /
                     ("selfmodel_nn_serialize_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                      "_" + std::to_string(reinterpret_cast<std::uintptr_t>(&temp_dir)));
  fs::create_directories(d);
  return d;
}

std::string expect_format_error(const std::string& bytes, const std::string& source) {
  try {
    deserialize_mlp<float>(bytes, source);
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FormatError";
  return {};
}

}  // namespace

TEST(BinaryIo, RoundTripAndTruncation) {
  BinaryWriter w;
  w.u8(7);
  w.u32(0xDEADBEEF);
  w.i64(-5);
  w.f32(1.5f);
  w.f64(-2.25);
  w.str("hello");
  BinaryReader r(w.data(), "x.bin");
  EXPECT_EQ(r.u8("a"), 7);
  EXPECT_EQ(r.u32("b"), 0xDEADBEEFu);
  EXPECT_EQ(r.i64("c"), -5);
  EXPECT_EQ(r.f32("d"), 1.5f);
  EXPECT_EQ(r.f64("e"), -2.25);
  EXPECT_EQ(r.str("f"), "hello");
  r.expect_end();
  try {
    r.u32("the widget count");
    FAIL();
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("x.bin"), std::string::npos) << m;
    EXPECT_NE(m.find("the widget count"), std::string::npos) << m;
  }
}

TEST(Serialize, RoundTripFloatDoubleWithNormaliser) {
  Rng rng(1);
  Mlp<float> net(MlpSpec({4, 9, 2}, Activation::kSilu, Activation::kTanh), rng);
  RunningMeanStd norm(4, 1e-6, 5.0);
  norm.update(Eigen::MatrixXd::Random(4, 20));
  const std::string bytes = serialize_mlp(net, &norm);
  std::optional<RunningMeanStd> got;
  const Mlp<float> back = deserialize_mlp<float>(bytes, "<mem>", &got);
  EXPECT_EQ(back.spec(), net.spec());
  EXPECT_EQ(back.params(), net.params());
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(*got == norm);

  Mlp<double> netd(MlpSpec({3, 5, 1}), rng);
  const fs::path file = temp_dir() / "model.smmlp";
  save_mlp(file, netd);
  std::optional<RunningMeanStd> none = RunningMeanStd(1);
  const MlpSpec expect = netd.spec();
  const Mlp<double> backd = load_mlp<double>(file, &none, &expect);
  EXPECT_EQ(backd.params(), netd.params());
  EXPECT_FALSE(none.has_value());
  fs::remove_all(file.parent_path());
}

TEST(Serialize, RefusesCorruptTruncatedWrongKind) {
  Rng rng(2);
  Mlp<float> net(MlpSpec({4, 9, 2}), rng);
  const std::string good = serialize_mlp(net);
  const fs::path dir = temp_dir();
  const fs::path file = dir / "m.smmlp";

  // Truncated at every length: always a FormatError naming the file, never a crash.
  for (std::size_t len = 0; len < good.size(); len += 7) {
    write_atomic(file, good.substr(0, len));
    try {
      load_mlp<float>(file);
      ADD_FAILURE() << "accepted a file truncated to " << len << " bytes";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
  // A single flipped bit anywhere in the payload fails the checksum.
  for (std::size_t pos : {std::size_t{21}, good.size() / 2, good.size() - 6}) {
    std::string bad = good;
    bad[pos] ^= 0x10;
    EXPECT_NE(expect_format_error(bad, "flip").find("checksum"), std::string::npos);
  }
  std::string magic = good;
  magic[0] = 'X';
  EXPECT_NE(expect_format_error(magic, "m").find("magic"), std::string::npos);
  std::string version = good;
  version[8] = 9;
  const std::string vmsg = expect_format_error(version, "v");
  EXPECT_NE(vmsg.find("version 9"), std::string::npos) << vmsg;
  EXPECT_NE(vmsg.find("expected 1"), std::string::npos) << vmsg;
  // Wrong dtype.
  try {
    deserialize_mlp<double>(good, "d");
    ADD_FAILURE();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("expected dtype float64, found float32"), std::string::npos)
        << e.what();
  }
  // Spec mismatch names both.
  const MlpSpec other({4, 10, 2});
  try {
    deserialize_mlp<float>(good, "s", nullptr, &other);
    ADD_FAILURE();
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("4-10-2"), std::string::npos) << m;
    EXPECT_NE(m.find("4-9-2"), std::string::npos) << m;
  }
  // Trailing garbage.
  EXPECT_THROW(deserialize_mlp<float>(good + "x", "t"), FormatError);
  fs::remove_all(dir);
}
