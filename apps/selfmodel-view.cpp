// selfmodel-view: a self-contained HTML page replaying policies on the robot in 3D (and their
// imagined twins in a self-model), or recorded trajectories; optionally a filmstrip SVG.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/view_run.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-view",
               "Writes one self-contained HTML page (three.js inlined, opens from file://) that replays "
               "the robot in 3D: policies run on the robot, optionally beside their imagined episodes "
               "in a self-model, or trajectory CSVs.",
               app::kSet | app::kSeed | app::kVerbosity);
  ViewRequest req;
  std::string robot, task, out, filmstrip;
  bool force = false;
  app.cli().add_option("--robot", robot, "robot name or path (default: the one the policies name)");
  app.cli().add_option("--policy", req.policies, "policy file (.smpol); repeat to compare policies side by side")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--trajectory", req.trajectories, "trajectory CSV (selfmodel-replay format) instead of a policy; repeatable")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--label", req.labels, "one label per --policy then --trajectory (default: file names)");
  app.cli().add_option("--task", task, "walk | jump | pybullet (default: the policy's training task)");
  app.cli().add_option("--episodes", req.episodes, "deterministic episodes per policy")->check(CLI::PositiveNumber);
  app.cli().add_option("--model", req.model, "self-model file: also show each episode imagined from the same start (needs --data)")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--data", req.data, "with --model: the model's dataset (clip box)")->check(CLI::ExistingFile);
  app.cli().add_option("--filmstrip", filmstrip, "also write a side-view filmstrip SVG");
  app.cli().add_option("--filmstrip-every", req.filmstrip_options.every, "steps between filmstrip panels");
  app.cli().add_option("--filmstrip-episode", req.filmstrip_options.episode, "episode shown in the filmstrip (default 0)");
  app.cli().add_option("--filmstrip-decimals", req.filmstrip_options.decimals, "decimals of the filmstrip's pixel coordinates (0-3)");
  app.cli().add_option("--out", out, "HTML page to write")->required();
  app.cli().add_flag("--force", force, "overwrite existing outputs");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    if (a.given("--robot")) req.robot = robot;
    if (a.given("--task")) req.task = task;
    req.sets = a.flags().sets;
    req.seed = a.flags().has_seed ? a.flags().seed : 0;
    req.filmstrip = filmstrip;
    const ViewSummary s = write_view_file(req, {out, force, a.command_line()});
    std::cout << "wrote " << out << ": robot " << s.robot << ", " << s.tracks << " tracks, up to " << s.max_frames
              << " frames, " << s.bytes << " bytes\n";
    if (!filmstrip.empty()) std::cout << "wrote " << filmstrip << "\n";
    return 0;
  });
}
