// The umbrella header selfmodel/selfmodel.hpp compiles on its own (it is this file's first
// include) and reaches every public header under include/selfmodel/<module>/, directly or
// through the headers it includes, so "include selfmodel.hpp" is the whole API.
#include "selfmodel/selfmodel.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kInclude = fs::path(SELFMODEL_SOURCE_DIR) / "include";

// The "selfmodel/..." headers `header` (a path under include/) includes.
std::vector<std::string> includes_of(const std::string& header) {
  std::ifstream in(kInclude / header);
  EXPECT_TRUE(in.good()) << header;
  static const std::regex kLine(R"re(^\s*#\s*include\s*"(selfmodel/[^"]+)")re");
  std::vector<std::string> out;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, kLine)) out.push_back(m[1]);
  return out;
}

}  // namespace

TEST(UmbrellaHeader, ReachesEveryPublicHeader) {
  std::set<std::string> reached;
  std::vector<std::string> todo = {"selfmodel/selfmodel.hpp"};
  while (!todo.empty()) {
    const std::string h = todo.back();
    todo.pop_back();
    if (!reached.insert(h).second) continue;
    for (const std::string& i : includes_of(h)) todo.push_back(i);
  }
  int headers = 0;
  for (const auto& e : fs::recursive_directory_iterator(kInclude / "selfmodel")) {
    if (!e.is_regular_file() || e.path().extension() != ".hpp") continue;
    ++headers;
    const std::string rel = fs::relative(e.path(), kInclude).generic_string();
    EXPECT_TRUE(reached.count(rel)) << rel << " is not reachable from selfmodel/selfmodel.hpp";
  }
  EXPECT_GT(headers, 40);  // the walk saw the tree
}

TEST(UmbrellaHeader, BringsInEachModulesEntryPoints) {
  // One type or function per module, named through the umbrella header alone.
  EXPECT_GT(sizeof(selfmodel::Rng), 0u);                  // core
  EXPECT_GT(sizeof(selfmodel::PhysicsOptions), 0u);       // sim
  EXPECT_GT(sizeof(selfmodel::BulletEnvOptions), 0u);     // env
  EXPECT_GT(sizeof(selfmodel::AdamOptions), 0u);          // nn
  EXPECT_GT(sizeof(selfmodel::SelfModelOptions), 0u);     // model
  EXPECT_GT(sizeof(selfmodel::PpoOptions), 0u);           // rl
  EXPECT_GT(sizeof(selfmodel::TrainPolicyConfig), 0u);    // experiment
  EXPECT_GT(sizeof(selfmodel::CellPlan), 0u);
}
