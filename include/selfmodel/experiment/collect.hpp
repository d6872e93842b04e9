#pragma once
/// @file
/// Random-motion data collection: the robot moves with uniform random actions, episode after
/// episode, and every transition is recorded.
#include <cstdint>
#include <memory>

#include "selfmodel/core/progress.hpp"
#include "selfmodel/env/world_options.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/sim/world.hpp"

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
/// there (the bad transition is dropped, the previous one is marked terminated).
Dataset collect_random_motion(std::shared_ptr<const RobotModel> robot, const CollectOptions& options,
                              std::uint64_t seed, const ProgressCallback& progress = {});

}  // namespace selfmodel
