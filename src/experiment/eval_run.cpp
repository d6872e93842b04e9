// One evaluation of a policy file or a baseline on the real robot (selfmodel-eval).
#include "selfmodel/experiment/eval_run.hpp"

#include <memory>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

PolicyEvalRun evaluate_policy_file(const PolicyEvalRequest& req) {
  if (req.policy.empty() && req.baseline.empty())
    throw ConfigError("expected --policy FILE or --baseline random|zero");
  GaussianPolicy policy;
  if (!req.policy.empty()) policy = load_policy(req.policy);
  const nlohmann::json& meta = policy.metadata();
  auto text = [&](const char* key) { return meta.contains(key) ? meta[key].get<std::string>() : std::string(); };
  // The state, physics and task settings the policy was trained with, then --set overrides
  // (e.g. --set task.walk.episode_steps=200).
  Config config = Config::from_string(text("state_yaml") + text("physics_yaml") + text("task_yaml"), req.policy);
  config.set_all(req.sets);
  if (req.task) config.set("task.name=" + *req.task, "--task " + *req.task);
  StateOptions state;
  PhysicsOptions physics;
  TaskOptions task_opts;
  load_options(config, "state", state);
  load_options(config, "physics", physics);
  load_options(config, "task", task_opts);
  const std::string robot = req.robot ? *req.robot : text("robot");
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
    res = evaluate_in_real_env(model, env, task_opts, policy, eo, seed);
  }
  nlohmann::json j = res.evaluation.to_json();
  j["robot"] = model->name();
  j["task"] = enum_to_string(task_opts.name);
  if (!req.baseline.empty()) j["baseline"] = req.baseline; else j["policy"] = req.policy;
  j["seed"] = seed;
  j["deterministic"] = !req.stochastic;
  out.title = model->name() + " / " + enum_to_string(task_opts.name);
  if (!req.model.empty()) {
    auto sm = std::make_shared<const SelfModel>(load_self_model(req.model, &layout));
    const nlohmann::json& info = sm->info();
    const std::int64_t transitions = info.contains("fit") && info["fit"].contains("transitions")
                                         ? info["fit"]["transitions"].get<std::int64_t>()
                                         : 0;
    ModelEnvOptions mo;
    if (config.has("dyna.model_env")) load_options(config, "dyna.model_env", mo);
    mo.member_mode = MemberMode::kMean;
    const Dataset data = load_dataset(req.data);
    ModelEnvData md = mo.halt_threshold > 0.0 ? model_env_data(data, transitions, *sm)
                                              : model_env_data(data, transitions);
    auto task_obj = make_task(*model, layout, physics.control_dt, task_opts);
    out.diagnosis = diagnose_transfer(model, env, task_obj, sm, md, mo, policy, req.episodes, seed);
    const TransferDiagnosis& dg = *out.diagnosis;
    j["diagnosis"] = {{"real_return", dg.real_return},
                      {"imagined_return", dg.imagined_return},
                      {"one_step_error_first", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.front()},
                      {"one_step_error_last", dg.mean_one_step.empty() ? 0.0 : dg.mean_one_step.back()},
                      {"open_loop_error_last", dg.mean_open_loop.empty() ? 0.0 : dg.mean_open_loop.back()}};
  }
  out.summary = std::move(j);
  return out;
}

void write_policy_eval(const RunDir& run, const PolicyEvalRun& r) {
  if (r.diagnosis) write_transfer_diagnosis(run.path(), *r.diagnosis, r.title);
  write_trajectories_csv(run.file("trajectories.csv"), r.result.trajectories);
  write_trajectory_plots(run.path(), r.result.trajectories, r.title);
  run.write_summary(r.summary);
}

void write_policy_eval(const RunOutput& out, std::uint64_t seed, const PolicyEvalRun& run_result) {
  write_policy_eval(RunDir::create_with_run_info(out, seed), run_result);
}

}  // namespace selfmodel
