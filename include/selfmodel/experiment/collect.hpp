#pragma once
/// @file
/// Random-motion data collection: the robot moves with uniform random actions, episode after
/// episode, and every transition is recorded.
#include <cstdint>
#include <memory>

#include "selfmodel/core/progress.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/sim/world.hpp"

namespace selfmodel {

/// Options of collect_random_motion.
struct CollectOptions {
  std::int64_t steps = 10000;  ///< transitions to record (the last episode is cut to fit)
  int episode_steps = 100;     ///< steps per episode before the robot is reset
  int threads = 1;             ///< worker threads (the data do not depend on it)
  StateOptions state;
  PhysicsOptions physics;
  ResetMode reset_mode = ResetMode::kNoisy;
  /// Throws ConfigError naming the bad field.
  void validate() const;
  template <class V>
  void visit(V& v) {
    v("steps", steps, "transitions to record", Range::at_least(1));
    v("episode_steps", episode_steps, "steps per episode before a reset", Range::at_least(1));
    v("threads", threads, "worker threads (the data do not depend on it)", Range::at_least(1));
    v("reset_mode", reset_mode, "zero: all joints at 0; noisy: PyBullet's random joint reset");
    v.section("state", state, "the state vector");
    v.section("physics", physics, "physics settings (PyBullet's by default)");
  }
};

/// Collects `options.steps` random-motion transitions. Episode e draws its reset noise and its
/// actions from Rng(seed).derive("collect").derive(e), so the data depend only on the seed and
/// options, not on the number of threads. An episode whose physics becomes non-finite ends
/// there (the bad transition is dropped, the previous one is marked terminated).
Dataset collect_random_motion(std::shared_ptr<const RobotModel> robot, const CollectOptions& options,
                              std::uint64_t seed, const ProgressCallback& progress = {});

}  // namespace selfmodel
