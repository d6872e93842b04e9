#pragma once
/// @file
/// The self-model as a VecEnv (docs/dyna.md; DESIGN.md "the self-model is just another
/// environment"): imagined episodes start from real start states, every step predicts the next
/// state of the whole batch with the ensemble and scores it with the same Task object as the real
/// env, from the predicted states (RealInfo is absent: TaskInput::real == nullptr).
///
/// Guards against model exploitation: predicted states are clipped to the training data's range
/// plus a margin, a non-finite prediction ends the episode (numerical failure, never propagated),
/// each environment uses a random ensemble member per step by default, and an optional penalty
/// on ensemble disagreement lowers the reward where the members disagree.
///
/// Channels the state does not hold are the task's business: JumpTask integrates the height
/// from the predicted v_z (h += v_z · dt) when the layout has no "z" channel.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/env/vec_env.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"

namespace selfmodel {

/// Which ensemble member predicts an imagined step.
enum class MemberMode {
  kRandom,  ///< a member drawn uniformly per environment per step (TS1 sampling; default)
  kMean,    ///< the ensemble mean
  kFixed,   ///< always member ModelEnvOptions::member
};

/// YAML names of MemberMode values ("random", "mean", "fixed").
inline const EnumNames<MemberMode>& enum_names(MemberMode) {
  static const EnumNames<MemberMode> names{
      {MemberMode::kRandom, "random"}, {MemberMode::kMean, "mean"}, {MemberMode::kFixed, "fixed"}};
  return names;
}

/// Where imagined episodes start.
enum class StartMode {
  kEpisodeStarts,  ///< a dataset episode's first state (full task episodes; default)
  kDatasetStates,  ///< any state of the dataset (MBPO-style branched rollouts)
};

/// YAML names of StartMode values ("episode_starts", "dataset_states").
inline const EnumNames<StartMode>& enum_names(StartMode) {
  static const EnumNames<StartMode> names{{StartMode::kEpisodeStarts, "episode_starts"},
                                          {StartMode::kDatasetStates, "dataset_states"}};
  return names;
}

/// The uncertainty u(s, a) of an imagined step that the reward penalty uses, in normalised Δs
/// units (each state value's change divided by its training-set standard deviation).
enum class Uncertainty {
  kMaxPairwise,  ///< max over member pairs of ‖μ_i − μ_j‖₂ (MOReL's disagreement; default)
  kMeanSpread,   ///< ‖std over members of μ_k‖₂ (the spread of the member means)
  kMaxSigma,     ///< max over members of ‖σ_k‖₂ (MOPO; needs probabilistic members)
};

/// YAML names of Uncertainty values ("max_pairwise", "mean_spread", "max_sigma").
inline const EnumNames<Uncertainty>& enum_names(Uncertainty) {
  static const EnumNames<Uncertainty> names{{Uncertainty::kMaxPairwise, "max_pairwise"},
                                            {Uncertainty::kMeanSpread, "mean_spread"},
                                            {Uncertainty::kMaxSigma, "max_sigma"}};
  return names;
}

/// Options of ModelVecEnv (config section `model_env`).
struct ModelEnvOptions {
  int num_envs = 1;                             ///< imagined environments stepped together
  MemberMode member_mode = MemberMode::kRandom;  ///< how the ensemble predicts a step
  int member = 0;                               ///< the member used by MemberMode::kFixed
  bool clip_states = true;  ///< clip predicted states to the data range ± clip_margin · range
  /// Margin of the clip box, as a fraction of each value's data range (max − min).
  double clip_margin = 0.1;
  /// reward −= disagreement_penalty · mean over state values of the ensemble standard deviation
  /// of the predicted next state (physical units, as SelfModel::predict_with_spread). 0 = off.
  double disagreement_penalty = 0.0;
  /// Start states: the dataset's episode starts, or every state of the dataset (branching).
  StartMode start = StartMode::kEpisodeStarts;
  /// k > 0: every imagined episode is truncated after min(k, task.max_episode_steps()) steps
  /// (MBPO's branch length; PPO bootstraps the value at the cut). 0 = the task's length.
  int rollout_length = 0;
  /// MOReL-style HALT: a step whose disagreement d (largest pairwise distance between member
  /// means, normalised Δs) exceeds halt_threshold × ModelEnvData::disagreement_max (the largest
  /// d over the model's own data) ends the episode as a termination (absorbing HALT, no value
  /// bootstrap) with reward halt_reward instead of the task's. 0 = off.
  double halt_threshold = 0.0;
  double halt_reward = 0.0;  ///< reward of the HALT step (MOReL's κ; ≤ 0 in practice)
  /// MOPO-style penalty: reward −= uncertainty_penalty · u(s, a) (u: `uncertainty`). 0 = off.
  double uncertainty_penalty = 0.0;
  Uncertainty uncertainty = Uncertainty::kMaxPairwise;  ///< u of the penalty
  /// True if a guard needs every member's prediction (HALT or the uncertainty penalty).
  bool needs_members() const { return halt_threshold > 0.0 || uncertainty_penalty > 0.0; }
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("num_envs", num_envs, "imagined environments stepped together", Range::at_least(1));
    v("member_mode", member_mode,
      "random: a random ensemble member per env per step; mean: ensemble mean; fixed: `member`");
    v("member", member, "ensemble member used by member_mode fixed", Range::at_least(0));
    v("clip_states", clip_states, "clip predicted states to the data range plus a margin");
    v("clip_margin", clip_margin, "clip margin as a fraction of each value's data range",
      Range::non_negative());
    v("disagreement_penalty", disagreement_penalty,
      "reward -= coef * mean ensemble std of the prediction (0 = off)", Range::non_negative());
    v("start", start,
      "episode_starts: dataset episode starts; dataset_states: any dataset state (branched)");
    v("rollout_length", rollout_length,
      "truncate imagined episodes after k steps (0 = the task's episode length)",
      Range::non_negative());
    v("halt_threshold", halt_threshold,
      "MOReL HALT: end an episode where disagreement > this x the data's largest (0 = off)",
      Range::non_negative());
    v("halt_reward", halt_reward, "reward of the HALT step (MOReL's kappa)");
    v("uncertainty_penalty", uncertainty_penalty,
      "MOPO penalty: reward -= this x u(s, a), normalised units (0 = off)", Range::non_negative());
    v("uncertainty", uncertainty,
      "u of the penalty: max_pairwise (MOReL), mean_spread, max_sigma (MOPO, probabilistic)");
  }
};

/// Where imagined episodes start and the box predicted states are clipped to.
struct ModelEnvData {
  Eigen::MatrixXd start_states;  ///< (S × M) real episode start states, one drawn per episode
  /// (S × M') every state of the data (StartMode::kDatasetStates); may be empty otherwise.
  Eigen::MatrixXd dataset_states;
  Eigen::VectorXd state_min;     ///< (S) per-value minimum of the training data
  Eigen::VectorXd state_max;     ///< (S) per-value maximum of the training data
  /// The largest disagreement (MOReL's: max pairwise distance of member means, normalised Δs)
  /// of the model over its own data: the scale of ModelEnvOptions::halt_threshold. 0 = not
  /// calibrated (calibrate_halt fills it).
  double disagreement_max = 0.0;
  /// Throws ConfigError if the shapes disagree, M = 0, a value is non-finite or min > max.
  void validate(int state_dim) const;
};

/// Distribution of the model's disagreement over a set of transitions.
struct DisagreementStats {
  double max = 0.0, mean = 0.0, p50 = 0.0, p90 = 0.0, p99 = 0.0;
  std::int64_t count = 0;  ///< transitions measured
};

/// MOReL's disagreement of every column (states S × B, actions A × B): the largest pairwise
/// distance ‖μ_i − μ_j‖₂ between member means in normalised Δs units (0 for K = 1), into d (B).
void max_pairwise_disagreement(const MemberPredictions& members, Eigen::Ref<Eigen::VectorXd> d);

/// The model's disagreement over the first `transitions` transitions of `data` (0 = all): the
/// calibration of the HALT threshold. ConfigError on a layout mismatch or an empty dataset.
DisagreementStats measure_disagreement(const SelfModel& model, const Dataset& data,
                                       std::int64_t transitions = 0);

/// Cumulative counters of the imagined env's guards since construction.
struct GuardStats {
  std::int64_t steps = 0;            ///< imagined steps taken (all envs)
  std::int64_t halts = 0;            ///< steps that entered HALT
  double penalty_sum = 0.0;          ///< Σ of uncertainty_penalty · u over the steps
  double disagreement_sum = 0.0;     ///< Σ of the MOReL disagreement d (when measured)
  std::int64_t measured = 0;         ///< steps on which d was measured
  /// The difference of two snapshots (this − earlier): the counters of an interval.
  GuardStats since(const GuardStats& earlier) const;
  /// Fraction of steps that entered HALT (0 when no step was counted).
  double halt_rate() const { return steps > 0 ? static_cast<double>(halts) / steps : 0.0; }
  /// Mean uncertainty penalty per step (reward units).
  double mean_penalty() const { return steps > 0 ? penalty_sum / steps : 0.0; }
  /// Mean ensemble disagreement over the steps where it was measured (normalised Δs).
  double mean_disagreement() const { return measured > 0 ? disagreement_sum / measured : 0.0; }
};

/// The episode start states (states.col(episode_begin[e]) for every episode), every state
/// (the `states` matrix: the start of every transition, for branched rollouts) and the per-value
/// [min, max] over states and next_states of the first `transitions` transitions of `data`
/// (0 = all; pass the model's |D| so that no unseen real data enter). ConfigError if empty.
ModelEnvData model_env_data(const Dataset& data, std::int64_t transitions = 0);

/// As model_env_data(data, transitions), and calibrates the HALT threshold's scale:
/// disagreement_max = measure_disagreement(model, data, transitions).max.
ModelEnvData model_env_data(const Dataset& data, std::int64_t transitions, const SelfModel& model);

/// N imagined environments of one self-model and task.
class ModelVecEnv : public VecEnv {
 public:
  /// `task` must be built for the model's state layout (same signature) and must not need
  /// RealInfo; `data` gives the start states and clip box (see model_env_data).
  /// std::invalid_argument for a null model or task (a caller mistake); ConfigError on a layout
  /// or shape mismatch, a control_dt mismatch, a bad member or bad options.
  /// All buffers are allocated here: step() does not allocate.
  ModelVecEnv(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
              ModelEnvData data, const ModelEnvOptions& options);
  /// As above with model_env_data(data, transitions); ConfigError if the dataset's layout
  /// signature is not the model's.
  ModelVecEnv(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
              const Dataset& data, const ModelEnvOptions& options, std::int64_t transitions = 0);

  /// Number of imagined environments N.
  int num_envs() const override { return options_.num_envs; }
  /// Length of the state vector the self-model predicts.
  int obs_dim() const override { return model_->state_dim(); }
  /// Number of actions per environment, each in [-1, 1].
  int action_dim() const override { return model_->action_dim(); }
  /// The layout of the state vector (the task's).
  const StateLayout& layout() const override { return task_->layout(); }
  /// The model's control time step (s), equal to the task's.
  double control_dt() const override { return model_->control_dt(); }
  /// Resets every environment: environment i draws its start state uniformly from the start
  /// states (or, with StartMode::kDatasetStates, from data.dataset_states) with Rng(seed).derive("env").derive(i); the random member draws come from
  /// Rng(seed).derive("model_env").derive("member"). obs: (S × N).
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) override;
  /// Clips actions (A × N) to [−1, 1], predicts the next states of the batch in one predict call
  /// (a second, predict_with_spread, when the disagreement penalty is on), clips them to the box,
  /// ends episodes whose prediction is non-finite (numerical_failure; obs stays the last finite
  /// state), scores the rest with the task (real = nullptr), truncates at
  /// max_episode_steps() and resets ended environments (VecStep semantics). ConfigError on
  /// a shape mismatch or if reset() was never called.
  void step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) override;

  /// The lower and upper clip bounds (S); ±infinity when clip_states is off.
  const Eigen::VectorXd& clip_low() const { return lo_; }
  /// Upper bound per state value of the imagined states (see clip_low).
  const Eigen::VectorXd& clip_high() const { return hi_; }
  /// Steps after which an imagined episode is truncated: min(rollout_length,
  /// task.max_episode_steps()), or the task's length when rollout_length is 0.
  int max_episode_steps() const { return max_steps_; }
  /// Total imagined steps since construction (over all environments).
  std::int64_t total_steps() const { return total_steps_; }
  /// The guards' counters since construction (HALTs, penalty, disagreement).
  const GuardStats& guard_stats() const { return guard_; }
  /// The HALT threshold in disagreement units (halt_threshold × data.disagreement_max; +∞ off).
  double halt_limit() const { return halt_limit_; }

 private:
  void reset_one(int i, Eigen::Ref<Eigen::VectorXd> out);
  // Next states from every member's prediction (the guards' path), with d and u per env.
  void predict_guarded(Eigen::Ref<Eigen::MatrixXd> next);

  std::shared_ptr<const SelfModel> model_;
  std::shared_ptr<const Task> task_;
  ModelEnvData data_;
  ModelEnvOptions options_;
  Eigen::VectorXd lo_, hi_;
  PredictWorkspace ws_;
  Eigen::MatrixXd obs_;     // current state of every env (S × N)
  Eigen::MatrixXd act_;     // clipped actions (A × N)
  Eigen::MatrixXd mean_;    // ensemble mean (S × N), penalty only
  Eigen::MatrixXd spread_;  // ensemble std (S × N), penalty only
  MemberPredictions members_;  // every member's prediction (guards only)
  Eigen::MatrixXf composed_;   // normalised Δs of the member each env uses (guards only)
  Eigen::VectorXd disagreement_, uncertainty_;  // per env (guards only)
  GuardStats guard_;
  double halt_limit_ = 0.0;
  std::vector<TaskMemory> memory_;
  std::vector<Rng> rngs_;
  Rng member_rng_{0};
  std::vector<double> returns_;
  std::vector<int> lengths_;
  bool was_reset_ = false;
  int max_steps_ = 0;
  std::int64_t total_steps_ = 0;
};

}  // namespace selfmodel
