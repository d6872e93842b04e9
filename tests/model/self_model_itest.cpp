// On a shipped robot: a default self-model fitted on 10k random-motion transitions beats both
// baselines (nothing changes, linear least squares) on hold-out one-step and 10-step errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

using namespace selfmodel;

TEST(SelfModelRobot, AntAt10kBeatsBothBaselines) {
  CollectOptions c;
  c.steps = 10000;
  const Dataset data = collect_random_motion(load_robot("ant"), c, 0);
  const SelfModelOptions o;  // the shipped defaults
  const DatasetSplit split = split_for_fit(data, o, 0);
  FitSummary sum;
  const SelfModel m = fit_self_model(split, o, 0, {}, &sum);
  const ModelMetrics mm = evaluate_self_model(m, split.train, split.holdout);
  ASSERT_EQ(mm.horizons[2], 10);
  EXPECT_LT(mm.model.one_step_mse, mm.linear.one_step_mse);
  EXPECT_LT(mm.model.one_step_mse, mm.no_change.one_step_mse);
  EXPECT_LT(mm.model.open_loop_mse[2], mm.linear.open_loop_mse[2]);
  EXPECT_LT(mm.model.open_loop_mse[2], mm.no_change.open_loop_mse[2]);
  // The fitted model is usable for the robot it was trained on and refuses another layout.
  const auto ant = load_robot("ant");
  EXPECT_NO_THROW(m.check_layout(StateLayout(*ant, c.state)));
  EXPECT_THROW(m.check_layout(StateLayout(*load_robot("hopper"), c.state)), ConfigError);
  // Loading the saved model for another robot's layout is refused; for its own, accepted.
  const auto path = std::filesystem::temp_directory_path() / ("selfmodel_itest_ant_" + std::to_string(::getpid()) + ".model");
  save_self_model(path, m);
  const StateLayout hopper_layout(*load_robot("hopper"), c.state);
  EXPECT_THROW(load_self_model(path, &hopper_layout), ConfigError);
  const StateLayout ant_layout(*ant, c.state);
  EXPECT_EQ(load_self_model(path, &ant_layout).serialize(), m.serialize());
  RecordProperty("one_step_model", std::to_string(mm.model.one_step_mse));
  RecordProperty("one_step_linear", std::to_string(mm.linear.one_step_mse));
}
