#pragma once
/// @file
/// Random-motion data collection: the robot moves with uniform random actions, episode after
/// episode, and every transition is recorded.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "selfmodel/core/progress.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/env/world_options.hpp"
#include "selfmodel/model/dataset.hpp"

namespace selfmodel {

/// Options of collect_random_motion: steps and episode length plus WorldOptions (threads,
/// reset_mode, state, physics).
struct CollectOptions : WorldOptions {
  std::int64_t steps = 10000;  ///< transitions to record (the last episode is cut to fit)
  int episode_steps = 100;     ///< steps per episode before the robot is reset
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("steps", steps, "transitions to record", Range::at_least(1));
    v("episode_steps", episode_steps, "steps per episode before a reset", Range::at_least(1));
    visit_worlds(v);
  }
};

/// Collects `options.steps` random-motion transitions. Episode e draws its reset noise and its
/// actions from Rng(seed).derive("collect").derive(e), so the data depend only on the seed and
/// options, not on the number of threads. An episode whose physics becomes non-finite ends
/// there (the bad transition is dropped, the previous one is marked terminated). Throws
/// ConfigError for bad options (steps or episode_steps < 1, bad world options) and
/// std::invalid_argument for a null robot.
Dataset collect_random_motion(std::shared_ptr<const RobotModel> robot, const CollectOptions& options,
                              std::uint64_t seed, const ProgressCallback& progress = {});

/// The configuration of a collect run (the YAML file of selfmodel-collect).
struct CollectRunConfig {
  std::uint64_t seed = 0;       ///< root random seed
  std::string robot = "ant";    ///< shipped robot name or path to a robot .yaml/.urdf
  CollectOptions collect;       ///< random-motion data collection
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root random seed");
    v("robot", robot, "shipped robot name or path to a robot .yaml/.urdf");
    v.section("collect", collect, "random-motion data collection");
  }
};

/// Sizes of a dataset written by collect_to_file.
struct CollectFileSummary {
  std::int64_t transitions = 0;  ///< transitions recorded
  std::int64_t episodes = 0;     ///< episodes they form
  int state_dim = 0;             ///< state vector size
  int action_dim = 0;            ///< action vector size (motors)
};

/// selfmodel-collect's run: refuses an existing out.path unless out.force (refuse_overwrite),
/// loads config.robot, collects config.collect.steps random-motion transitions with
/// config.seed (collect_random_motion) and saves them to out.path (.npz), with
/// make_run_info(config.seed, out.command_line) plus the resolved config as provenance. Throws
/// RobotError, ConfigError or IoError.
CollectFileSummary collect_to_file(const CollectRunConfig& config, const RunOutput& out,
                                   const ProgressCallback& progress = {});

}  // namespace selfmodel
