#pragma once
/// @file
/// Deterministic random numbers. All sampling is our own code (xoshiro256** plus our own uniform
/// and normal transforms), so results are bit-identical across standard libraries and platforms.
///
/// Seed derivation: a run has one root seed S (from the config). Each sub-component draws from
/// Rng(S).derive("<name>"), where the child's state is seeded from splitmix64(S ^ fnv1a64(name))
/// chained through the parent's derivation path. Component names used by the library:
///   "collect"  random-motion data collection,   "model"  self-model init and minibatches,
///   "ppo"      policy init, sampling and minibatches, "eval" evaluation resets,
///   "env/<i>"  reset noise of environment i inside a vector env.
/// Deriving never advances the parent, so adding a component does not change the others.
#include <cstdint>
#include <string_view>

namespace selfmodel {

/// xoshiro256** generator with splitmix64 seeding and named derivation of child streams.
class Rng {
 public:
  /// Seeds the generator from a 64-bit seed (any value, including 0).
  explicit Rng(std::uint64_t seed = 0);

  /// Child stream for a named sub-component; does not advance this generator.
  Rng derive(std::string_view name) const;
  /// Child stream for an indexed sub-component (e.g. environment i); does not advance this.
  Rng derive(std::uint64_t index) const;

  /// Next raw 64-bit value.
  std::uint64_t next_u64();
  /// Uniform double in [0, 1), 53 random bits.
  double uniform();
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n) without modulo bias; n must be > 0.
  std::uint64_t uniform_int(std::uint64_t n);
  /// Standard normal N(0, 1) (Marsaglia polar method, caches the second value).
  double normal();
  /// Normal N(mean, stddev^2).
  double normal(double mean, double stddev);

  /// The seed that created this stream (after derivation), for logging.
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
  double cached_normal_ = 0.0;
  bool has_cached_normal_ = false;
};

/// splitmix64 finaliser: a bijective 64-bit mix, used for seeding and derivation.
std::uint64_t splitmix64(std::uint64_t x);
/// 64-bit FNV-1a hash of a byte string (stable across platforms).
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace selfmodel
