#include "selfmodel/model/dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/npy.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "support/app_runner.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

Dataset small_dataset() {
  CollectOptions o;
  o.steps = 40;
  o.episode_steps = 15;
  return collect_random_motion(load_robot("hopper"), o, 11);
}

}  // namespace

TEST(DatasetIo, SaveLoadRoundTripIsExact) {
  const fs::path p = test_support::scratch_dir("dataset") / "d.npz";
  const Dataset d = small_dataset();
  save_dataset(p, d, {{"note", "test"}});
  const Dataset e = load_dataset(p);
  EXPECT_EQ(e.robot, "hopper");
  EXPECT_EQ(e.layout_signature, d.layout_signature);
  EXPECT_EQ(e.state_names, d.state_names);
  EXPECT_EQ(e.action_names, d.action_names);
  EXPECT_EQ(e.states, d.states);
  EXPECT_EQ(e.actions, d.actions);
  EXPECT_EQ(e.next_states, d.next_states);
  EXPECT_EQ(e.episode_begin, d.episode_begin);
  EXPECT_EQ(e.terminated, d.terminated);
  EXPECT_EQ(e.seed, 11u);
  EXPECT_EQ(read_dataset_meta(p)["provenance"]["note"], "test");
  // numpy layout: states are (N, state_dim).
  const auto z = read_npz(p);
  EXPECT_EQ(z.at("states").shape, (std::vector<std::int64_t>{40, d.state_dim()}));
}

TEST(DatasetIo, TruncatedOrCorruptFilesAreRefused) {
  const fs::path dir = test_support::scratch_dir("dataset_bad");
  const fs::path p = dir / "d.npz";
  save_dataset(p, small_dataset());
  const std::string bytes = read_file(p);
  write_atomic(dir / "trunc.npz", std::string_view(bytes).substr(0, bytes.size() / 2));
  EXPECT_THROW(load_dataset(dir / "trunc.npz"), FormatError);
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x10;
  write_atomic(dir / "flip.npz", flipped);
  EXPECT_THROW(load_dataset(dir / "flip.npz"), FormatError);
  write_atomic(dir / "text.npz", std::string("not a zip"));
  EXPECT_THROW(load_dataset(dir / "text.npz"), FormatError);
  // Shapes that disagree with the names in meta.
  auto z = read_npz(p);
  z.at("actions").shape = {20, z.at("actions").shape[1]};
  z.at("actions").data.resize(static_cast<std::size_t>(20 * z.at("actions").shape[1] * 8));
  write_npz(dir / "shape.npz", z);
  EXPECT_THROW(load_dataset(dir / "shape.npz"), FormatError);
  // Episode boundaries that do not end at N.
  z = read_npz(p);
  z.at("episode_begin") = NpyArray::from<std::int64_t>(std::vector<std::int64_t>{0, 15, 90});
  write_npz(dir / "eb.npz", z);
  EXPECT_THROW(load_dataset(dir / "eb.npz"), FormatError);
  // A valid npz that is not a dataset.
  write_npz(dir / "other.npz", std::vector<std::pair<std::string, NpyArray>>{
                                   {"x", NpyArray::from<double>(std::vector<double>{1.0, 2.0})}});
  try {
    load_dataset(dir / "other.npz");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("not a selfmodel dataset"), std::string::npos) << e.what();
  }
}

TEST(DatasetIo, NonFiniteValuesAreRejectedAtLoad) {
  const fs::path dir = test_support::scratch_dir("dataset_nan");
  const fs::path p = dir / "d.npz";
  save_dataset(p, small_dataset());
  auto z = read_npz(p);
  std::vector<double> s = z.at("states").values<double>();
  s[17] = std::numeric_limits<double>::quiet_NaN();
  z["states"] = NpyArray::from<double>(z.at("states").shape, s.data());
  write_npz(dir / "nan.npz", z);
  try {
    load_dataset(dir / "nan.npz");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  // Nor are they written.
  Dataset bad = small_dataset();
  bad.actions(1, 4) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(save_dataset(dir / "inf.npz", bad), FormatError);
}

TEST(DatasetIo, MismatchedShapesAndBoundariesAreRejected) {
  Dataset d = small_dataset();
  Dataset bad = d;
  bad.episode_begin.back() = 39;
  EXPECT_THROW(bad.validate(), FormatError);
  bad = d;
  bad.actions.conservativeResize(Eigen::NoChange, 39);
  EXPECT_THROW(bad.validate(), FormatError);
  bad = d;
  bad.state_names.pop_back();
  EXPECT_THROW(bad.validate(), FormatError);
  EXPECT_THROW(save_dataset(test_support::scratch_dir("dataset_bad2") / "x.npz", bad), FormatError);
}
