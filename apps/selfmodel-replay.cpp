// selfmodel-replay: applies an action sequence (CSV) to a robot and writes its trajectory with
// the columns of the PyBullet reference trajectories.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/replay.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-replay",
               "Replays actions.csv (header of motor names, one row per control step, values in "
               "[-1, 1]) and writes the trajectory (torso pose and velocity, joints, contacts, "
               "torques) as CSV.",
               app::kSeed | app::kVerbosity);
  std::string robot, actions, out, init = "zero";
  bool force = false;
  app.cli().add_option("--robot", robot, "robot name or path to a robot .yaml/.urdf")->required();
  app.cli().add_option("--actions", actions, "action CSV file")->required()->check(CLI::ExistingFile);
  app.cli()
      .add_option("--init", init, "zero: all joints at 0 (the reference runs); reset: seeded noisy reset")
      ->check(CLI::IsMember({"zero", "reset"}));
  app.cli().add_option("--out", out, "trajectory CSV to write")->required();
  app.cli().add_flag("--force", force, "overwrite an existing output file");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    const ReplayFileSummary r = replay_actions_file(
        robot, actions, {out, force, a.command_line()}, init == "zero" ? ResetMode::kZero : ResetMode::kNoisy,
        a.flags().seed);
    std::cout << "wrote " << out << ": " << r.rows << " rows\n";
    if (r.rows < r.steps + 1)
      std::cerr << "warning: the state became non-finite after step " << r.rows - 1 << "\n";
    return 0;
  });
}
