#include "selfmodel/experiment/dyna.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel {

void DynaOptions::validate() const {
  try {
    ppo.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("dyna.") + e.what());
  }
  try {
    model_env.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("dyna.") + e.what());
  }
  if (eval_every < 0)
    throw ConfigError("dyna.eval_every: expected an integer >= 0 (0 = final evaluation only), found " +
                      std::to_string(eval_every));
  if (eval_episodes < 1)
    throw ConfigError("dyna.eval_episodes: expected an integer >= 1, found " +
                      std::to_string(eval_episodes));
  if (rollout_length < 0)
    throw ConfigError("dyna.rollout_length: expected an integer >= 0 (0 = full task episodes), found " +
                      std::to_string(rollout_length));
  if (rollout_length > 0 && model_env.rollout_length != 0 && model_env.rollout_length != rollout_length)
    throw ConfigError("dyna.rollout_length = " + std::to_string(rollout_length) +
                      " contradicts dyna.model_env.rollout_length = " +
                      std::to_string(model_env.rollout_length) + " (set one of them)");
  if (rollout_length_auto && (rollout_length > 0 || model_env.rollout_length > 0))
    throw ConfigError("dyna.rollout_length_auto: true excludes a fixed dyna.rollout_length (found " +
                      std::to_string(std::max(rollout_length, model_env.rollout_length)) + ")");
  iterative.validate();
  if (ppo.total_steps % model_env.num_envs != 0)
    throw ConfigError("dyna.ppo.total_steps: expected a multiple of dyna.model_env.num_envs = " +
                      std::to_string(model_env.num_envs) + ", found " +
                      std::to_string(ppo.total_steps));
}

ModelEnvOptions DynaOptions::training_env(int trusted_horizon) const {
  ModelEnvOptions o = model_env;
  const int k = rollout_length_auto ? std::max(1, trusted_horizon) : rollout_length;
  if (k > 0) {
    o.start = StartMode::kDatasetStates;
    o.rollout_length = k;
  }
  return o;
}

int trusted_rollout_length(const SelfModel& model) {
  const nlohmann::json& info = model.info();
  if (!info.contains("trusted_horizon") || !info["trusted_horizon"].is_number_integer())
    throw ConfigError("dyna.rollout_length_auto: the self-model records no trusted horizon h* (info "
                      "'trusted_horizon'); fit it with selfmodel-train-model or through the Dyna pipeline "
                      "with rollout_length_auto set");
  return std::max(1, info["trusted_horizon"].get<int>());
}

DynaResult train_dyna(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& real_env,
                      std::shared_ptr<const Task> task, std::shared_ptr<const SelfModel> model,
                      const ModelEnvData& data, const DynaOptions& options, std::uint64_t seed,
                      const DynaCallbacks& callbacks, const GaussianPolicy* initial) {
  options.validate();
  real_env.validate();
  if (!robot) throw std::invalid_argument("train_dyna: robot is null");
  if (!model) throw std::invalid_argument("train_dyna: model is null");
  if (!task) throw std::invalid_argument("train_dyna: task is null");
  model->check_layout(StateLayout(*robot, real_env.state).signature(),
                      "the real env (robot '" + robot->name() + "' with env.state)");

  const ModelEnvOptions train_options =
      options.training_env(options.rollout_length_auto ? trusted_rollout_length(*model) : 0);
  ModelVecEnv train_env(model, task, data, train_options);
  // Evaluation envs of their own (the training env's state must not be touched), one episode
  // per env: full task episodes from the dataset's episode starts in the model.
  ModelEnvOptions eval_model = options.model_env;
  eval_model.num_envs = options.eval_episodes;
  eval_model.start = StartMode::kEpisodeStarts;
  eval_model.rollout_length = 0;
  ModelVecEnv imagined_env(model, task, data, eval_model);
  BulletEnvOptions eval_real = real_env;
  eval_real.num_envs = options.eval_episodes;
  BulletVecEnv real(robot, eval_real, task);
  const std::uint64_t eval_seed = Rng(seed).derive("dyna").derive("eval").next_u64();

  DynaResult result;
  GuardStats last_guards;
  auto evaluate = [&](int update, std::int64_t steps, const GaussianPolicy& trained) {
    GaussianPolicy p = trained;  // act() uses scratch; the copy keeps the trainer's untouched
    p.normalizer().set_frozen(true);
    DynaEvalPoint pt;
    pt.update = update;
    pt.imagined_steps = steps;
    pt.imagined = evaluate_policy(imagined_env, p, options.eval_episodes, eval_seed);
    pt.real = evaluate_policy(real, p, options.eval_episodes, eval_seed);
    pt.guards = train_env.guard_stats().since(last_guards);
    last_guards = train_env.guard_stats();
    result.curve.push_back(pt);
    if (callbacks.on_eval) callbacks.on_eval(result.curve.back());
  };

  PpoCallbacks cb;
  cb.progress = rename_stage(callbacks.progress, "imagined PPO");
  if (callbacks.on_update)
    cb.on_update = [&](const PpoUpdateStats& s) {
      callbacks.on_update(s);
      return true;
    };
  if (options.eval_every > 0)
    cb.on_policy = [&](const PpoUpdateStats& s, const GaussianPolicy& p) {
      if (s.update % options.eval_every == 0) evaluate(s.update, s.env_steps, p);
    };
  result.rollout_length = train_options.rollout_length;
  result.ppo = train_ppo(train_env, options.ppo, seed, cb, initial);
  const PpoSummary& sum = result.ppo.summary;
  if (result.curve.empty() || result.curve.back().update != sum.updates)
    evaluate(sum.updates, sum.env_steps, result.ppo.policy);
  result.imagined_eval = result.curve.back().imagined;
  result.real_eval = result.curve.back().real;
  return result;
}

std::string dyna_csv_header() {
  return "update,imagined_steps,imagined_return,imagined_lo,imagined_hi,real_return,real_lo,"
         "real_hi,gap,halt_rate,mean_penalty,mean_disagreement\n";
}

std::string dyna_csv_row(const DynaEvalPoint& p) {
  std::ostringstream o;
  o.precision(9);
  auto num = [&](double x) {
    if (std::isfinite(x)) o << x; else o << "nan";
  };
  o << p.update << ',' << p.imagined_steps << ',';
  num(p.imagined.ci.estimate); o << ',';
  num(p.imagined.ci.lo); o << ',';
  num(p.imagined.ci.hi); o << ',';
  num(p.real.ci.estimate); o << ',';
  num(p.real.ci.lo); o << ',';
  num(p.real.ci.hi); o << ',';
  num(p.gap()); o << ',';
  num(p.guards.halt_rate()); o << ',';
  num(p.guards.mean_penalty()); o << ',';
  num(p.guards.mean_disagreement());
  o << '\n';
  return o.str();
}

void write_dyna_plot(const std::filesystem::path& path, const std::vector<DynaEvalPoint>& curve,
                     const std::string& title) {
  SvgSeries im{"imagined (self-model)", {}, {}, "#1f77b4", true};
  SvgSeries re{"real (Bullet)", {}, {}, "#d62728", true};
  SvgSeries im_lo{"", {}, {}, "#9ec5e8", false}, im_hi = im_lo;
  SvgSeries re_lo{"", {}, {}, "#f0a5a5", false}, re_hi = re_lo;
  for (const DynaEvalPoint& p : curve) {
    const double x = static_cast<double>(p.imagined_steps);
    for (SvgSeries* s : {&im, &re, &im_lo, &im_hi, &re_lo, &re_hi}) s->x.push_back(x);
    im.y.push_back(p.imagined.ci.estimate);
    re.y.push_back(p.real.ci.estimate);
    im_lo.y.push_back(p.imagined.ci.lo);
    im_hi.y.push_back(p.imagined.ci.hi);
    re_lo.y.push_back(p.real.ci.lo);
    re_hi.y.push_back(p.real.ci.hi);
  }
  SvgPlotOptions po;
  po.title = title + ": the same policy in the self-model and on the robot (light lines: 95% CI)";
  po.x_label = "imagined steps";
  po.y_label = "mean return (deterministic)";
  write_svg_line_plot(path, {im_lo, im_hi, re_lo, re_hi, im, re}, po);
}

}  // namespace selfmodel
