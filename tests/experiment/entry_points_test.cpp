// The apps' entry points (experiment/): their typed configs refuse bad names at loading, and
// they refuse to overwrite output without --force before doing any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/replay.hpp"
#include "selfmodel/experiment/train_model.hpp"
#include "selfmodel/experiment/train_policy.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("selfmodel_entry_points_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string config_error(const std::string& assignment) {
  Config c;
  c.set(assignment);
  try {
    load_train_policy_config(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

}  // namespace

TEST(TrainPolicyConfig, EnumFieldsNameKeyValidNamesAndWhatWasFound) {
  EXPECT_NE(config_error("env.kind=simulated").find(
                "env.kind: expected one of {real, model}, found \"simulated\" at --set env.kind=simulated"),
            std::string::npos)
      << config_error("env.kind=simulated");
  EXPECT_NE(config_error("ppo.policy.activation=gelu")
                .find("ppo.policy.activation: expected one of {identity, tanh, relu, silu}, found \"gelu\""),
            std::string::npos);
  EXPECT_NE(config_error("model.activation=sigmoid")
                .find("model.activation: expected one of {identity, tanh, relu, silu}, found \"sigmoid\""),
            std::string::npos);
  EXPECT_NE(config_error("task.name=fly").find("task.name: expected one of {walk, jump, pybullet}, found \"fly\""),
            std::string::npos);
  Config c;
  c.set("env.kind=model");
  c.set("env.data=d.npz");
  c.set("task.name=jump");
  c.set("dyna.ppo.policy.activation=relu");
  const TrainPolicyConfig cfg = load_train_policy_config(c);
  EXPECT_EQ(cfg.env.kind, EnvKind::kModel);
  EXPECT_EQ(cfg.task.name, TaskName::kJump);
  EXPECT_EQ(cfg.dyna.ppo.policy.activation, Activation::kRelu);
  // Written back as the strings they were: quoted, so config.yaml keeps its bytes.
  const std::string yaml = to_yaml(cfg);
  EXPECT_NE(yaml.find("  kind: \"model\"\n"), std::string::npos);
  EXPECT_NE(yaml.find("  name: \"jump\"\n"), std::string::npos);
  EXPECT_NE(yaml.find("activation: \"relu\"\n"), std::string::npos);
}

TEST(EntryPoints, RefuseExistingOutputWithoutForceBeforeAnyWork) {
  const fs::path d = fresh_dir("refuse");
  const fs::path file = d / "existing";
  write_atomic(file, "keep me");
  const std::string refused = "'" + file.string() + "' exists; pass --force to overwrite it";
  auto io_error = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("(no IoError)");
  };
  // The robot does not exist: the refusal comes first, so no robot is loaded.
  CollectRunConfig collect;
  collect.robot = "no_such_robot";
  EXPECT_EQ(io_error([&] { collect_to_file(collect, RunOutput{file, false, {}}); }), refused);
  EXPECT_EQ(io_error([&] { replay_actions_file("no_such_robot", file, RunOutput{file, false, {}}, ResetMode::kZero, 0); }),
            refused);
  TrainModelFiles files;
  files.data = d / "no_such_data.npz";
  files.out.path = d / "model.smself";
  write_atomic(files.metrics(), "{}");  // only the metrics file exists
  EXPECT_EQ(files.metrics(), d / "model.smself.metrics.json");
  EXPECT_EQ(io_error([&] { train_model_file(TrainModelConfig{}, files); }),
            "'" + files.out.path.string() + "' (or its .metrics.json) exists; pass --force to overwrite it");
  const fs::path run = d / "run";
  write_atomic(run / "something", "x");
  EXPECT_NE(io_error([&] { train_policy_to_dir(TrainPolicyConfig{}, RunOutput{run, false, {}}); })
                .find("exists and is not empty; choose another --out or pass --force"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(run / "config.yaml"));
  EXPECT_EQ(read_file(file), "keep me");
}
