#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/rl/ppo_threads.hpp"
#include "rl/ppo_internal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <optional>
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

namespace {

// The policy train_ppo starts from: a copy of `initial` (dims checked) or a fresh one drawn
// from `init_rng`. Without normalize_obs its normaliser stays at mean 0, var 1 (≈ identity, no
// clip), frozen.
GaussianPolicy initial_policy(const PpoOptions& options, int obs_dim, int act_dim, const GaussianPolicy* initial,
                              Rng& init_rng) {
  if (initial) {
    if (initial->obs_dim() != obs_dim || initial->action_dim() != act_dim)
      throw ConfigError("train_ppo: the initial policy has obs/action dims " +
                        std::to_string(initial->obs_dim()) + "/" + std::to_string(initial->action_dim()) +
                        ", the env " + std::to_string(obs_dim) + "/" + std::to_string(act_dim));
    GaussianPolicy policy = *initial;
    policy.normalizer().set_frozen(!options.normalize_obs);
    return policy;
  }
  PolicyNetOptions net = options.policy;
  if (!options.normalize_obs) net.obs_clip = 0.0;
  GaussianPolicy policy(obs_dim, act_dim, net, init_rng);
  policy.normalizer().set_frozen(!options.normalize_obs);
  return policy;
}

// One train_ppo run's state shared by its steps (CleanRL's ppo_continuous_action.py, in order):
// rollout → advantages → ppo_update → the update's statistics. Timings accumulate in env_s
// (env.step and reset), inference_s (sampling, values, normalisers) and update_s.
class PpoRun {
 public:
  PpoRun(VecEnv& env, const PpoOptions& options, GaussianPolicy& policy, std::int64_t steps_per_env)
      : env_(env),
        options_(options),
        policy_(policy),
        obs_rms_(policy.normalizer()),
        n_(env.num_envs()),
        ret_rms_(1, options.reward_eps, 0.0),
        disc_return_(Eigen::MatrixXd::Zero(1, n_)),
        buf_(env.obs_dim(), env.action_dim(), n_,
             static_cast<int>(std::min<std::int64_t>(options.num_steps, steps_per_env))),
        raw_obs_(env.obs_dim(), n_),
        obs_norm_(env.obs_dim(), n_),
        clipped_(env.action_dim(), n_),
        vals_(n_),
        trunc_obs_(env.obs_dim(), n_),
        trunc_vals_(n_) {
    trunc_idx_.reserve(static_cast<std::size_t>(n_));
  }

  // Resets the env with `seed` and normalises the first observations.
  void reset(std::uint64_t seed) {
    const auto t0 = Clock::now();
    env_.reset(seed, raw_obs_);
    env_s += seconds_since(t0);
    obs_rms_.update(raw_obs_);
    obs_rms_.normalize(raw_obs_, obs_norm_);
  }

  // T steps of every env into the rollout buffer; episodes that end are counted in `st`
  // (episodes, and their return and length sums in ret_sum / len_sum).
  void rollout(int T, Rng& act_rng, PpoUpdateStats& st, PpoSummary& sum) {
    ret_sum = len_sum = 0.0;
    for (int t = 0; t < T; ++t) {
      auto t0 = Clock::now();
      const Eigen::Index c0 = static_cast<Eigen::Index>(t) * n_;
      buf_.obs.middleCols(c0, n_) = obs_norm_;
      policy_.sample_normalized(obs_norm_, act_rng, buf_.actions.middleCols(c0, n_), buf_.log_probs.segment(c0, n_));
      policy_.value_normalized(obs_norm_, vals_);
      buf_.values.row(t) = vals_.transpose();
      clipped_ = buf_.actions.middleCols(c0, n_).cwiseMax(-1.0).cwiseMin(1.0);
      inference_s += seconds_since(t0);

      t0 = Clock::now();
      env_.step(clipped_, step_);
      env_s += seconds_since(t0);

      t0 = Clock::now();
      record_step(t, st, sum);
      if (options_.normalize_reward) normalize_rewards(t);
      obs_rms_.update(step_.obs);
      obs_rms_.normalize(step_.obs, obs_norm_);
      bootstrap_truncated(t);
      inference_s += seconds_since(t0);
    }
  }

  // GAE over the T collected steps (bootstrapping from the state after the rollout) and the
  // explained variance of the old values; returns the update's start time for update_s.
  Clock::time_point advantages(int T, PpoUpdateStats& st) {
    const auto t0 = Clock::now();
    policy_.value_normalized(obs_norm_, vals_);
    for (int t = 0; t < T; ++t)
      for (int i = 0; i < n_; ++i)
        if (buf_.done(t, i) == 0.0) buf_.next_values(t, i) = t + 1 < T ? buf_.values(t + 1, i) : vals_[i];
    buf_.steps = T;
    buf_.finish(options_.gamma, options_.gae_lambda);
    const Eigen::MatrixXd v_old = buf_.values.topRows(T);
    const Eigen::Map<const Eigen::ArrayXd> y(buf_.returns.data(), buf_.returns.size());
    const Eigen::ArrayXd res = y - Eigen::Map<const Eigen::ArrayXd>(v_old.data(), v_old.size());
    const double vy = variance(y);
    st.explained_variance = vy == 0.0 ? NAN : 1.0 - variance(res) / vy;
    return t0;
  }

  RolloutBuffer& buffer() { return buf_; }
  // Mean return of the last (up to 20) episodes; nullopt if none ended.
  std::optional<double> recent_return() const {
    if (recent_returns_.empty()) return std::nullopt;
    return std::accumulate(recent_returns_.begin(), recent_returns_.end(), 0.0) /
           static_cast<double>(recent_returns_.size());
  }

  double env_s = 0.0, inference_s = 0.0, update_s = 0.0;
  double ret_sum = 0.0, len_sum = 0.0;  ///< over the episodes that ended in this rollout

 private:
  // Step t's rewards, terminations and dones into the buffer; ended episodes into `st`.
  void record_step(int t, PpoUpdateStats& st, PpoSummary& sum) {
    trunc_idx_.clear();
    for (int i = 0; i < n_; ++i) {
      const double r = step_.reward[i];
      if (step_.numerical_failure[i]) ++sum.numerical_failures;
      if (options_.normalize_reward) disc_return_(0, i) = disc_return_(0, i) * options_.gamma + r;
      buf_.terminated(t, i) = step_.terminated[i] ? 1.0 : 0.0;
      buf_.done(t, i) = step_.done(i) ? 1.0 : 0.0;
      buf_.rewards(t, i) = r;
      if (step_.done(i)) {
        ++st.episodes;
        ret_sum += step_.episode_return[i];
        len_sum += step_.episode_length[i];
        recent_returns_.push_back(step_.episode_return[i]);
        if (recent_returns_.size() > 20) recent_returns_.pop_front();
        if (!step_.terminated[i]) trunc_idx_.push_back(i);
      }
    }
  }

  // gym's NormalizeReward: update with the discounted returns, scale by their std, then
  // forget the return of episodes that ended.
  void normalize_rewards(int t) {
    ret_rms_.update(disc_return_);
    const double inv = 1.0 / std::sqrt(ret_rms_.var()[0] + options_.reward_eps);
    for (int i = 0; i < n_; ++i) {
      double r = buf_.rewards(t, i) * inv;
      if (options_.reward_clip > 0) r = std::clamp(r, -options_.reward_clip, options_.reward_clip);
      buf_.rewards(t, i) = r;
      if (step_.done(i)) disc_return_(0, i) = 0.0;
    }
  }

  // Truncated episodes bootstrap from the value of their last observation.
  void bootstrap_truncated(int t) {
    if (trunc_idx_.empty()) return;
    const Eigen::Index m = static_cast<Eigen::Index>(trunc_idx_.size());
    for (Eigen::Index q = 0; q < m; ++q) trunc_obs_.col(q) = step_.final_obs.col(trunc_idx_[q]);
    obs_rms_.normalize(trunc_obs_.leftCols(m), trunc_obs_.leftCols(m));
    policy_.value_normalized(trunc_obs_.leftCols(m), trunc_vals_.head(m));
    for (Eigen::Index q = 0; q < m; ++q) buf_.next_values(t, trunc_idx_[q]) = trunc_vals_[q];
  }

  VecEnv& env_;
  const PpoOptions& options_;
  GaussianPolicy& policy_;
  RunningMeanStd& obs_rms_;
  const int n_;
  RunningMeanStd ret_rms_;
  Eigen::MatrixXd disc_return_;  // per-env discounted return (1 × N)
  RolloutBuffer buf_;
  Eigen::MatrixXd raw_obs_, obs_norm_, clipped_;
  Eigen::VectorXd vals_;
  Eigen::MatrixXd trunc_obs_;
  Eigen::VectorXd trunc_vals_;
  std::vector<int> trunc_idx_;
  VecStep step_;
  std::deque<double> recent_returns_;
};

// The update's figures from ppo_update's result and the policy after it.
void fill_update_stats(PpoUpdateStats& st, const PpoUpdateResult& ur, const GaussianPolicy& policy, double ret_sum,
                       double len_sum) {
  st.policy_loss = ur.last.policy_loss;
  st.value_loss = ur.last.value_loss;
  st.entropy = ur.last.entropy;
  st.epochs_run = ur.epochs_run;
  if (st.episodes > 0) {
    st.episode_return = ret_sum / st.episodes;
    st.episode_length = len_sum / st.episodes;
  }
  st.approx_kl = ur.approx_kl;
  st.old_approx_kl = ur.old_approx_kl;
  st.clip_fraction = ur.clip_fraction;
  st.grad_norm = ur.grad_norm;
  st.std_mean = 0.0;
  for (int k = 0; k < policy.action_dim(); ++k) st.std_mean += std::exp(policy.log_std()[k]) / policy.action_dim();
}

void report_update(const PpoCallbacks& callbacks, const PpoUpdateStats& st, std::int64_t total_steps) {
  ProgressEvent ev;
  ev.stage = "ppo";
  ev.done = st.env_steps;
  ev.total = total_steps;
  ev.unit = "steps";
  ev.metrics = {{"return", st.episode_return}, {"kl", st.approx_kl}, {"clip", st.clip_fraction},
                {"ev", st.explained_variance}, {"std", st.std_mean}};
  report_progress(callbacks.progress, ev);
}

}  // namespace

PpoResult train_ppo(VecEnv& env, const PpoOptions& options, std::uint64_t seed,
                    const PpoCallbacks& callbacks, const GaussianPolicy* initial) {
  options.validate();
  const auto t_start = Clock::now();
  const int N = env.num_envs();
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
  policy = initial_policy(options, env.obs_dim(), env.action_dim(), initial, init_rng);
  PpoOptimizer opt(policy, options);
  PpoRun run(env, options, policy, steps_per_env);
  run.reset(seed);

  PpoUpdateScratch scratch;
  PpoSummary& sum = result.summary;
  std::int64_t collected = 0;
  bool stop = false;
  for (int u = 1; u <= num_updates && !stop; ++u) {
    const auto t_update = Clock::now();
    const double env_s0 = run.env_s, inf_s0 = run.inference_s, upd_s0 = run.update_s;
    const int T = static_cast<int>(std::min<std::int64_t>(options.num_steps, steps_per_env - collected / N));
    const double frac = 1.0 - static_cast<double>(u - 1) / num_updates;
    const double lr_now = options.anneal_lr ? frac * options.lr : options.lr;
    opt.set_lr(lr_now);
    PpoUpdateStats st;
    st.update = u;
    st.lr = lr_now;

    run.rollout(T, act_rng, st, sum);
    collected += static_cast<std::int64_t>(T) * N;
    const auto t0 = run.advantages(T, st);
    const PpoUpdateResult ur = ppo_update(policy, run.buffer(), options, opt, mb_rng, scratch, ppo_update_threads());
    if (ur.non_finite) {
      sum.stop_reason = PpoStopReason::kNonFiniteLoss;
      sum.message = "non-finite loss or gradient at update " + std::to_string(u) +
                    "; kept the policy before that minibatch";
      stop = true;
    }
    run.update_s += seconds_since(t0);

    fill_update_stats(st, ur, policy, run.ret_sum, run.len_sum);
    st.env_steps = collected;
    st.batch_size = static_cast<int>(run.buffer().size());
    const double dt = seconds_since(t_update);
    st.steps_per_s = dt > 0 ? static_cast<double>(T) * N / dt : 0.0;
    st.env_s = run.env_s - env_s0;
    st.learner_s = (run.inference_s - inf_s0) + (run.update_s - upd_s0);
    sum.updates = u;
    sum.episodes += st.episodes;
    result.history.push_back(st);

    report_update(callbacks, st, options.total_steps);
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
  if (const std::optional<double> r = run.recent_return()) sum.final_return = *r;
  sum.env_s = run.env_s;
  sum.inference_s = run.inference_s;
  sum.update_s = run.update_s;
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
