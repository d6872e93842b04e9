#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/rl/ppo_threads.hpp"
#include "rl/ppo_internal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/vec_env.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"

namespace selfmodel {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Population variance (numpy's np.var), as CleanRL's explained variance uses.
double variance(const Eigen::Ref<const Eigen::ArrayXd>& x) {
  if (x.size() == 0) return NAN;
  return (x - x.mean()).square().mean();
}

}  // namespace

const EnumNames<PpoStopReason>& enum_names(PpoStopReason) {
  static const EnumNames<PpoStopReason> names{{PpoStopReason::kBudgetReached, "budget_reached"},
                                              {PpoStopReason::kNonFiniteLoss, "non_finite_loss"},
                                              {PpoStopReason::kCancelled, "cancelled"}};
  return names;
}

void PpoOptions::validate() const {
  selfmodel::validate(*this, "ppo");
  policy.validate();
}

PpoOptions ppo_options_for_budget(std::int64_t budget, int num_envs) {
  if (num_envs < 1) throw ConfigError("ppo_options_for_budget: expected num_envs >= 1");
  if (budget < 1 || budget % num_envs != 0)
    throw ConfigError("ppo_options_for_budget: expected a budget that is a positive multiple of "
                      "num_envs = " + std::to_string(num_envs) + ", found " + std::to_string(budget));
  PpoOptions o;
  o.total_steps = budget;
  o.num_steps = std::max(1, 256 / num_envs);
  o.num_minibatches = 4;
  return o;
}

nlohmann::json PpoSummary::to_json() const {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"stop_reason", enum_to_string(stop_reason)},
          {"message", message},
          {"env_steps", env_steps},
          {"updates", updates},
          {"episodes", episodes},
          {"numerical_failures", numerical_failures},
          {"final_return", num(final_return)},
          {"wall_s", wall_s},
          {"env_s", env_s},
          {"inference_s", inference_s},
          {"update_s", update_s},
          {"learner_share", wall_s > 0 ? (inference_s + update_s) / wall_s : 0.0}};
}

PpoResult train_ppo(VecEnv& env, const PpoOptions& options, std::uint64_t seed,
                    const PpoCallbacks& callbacks, const GaussianPolicy* initial) {
  options.validate();
  const auto t_start = Clock::now();
  const int N = env.num_envs();
  const int obs_dim = env.obs_dim();
  const int act_dim = env.action_dim();
  if (options.total_steps % N != 0)
    throw ConfigError("ppo.total_steps: expected a multiple of the env's num_envs = " +
                      std::to_string(N) + " (so that exactly total_steps steps are collected), found " +
                      std::to_string(options.total_steps));
  const std::int64_t steps_per_env = options.total_steps / N;
  const int num_updates =
      static_cast<int>((steps_per_env + options.num_steps - 1) / options.num_steps);

  const Rng root = Rng(seed).derive("ppo");
  Rng init_rng = root.derive("init");
  Rng act_rng = root.derive("act");
  Rng mb_rng = root.derive("minibatch");

  PpoResult result;
  GaussianPolicy& policy = result.policy;
  if (initial) {
    if (initial->obs_dim() != obs_dim || initial->action_dim() != act_dim)
      throw ConfigError("train_ppo: the initial policy has obs/action dims " +
                        std::to_string(initial->obs_dim()) + "/" + std::to_string(initial->action_dim()) +
                        ", the env " + std::to_string(obs_dim) + "/" + std::to_string(act_dim));
    policy = *initial;
    policy.normalizer().set_frozen(!options.normalize_obs);
  } else {
    PolicyNetOptions net = options.policy;
    if (!options.normalize_obs) net.obs_clip = 0.0;
    policy = GaussianPolicy(obs_dim, act_dim, net, init_rng);
    // Without normalisation the normaliser stays at mean 0, var 1 (≈ identity, no clip).
    policy.normalizer().set_frozen(!options.normalize_obs);
  }
  RunningMeanStd& obs_rms = policy.normalizer();
  RunningMeanStd ret_rms(1, options.reward_eps, 0.0);
  Eigen::MatrixXd disc_return = Eigen::MatrixXd::Zero(1, N);  // per-env discounted return

  PpoOptimizer opt(policy, options);

  RolloutBuffer buf(obs_dim, act_dim, N, static_cast<int>(std::min<std::int64_t>(options.num_steps, steps_per_env)));
  Eigen::MatrixXd raw_obs(obs_dim, N), obs_norm(obs_dim, N), clipped(act_dim, N);
  Eigen::VectorXd vals(N);
  Eigen::MatrixXd trunc_obs(obs_dim, N);
  Eigen::VectorXd trunc_vals(N);
  std::vector<int> trunc_idx;
  trunc_idx.reserve(static_cast<std::size_t>(N));
  VecStep step;

  const auto t_reset = Clock::now();
  env.reset(seed, raw_obs);
  double env_s = seconds_since(t_reset), inference_s = 0.0, update_s = 0.0;
  obs_rms.update(raw_obs);
  obs_rms.normalize(raw_obs, obs_norm);

  PpoUpdateScratch scratch;
  std::deque<double> recent_returns;
  PpoSummary& sum = result.summary;
  std::int64_t collected = 0;
  bool stop = false;

  for (int u = 1; u <= num_updates && !stop; ++u) {
    const auto t_update = Clock::now();
    const double env_s0 = env_s, inf_s0 = inference_s, upd_s0 = update_s;
    const int T = static_cast<int>(std::min<std::int64_t>(options.num_steps, steps_per_env - collected / N));
    const double frac = 1.0 - static_cast<double>(u - 1) / num_updates;
    const double lr_now = options.anneal_lr ? frac * options.lr : options.lr;
    opt.set_lr(lr_now);

    PpoUpdateStats st;
    st.update = u;
    st.lr = lr_now;
    double ret_sum = 0.0, len_sum = 0.0;

    // ---- rollout
    for (int t = 0; t < T; ++t) {
      auto t0 = Clock::now();
      const Eigen::Index c0 = static_cast<Eigen::Index>(t) * N;
      buf.obs.middleCols(c0, N) = obs_norm;
      policy.sample_normalized(obs_norm, act_rng, buf.actions.middleCols(c0, N),
                               buf.log_probs.segment(c0, N));
      policy.value_normalized(obs_norm, vals);
      buf.values.row(t) = vals.transpose();
      clipped = buf.actions.middleCols(c0, N).cwiseMax(-1.0).cwiseMin(1.0);
      inference_s += seconds_since(t0);

      t0 = Clock::now();
      env.step(clipped, step);
      env_s += seconds_since(t0);

      t0 = Clock::now();
      trunc_idx.clear();
      for (int i = 0; i < N; ++i) {
        double r = step.reward[i];
        if (step.numerical_failure[i]) ++sum.numerical_failures;
        if (options.normalize_reward) {
          disc_return(0, i) = disc_return(0, i) * options.gamma + r;
        }
        buf.terminated(t, i) = step.terminated[i] ? 1.0 : 0.0;
        buf.done(t, i) = step.done(i) ? 1.0 : 0.0;
        buf.rewards(t, i) = r;
        if (step.done(i)) {
          ++st.episodes;
          ret_sum += step.episode_return[i];
          len_sum += step.episode_length[i];
          recent_returns.push_back(step.episode_return[i]);
          if (recent_returns.size() > 20) recent_returns.pop_front();
          if (!step.terminated[i]) trunc_idx.push_back(i);
        }
      }
      if (options.normalize_reward) {
        // gym's NormalizeReward: update with the discounted returns, scale by their std,
        // then forget the return of episodes that ended.
        ret_rms.update(disc_return);
        const double inv = 1.0 / std::sqrt(ret_rms.var()[0] + options.reward_eps);
        for (int i = 0; i < N; ++i) {
          double r = buf.rewards(t, i) * inv;
          if (options.reward_clip > 0) r = std::clamp(r, -options.reward_clip, options.reward_clip);
          buf.rewards(t, i) = r;
          if (step.done(i)) disc_return(0, i) = 0.0;
        }
      }
      obs_rms.update(step.obs);
      obs_rms.normalize(step.obs, obs_norm);
      // Truncated episodes bootstrap from the value of their last observation.
      if (!trunc_idx.empty()) {
        const Eigen::Index m = static_cast<Eigen::Index>(trunc_idx.size());
        for (Eigen::Index q = 0; q < m; ++q) trunc_obs.col(q) = step.final_obs.col(trunc_idx[q]);
        obs_rms.normalize(trunc_obs.leftCols(m), trunc_obs.leftCols(m));
        policy.value_normalized(trunc_obs.leftCols(m), trunc_vals.head(m));
        for (Eigen::Index q = 0; q < m; ++q) buf.next_values(t, trunc_idx[q]) = trunc_vals[q];
      }
      inference_s += seconds_since(t0);
    }
    collected += static_cast<std::int64_t>(T) * N;

    // ---- advantages
    auto t0 = Clock::now();
    policy.value_normalized(obs_norm, vals);  // bootstrap from the state after the rollout
    for (int t = 0; t < T; ++t)
      for (int i = 0; i < N; ++i)
        if (buf.done(t, i) == 0.0) buf.next_values(t, i) = t + 1 < T ? buf.values(t + 1, i) : vals[i];
    buf.steps = T;
    buf.finish(options.gamma, options.gae_lambda);
    {
      const Eigen::MatrixXd v_old = buf.values.topRows(T);
      const Eigen::Map<const Eigen::ArrayXd> y(buf.returns.data(), buf.returns.size());
      const Eigen::ArrayXd res = y - Eigen::Map<const Eigen::ArrayXd>(v_old.data(), v_old.size());
      const double vy = variance(y);
      st.explained_variance = vy == 0.0 ? NAN : 1.0 - variance(res) / vy;
    }

    // ---- epochs of minibatch updates
    const Eigen::Index nb = buf.size();
    const PpoUpdateResult ur = ppo_update(policy, buf, options, opt, mb_rng, scratch, ppo_update_threads());
    if (ur.non_finite) {
      sum.stop_reason = PpoStopReason::kNonFiniteLoss;
      sum.message = "non-finite loss or gradient at update " + std::to_string(u) +
                    "; kept the policy before that minibatch";
      stop = true;
    }
    st.policy_loss = ur.last.policy_loss;
    st.value_loss = ur.last.value_loss;
    st.entropy = ur.last.entropy;
    st.epochs_run = ur.epochs_run;
    update_s += seconds_since(t0);

    st.env_steps = collected;
    st.batch_size = static_cast<int>(nb);
    if (st.episodes > 0) {
      st.episode_return = ret_sum / st.episodes;
      st.episode_length = len_sum / st.episodes;
    }
    st.approx_kl = ur.approx_kl;
    st.old_approx_kl = ur.old_approx_kl;
    st.clip_fraction = ur.clip_fraction;
    st.grad_norm = ur.grad_norm;
    st.std_mean = 0.0;
    for (int k = 0; k < act_dim; ++k) st.std_mean += std::exp(policy.log_std()[k]) / act_dim;
    const double dt = seconds_since(t_update);
    st.steps_per_s = dt > 0 ? static_cast<double>(T) * N / dt : 0.0;
    st.env_s = env_s - env_s0;
    st.learner_s = (inference_s - inf_s0) + (update_s - upd_s0);
    sum.updates = u;
    sum.episodes += st.episodes;
    result.history.push_back(st);

    ProgressEvent ev;
    ev.stage = "ppo";
    ev.done = collected;
    ev.total = options.total_steps;
    ev.unit = "steps";
    ev.metrics = {{"return", st.episode_return}, {"kl", st.approx_kl}, {"clip", st.clip_fraction},
                  {"ev", st.explained_variance}, {"std", st.std_mean}};
    report_progress(callbacks.progress, ev);
    if (callbacks.on_update && !callbacks.on_update(st) && !stop) {
      sum.stop_reason = PpoStopReason::kCancelled;
      sum.message = "cancelled by the on_update callback after update " + std::to_string(u);
      stop = true;
    }
    if (callbacks.on_policy) callbacks.on_policy(st, policy);
  }

  if (sum.message.empty())
    sum.message = "collected the budget of " + std::to_string(options.total_steps) + " env steps in " +
                  std::to_string(sum.updates) + " updates";
  sum.env_steps = collected;
  if (!recent_returns.empty())
    sum.final_return = std::accumulate(recent_returns.begin(), recent_returns.end(), 0.0) /
                       static_cast<double>(recent_returns.size());
  sum.env_s = env_s;
  sum.inference_s = inference_s;
  sum.update_s = update_s;
  sum.wall_s = seconds_since(t_start);
  policy.normalizer().set_frozen(true);
  return result;
}

std::string ppo_csv_header() {
  return "update,env_steps,batch_size,episodes,episode_return,episode_length,policy_loss,"
         "value_loss,entropy,approx_kl,old_approx_kl,clip_fraction,explained_variance,grad_norm,"
         "lr,std_mean,epochs_run,steps_per_s,env_s,learner_s\n";
}

std::string ppo_csv_row(const PpoUpdateStats& s) {
  std::ostringstream o;
  o.precision(9);
  auto num = [&](double x) -> std::ostringstream& {
    if (std::isfinite(x)) o << x; else o << "nan";
    return o;
  };
  o << s.update << ',' << s.env_steps << ',' << s.batch_size << ',' << s.episodes << ',';
  num(s.episode_return) << ',';
  num(s.episode_length) << ',';
  num(s.policy_loss) << ',';
  num(s.value_loss) << ',';
  num(s.entropy) << ',';
  num(s.approx_kl) << ',';
  num(s.old_approx_kl) << ',';
  num(s.clip_fraction) << ',';
  num(s.explained_variance) << ',';
  num(s.grad_norm) << ',';
  num(s.lr) << ',';
  num(s.std_mean) << ',' << s.epochs_run << ',';
  num(s.steps_per_s) << ',';
  num(s.env_s) << ',';
  num(s.learner_s) << '\n';
  return o.str();
}

}  // namespace selfmodel
