#pragma once
// A small hopper self-model shared by the tests of the imagined env and the Dyna trainer:
// 400 random-motion transitions (50-step episodes, seed 1) and a 3-member, 32-wide ensemble fitted
// for 5 epochs (seed 2). Built once per test executable; tiny so that the tests stay fast.
#include <memory>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel::test_support {

struct HopperModelFixture {
  std::shared_ptr<const RobotModel> robot;
  Dataset data;
  std::shared_ptr<const SelfModel> model;
};

inline const HopperModelFixture& hopper() {
  static const HopperModelFixture f = [] {
    HopperModelFixture x;
    x.robot = load_robot("hopper");
    CollectOptions c;
    c.steps = 400;
    c.episode_steps = 50;
    x.data = collect_random_motion(x.robot, c, 1);
    SelfModelOptions o;
    o.hidden = {32};
    o.ensemble = 3;
    o.batch_size = 64;
    o.max_epochs = 5;
    x.model = std::make_shared<const SelfModel>(fit_self_model(x.data, o, 2));
    return x;
  }();
  return f;
}

}  // namespace selfmodel::test_support
