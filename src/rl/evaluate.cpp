#include "selfmodel/rl/evaluate.hpp"

#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/vec_env.hpp"

namespace selfmodel {

nlohmann::json PolicyEvaluation::to_json() const {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"episodes", returns.size()},
          {"mean_return", num(ci.estimate)},
          {"ci95", {num(ci.lo), num(ci.hi)}},
          {"stddev", num(sample_stddev(returns))},
          {"returns", returns},
          {"lengths", lengths}};
}

std::uint64_t eval_reset_seed(std::uint64_t seed, int round) {
  if (round < 0) throw std::invalid_argument("eval_reset_seed: round < 0");
  Rng r = Rng(seed).derive("eval").derive(static_cast<std::uint64_t>(round));
  return r.next_u64();
}

PolicyEvaluation evaluate_policy(VecEnv& env, GaussianPolicy& policy, int episodes, std::uint64_t seed,
                                 bool deterministic, const EvalObserver& observer) {
  if (policy.obs_dim() != env.obs_dim() || policy.action_dim() != env.action_dim())
    throw ConfigError("evaluate_policy: the policy expects obs/action dims " +
                      std::to_string(policy.obs_dim()) + "/" + std::to_string(policy.action_dim()) +
                      ", the env has " + std::to_string(env.obs_dim()) + "/" + std::to_string(env.action_dim()));
  Rng noise = Rng(seed).derive("eval/noise");
  return evaluate_actions(
      env, [&](const Eigen::MatrixXd& obs, Eigen::MatrixXd& act) { policy.act(obs, deterministic, noise, act); },
      episodes, seed, observer);
}

PolicyEvaluation evaluate_actions(VecEnv& env, const ActionFunction& act_fn, int episodes,
                                  std::uint64_t seed, const EvalObserver& observer) {
  if (episodes < 1) throw ConfigError("evaluate_policy: expected episodes >= 1, found " + std::to_string(episodes));
  if (!act_fn) throw ConfigError("evaluate_actions: no action function");
  const int N = env.num_envs();
  Eigen::MatrixXd obs(env.obs_dim(), N), act(env.action_dim(), N);
  VecStep step;
  PolicyEvaluation out;
  for (int round = 0; static_cast<int>(out.returns.size()) < episodes; ++round) {
    env.reset(eval_reset_seed(seed, round), obs);
    const int first = round * N;
    std::vector<char> active(static_cast<std::size_t>(N), 1);
    std::vector<double> ret(static_cast<std::size_t>(N), NAN);
    std::vector<int> len(static_cast<std::size_t>(N), 0);
    int remaining = N;
    if (observer)
      for (int i = 0; i < N; ++i) observer(i, first + i, 0);
    for (int t = 1; remaining > 0; ++t) {
      act_fn(obs, act);
      act = act.cwiseMax(-1.0).cwiseMin(1.0);
      env.step(act, step);
      obs = step.obs;
      for (int i = 0; i < N; ++i) {
        if (!active[i]) continue;
        if (step.done(i)) {
          active[i] = 0;
          --remaining;
          ret[i] = step.episode_return[i];
          len[i] = step.episode_length[i];
        } else if (observer) {
          observer(i, first + i, t);
        }
      }
    }
    for (int i = 0; i < N && static_cast<int>(out.returns.size()) < episodes; ++i) {
      out.returns.push_back(ret[i]);
      out.lengths.push_back(len[i]);
    }
  }
  out.ci = t_confidence_interval(out.returns, 0.95);
  return out;
}

}  // namespace selfmodel
