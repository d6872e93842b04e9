#include "selfmodel/experiment/dyna_iterative.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/model/model_metrics.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "experiment/transition_recorder.hpp"

namespace selfmodel {

void IterativeOptions::validate() const {
  if (rounds < 0)
    throw ConfigError("dyna.iterative.rounds: expected an integer >= 0 (0 = plain Dyna), found " +
                      std::to_string(rounds));
  if (!(random_fraction > 0.0 && random_fraction < 1.0))
    throw ConfigError("dyna.iterative.random_fraction: expected a number in (0, 1), found " +
                      std::to_string(random_fraction));
  if (ppo_on_real && rounds < 1)
    throw ConfigError("dyna.iterative.ppo_on_real: expected rounds >= 1 (the real episodes PPO trains on are the "
                      "rounds'), found rounds = " + std::to_string(rounds));
}

std::int64_t RealBudget::total() const {
  std::int64_t t = random;
  for (std::int64_t r : rounds) t += r;
  return t;
}

RealBudget split_real_budget(std::int64_t budget, const IterativeOptions& options) {
  options.validate();
  const std::int64_t r = options.rounds;
  if (budget < r + 1)
    throw ConfigError("dyna.iterative: a real budget of " + std::to_string(budget) +
                      " transitions cannot be split into random motion and " + std::to_string(r) +
                      " rounds (needs at least " + std::to_string(r + 1) + ")");
  RealBudget b;
  b.random = std::llround(options.random_fraction * static_cast<double>(budget));
  b.random = std::clamp<std::int64_t>(b.random, 1, budget - r);
  if (r == 0) {
    b.random = budget;
    return b;
  }
  const std::int64_t rest = budget - b.random;
  for (std::int64_t k = 0; k < r; ++k) b.rounds.push_back(rest / r + (k < rest % r ? 1 : 0));
  return b;
}

Dataset collect_policy_transitions(std::shared_ptr<const RobotModel> robot,
                                   const BulletEnvOptions& env, std::shared_ptr<const Task> task,
                                   const GaussianPolicy& policy, std::int64_t steps,
                                   bool sample_actions, std::uint64_t seed,
                                   std::vector<double>* episode_returns) {
  if (steps < 1)
    throw ConfigError("collect_policy_transitions: expected steps >= 1, found " + std::to_string(steps));
  BulletEnvOptions one = env;
  one.num_envs = 1;
  BulletVecEnv real(robot, one, std::move(task));
  GaussianPolicy p = policy;
  p.normalizer().set_frozen(true);
  iterative_detail::TransitionRecorder rec(real, robot->name(), robot->motor_names(), steps, seed);
  Rng noise = Rng(seed).derive("policy_data");
  Eigen::MatrixXd obs(real.obs_dim(), 1), act(real.action_dim(), 1);
  VecStep out;
  real.reset(seed, obs);
  for (std::int64_t t = 0; t < steps; ++t) {
    p.act(obs, !sample_actions, noise, act);
    act = act.cwiseMax(-1.0).cwiseMin(1.0);
    real.step(act, out);
    rec.add(obs.col(0), act.col(0), out);
    obs = out.obs;
  }
  if (episode_returns)
    episode_returns->insert(episode_returns->end(), rec.episode_returns().begin(), rec.episode_returns().end());
  return rec.finish();
}

namespace {

// The hybrid's real phase: PPO on the real robot (one world) for exactly `steps` steps from a
// copy of `current`, with the imagined phases' PPO settings but rollouts of up to 256 steps in
// 4 minibatches (the model-free arm's, ppo_options_for_budget); its transitions are the round's
// data.
struct RealPpoPhase {
  Dataset data;                  ///< the phase's transitions, as recorded
  GaussianPolicy policy;         ///< the policy after the phase
  int updates = 0;               ///< PPO updates run
  std::vector<double> returns;   ///< returns of the episodes it finished
};

RealPpoPhase real_ppo_phase(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& env,
                            std::shared_ptr<const Task> task, const GaussianPolicy& current, std::int64_t steps,
                            const PpoOptions& imagined_ppo, std::uint64_t seed) {
  BulletEnvOptions one = env;
  one.num_envs = 1;
  BulletVecEnv real(robot, one, std::move(task));
  iterative_detail::TransitionRecorder rec(real, robot->name(), robot->motor_names(), steps, seed);
  iterative_detail::RecordingVecEnv recording(real, rec);
  const PpoOptions budget = ppo_options_for_budget(steps, 1);
  PpoOptions o = imagined_ppo;
  o.total_steps = budget.total_steps;
  o.num_steps = budget.num_steps;
  o.num_minibatches = budget.num_minibatches;
  PpoResult r = train_ppo(recording, o, seed, {}, &current);
  RealPpoPhase out{Dataset{}, std::move(r.policy), r.summary.updates, rec.episode_returns()};
  out.data = rec.finish();
  return out;
}

}  // namespace

IterativeResult train_dyna_iterative(std::shared_ptr<const RobotModel> robot,
                                     const BulletEnvOptions& real_env,
                                     std::shared_ptr<const Task> task, const Dataset& random_data,
                                     std::int64_t budget, const SelfModelOptions& model_options,
                                     const DynaOptions& options, std::uint64_t seed,
                                     const DynaCallbacks& callbacks) {
  options.validate();
  if (!robot || !task) throw std::invalid_argument("train_dyna_iterative: robot or task is null");
  const RealBudget split = split_real_budget(budget, options.iterative);
  if (random_data.num_transitions() < split.random)
    throw ConfigError("dyna.iterative: the random-motion data hold " +
                      std::to_string(random_data.num_transitions()) + " transitions, " +
                      std::to_string(split.random) + " are needed");
  const int phases = static_cast<int>(split.rounds.size()) + 1;
  const std::int64_t n_env = options.model_env.num_envs;
  const std::int64_t per_phase = (options.ppo.total_steps / phases / n_env) * n_env;
  if (per_phase < n_env)
    throw ConfigError("dyna.ppo.total_steps: " + std::to_string(options.ppo.total_steps) +
                      " imagined steps are too few for " + std::to_string(phases) +
                      " phases of at least one step per imagined env");
  SelfModelOptions fit_options = model_options;
  fit_options.transitions = 0;

  IterativeResult result;
  result.rounds.reserve(static_cast<std::size_t>(phases));  // `current` points into it
  result.real_data = random_data.first_transitions(split.random);
  const Rng root = Rng(seed).derive("iterative");
  const GaussianPolicy* current = nullptr;
  std::int64_t steps_done = 0;
  int updates_done = 0;
  for (int r = 0; r < phases; ++r) {
    const Rng rr = root.derive(static_cast<std::uint64_t>(r));
    IterativeRound round;
    round.round = r;
    // Each phase of each round is its own progress stage, so its rate is its own.
    const ProgressCallback progress =
        prefix_stage(callbacks.progress, "round " + std::to_string(r + 1) + "/" + std::to_string(phases) + ": ");
    std::optional<RealPpoPhase> real_phase;  // the hybrid's real PPO phase (its policy is `current` after it)
    if (r > 0) {
      const std::int64_t n = split.rounds[static_cast<std::size_t>(r - 1)];
      std::vector<double> returns;
      report_progress(progress, {"real episodes", 0, n, "steps", {}});
      Dataset fresh;
      if (options.iterative.ppo_on_real) {
        real_phase = real_ppo_phase(robot, real_env, task, *current, n, options.ppo, rr.derive("real_ppo").next_u64());
        fresh = std::move(real_phase->data);
        returns = real_phase->returns;
        round.real_ppo_updates = real_phase->updates;
        current = &real_phase->policy;
      } else {
        fresh = collect_policy_transitions(robot, real_env, task, *current, n, options.iterative.sample_actions,
                                           rr.derive("collect").next_u64(), &returns);
      }
      report_progress(progress, {"real episodes", fresh.num_transitions(), n, "steps",
                                 {{"episodes", static_cast<double>(returns.size())}}});
      round.added = fresh.num_transitions();
      round.episodes = static_cast<int>(returns.size());
      double sum = 0.0;
      for (double x : returns) sum += x;
      round.collected_return =
          returns.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / returns.size();
      result.real_data = concatenate_datasets(result.real_data, fresh);
    } else {
      round.added = split.random;
    }
    round.real_transitions = result.real_data.num_transitions();
    const std::uint64_t fit_seed = rr.derive("fit").next_u64();
    const DatasetSplit fit_split = split_for_fit(result.real_data, fit_options, fit_seed);
    SelfModel m = fit_self_model(fit_split, fit_options, fit_seed, progress, &round.fit);
    m.info()["fit"] = round.fit.to_json();
    if (options.rollout_length_auto) m.info()["trusted_horizon"] = measure_trusted_horizon(m, fit_split);
    m.info()["iterative_round"] = r;
    result.model = std::make_shared<const SelfModel>(std::move(m));
    const ModelEnvData data = options.model_env.halt_threshold > 0.0
                                  ? model_env_data(result.real_data, 0, *result.model)
                                  : model_env_data(result.real_data, 0);
    DynaOptions phase = options;
    phase.ppo.total_steps = r + 1 < phases ? per_phase : options.ppo.total_steps - per_phase * (phases - 1);
    DynaCallbacks cb = callbacks;
    cb.progress = progress;
    // Evaluation points and updates count on across phases.
    if (callbacks.on_eval)
      cb.on_eval = [&, steps_done, updates_done](const DynaEvalPoint& p) {
        DynaEvalPoint q = p;
        q.update += updates_done;
        q.imagined_steps += steps_done;
        callbacks.on_eval(q);
      };
    round.dyna = train_dyna(robot, real_env, task, result.model, data, phase,
                            rr.derive("ppo").next_u64(), cb, current);
    for (DynaEvalPoint& p : round.dyna.curve) {
      p.update += updates_done;
      p.imagined_steps += steps_done;
    }
    steps_done += round.dyna.ppo.summary.env_steps;
    updates_done += round.dyna.ppo.summary.updates;
    result.rounds.push_back(std::move(round));
    current = &result.rounds.back().dyna.ppo.policy;
    if (result.rounds.back().dyna.ppo.summary.stop_reason == PpoStopReason::kNonFiniteLoss) break;
  }
  result.final = result.rounds.back().dyna;
  if (result.real_transitions() != split.total() && result.rounds.size() == static_cast<std::size_t>(phases))
    throw Error("train_dyna_iterative: used " + std::to_string(result.real_transitions()) +
                " real transitions, the budget is " + std::to_string(split.total()));
  return result;
}

nlohmann::json iterative_rounds_json(const std::vector<IterativeRound>& rounds) {
  nlohmann::json out = nlohmann::json::array();
  for (const IterativeRound& r : rounds) {
    GuardStats g;
    for (const DynaEvalPoint& p : r.dyna.curve) {
      g.steps += p.guards.steps;
      g.halts += p.guards.halts;
    }
    out.push_back({{"round", r.round},
                   {"added", r.added},
                   {"real_transitions", r.real_transitions},
                   {"episodes", r.episodes},
                   {"collected_return", std::isfinite(r.collected_return) ? nlohmann::json(r.collected_return) : nlohmann::json()},
                   {"fit_holdout_loss", r.fit.ensemble_holdout_loss},
                   {"imagined_steps", r.dyna.ppo.summary.env_steps},
                   {"imagined_return", r.dyna.imagined_eval.ci.estimate},
                   {"real_return", r.dyna.real_eval.ci.estimate},
                   {"halt_rate", g.halt_rate()}});
    if (r.real_ppo_updates > 0) out.back()["real_ppo_updates"] = r.real_ppo_updates;
  }
  return out;
}

std::string iterative_rounds_csv(const std::vector<IterativeRound>& rounds) {
  std::ostringstream o;
  o.precision(9);
  o << "round,added,real_transitions,episodes,collected_return,fit_holdout_loss,imagined_steps,"
       "imagined_return,real_return,halt_rate\n";
  for (const nlohmann::json& r : iterative_rounds_json(rounds)) {
    o << r["round"].get<int>() << ',' << r["added"].get<std::int64_t>() << ','
      << r["real_transitions"].get<std::int64_t>() << ',' << r["episodes"].get<int>() << ',';
    if (r["collected_return"].is_null()) o << "nan"; else o << r["collected_return"].get<double>();
    o << ',' << r["fit_holdout_loss"].get<double>() << ',' << r["imagined_steps"].get<std::int64_t>()
      << ',' << r["imagined_return"].get<double>() << ',' << r["real_return"].get<double>() << ','
      << r["halt_rate"].get<double>() << '\n';
  }
  return o.str();
}

}  // namespace selfmodel
