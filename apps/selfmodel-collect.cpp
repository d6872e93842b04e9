// selfmodel-collect: records random-motion transitions of a robot into a dataset file (.npz).
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/collect.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-collect",
               "Moves a robot with uniform random actions and writes every transition (s, a, s') "
               "with its episode boundaries to a dataset file readable by numpy.load.",
               app::kConfigFile | app::kSet | app::kSeed | app::kVerbosity);
  std::string robot, out;
  std::int64_t steps = 0;
  int threads = 0;
  bool force = false;
  app.cli().add_option("--robot", robot, "robot name (e.g. ant) or path to a robot .yaml/.urdf");
  app.cli().add_option("--steps", steps, "transitions to record (collect.steps)");
  app.cli().add_option("--threads", threads, "worker threads (collect.threads)");
  app.cli().add_option("--out", out, "dataset file to write (.npz)")->required();
  app.cli().add_flag("--force", force, "overwrite an existing dataset file");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    Config config = a.load_config();
    a.override_if_given(config, "--robot", "robot", robot);
    a.override_if_given(config, "--steps", "collect.steps", std::to_string(steps));
    a.override_if_given(config, "--threads", "collect.threads", std::to_string(threads));
    CollectRunConfig cfg;
    load_options(config, "", cfg);
    const CollectFileSummary data = collect_to_file(cfg, {out, force, a.command_line()}, a.progress());
    std::cout << "wrote " << out << ": " << data.transitions << " transitions, " << data.episodes
              << " episodes, state " << data.state_dim << ", action " << data.action_dim << "\n";
    return 0;
  });
}
