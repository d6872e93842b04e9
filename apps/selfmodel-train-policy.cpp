// selfmodel-train-policy: trains a PPO policy on a robot and task and writes a run directory
// (config.yaml, run.json, ppo.csv per update, learning_curve.svg, policy.smpol, summary.json).
// With --env model PPO trains inside a self-model (loaded with --model or fitted on --data and
// saved as model.smself) by train_dyna, which evaluates the policy in the imagined and in the
// real env (dyna.csv, dyna.svg: the two returns side by side).
#include <algorithm>
#include <iostream>
#include <memory>

#include "app_common.hpp"
#include "selfmodel/core/csv_log.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/svg_plot.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/experiment/dyna.hpp"
#include "selfmodel/experiment/dyna_iterative.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/rl/evaluate.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace {

// The environment section: which env PPO trains in, plus the Bullet env's own options.
struct EnvSection {
  std::string kind = "real";
  selfmodel::BulletEnvOptions bullet;
  std::string data;        // kind model: the random-motion dataset (start states, clip box)
  std::string model_file;  // kind model: a self-model file; empty = fit one on `data`
  template <class V>
  void visit(V& v) {
    v("kind", kind, "real: the Bullet robot; model: the learned self-model (Dyna)");
    bullet.visit(v);
    v("data", data, "kind model: dataset of the self-model (episode starts and clip box)");
    v("model_file", model_file, "kind model: self-model file (empty: fit one on `data` first)");
  }
};

struct TrainPolicyConfig {
  std::uint64_t seed = 0;
  std::string robot = "hopper";
  EnvSection env;
  selfmodel::TaskOptions task;
  selfmodel::PpoOptions ppo;
  selfmodel::SelfModelOptions model;  // env.kind model without env.model_file: the fit
  selfmodel::DynaOptions dyna;        // env.kind model: PPO in the model and its evaluations
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root random seed");
    v("robot", robot, "shipped robot name or path to a robot .yaml/.urdf");
    v.section("env", env, "training environment");
    v.section("task", task, "reward and termination");
    v.section("ppo", ppo, "env.kind real: PPO (CleanRL ppo_continuous_action defaults)");
    v.section("model", model, "env.kind model without a model file: the self-model fit");
    v.section("dyna", dyna, "env.kind model: PPO inside the self-model (dyna.ppo) and evaluations");
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-train-policy",
               "Trains a PPO policy (Gaussian actor, value critic, CleanRL defaults) on a robot and "
               "task; writes the policy, per-update diagnostics and a learning curve to --out.");
  std::string env_kind, robot, task, model_path, data_path;
  std::int64_t steps = 0, budget = 0;
  int num_envs = 0, threads = 0, eval_every = -1, rollout_length = -1;
  app.cli().add_option("--env", env_kind, "real (Bullet) | model (the learned self-model)");
  app.cli().add_option("--model", model_path, "--env model: self-model file (env.model_file)");
  app.cli().add_option("--data", data_path,
                       "--env model: dataset for start states and clip box; fits a model on it "
                       "when --model is not given (env.data)");
  app.cli().add_option("--robot", robot, "robot name (hopper, ant, ...) or .yaml/.urdf path");
  app.cli().add_option("--task", task, "walk | jump | pybullet");
  app.cli().add_option("--steps", steps, "environment steps in total (ppo.total_steps)");
  app.cli().add_option("--budget", budget,
                       "small real-data budget: exactly N env steps with ~256 samples per update "
                       "(4 envs x 64 steps, 4 minibatches; overrides --steps)");
  app.cli().add_option("--num-envs", num_envs, "environments stepped together (env.num_envs)");
  app.cli().add_option("--threads", threads, "env worker threads (env.threads)");
  app.cli().add_option("--eval-every", eval_every,
                       "--env model: evaluate in the real and imagined env every K updates "
                       "(dyna.eval_every; 0 = final only)");
  app.cli().add_option("--rollout-length", rollout_length,
                       "--env model: MBPO-style k-step rollouts branched from any dataset state "
                       "(dyna.rollout_length; 0 = full episodes)");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    Config config = a.load_config();
    a.override_if_given(config, "--env", "env.kind", env_kind);
    a.override_if_given(config, "--robot", "robot", robot);
    a.override_if_given(config, "--task", "task.name", task);
    a.override_if_given(config, "--model", "env.model_file", model_path);
    a.override_if_given(config, "--data", "env.data", data_path);
    // --steps and --num-envs go to the trainer that runs: PPO on the robot or PPO in the model.
    const bool model_kind = config.has("env.kind") && config.scalar("env.kind") == "model";
    a.override_if_given(config, "--steps", model_kind ? "dyna.ppo.total_steps" : "ppo.total_steps", std::to_string(steps));
    a.override_if_given(config, "--num-envs", model_kind ? "dyna.model_env.num_envs" : "env.num_envs",
                        std::to_string(num_envs));
    a.override_if_given(config, "--eval-every", "dyna.eval_every", std::to_string(eval_every));
    a.override_if_given(config, "--rollout-length", "dyna.rollout_length", std::to_string(rollout_length));
    a.override_if_given(config, "--threads", "env.threads", std::to_string(threads));
    TrainPolicyConfig cfg;
    if (a.given("--budget")) {
      if (budget < 1) throw ConfigError("--budget: expected an integer >= 1 (real env steps), found " + std::to_string(budget));
      // Budget mode: 4 envs unless given, and the budget presets underneath any --set.
      if (!config.has("env.num_envs")) config.set("env.num_envs=4");
      cfg.env.bullet.num_envs = std::stoi(config.scalar("env.num_envs"));
      cfg.ppo = ppo_options_for_budget(budget, cfg.env.bullet.num_envs);
    }
    // PyBullet's reward needs PyBullet's observation.
    if (config.has("task.name") && config.scalar("task.name") == "pybullet" && !config.has("env.state.kind"))
      config.set("env.state.kind=pybullet");
    load_options(config, "", cfg);
    const bool imagined = cfg.env.kind == "model";
    if (!imagined && cfg.env.kind != "real")
      throw ConfigError("env.kind: expected 'real' or 'model', found '" + cfg.env.kind + "'");
    cfg.env.bullet.validate();
    if (imagined) {
      if (a.given("--budget")) throw ConfigError("--budget is for --env real (a real-data budget)");
      if (cfg.env.data.empty())
        throw ConfigError("--env model needs --data D (the self-model's dataset: episode starts "
                          "and clip box), and optionally --model M");
      cfg.dyna.validate();
      if (cfg.env.model_file.empty()) cfg.model.validate();
      if (cfg.dyna.iterative.rounds > 0 && !cfg.env.model_file.empty())
        throw ConfigError("dyna.iterative.rounds > 0 fits its own self-models round by round: "
                          "give --data (random motion) and model.transitions (|D|), not --model");
    } else {
      cfg.ppo.validate();
    }

    const RunDir run = a.create_run_dir();
    run.write_config(to_yaml(cfg));
    run.write_run_info(cfg.seed, a.command_line());
    auto model = load_robot(cfg.robot);
    const StateLayout layout(*model, cfg.env.bullet.state);
    auto task_obj = make_task(*model, layout, cfg.env.bullet.physics.control_dt, cfg.task);

    nlohmann::json summary;
    summary["robot"] = model->name();
    summary["task"] = task_obj->name();
    summary["policy"] = "policy.smpol";
    summary["env"] = cfg.env.kind;
    // ppo.csv and dyna.csv grow by one whole row per update / evaluation (CsvAppendLog replaces
    // the file atomically at each row), so no reader ever sees a torn row, even mid-run.
    CsvAppendLog csv(run.file("ppo.csv"), ppo_csv_header());
    auto write_row = [&](const PpoUpdateStats& s) { csv.append(ppo_csv_row(s)); };
    PpoResult res;
    if (imagined) {
      const Dataset data = load_dataset(cfg.env.data);
      CsvAppendLog dcsv(run.file("dyna.csv"), dyna_csv_header());
      DynaCallbacks cb;
      cb.progress = a.progress();
      cb.on_update = write_row;
      cb.on_eval = [&](const DynaEvalPoint& p) {
        dcsv.append(dyna_csv_row(p));
        log_info("update " + std::to_string(p.update) + ": imagined return " +
                 std::to_string(p.imagined.ci.estimate) + ", real return " + std::to_string(p.real.ci.estimate));
      };
      DynaResult dr;
      std::int64_t real_used = 0;
      if (cfg.dyna.iterative.rounds > 0) {
        const std::int64_t budget = cfg.model.transitions > 0 ? cfg.model.transitions : data.num_transitions();
        log_info("iterative self-modelling on '" + model->name() + "' / " + task_obj->name() + ": " +
                 std::to_string(budget) + " real transitions, " +
                 std::to_string(cfg.dyna.iterative.rounds) + " policy rounds");
        IterativeResult ir = train_dyna_iterative(model, cfg.env.bullet, task_obj, data, budget,
                                                  cfg.model, cfg.dyna, cfg.seed, cb);
        save_self_model(run.file("model.smself"), *ir.model);
        save_dataset(run.file("real_data.npz"), ir.real_data, {{"config", to_yaml(cfg)}});
        write_atomic(run.file("rounds.csv"), iterative_rounds_csv(ir));
        summary["rounds"] = iterative_rounds_json(ir);
        real_used = ir.real_transitions();
        dr = std::move(ir.final);
        summary["model"] = std::string("model.smself");
      } else {
        std::int64_t transitions = cfg.model.transitions;
        std::shared_ptr<const SelfModel> self_model;
        if (!cfg.env.model_file.empty()) {
          self_model = std::make_shared<const SelfModel>(load_self_model(cfg.env.model_file, &layout));
          // The start states and clip box come from the model's own |D| when it recorded one.
          const nlohmann::json& info = self_model->info();
          if (info.contains("fit") && info["fit"].contains("transitions"))
            transitions = info["fit"]["transitions"].get<std::int64_t>();
        } else {
          if (data.layout_signature != layout.signature())
            throw ConfigError("dataset '" + cfg.env.data + "' has state layout '" +
                              data.layout_signature + "', the robot and env.state give '" +
                              layout.signature() + "'");
          log_info("fitting a self-model on " + cfg.env.data + " (" +
                   std::to_string(data.num_transitions()) + " transitions)");
          FitSummary fit;
          SelfModel m = fit_self_model(data, cfg.model, cfg.seed, a.progress(), &fit);
          m.info()["fit"] = fit.to_json();
          save_self_model(run.file("model.smself"), m);
          self_model = std::make_shared<const SelfModel>(std::move(m));
          transitions = fit.transitions;
        }
        self_model->check_layout(data.layout_signature, "dataset '" + cfg.env.data + "'");
        // The HALT threshold is relative to the model's disagreement on its own |D|.
        ModelEnvData env_data = model_env_data(data, transitions);
        if (cfg.dyna.model_env.halt_threshold > 0.0) {
          const DisagreementStats st = measure_disagreement(*self_model, data, transitions);
          env_data.disagreement_max = st.max;
          summary["disagreement_on_data"] = {{"max", st.max}, {"mean", st.mean}, {"p50", st.p50},
                                             {"p90", st.p90}, {"p99", st.p99}, {"count", st.count}};
          log_info("HALT above " + std::to_string(cfg.dyna.model_env.halt_threshold) + " x " +
                   std::to_string(st.max) + " (largest disagreement on the data; p50 " +
                   std::to_string(st.p50) + ", p90 " + std::to_string(st.p90) + ", p99 " +
                   std::to_string(st.p99) + ")");
        }
        log_info("training PPO inside the self-model of '" + model->name() + "' / " + task_obj->name() +
                 " for " + std::to_string(cfg.dyna.ppo.total_steps) + " imagined steps (" +
                 std::to_string(cfg.dyna.model_env.num_envs) + " envs" +
                 (cfg.dyna.rollout_length > 0 ? ", branched rollouts of " + std::to_string(cfg.dyna.rollout_length) + " steps" : std::string()) +
                 "; start states and clip box from " + std::to_string(transitions == 0 ? data.num_transitions() : transitions) +
                 " transitions)");
        dr = train_dyna(model, cfg.env.bullet, task_obj, self_model, env_data, cfg.dyna, cfg.seed, cb);
        real_used = transitions == 0 ? data.num_transitions() : transitions;
        summary["model"] = cfg.env.model_file.empty() ? std::string("model.smself") : cfg.env.model_file;
      }
      dcsv.close();
      write_dyna_plot(run.file("dyna.svg"), dr.curve, model->name() + " / " + task_obj->name());
      // The same policy in the imagined and in the real env: their gap is the model-exploitation
      // signal.
      summary["imagined_eval"] = dr.imagined_eval.to_json();
      summary["real_eval"] = dr.real_eval.to_json();
      summary["imagined_minus_real"] = dr.imagined_eval.ci.estimate - dr.real_eval.ci.estimate;
      summary["model_transitions"] = real_used;
      summary["real_transitions"] = real_used;
      std::cout << "imagined return " << dr.imagined_eval.ci.estimate << ", real return "
                << dr.real_eval.ci.estimate << " (" << cfg.dyna.eval_episodes << " episodes each)\n";
      res = std::move(dr.ppo);
    } else {
      BulletVecEnv env(model, cfg.env.bullet, task_obj);
      log_info("training PPO on '" + model->name() + "' / " + task_obj->name() + " for " +
               std::to_string(cfg.ppo.total_steps) + " steps (" + std::to_string(env.num_envs()) +
               " envs, obs " + std::to_string(env.obs_dim()) + ", actions " +
               std::to_string(env.action_dim()) + ")");
      PpoCallbacks cb;
      cb.progress = a.progress();
      cb.on_update = [&](const PpoUpdateStats& s) {
        write_row(s);
        return true;
      };
      res = train_ppo(env, cfg.ppo, cfg.seed, cb);
    }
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
    meta["trained_in"] = cfg.env.kind;
    save_policy(run.file("policy.smpol"), res.policy);

    SvgSeries curve{"training episodes (mean per update)", {}, {}, "", false};
    for (const PpoUpdateStats& s : res.history) {
      curve.x.push_back(static_cast<double>(s.env_steps));
      curve.y.push_back(s.episode_return);
    }
    SvgPlotOptions po;
    po.title = model->name() + " / " + task_obj->name() + ": PPO learning curve" +
               (imagined ? " (imagined episodes)" : "");
    po.x_label = imagined ? "imagined steps" : "environment steps";
    po.y_label = "episode return";
    write_svg_line_plot(run.file("learning_curve.svg"), {curve}, po);

    const nlohmann::json ppo_summary = res.summary.to_json();
    for (auto it = ppo_summary.begin(); it != ppo_summary.end(); ++it) summary[it.key()] = it.value();
    run.write_summary(summary);
    std::cout << "wrote " << run.path().string() << ": " << res.summary.message
              << "; mean return of the last episodes " << res.summary.final_return << "\n";
    return res.summary.stop_reason == PpoStopReason::kNonFiniteLoss ? 1 : 0;
  });
}
