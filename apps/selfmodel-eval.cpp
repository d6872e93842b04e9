// selfmodel-eval: deterministic (mean-action) evaluation of a trained policy on the real robot;
// prints the returns with a 95 % confidence interval as JSON and optionally writes them, the
// torso trajectories (CSV) and plots (SVG) to --out.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/experiment/transfer_diagnostics.hpp"
#include "selfmodel/sim/robot_model.hpp"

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
    if (policy_path.empty() && baseline_name.empty())
      throw ConfigError("expected --policy FILE or --baseline random|zero");
    GaussianPolicy policy;
    if (!policy_path.empty()) policy = load_policy(policy_path);
    const nlohmann::json& meta = policy.metadata();
    auto text = [&](const char* key) { return meta.contains(key) ? meta[key].get<std::string>() : std::string(); };
    // The state, physics and task settings the policy was trained with, then --set overrides
    // (e.g. --set task.walk.episode_steps=200).
    Config config = Config::from_string(text("state_yaml") + text("physics_yaml") + text("task_yaml"), policy_path);
    config.set_all(a.flags().sets);
    a.override_if_given(config, "--task", "task.name", task);
    StateOptions state;
    PhysicsOptions physics;
    TaskOptions task_opts;
    load_options(config, "state", state);
    load_options(config, "physics", physics);
    load_options(config, "task", task_opts);
    if (!a.given("--robot")) robot = text("robot");
    if (robot.empty()) throw ConfigError("expected --robot (the policy file does not name its robot)");
    auto model = load_robot(robot);
    const StateLayout layout(*model, state);
    if (meta.contains("layout_signature") && text("layout_signature") != layout.signature())
      throw ConfigError("the policy was trained on state layout '" + text("layout_signature") +
                        "', but robot '" + robot + "' gives '" + layout.signature() + "'");
    BulletEnvOptions env;
    env.state = state;
    env.physics = physics;
    RealEvalOptions eo;
    eo.episodes = episodes;
    eo.threads = threads;
    eo.deterministic = !stochastic;
    eo.record_trajectories = !a.flags().out.empty();
    const std::uint64_t seed = a.flags().has_seed ? a.flags().seed : 0;
    RealEvalResult res;
    if (!baseline_name.empty()) {
      Baseline baseline = Baseline::kRandom;
      bool known = false;
      for (const auto& [b, name] : enum_names(Baseline{}))
        if (name == baseline_name) baseline = b, known = true;
      if (!known) throw ConfigError("--baseline: expected random or zero, found '" + baseline_name + "'");
      res = evaluate_baseline_in_real_env(model, env, task_opts, baseline, eo, seed);
    } else {
      res = evaluate_in_real_env(model, env, task_opts, policy, eo, seed);
    }
    nlohmann::json j = res.evaluation.to_json();
    j["robot"] = model->name();
    j["task"] = task_opts.name;
    if (!baseline_name.empty()) j["baseline"] = baseline_name; else j["policy"] = policy_path;
    j["seed"] = seed;
    j["deterministic"] = !stochastic;
    if (!model_path.empty() && (policy_path.empty() || data_path.empty() || a.flags().out.empty()))
      throw ConfigError("--model (transfer diagnostics) needs --policy, --data and --out");
    if (!a.flags().out.empty()) {
      const RunDir run = a.create_run_dir();
      if (!model_path.empty()) {
        auto sm = std::make_shared<const SelfModel>(load_self_model(model_path, &layout));
        const nlohmann::json& info = sm->info();
        const std::int64_t transitions = info.contains("fit") && info["fit"].contains("transitions")
                                             ? info["fit"]["transitions"].get<std::int64_t>()
                                             : 0;
        ModelEnvOptions mo;
        if (config.has("dyna.model_env")) load_options(config, "dyna.model_env", mo);
        mo.member_mode = MemberMode::kMean;
        const Dataset data = load_dataset(data_path);
        ModelEnvData md = mo.halt_threshold > 0.0 ? model_env_data(data, transitions, *sm)
                                                  : model_env_data(data, transitions);
        auto task_obj = make_task(*model, layout, physics.control_dt, task_opts);
        const TransferDiagnosis dg = diagnose_transfer(model, env, task_obj, sm, md, mo, policy,
                                                       episodes, seed);
        write_transfer_diagnosis(run.path(), dg, model->name() + " / " + task_opts.name);
        j["diagnosis"] = {{"real_return", dg.real_return},
                          {"imagined_return", dg.imagined_return},
                          {"one_step_error_first", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.front()},
                          {"one_step_error_last", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.back()},
                          {"open_loop_error_last", dg.mean_open_loop.empty() ? 0.0 : dg.mean_open_loop.back()}};
      }
      run.write_run_info(seed, a.command_line());
      write_trajectories_csv(run.file("trajectories.csv"), res.trajectories);
      write_trajectory_plots(run.path(), res.trajectories, model->name() + " / " + task_opts.name);
      run.write_summary(j);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  });
}
