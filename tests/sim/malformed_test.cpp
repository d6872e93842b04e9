// The malformed-robot corpus (tests/data/robots_bad, index in expected.txt): each file is
// rejected with a RobotError whose message names the file and the rule; nothing crashes or hangs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {
struct BadCase {
  std::string file, expect;
};
// Readable parameter in gtest/ctest output (instead of raw bytes).
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file << " (expects: " << c.expect << ")"; }
std::vector<BadCase> corpus() {
  std::vector<BadCase> out;
  std::ifstream in(fs::path(SELFMODEL_TEST_DATA_DIR) / "robots_bad" / "expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) out.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return out;
}
}  // namespace

class Malformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(Malformed, RejectedWithClearMessage) {
  const auto& c = GetParam();
  const std::string path = (fs::path(SELFMODEL_TEST_DATA_DIR) / "robots_bad" / c.file).string();
  try {
    load_robot(path);
    FAIL() << c.file << " was accepted";
  } catch (const RobotError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg << "\nexpected to mention: " << c.expect;
    EXPECT_TRUE(msg.find(".urdf") != std::string::npos || msg.find(".yaml") != std::string::npos)
        << "message should name the file: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(corpus()), [](const auto& i) {
  std::string n = i.param.file;
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(MalformedCorpus, HasAtLeast25Kinds) { EXPECT_GE(corpus().size(), 25u); }
