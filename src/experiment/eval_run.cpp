// One evaluation of a policy file or a baseline on the real robot (selfmodel-eval).
#include "selfmodel/experiment/eval_run.hpp"

#include <memory>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/experiment/view_page.hpp"
#include "selfmodel/experiment/view_run.hpp"
#include "experiment/eval_setup_internal.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

namespace eval_detail {

PolicySetup load_policy_setup(const std::string& policy_path, const std::optional<std::string>& robot_override,
                              const std::optional<std::string>& task, const std::vector<std::string>& sets) {
  PolicySetup s;
  if (!policy_path.empty()) s.policy = load_policy(policy_path);
  const nlohmann::json& meta = s.policy.metadata();
  auto text = [&](const char* key) { return meta.contains(key) ? meta[key].get<std::string>() : std::string(); };
  // The state, physics and task settings the policy was trained with, then --set overrides
  // (e.g. --set task.walk.episode_steps=200).
  s.config = Config::from_string(text("state_yaml") + text("physics_yaml") + text("task_yaml"), policy_path);
  s.config.set_all(sets);
  if (task) s.config.set("task.name=" + *task, "--task " + *task);
  load_options(s.config, "state", s.env.state);
  load_options(s.config, "physics", s.env.physics);
  load_options(s.config, "task", s.task);
  const std::string robot = robot_override ? *robot_override : text("robot");
  if (robot.empty()) throw ConfigError("expected --robot (the policy file does not name its robot)");
  s.robot = load_robot(robot);
  const StateLayout layout(*s.robot, s.env.state);
  if (meta.contains("layout_signature") && text("layout_signature") != layout.signature())
    throw ConfigError(policy_path + ": the policy was trained on state layout '" + text("layout_signature") +
                      "', but robot '" + robot + "' gives '" + layout.signature() + "'");
  if (!policy_path.empty() && (s.policy.obs_dim() != layout.dim() || s.policy.action_dim() != s.robot->num_motors()))
    throw ConfigError(policy_path + ": the policy takes " + std::to_string(s.policy.obs_dim()) +
                      " state values and gives " + std::to_string(s.policy.action_dim()) + " actions, robot '" +
                      robot + "' has " + std::to_string(layout.dim()) + " and " +
                      std::to_string(s.robot->num_motors()));
  return s;
}

ModelSetup load_model_setup(const std::string& model_path, const std::string& data_path, const PolicySetup& setup) {
  const StateLayout layout(*setup.robot, setup.env.state);
  ModelSetup m;
  m.model = std::make_shared<const SelfModel>(load_self_model(model_path, &layout));
  const nlohmann::json& info = m.model->info();
  const std::int64_t transitions = info.contains("fit") && info["fit"].contains("transitions")
                                       ? info["fit"]["transitions"].get<std::int64_t>()
                                       : 0;
  if (setup.config.has("dyna.model_env")) load_options(setup.config, "dyna.model_env", m.options);
  m.options.member_mode = MemberMode::kMean;
  const Dataset data = load_dataset(data_path);
  m.data = m.options.halt_threshold > 0.0 ? model_env_data(data, transitions, *m.model)
                                          : model_env_data(data, transitions);
  m.task = make_task(*setup.robot, layout, setup.env.physics.control_dt, setup.task);
  return m;
}

}  // namespace eval_detail

PolicyEvalRun evaluate_policy_file(const PolicyEvalRequest& req) {
  if (req.policy.empty() && req.baseline.empty())
    throw ConfigError("expected --policy FILE or --baseline random|zero");
  eval_detail::PolicySetup setup = eval_detail::load_policy_setup(req.policy, req.robot, req.task, req.sets);
  auto& model = setup.robot;
  const TaskOptions& task_opts = setup.task;
  BulletEnvOptions env = setup.env;
  RealEvalOptions eo;
  eo.episodes = req.episodes;
  eo.threads = req.threads;
  eo.deterministic = !req.stochastic;
  eo.record_trajectories = req.record_trajectories;
  const std::uint64_t seed = req.seed;
  PolicyEvalRun out;
  RealEvalResult& res = out.result;
  if (!req.baseline.empty()) {
    Baseline baseline = Baseline::kRandom;
    bool known = false;
    for (const auto& [b, name] : enum_names(Baseline{}))
      if (name == req.baseline) baseline = b, known = true;
    if (!known) throw ConfigError("--baseline: expected random or zero, found '" + req.baseline + "'");
    res = evaluate_baseline_in_real_env(model, env, task_opts, baseline, eo, seed);
  } else {
    res = evaluate_in_real_env(model, env, task_opts, setup.policy, eo, seed);
  }
  nlohmann::json j = res.evaluation.to_json();
  j["robot"] = model->name();
  j["task"] = enum_to_string(task_opts.name);
  if (!req.baseline.empty()) j["baseline"] = req.baseline; else j["policy"] = req.policy;
  j["seed"] = seed;
  j["deterministic"] = !req.stochastic;
  out.title = model->name() + " / " + enum_to_string(task_opts.name);
  if (!req.model.empty()) {
    const eval_detail::ModelSetup ms = eval_detail::load_model_setup(req.model, req.data, setup);
    // The diagnosis runs the evaluation's own episodes (its reset seeds), so that its real
    // tracks and view.html show the episodes of trajectories.csv.
    const std::uint64_t reset_seed = eval_reset_seed(seed);
    out.diagnosis = diagnose_transfer(model, env, ms.task, ms.model, ms.data, ms.options, setup.policy,
                                      req.episodes, reset_seed);
    const TransferDiagnosis& dg = *out.diagnosis;
    j["diagnosis"] = {{"real_return", dg.real_return},
                      {"imagined_return", dg.imagined_return},
                      {"one_step_error_first", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.front()},
                      {"one_step_error_last", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.back()},
                      {"open_loop_error_last", dg.mean_open_loop.empty() ? 0.0 : dg.mean_open_loop.back()}};
    out.view = diagnosis_view_scene(model, env, reset_seed, dg, req.policy, out.title);
  }
  out.summary = std::move(j);
  return out;
}

void write_policy_eval(const RunDir& run, const PolicyEvalRun& r) {
  if (r.diagnosis) write_transfer_diagnosis(run.path(), *r.diagnosis, r.title);
  if (r.view) write_view_html(run.file("view.html"), *r.view);
  write_trajectories_csv(run.file("trajectories.csv"), r.result.trajectories);
  write_trajectory_plots(run.path(), r.result.trajectories, r.title);
  run.write_summary(r.summary);
}

void write_policy_eval(const RunOutput& out, std::uint64_t seed, const PolicyEvalRun& run_result) {
  write_policy_eval(RunDir::create_with_run_info(out, seed), run_result);
}

}  // namespace selfmodel
