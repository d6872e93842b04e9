// Integration: a multi-step self-model of the hopper stays better than a linear model for 25
// steps. Fixed before its first run (settings and claim): hopper random motion, |D| = 10k
// (collect seed 1, 100-step episodes), evaluation on a separate 5000-step collection (seed 2);
// the default ensemble (K = 5, 2×256 SiLU) with rollout_loss {horizon 10, decay 0.9, warm
// start}, selection_horizon 25, grad_clip 10, fit seed 0. Claim: the held-out open-loop error
// at H = 25 is below the linear model's (docs/self-model.md, "Multi-step fits").
#include <gtest/gtest.h>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

TEST(RolloutFitHopper, MultiStepModelBeatsLinearAtH25) {
  const auto robot = load_robot("hopper");
  CollectOptions c;
  c.steps = 10000;
  const Dataset train = collect_random_motion(robot, c, 1);
  c.steps = 5000;
  const Dataset eval = collect_random_motion(robot, c, 2);
  SelfModelOptions o;
  o.rollout_loss.horizon = 10;
  o.rollout_loss.decay = 0.9;
  o.selection_horizon = 25;
  o.grad_clip = 10.0;
  FitSummary f;
  const SelfModel m = fit_self_model(train, o, 0, {}, &f);
  MetricsOptions mo;
  mo.horizons = {1, 10, 25};
  const ModelMetrics mm = evaluate_self_model(m, train, eval, mo);
  std::printf("H=1/10/25 model %.4f %.4f %.4f, linear %.4f %.4f %.4f, h* %d, fit %.1f s\n",
              mm.model.open_loop_mse[0], mm.model.open_loop_mse[1], mm.model.open_loop_mse[2],
              mm.linear.open_loop_mse[0], mm.linear.open_loop_mse[1], mm.linear.open_loop_mse[2],
              mm.trusted_horizon, f.cpu_seconds);
  EXPECT_LT(mm.model.open_loop_mse[2], mm.linear.open_loop_mse[2]);
}
