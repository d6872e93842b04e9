#include "selfmodel/core/paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "selfmodel/core/error.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {
struct PathsTest : ::testing::Test {
  void SetUp() override { ::unsetenv("SELFMODEL_DATA_DIR"); }
  void TearDown() override { ::unsetenv("SELFMODEL_DATA_DIR"); }
};
}  // namespace

TEST_F(PathsTest, FindsSourceTreeInDevelopmentBuild) {
  // Tests run from the build tree: no share/selfmodel next to the executable, so the compiled-in
  // source directory is found.
  const fs::path d = data_dir();
  EXPECT_TRUE(fs::is_directory(d / "configs") || fs::is_directory(d / "robots")) << d;
  EXPECT_EQ(fs::weakly_canonical(d), fs::weakly_canonical(SELFMODEL_SOURCE_DIR));
  EXPECT_EQ(fs::weakly_canonical(resolve_data_file("configs/README.md")),
            fs::weakly_canonical(fs::path(SELFMODEL_SOURCE_DIR) / "configs/README.md"));
  EXPECT_FALSE(executable_path().empty());
  EXPECT_GE(data_dir_candidates().size(), 3u);
}

TEST_F(PathsTest, EnvironmentVariableWins) {
  const fs::path d = fs::temp_directory_path() / ("selfmodel_paths_" + std::to_string(::getpid()));
  fs::create_directories(d / "robots");
  std::ofstream(d / "robots" / "toy.urdf") << "<robot/>";
  ::setenv("SELFMODEL_DATA_DIR", d.c_str(), 1);
  EXPECT_EQ(data_dir(), d);
  EXPECT_EQ(data_dir_candidates().front(), d);
  EXPECT_EQ(resolve_data_file("robots/toy.urdf"), d / "robots" / "toy.urdf");
  // Not found: the message lists where it looked.
  try {
    resolve_data_file("robots/missing.urdf");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot find data file 'robots/missing.urdf'; looked in:"), std::string::npos) << m;
    EXPECT_NE(m.find((d / "robots/missing.urdf").string()), std::string::npos) << m;
  }
}

TEST_F(PathsTest, WrongEnvironmentVariableIsAnError) {
  ::setenv("SELFMODEL_DATA_DIR", "/nonexistent/selfmodel-data", 1);
  try {
    data_dir();
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("SELFMODEL_DATA_DIR='/nonexistent/selfmodel-data'"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_data_file("robots/ant.urdf"), IoError);
}

TEST_F(PathsTest, AbsoluteAndWorkingDirectoryPaths) {
  const fs::path f = fs::temp_directory_path() / ("selfmodel_abs_" + std::to_string(::getpid()));
  std::ofstream(f) << "x";
  EXPECT_EQ(resolve_data_file(f), f);
  EXPECT_THROW(resolve_data_file("/nonexistent/x.yaml"), IoError);
}
