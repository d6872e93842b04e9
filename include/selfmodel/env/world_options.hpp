#pragma once
/// @file
/// Settings shared by everything that runs Bullet worlds of one robot: BulletEnvOptions (the
/// batched environment) and CollectOptions (random-motion data) derive from it, so both read
/// the same YAML keys (threads, reset_mode, state, physics) with the same meaning.
#include <string>

#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/sim/world.hpp"

namespace selfmodel {

/// Threads, reset rule, state vector and physics of a set of Bullet worlds.
struct WorldOptions {
  int threads = 1;  ///< worker threads stepping the worlds (results do not depend on it)
  StateOptions state;
  PhysicsOptions physics;
  ResetMode reset_mode = ResetMode::kNoisy;
  /// Throws ConfigError naming the bad field as `section`.field (e.g. "env.threads").
  void validate_worlds(const std::string& section) const;
  /// Visits threads, reset_mode, state and physics (in this order, after the deriving struct's
  /// own leading fields).
  template <class V>
  void visit_worlds(V& v) {
    v("threads", threads, "worker threads (results do not depend on it)", Range::at_least(1));
    v("reset_mode", reset_mode, "zero: all joints at 0; noisy: PyBullet's random joint reset");
    v.section("state", state, "the state vector");
    v.section("physics", physics, "physics settings (PyBullet's by default)");
  }
};

}  // namespace selfmodel
