// ppo_update does not touch the heap after its first call (in both precisions): the shuffled
// batch, loss workspaces, gradients and the float copies of the nets are sized once, and
// shorter rollouts (the budget mode's last one) reuse the leading columns.
#include <gtest/gtest.h>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "rl/ppo_internal.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"

#include "support/malloc_counter.hpp"
#include "support/synthetic_rollout.hpp"

namespace selfmodel {
namespace {

using test_support::g_allocs;
using test_support::g_counting;

long allocs_after_first_update(PpoPrecision prec) {
  const int obs_dim = 6, act_dim = 2, N = 4, T = 64;
  PpoOptions o = ppo_options_for_budget(1000, N);
  o.update_precision = prec;
  Rng rng(1);
  GaussianPolicy policy(obs_dim, act_dim, o.policy, rng);
  RolloutBuffer buf(obs_dim, act_dim, N, T);
  Rng data(2);
  test_support::fill_synthetic_rollout(policy, buf, data, 0.05, o);
  PpoOptimizer opt(policy, o);
  PpoUpdateScratch scratch;
  Rng mb(3);
  ppo_update(policy, buf, o, opt, mb, scratch);  // sizes everything
  g_allocs = 0;
  g_counting = true;
  ppo_update(policy, buf, o, opt, mb, scratch);
  g_counting = false;
  buf.steps = 58;  // a shortened last rollout: 232 samples, minibatches of 58
  buf.finish(o.gamma, o.gae_lambda);  // (GAE's outputs are resized here, outside the count)
  g_counting = true;
  ppo_update(policy, buf, o, opt, mb, scratch);
  g_counting = false;
  return g_allocs.load();
}

TEST(PpoAllocation, UpdateIsAllocationFreeAfterTheFirstCall) {
  EXPECT_EQ(allocs_after_first_update(PpoPrecision::kFloat), 0);
  EXPECT_EQ(allocs_after_first_update(PpoPrecision::kDouble), 0);
}

}  // namespace
}  // namespace selfmodel
