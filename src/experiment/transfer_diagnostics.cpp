#include "selfmodel/experiment/transfer_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel {

namespace {

// The real episodes: one env per episode, each recorded until its first episode ends.
void run_real(BulletVecEnv& real, GaussianPolicy& policy, std::uint64_t seed,
              std::vector<PairedEpisode>& out) {
  const int n = real.num_envs(), s = real.obs_dim(), a = real.action_dim();
  Eigen::MatrixXd obs(s, n), act(a, n);
  real.reset(seed, obs);
  std::vector<std::vector<Eigen::VectorXd>> states(static_cast<std::size_t>(n));
  std::vector<std::vector<Eigen::VectorXd>> actions(static_cast<std::size_t>(n));
  std::vector<char> running(static_cast<std::size_t>(n), 1);
  for (int i = 0; i < n; ++i) states[static_cast<std::size_t>(i)].push_back(obs.col(i));
  Rng unused(0);
  VecStep step;
  int open = n;
  while (open > 0) {
    policy.act(obs, true, unused, act);
    act = act.cwiseMax(-1.0).cwiseMin(1.0);
    real.step(act, step);
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!running[ui]) continue;
      actions[ui].push_back(act.col(i));
      out[ui].real_rewards.push_back(step.reward[i]);
      if (step.done(i)) {
        states[ui].push_back(step.final_obs.col(i));
        running[ui] = 0;
        --open;
      } else {
        states[ui].push_back(step.obs.col(i));
      }
    }
    obs = step.obs;
  }
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    PairedEpisode& e = out[ui];
    e.real_states.resize(s, static_cast<Eigen::Index>(states[ui].size()));
    for (std::size_t t = 0; t < states[ui].size(); ++t) e.real_states.col(static_cast<Eigen::Index>(t)) = states[ui][t];
    e.real_actions.resize(a, static_cast<Eigen::Index>(actions[ui].size()));
    for (std::size_t t = 0; t < actions[ui].size(); ++t) e.real_actions.col(static_cast<Eigen::Index>(t)) = actions[ui][t];
  }
}

void model_errors(const SelfModel& model, PairedEpisode& e) {
  const Eigen::Index t_len = e.real_actions.cols();
  const int s = model.state_dim();
  const Eigen::VectorXd dy_std = model.target_normalizer().stddev();
  const Eigen::VectorXd s_std = model.input_normalizer().stddev().head(s);
  // One step from every real (s_t, a_t), as one batch.
  const Eigen::MatrixXd pred =
      model.predict(e.real_states.leftCols(t_len), e.real_actions, PredictMode::kMean);
  for (Eigen::Index t = 0; t < t_len; ++t) {
    const Eigen::VectorXd err = (pred.col(t) - e.real_states.col(t + 1)).cwiseQuotient(dy_std);
    e.one_step_error.push_back(std::sqrt(err.squaredNorm() / s));
  }
  // Open loop on the real actions.
  Eigen::MatrixXd x = e.real_states.col(0);
  for (Eigen::Index t = 0; t < t_len; ++t) {
    x = model.predict(x, e.real_actions.col(t), PredictMode::kMean);
    const Eigen::VectorXd err = (x.col(0) - e.real_states.col(t + 1)).cwiseQuotient(s_std);
    e.open_loop_error.push_back(x.allFinite() ? std::sqrt(err.squaredNorm() / s)
                                              : std::numeric_limits<double>::quiet_NaN());
  }
}

void run_imagined(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
                  ModelEnvData data, ModelEnvOptions o, GaussianPolicy& policy,
                  std::uint64_t seed, PairedEpisode& e) {
  data.start_states = e.real_states.col(0);
  o.num_envs = 1;
  o.start = StartMode::kEpisodeStarts;
  o.rollout_length = 0;
  ModelVecEnv env(std::move(model), std::move(task), std::move(data), o);
  const int s = env.obs_dim(), a = env.action_dim();
  Eigen::MatrixXd obs(s, 1), act(a, 1);
  env.reset(seed, obs);
  std::vector<Eigen::VectorXd> states{obs.col(0)};
  Rng unused(0);
  VecStep step;
  for (;;) {
    policy.act(obs, true, unused, act);
    env.step(act, step);
    e.imagined_rewards.push_back(step.reward[0]);
    if (step.done(0)) {
      states.push_back(step.final_obs.col(0));
      break;
    }
    states.push_back(step.obs.col(0));
    obs = step.obs;
  }
  e.imagined_states.resize(s, static_cast<Eigen::Index>(states.size()));
  for (std::size_t t = 0; t < states.size(); ++t) e.imagined_states.col(static_cast<Eigen::Index>(t)) = states[t];
}

double sum(const std::vector<double>& v) {
  double x = 0.0;
  for (double y : v) x += y;
  return x;
}

}  // namespace

std::vector<PairedEpisode> run_policy_episodes(std::shared_ptr<const RobotModel> robot,
                                               const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                               const GaussianPolicy& policy, int episodes, std::uint64_t seed) {
  if (episodes < 1)
    throw ConfigError("expected episodes >= 1, found " + std::to_string(episodes));
  if (!robot || !task) throw std::invalid_argument("run_policy_episodes: robot or task is null");
  BulletEnvOptions eo = env;
  eo.num_envs = episodes;
  BulletVecEnv real(robot, eo, task);
  if (policy.obs_dim() != real.obs_dim() || policy.action_dim() != real.action_dim())
    throw ConfigError("the policy takes " + std::to_string(policy.obs_dim()) + " state values and gives " +
                      std::to_string(policy.action_dim()) + " actions; robot '" + robot->name() + "' has " +
                      std::to_string(real.obs_dim()) + " and " + std::to_string(real.action_dim()));
  GaussianPolicy p = policy;
  p.normalizer().set_frozen(true);
  std::vector<PairedEpisode> out(static_cast<std::size_t>(episodes));
  run_real(real, p, seed, out);
  return out;
}

TransferDiagnosis diagnose_transfer(std::shared_ptr<const RobotModel> robot,
                                    const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                    std::shared_ptr<const SelfModel> model, const ModelEnvData& data,
                                    const ModelEnvOptions& model_env, const GaussianPolicy& policy,
                                    int episodes, std::uint64_t seed) {
  if (!model) throw std::invalid_argument("diagnose_transfer: model is null");
  if (robot && task) model->check_layout(StateLayout(*robot, env.state).signature(), "the real env");
  GaussianPolicy p = policy;
  p.normalizer().set_frozen(true);
  TransferDiagnosis d;
  d.episodes = run_policy_episodes(robot, env, task, p, episodes, seed);
  d.state_names = StateLayout(*robot, env.state).value_names();
  for (PairedEpisode& e : d.episodes) {
    model_errors(*model, e);
    run_imagined(model, task, data, model_env, p, seed, e);
    d.real_return += sum(e.real_rewards) / episodes;
    d.imagined_return += sum(e.imagined_rewards) / episodes;
    const std::size_t t_len = e.one_step_error.size();
    if (d.reached.size() < t_len) {
      d.reached.resize(t_len, 0);
      d.mean_one_step.resize(t_len, 0.0);
      d.mean_open_loop.resize(t_len, 0.0);
    }
    for (std::size_t t = 0; t < t_len; ++t) {
      ++d.reached[t];
      d.mean_one_step[t] += e.one_step_error[t];
      d.mean_open_loop[t] += e.open_loop_error[t];
    }
  }
  for (std::size_t t = 0; t < d.reached.size(); ++t) {
    d.mean_one_step[t] /= d.reached[t];
    d.mean_open_loop[t] /= d.reached[t];
  }
  return d;
}

void write_transfer_diagnosis(const std::filesystem::path& dir, const TransferDiagnosis& d,
                              const std::string& title) {
  std::ostringstream e;
  e.precision(9);
  e << "step,one_step_error,open_loop_error,episodes\n";
  for (std::size_t t = 0; t < d.reached.size(); ++t)
    e << t + 1 << ',' << d.mean_one_step[t] << ',' << d.mean_open_loop[t] << ',' << d.reached[t] << '\n';
  write_atomic(dir / "diagnostics.csv", e.str());

  std::ostringstream tr;
  tr.precision(9);
  tr << "episode,source,step,reward,return";
  for (const std::string& n : d.state_names) tr << ',' << n;
  tr << '\n';
  auto rows = [&](std::size_t ep, const char* source, const Eigen::MatrixXd& states,
                  const std::vector<double>& rewards) {
    double ret = 0.0;
    for (Eigen::Index t = 0; t < states.cols(); ++t) {
      const double r = t == 0 ? 0.0 : rewards[static_cast<std::size_t>(t - 1)];
      ret += r;
      tr << ep << ',' << source << ',' << t << ',' << r << ',' << ret;
      for (Eigen::Index i = 0; i < states.rows(); ++i) tr << ',' << states(i, t);
      tr << '\n';
    }
  };
  for (std::size_t k = 0; k < d.episodes.size(); ++k) {
    rows(k, "real", d.episodes[k].real_states, d.episodes[k].real_rewards);
    rows(k, "imagined", d.episodes[k].imagined_states, d.episodes[k].imagined_rewards);
  }
  write_atomic(dir / "paired_trajectories.csv", tr.str());

  SvgSeries one{"one-step (units of std of s' - s)", {}, {}, "#1f77b4", true};
  SvgSeries open{"open loop on the real actions (units of std of s)", {}, {}, "#d62728", true};
  for (std::size_t t = 0; t < d.reached.size(); ++t) {
    one.x.push_back(static_cast<double>(t + 1));
    one.y.push_back(d.mean_one_step[t]);
    open.x.push_back(static_cast<double>(t + 1));
    open.y.push_back(std::isfinite(d.mean_open_loop[t]) ? d.mean_open_loop[t] : 0.0);
  }
  SvgPlotOptions po;
  po.title = title + ": self-model error along the policy's real trajectories (RMS)";
  po.x_label = "step";
  po.y_label = "error";
  write_svg_line_plot(dir / "errors.svg", {one, open}, po);

  // Return so far against the step, starting at (0, 0).
  auto running_return = [](SvgSeries series, const std::vector<double>& rewards) {
    double acc = 0.0;
    series.x.push_back(0.0);
    series.y.push_back(0.0);
    for (std::size_t t = 0; t < rewards.size(); ++t) {
      acc += rewards[t];
      series.x.push_back(static_cast<double>(t + 1));
      series.y.push_back(acc);
    }
    return series;
  };
  std::vector<SvgSeries> ret;
  for (std::size_t k = 0; k < d.episodes.size(); ++k) {
    ret.push_back(running_return({k == 0 ? "real" : "", {}, {}, "#d62728", false},
                                 d.episodes[k].real_rewards));
    ret.push_back(running_return({k == 0 ? "imagined (same policy, same start)" : "", {}, {}, "#1f77b4", false},
                                 d.episodes[k].imagined_rewards));
  }
  po.title = title + ": return so far, the same policy on the robot and in the self-model";
  po.y_label = "return so far";
  write_svg_line_plot(dir / "returns.svg", ret, po);
}

}  // namespace selfmodel
