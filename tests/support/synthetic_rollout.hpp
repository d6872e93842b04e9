// A full rollout buffer of synthetic data for PPO update tests and benchmarks: N(0, 1)
// observations, actions and log-probabilities sampled from `policy`, N(0, 1) rewards, values and
// next values, no terminations, and episode ends with probability `done_probability` per step.
// Draws from `data` in a fixed order (observations, actions, then per step and env: reward,
// value, next value, done), then computes GAE.
#pragma once

#include "selfmodel/core/rng.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"

namespace selfmodel::test_support {

/// Fills all `buf.max_steps` steps of `buf` (sets buf.steps) and runs buf.finish(gamma, lambda).
inline void fill_synthetic_rollout(GaussianPolicy& policy, RolloutBuffer& buf,
                                   Rng& data, double done_probability,
                                   const PpoOptions& o) {
  const int steps = buf.max_steps, envs = static_cast<int>(buf.rewards.cols());
  buf.steps = steps;
  for (Eigen::Index k = 0; k < buf.obs.size(); ++k) buf.obs.data()[k] = data.normal();
  policy.sample_normalized(buf.obs, data, buf.actions, buf.log_probs);
  for (int t = 0; t < steps; ++t)
    for (int i = 0; i < envs; ++i) {
      buf.rewards(t, i) = data.normal();
      buf.values(t, i) = data.normal();
      buf.next_values(t, i) = data.normal();
      buf.terminated(t, i) = 0.0;
      buf.done(t, i) = data.uniform() < done_probability ? 1.0 : 0.0;
    }
  buf.finish(o.gamma, o.gae_lambda);
}

}  // namespace selfmodel::test_support
