// A first program against the installed library: a robot moves at random on Bullet, learns a
// model of its own dynamics from that motion, and the model's one-step error on motion it has
// not seen is printed. Build it as any find_package(selfmodel) project (CMakeLists.txt beside
// this file); CI builds and runs it against an install prefix (tests/consumer).
#include <selfmodel/selfmodel.hpp>

#include <cstdio>
#include <exception>

int main() {
  using namespace selfmodel;
  try {
    // 1. The robot: URDF + robot YAML from the installed data directory, parsed once (immutable).
    std::shared_ptr<const RobotModel> robot = load_robot("hopper");
    std::printf("%s: %d motors, %.2f kg\n", robot->name().c_str(), robot->num_motors(), robot->total_mass());

    // 2. Random motion: 2000 transitions, episodes of 100 steps, every random number derived from seed 1.
    CollectOptions collect;
    collect.steps = 2000;
    const Dataset data = collect_random_motion(robot, collect, /*seed=*/1);
    std::printf("collected %lld transitions in %d episodes, state dim %d\n",
                static_cast<long long>(data.num_transitions()), data.num_episodes(), data.state_dim());

    // 3. The self-model: a small ensemble, early-stopped on held-out episodes.
    SelfModelOptions model;
    model.hidden = {64, 64};
    model.ensemble = 2;
    model.max_epochs = 20;
    FitSummary fit;
    const SelfModel self_model = fit_self_model(data, model, /*seed=*/1, {}, &fit);
    std::printf("hold-out error (MSE of the normalised state change): %.4f after %.2f s\n",
                fit.ensemble_holdout_loss, fit.seconds);
    return fit.ensemble_holdout_loss < 1.0 ? 0 : 1;  // an untrained model scores about 1
  } catch (const std::exception& e) {  // selfmodel::Error and its kinds say what and where
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
