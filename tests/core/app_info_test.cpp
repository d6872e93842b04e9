// Runs the selfmodel-info program: exit codes and one-line messages for good and bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "selfmodel/core/npy.hpp"
#include "support/app_runner.hpp"

namespace fs = std::filesystem;

namespace {

using selfmodel::test_support::AppResult;
using selfmodel::test_support::count_lines;
using selfmodel::test_support::scratch_dir;
using Result = AppResult;

fs::path info_binary() { return selfmodel::test_support::app_binary("selfmodel-info"); }
fs::path work_dir() { return scratch_dir("app_test"); }
Result run(const std::string& args) { return selfmodel::test_support::run_app_binary("selfmodel-info", args); }

class AppInfo : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(info_binary()))
      GTEST_SKIP() << info_binary() << " not built (SELFMODEL_BUILD_APPS=OFF?)";
  }
};

}  // namespace

TEST_F(AppInfo, PrintsVersionsAndDataDir) {
  const Result r = run("");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("selfmodel 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("data dir: "), std::string::npos);
  EXPECT_NE(r.out.find("  bullet_double_precision: true"), std::string::npos) << r.out;
  const Result j = run("--json");
  EXPECT_EQ(j.code, 0);
  EXPECT_NE(j.out.find("\"library_versions\""), std::string::npos) << j.out;
}

TEST_F(AppInfo, HelpAndVersionExitZero) {
  EXPECT_EQ(run("--help").code, 0);
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("selfmodel-info "), std::string::npos) << v.out;
}

TEST_F(AppInfo, BadFlagIsExitCode2WithOneLine) {
  const Result r = run("--no-such-flag");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("selfmodel-info: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-such-flag"), std::string::npos) << r.err;
}

TEST_F(AppInfo, CheckConfig) {
  const fs::path d = work_dir();
  std::ofstream(d / "good.yaml") << "seed: 3\nppo:\n  lr: 0.1\n";
  Result r = run("--check-config '" + (d / "good.yaml").string() + "' --set ppo.lr=0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ppo.lr = 0.2    # --set ppo.lr=0.2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed = 3    # " + (d / "good.yaml").string() + ":1:1"), std::string::npos)
      << r.out;

  std::ofstream(d / "bad.yaml") << "seed: 3\nppo:\n  lr: [0.1\n";
  r = run("--check-config '" + (d / "bad.yaml").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("selfmodel-info: config error: YAML syntax error at " +
                       (d / "bad.yaml").string() + ":"),
            std::string::npos) << r.err;

  std::ofstream(d / "dup.yaml") << "a: 1\na: 2\n";
  r = run("--check-config '" + (d / "dup.yaml").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("duplicate key 'a'"), std::string::npos) << r.err;

  r = run("--check-config '" + (d / "missing.yaml").string() + "'");
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("selfmodel-info: I/O error: cannot open"), std::string::npos) << r.err;

  r = run("--check-config '" + (d / "good.yaml").string() + "' --set ppo.lr.x=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'ppo.lr' is not a section"), std::string::npos) << r.err;
}

TEST_F(AppInfo, InspectNpzAndCorruptDataExitCode4) {
  const fs::path d = work_dir();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 3);
  selfmodel::write_npz(d / "data.npz", std::vector<std::pair<std::string, selfmodel::NpyArray>>{
                                           {"obs", selfmodel::to_npy(m)}});
  Result r = run("--inspect-npz '" + (d / "data.npz").string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "obs: f8 (4, 3)\n");
  std::ofstream(d / "junk.npz") << "this is not a zip archive at all, just text";
  r = run("--inspect-npz '" + (d / "junk.npz").string() + "'");
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("selfmodel-info: data file error: " + (d / "junk.npz").string()),
            std::string::npos) << r.err;
}
