#include "selfmodel/core/run_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <cmath>
#include <regex>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/version.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("selfmodel_run_dir_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

struct Opts {
  double lr = 0.25;
  int steps = 7;
  template <class V>
  void visit(V& v) {
    v("lr", lr, "learning rate", Range::positive());
    v("steps", steps, "number of steps", Range::at_least(1));
  }
};

}  // namespace

TEST(RunDir, CreatesAndWritesAllFiles) {
  const fs::path d = fresh_dir("a/b");
  const RunDir run = RunDir::create(d);
  EXPECT_TRUE(fs::is_directory(d));
  Opts o;
  o.lr = 0.5;
  run.write_config(to_yaml(o));
  run.write_run_info(1234, {"selfmodel-train", "--seed", "1234"}, {{"robot", "ant"}});
  run.write_summary({{"return", 3.5}, {"status", "ok"}});

  // The resolved config loads back to the same options.
  Opts back;
  load_options(Config::from_file(d / "config.yaml"), "", back);
  EXPECT_EQ(back.lr, 0.5);
  EXPECT_EQ(back.steps, 7);

  const nlohmann::json info = read_json(d / "run.json");
  EXPECT_EQ(info["seed"], 1234);
  EXPECT_EQ(info["git_revision"], git_revision());
  EXPECT_EQ(info["library_versions"]["selfmodel"], version());
  EXPECT_EQ(info["command_line"][1], "--seed");
  EXPECT_EQ(info["robot"], "ant");
  EXPECT_FALSE(info["hostname"].get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(info["start_time_utc"].get<std::string>(),
                               std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  EXPECT_EQ(read_json(d / "summary.json")["status"], "ok");
  // Pretty-printed with a trailing newline.
  const std::string text = read_file(d / "summary.json");
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n  \""), std::string::npos);
}

TEST(RunDir, RefusesNonEmptyUnlessForced) {
  const fs::path d = fresh_dir("existing");
  RunDir::create(d).write_summary({{"old", true}});
  try {
    RunDir::create(d);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not empty"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos);
  }
  const RunDir forced = RunDir::create(d, true);
  EXPECT_FALSE(fs::exists(d / "summary.json"));  // stale summary removed
  // An existing empty directory is fine without force.
  const fs::path e = fresh_dir("empty");
  fs::create_directories(e);
  EXPECT_NO_THROW(RunDir::create(e));
  // A file in the way is refused even with force.
  const fs::path f = fresh_dir("file");
  fs::create_directories(f.parent_path());
  std::ofstream(f) << "x";
  EXPECT_THROW(RunDir::create(f, true), IoError);
}

TEST(RunDir, ReadJsonErrors) {
  const fs::path d = fresh_dir("json");
  write_atomic(d / "bad.json", "{\"a\": 1,, }");
  try {
    read_json(d / "bad.json");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find((d / "bad.json").string() + ": invalid JSON at byte"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(read_json(d / "missing.json"), IoError);
  write_json(d / "nan.json", {{"x", std::nan("")}});
  EXPECT_TRUE(read_json(d / "nan.json")["x"].is_null());
}

TEST(RunDir, RefuseOverwriteNamesThePathAndTheFlag) {
  const fs::path d = fresh_dir("refuse");
  fs::create_directories(d);
  const fs::path f = d / "out.npz";
  EXPECT_NO_THROW(refuse_overwrite(f, false));  // absent: fine
  write_atomic(f, "x");
  try {
    refuse_overwrite(f, false);
    ADD_FAILURE() << "no IoError for an existing file";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "'" + f.string() + "' exists; pass --force to overwrite it");
  }
  EXPECT_NO_THROW(refuse_overwrite(f, true));
}

TEST(RunDir, CreateWithRunInfoWritesRunJsonAndHonoursForce) {
  const fs::path d = fresh_dir("with_info");
  const RunOutput out{d, false, {"selfmodel-x", "--out", d.string()}};
  const RunDir run = RunDir::create_with_run_info(out, 42);
  const nlohmann::json info = read_json(run.file("run.json"));
  EXPECT_EQ(info["seed"], 42);
  EXPECT_EQ(info["command_line"], nlohmann::json(out.command_line));
  EXPECT_THROW(RunDir::create_with_run_info(out, 1), IoError);  // not empty, no --force
  RunOutput forced = out;
  forced.force = true;
  EXPECT_EQ(read_json(RunDir::create_with_run_info(forced, 7).file("run.json"))["seed"], 7);
}
