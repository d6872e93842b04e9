// One policy-training run (selfmodel-train-policy): PPO on the real robot, or Dyna inside a
// self-model (loaded, fitted here, or fitted round by round), then the policy file, the
// learning curve and summary.json.
#include "selfmodel/experiment/train_policy.hpp"

#include <memory>

#include "selfmodel/core/csv_log.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/svg_plot.hpp"
#include "selfmodel/experiment/arms.hpp"
#include "selfmodel/experiment/sweep.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

namespace {

// What a policy file's metadata and the learning curve name.
struct PolicyProvenance {
  std::string robot, task;
  TaskOptions task_options;
  BulletEnvOptions env;
  std::string layout_signature;
  std::uint64_t seed = 0;
  EnvKind trained_in = EnvKind::kReal;
};

// policy.smpol (metadata: robot, task, its YAML, state and physics YAML, layout, env steps,
// seed, env kind), learning_curve.svg, and the PPO summary's keys added to `summary`.
// An iterative arm's own files: rounds.csv and real_data.npz (every real transition of the last
// fit: its clip box and start states, for selfmodel-eval --model --data), with `config_yaml` in
// the dataset's metadata.
void write_iterative_files(const RunDir& run, const ArmResult& arm, const std::string& config_yaml) {
  save_dataset(run.file("real_data.npz"), *arm.real_data, {{"config", config_yaml}});
  write_atomic(run.file("rounds.csv"), iterative_rounds_csv(arm.rounds));
}

void write_policy_files(const RunDir& run, PpoResult& res, const PolicyProvenance& p, nlohmann::json& summary) {
  const bool imagined = p.trained_in == EnvKind::kModel;
  nlohmann::json& meta = res.policy.metadata();
  meta["robot"] = p.robot;
  meta["task"] = p.task;
  meta["task_yaml"] = to_yaml(p.task_options, "task");
  meta["state_yaml"] = to_yaml(p.env.state, "state");
  meta["physics_yaml"] = to_yaml(p.env.physics, "physics");
  meta["layout_signature"] = p.layout_signature;
  meta["env_steps"] = res.summary.env_steps;
  meta["seed"] = p.seed;
  meta["trained_in"] = enum_to_string(p.trained_in);
  save_policy(run.file("policy.smpol"), res.policy);

  SvgSeries curve{"training episodes (mean per update)", {}, {}, "", false};
  for (const PpoUpdateStats& s : res.history) {
    curve.x.push_back(static_cast<double>(s.env_steps));
    curve.y.push_back(s.episode_return);
  }
  SvgPlotOptions po;
  po.title = p.robot + " / " + p.task + ": PPO learning curve" + (imagined ? " (imagined episodes)" : "");
  po.x_label = imagined ? "imagined steps" : "environment steps";
  po.y_label = "episode return";
  write_svg_line_plot(run.file("learning_curve.svg"), {curve}, po);

  const nlohmann::json ppo_summary = res.summary.to_json();
  for (auto it = ppo_summary.begin(); it != ppo_summary.end(); ++it) summary[it.key()] = it.value();
}

}  // namespace

TrainPolicyConfig load_train_policy_config(Config& config, std::int64_t transitions) {
  TrainPolicyConfig cfg;
  if (transitions > 0) {
    // |D| mode: 4 envs unless given, and the budget presets underneath any --set.
    if (!config.has("env.num_envs")) config.set("env.num_envs=4");
    cfg.env.bullet.num_envs = std::stoi(config.scalar("env.num_envs"));
    cfg.ppo = ppo_options_for_budget(transitions, cfg.env.bullet.num_envs);
  }
  // PyBullet's reward needs PyBullet's observation.
  if (config.has("task.name") && config.scalar("task.name") == "pybullet" && !config.has("env.state.kind"))
    config.set("env.state.kind=pybullet");
  load_options(config, "", cfg);
  const bool imagined = cfg.env.kind == EnvKind::kModel;
  cfg.env.bullet.validate();
  if (imagined) {
    if (transitions > 0) throw ConfigError("--transitions is for --env real (a real-data budget |D|)");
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
  return cfg;
}

TrainPolicyResult train_policy_run(const TrainPolicyConfig& cfg, const RunDir& run,
                                   const ProgressCallback& progress) {
  const bool imagined = cfg.env.kind == EnvKind::kModel;
  TrainPolicyResult out;
  auto robot = load_robot(cfg.robot);
  const StateLayout layout(*robot, cfg.env.bullet.state);
  auto task_obj = make_task(*robot, layout, cfg.env.bullet.physics.control_dt, cfg.task);

  nlohmann::json summary;
  summary["robot"] = robot->name();
  summary["task"] = task_obj->name();
  summary["policy"] = "policy.smpol";
  summary["env"] = enum_to_string(cfg.env.kind);
  // ppo.csv and dyna.csv grow by one whole row per update / evaluation (CsvAppendLog replaces
  // the file atomically at each row), so no reader ever sees a torn row, even mid-run.
  CsvAppendLog csv(run.file("ppo.csv"), ppo_csv_header());
  ArmContext context;
  context.robot = robot;
  context.task = task_obj;
  context.callbacks.progress = progress;
  context.callbacks.on_update = [&](const PpoUpdateStats& s) { csv.append(ppo_csv_row(s)); };
  context.verbose = true;
  ArmResult arm;
  if (imagined) {
    const Dataset data = load_dataset(cfg.env.data);
    CsvAppendLog dcsv(run.file("dyna.csv"), dyna_csv_header());
    context.callbacks.on_eval = [&](const DynaEvalPoint& p) {
      dcsv.append(dyna_csv_row(p));
      log_info("update " + std::to_string(p.update) + ": imagined return " +
               std::to_string(p.imagined.ci.estimate) + ", real return " + std::to_string(p.real.ci.estimate));
    };
    if (cfg.dyna.iterative.rounds > 0) {
      const std::int64_t budget = cfg.model.transitions > 0 ? cfg.model.transitions : data.num_transitions();
      arm = run_iterative_arm(context, cfg.env.bullet, data, budget, cfg.model, cfg.dyna, cfg.seed);
      save_self_model(run.file("model.smself"), *arm.model);
      write_iterative_files(run, arm, to_yaml(cfg));
      summary["rounds"] = iterative_rounds_json(arm.rounds);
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
        FittedSelfModel fitted =
            fit_arm_self_model(data, cfg.model, cfg.seed, progress, cfg.dyna.rollout_length_auto);
        save_self_model(run.file("model.smself"), *fitted.model);
        self_model = std::move(fitted.model);
        transitions = fitted.fit.transitions;
      }
      self_model->check_layout(data.layout_signature, "dataset '" + cfg.env.data + "'");
      arm = run_dyna_arm(context, cfg.env.bullet, self_model, data, transitions, cfg.dyna, cfg.seed);
      if (arm.disagreement) {
        const DisagreementStats& st = *arm.disagreement;
        summary["disagreement_on_data"] = {{"max", st.max}, {"mean", st.mean}, {"p50", st.p50},
                                           {"p90", st.p90}, {"p99", st.p99}, {"count", st.count}};
      }
      summary["model"] = cfg.env.model_file.empty() ? std::string("model.smself") : cfg.env.model_file;
    }
    dcsv.close();
    write_dyna_plot(run.file("dyna.svg"), arm.curve, robot->name() + " / " + task_obj->name());
    // The same policy in the imagined and in the real env: their gap is the model-exploitation
    // signal.
    summary["imagined_eval"] = arm.imagined_eval->to_json();
    summary["real_eval"] = arm.dyna_real_eval->to_json();
    summary["imagined_minus_real"] = arm.imagined_eval->ci.estimate - arm.dyna_real_eval->ci.estimate;
    summary["transitions"] = arm.real_transitions;  // |D| (model_transitions and real_transitions before)
    out.imagined_eval = arm.imagined_eval;
    out.real_eval = arm.dyna_real_eval;
  } else {
    arm = run_model_free_arm(context, cfg.env.bullet, cfg.ppo, cfg.seed);
  }
  csv.close();
  PpoResult& res = *arm.ppo;
  write_policy_files(run, res, PolicyProvenance{robot->name(), task_obj->name(), cfg.task, cfg.env.bullet,
                                                layout.signature(), cfg.seed, cfg.env.kind},
                     summary);
  run.write_summary(summary);
  out.ppo = res.summary;
  out.summary = std::move(summary);
  return out;
}

TrainPolicyResult train_policy_to_dir(const TrainPolicyConfig& cfg, const RunOutput& out,
                                      const ProgressCallback& progress) {
  const RunDir run = RunDir::create(out.path, out.force);
  run.write_config(to_yaml(cfg));
  run.write_run_info(cfg.seed, out.command_line);
  return train_policy_run(cfg, run, progress);
}

TrainPolicyResult train_policy_cell_to_dir(const SweepConfig& sweep, const std::string& key, const RunOutput& out,
                                           const ProgressCallback& progress) {
  const SweepCell cell = find_cell(sweep, key);
  if (cell.arm == Arm::kRandom)
    throw ConfigError("--cell " + key + ": expected a cell of an arm that trains a policy (self_model, "
                      "self_model_iterative, model_free or a variant of them), found the random arm");
  const CellPlan plan = cell_plan(sweep, cell);  // the plan the sweep hashes and runs
  const bool imagined = is_self_model_arm(cell.arm);
  const RunDir run = RunDir::create(out.path, out.force);
  run.write_config(sweep_yaml(sweep));
  run.write_run_info(sweep.seed, out.command_line, {{"cell", key}});

  ArmContext context = cell_arm_context(plan);
  CsvAppendLog csv(run.file("ppo.csv"), ppo_csv_header());
  std::optional<CsvAppendLog> dcsv;
  if (imagined) dcsv.emplace(run.file("dyna.csv"), dyna_csv_header());
  context.callbacks.progress = progress;
  context.callbacks.on_update = [&](const PpoUpdateStats& s) { csv.append(ppo_csv_row(s)); };
  if (imagined) context.callbacks.on_eval = [&](const DynaEvalPoint& p) { dcsv->append(dyna_csv_row(p)); };
  context.verbose = true;
  ArmResult arm = run_cell_arm(plan, context);
  csv.close();
  if (dcsv) dcsv->close();
  const CellResult result = cell_result(plan, arm);
  // The sweep's cells/<key>/result.json, without the timing.
  write_json(run.file("result.json"), result.to_json());

  const std::string task_name = context.task->name();
  nlohmann::json summary;
  summary["cell"] = key;
  summary["robot"] = context.robot->name();
  summary["task"] = task_name;
  summary["policy"] = "policy.smpol";
  summary["env"] = enum_to_string(imagined ? EnvKind::kModel : EnvKind::kReal);
  if (imagined) {
    save_self_model(run.file("model.smself"), *arm.model);
    summary["model"] = std::string("model.smself");
    write_dyna_plot(run.file("dyna.svg"), arm.curve, context.robot->name() + " / " + task_name);
    if (cell.arm == Arm::kSelfModelIterative) write_iterative_files(run, arm, sweep_yaml(sweep));
    summary["imagined_eval"] = arm.imagined_eval->to_json();
  }
  summary["real_eval"] = arm.real_eval->to_json();
  summary["transitions"] = arm.real_transitions;  // |D|
  const StateLayout layout(*context.robot, plan.eval_env.state);
  const BulletEnvOptions& env = imagined ? plan.eval_env : plan.train_env;
  write_policy_files(run, *arm.ppo, PolicyProvenance{context.robot->name(), task_name, plan.task, env, layout.signature(),
                                                     plan.seeds.train, imagined ? EnvKind::kModel : EnvKind::kReal},
                     summary);
  run.write_summary(summary);
  TrainPolicyResult res;
  res.ppo = arm.ppo->summary;
  res.summary = std::move(summary);
  if (imagined) res.imagined_eval = arm.imagined_eval;
  res.real_eval = arm.real_eval;
  return res;
}

}  // namespace selfmodel
