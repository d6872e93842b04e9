#pragma once
// The Ant-sized self-model and task of bench_dyna and bench_shares: fit_self_model's defaults
// (K = 5, 29 -> 256 -> 256 -> 21 SiLU, float) fitted for one epoch on 1000 random-motion Ant
// transitions (the weights do not change the cost), walk task; and the transfer guards.
#include <memory>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"

namespace selfmodel_bench {

using namespace selfmodel;

struct AntModel {
  Dataset data;
  std::shared_ptr<const SelfModel> model;
  std::shared_ptr<const Task> task;
};

inline const AntModel& ant() {
  static const AntModel a = [] {
    AntModel x;
    auto robot = load_robot("ant");
    CollectOptions c;
    c.steps = 1000;
    x.data = collect_random_motion(robot, c, 0);
    SelfModelOptions o;
    o.max_epochs = 1;
    x.model = std::make_shared<const SelfModel>(fit_self_model(x.data, o, 0));
    x.task = make_task(*robot, StateLayout(*robot, StateOptions{}), x.model->control_dt(), TaskOptions{});
    return x;
  }();
  return a;
}

inline void guard(ModelEnvOptions& o, bool on) {
  if (!on) return;
  o.halt_threshold = 1.0;
  o.halt_reward = 0.0;
  o.uncertainty_penalty = 0.01;
}

}  // namespace selfmodel_bench
