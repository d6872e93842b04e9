// selfmodel-eval: deterministic (mean-action) evaluation of a trained policy on the real robot;
// prints the returns with a 95 % confidence interval as JSON and optionally writes them, the
// torso trajectories (CSV) and plots (SVG) to --out.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/eval_run.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-eval",
               "Evaluates a policy file on the real (Bullet) robot with the mean action and reports "
               "the episode returns with a 95% confidence interval.",
               app::kSet | app::kSeed | app::kOut | app::kVerbosity);
  std::string robot, task, policy_path;
  int episodes = 10, threads = 1;
  std::string baseline_name;
  bool stochastic = false;
  auto* pol = app.cli().add_option("--policy", policy_path, "policy file (policy.smpol)")->check(CLI::ExistingFile);
  app.cli()
      .add_option("--baseline", baseline_name,
                  "instead of a policy: random (uniform actions in [-1, 1]) or zero (no policy); "
                  "needs --robot and --task, default state and physics")
      ->excludes(pol);
  app.cli().add_option("--robot", robot, "robot (default: the one the policy was trained on)");
  app.cli().add_option("--task", task, "walk | jump | pybullet (default: the training task)");
  app.cli().add_option("--episodes", episodes, "episodes to run")->check(CLI::PositiveNumber);
  app.cli().add_option("--threads", threads, "env worker threads")->check(CLI::PositiveNumber);
  app.cli().add_flag("--stochastic", stochastic, "sample actions instead of using the mean");
  std::string model_path, data_path;
  app.cli()
      .add_option("--model", model_path,
                  "also diagnose transfer with this self-model: its errors along the policy's real "
                  "trajectories and the same policy imagined from the same starts (needs --data, --out)")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--data", data_path, "with --model: the model's dataset (clip box)")->check(CLI::ExistingFile);

  return app::run_app(argc, argv, app, [&](app::App& a) {
    if (!model_path.empty() && (policy_path.empty() || data_path.empty() || a.flags().out.empty()))
      throw ConfigError("--model (transfer diagnostics) needs --policy, --data and --out");
    PolicyEvalRequest req;
    req.policy = policy_path;
    req.baseline = baseline_name;
    if (a.given("--robot")) req.robot = robot;
    if (a.given("--task")) req.task = task;
    req.sets = a.flags().sets;
    req.episodes = episodes;
    req.threads = threads;
    req.stochastic = stochastic;
    req.seed = a.flags().has_seed ? a.flags().seed : 0;
    req.record_trajectories = !a.flags().out.empty();
    req.model = model_path;
    req.data = data_path;
    const PolicyEvalRun res = evaluate_policy_file(req);
    if (!a.flags().out.empty()) write_policy_eval(a.run_output(), req.seed, res);
    const nlohmann::json& j = res.summary;
    std::cout << j.dump(2) << "\n";
    return 0;
  });
}
