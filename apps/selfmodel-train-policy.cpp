// selfmodel-train-policy: trains a PPO policy on a robot and task and writes a run directory
// (config.yaml, run.json, ppo.csv per update, learning_curve.svg, policy.smpol, summary.json).
#include <fstream>
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/core/svg_plot.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace {

// The environment section: which env PPO trains in, plus the Bullet env's own options.
struct EnvSection {
  std::string kind = "real";
  selfmodel::BulletEnvOptions bullet;
  template <class V>
  void visit(V& v) {
    v("kind", kind, "real: the Bullet robot (model: the learned self-model, with the Dyna issue)");
    bullet.visit(v);
  }
};

struct TrainPolicyConfig {
  std::uint64_t seed = 0;
  std::string robot = "hopper";
  EnvSection env;
  selfmodel::TaskOptions task;
  selfmodel::PpoOptions ppo;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root random seed");
    v("robot", robot, "shipped robot name or path to a robot .yaml/.urdf");
    v.section("env", env, "training environment");
    v.section("task", task, "reward and termination");
    v.section("ppo", ppo, "PPO (CleanRL ppo_continuous_action defaults)");
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-train-policy",
               "Trains a PPO policy (Gaussian actor, value critic, CleanRL defaults) on a robot and "
               "task; writes the policy, per-update diagnostics and a learning curve to --out.");
  std::string env_kind, robot, task;
  std::int64_t steps = 0, budget = 0;
  int num_envs = 0, threads = 0;
  app.cli().add_option("--env", env_kind, "real (Bullet) | model (comes with the Dyna issue)");
  app.cli().add_option("--robot", robot, "robot name (hopper, ant, ...) or .yaml/.urdf path");
  app.cli().add_option("--task", task, "walk | jump | pybullet");
  app.cli().add_option("--steps", steps, "environment steps in total (ppo.total_steps)");
  app.cli().add_option("--budget", budget,
                       "small real-data budget: exactly N env steps with ~256 samples per update "
                       "(4 envs x 64 steps, 4 minibatches; overrides --steps)");
  app.cli().add_option("--num-envs", num_envs, "environments stepped together (env.num_envs)");
  app.cli().add_option("--threads", threads, "env worker threads (env.threads)");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    Config config = a.load_config();
    if (!env_kind.empty()) config.set("env.kind=" + env_kind);
    if (!robot.empty()) config.set("robot=" + robot);
    if (!task.empty()) config.set("task.name=" + task);
    if (steps != 0) config.set("ppo.total_steps=" + std::to_string(steps));
    if (num_envs != 0) config.set("env.num_envs=" + std::to_string(num_envs));
    if (threads != 0) config.set("env.threads=" + std::to_string(threads));
    TrainPolicyConfig cfg;
    if (budget != 0) {
      // Budget mode: 4 envs unless given, and the budget presets underneath any --set.
      if (!config.has("env.num_envs")) config.set("env.num_envs=4");
      cfg.env.bullet.num_envs = std::stoi(config.scalar("env.num_envs"));
      cfg.ppo = ppo_options_for_budget(budget, cfg.env.bullet.num_envs);
    }
    // PyBullet's reward needs PyBullet's observation.
    if (config.has("task.name") && config.scalar("task.name") == "pybullet" && !config.has("env.state.kind"))
      config.set("env.state.kind=pybullet");
    load_options(config, "", cfg);
    if (cfg.env.kind == "model")
      throw ConfigError("--env model: training inside the learned self-model comes with the Dyna "
                        "issue; use --env real for now");
    if (cfg.env.kind != "real")
      throw ConfigError("env.kind: expected 'real' (or 'model', not yet available), found '" + cfg.env.kind + "'");
    cfg.env.bullet.validate();
    cfg.ppo.validate();

    const RunDir run = a.create_run_dir();
    run.write_config(to_yaml(cfg));
    run.write_run_info(cfg.seed, a.command_line());
    auto model = load_robot(cfg.robot);
    const StateLayout layout(*model, cfg.env.bullet.state);
    auto task_obj = make_task(*model, layout, cfg.env.bullet.physics.control_dt, cfg.task);
    BulletVecEnv env(model, cfg.env.bullet, task_obj);
    log_info("training PPO on '" + model->name() + "' / " + task_obj->name() + " for " +
             std::to_string(cfg.ppo.total_steps) + " steps (" + std::to_string(env.num_envs()) +
             " envs, obs " + std::to_string(env.obs_dim()) + ", actions " + std::to_string(env.action_dim()) + ")");

    std::ofstream csv(run.file("ppo.csv"));
    if (!csv) throw IoError("cannot write '" + run.file("ppo.csv").string() + "'");
    csv << ppo_csv_header();
    PpoCallbacks cb;
    cb.progress = a.progress();
    cb.on_update = [&](const PpoUpdateStats& s) {
      csv << ppo_csv_row(s) << std::flush;
      return true;
    };
    PpoResult res = train_ppo(env, cfg.ppo, cfg.seed, cb);
    csv.close();

    nlohmann::json& meta = res.policy.metadata();
    meta["robot"] = model->name();
    meta["task"] = task_obj->name();
    meta["task_yaml"] = to_yaml(cfg.task, "task");
    meta["state_yaml"] = to_yaml(cfg.env.bullet.state, "state");
    meta["physics_yaml"] = to_yaml(cfg.env.bullet.physics, "physics");
    meta["layout_signature"] = layout.signature();
    meta["env_steps"] = res.summary.env_steps;
    meta["seed"] = cfg.seed;
    save_policy(run.file("policy.smpol"), res.policy);

    SvgSeries curve{"training episodes (mean per update)", {}, {}, "", false};
    for (const PpoUpdateStats& s : res.history) {
      curve.x.push_back(static_cast<double>(s.env_steps));
      curve.y.push_back(s.episode_return);
    }
    SvgPlotOptions po;
    po.title = model->name() + " / " + task_obj->name() + ": PPO learning curve";
    po.x_label = "environment steps";
    po.y_label = "episode return";
    write_svg_line_plot(run.file("learning_curve.svg"), {curve}, po);

    nlohmann::json summary = res.summary.to_json();
    summary["robot"] = model->name();
    summary["task"] = task_obj->name();
    summary["policy"] = "policy.smpol";
    run.write_summary(summary);
    std::cout << "wrote " << run.path().string() << ": " << res.summary.message
              << "; mean return of the last episodes " << res.summary.final_return << "\n";
    return res.summary.stop_reason == PpoStopReason::kNonFiniteLoss ? 1 : 0;
  });
}
