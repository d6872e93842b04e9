#pragma once
/// @file
/// How good a self-model is, measured on hold-out episodes: one-step error, open-loop error
/// over H steps, and the same for two baselines any model must beat ("nothing changes" and a
/// linear least-squares model), plus the ensemble disagreement, the calibration of the
/// predicted uncertainty and how well the disagreement detects the model's own errors
/// (docs/self-model.md).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"

namespace selfmodel {

/// Linear least-squares dynamics in the self-model's normalised units:
/// norm_dy(s' − s) ≈ W · [norm_in([s; a]); 1], fitted by ridge-regularised normal equations in
/// double precision. The "linear" baseline of the metrics.
class LinearDynamics {
 public:
  /// Fits W on `train` using `model`'s normalisers (so errors are comparable). `ridge` (≥ 0)
  /// is added to the diagonal of the normal matrix, scaled by the number of transitions.
  static LinearDynamics fit(const Dataset& train, const SelfModel& model, double ridge = 1e-6);
  /// Next states (S × B) for states (S × B) and actions (A × B).
  Eigen::MatrixXd predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
                          const Eigen::Ref<const Eigen::MatrixXd>& actions) const;
  /// The fitted matrix W (S × (S+A+1)), normalised units.
  const Eigen::MatrixXd& weights() const { return w_; }

 private:
  Eigen::MatrixXd w_;
  Eigen::VectorXd in_mean_, in_inv_std_, dy_mean_, dy_std_;
};

/// Options of evaluate_self_model (config section `metrics`).
struct MetricsOptions {
  std::vector<int> horizons = {1, 5, 10, 25, 100};  ///< open-loop horizons H (steps)
  int start_stride = 5;  ///< open-loop rollouts start every start_stride steps of an episode
  /// The trusted horizon h* is the largest H at which the open-loop error (σ_s² units: 1 = the
  /// state's variance) stays below this fraction and below the linear model's at every step
  /// 1..H. 0.5: the prediction still explains at least half of each value's variance.
  double trusted_fraction = 0.5;
  /// Also roll the model and the linear baseline out with every predicted state clipped to the
  /// training data's range (states and next states, model_env_data) ± clip_margin · range per
  /// value, as the imagined env does (ModelEnvOptions::clip_states): the error of the model as
  /// PPO meets it. Off by default.
  bool clipped_rollouts = false;
  double clip_margin = 0.1;  ///< fraction of each value's training range added on both sides
  /// Also measure the model with one member drawn at random per column and step, as the
  /// imagined env's member_mode: random predicts (the states PPO trains on), where the default
  /// figures follow the ensemble mean, which averages the members' drifts. The draws are fixed
  /// streams (Rng(0).derive("metrics.random_member")), so the metrics stay a function of the
  /// model and the data. With clipped_rollouts, also clipped (the same draws). Off by default.
  bool random_member_rollouts = false;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("horizons", horizons, "open-loop horizons in steps", Range::at_least(1));
    v("start_stride", start_stride, "steps between open-loop start points", Range::at_least(1));
    v("trusted_fraction", trusted_fraction,
      "h* = largest H with the open-loop error below this fraction of the state variance and below the linear "
      "model's at every step",
      Range::positive());
    v("clipped_rollouts", clipped_rollouts,
      "also report open-loop errors with predicted states clipped to the training range, as the imagined env "
      "clips them");
    v("clip_margin", clip_margin, "clipped_rollouts: margin as a fraction of each value's training range",
      Range::at_least(0.0));
    v("random_member_rollouts", random_member_rollouts,
      "also report the errors of one member drawn at random per step, as the imagined env's member_mode: random "
      "predicts");
  }
};

/// Errors of one predictor on the evaluation episodes.
struct PredictorErrors {
  /// One-step MSE of s' − s in the model's normalised Δs units (1 = the variance of the state
  /// change), mean over values and transitions.
  double one_step_mse = 0.0;
  std::vector<double> one_step_mse_per_channel;  ///< (S) the same per state value
  /// Per horizon H: MSE of the open-loop predicted state after H steps against the real one,
  /// in units of the state's standard deviation ((ŝ−s)/σ_s)², mean over values and starts.
  std::vector<double> open_loop_mse;
  /// Per horizon, the same per state value (horizons × S).
  std::vector<std::vector<double>> open_loop_mse_per_channel;
};

/// How well the ensemble knows its own uncertainty, on the one-step predictions of every
/// evaluation transition, in normalised Δs units (each value's change divided by its training
/// standard deviation). NaN (null in JSON) where undefined.
struct UncertaintyMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool probabilistic = false;  ///< the members are gaussian (the NLLs are defined)
  /// Per member: mean Gaussian NLL per value (nats, including ½ log 2π) of the truth under the
  /// member's N(μ_k, σ_k²). Empty for deterministic members.
  std::vector<double> member_nll;
  /// Mean NLL per value under the equal-weight mixture of the members' Gaussians (per value:
  /// −log (1/K Σ_k N(y; μ_k, σ_k²))). Gaussian members only.
  double nll_mixture = kNaN;
  /// Mean NLL per value under the moment-matched Gaussian N(μ̄, σ²), σ² = mean_k σ_k² +
  /// var_k μ_k (the σ the coverage uses). Gaussian members only.
  double nll_moment_matched = kNaN;
  /// Fraction of evaluation values y with |y − μ̄| ≤ σ (resp. 2σ), σ the ensemble's total
  /// standard deviation (sqrt(mean member variance + variance of the member means); for
  /// deterministic members only the spread of the member means). Calibrated: 0.683 / 0.954.
  double coverage_1sigma = kNaN;
  double coverage_2sigma = kNaN;
  /// Spearman rank correlation between the disagreement of a transition (MOReL's largest
  /// pairwise distance ‖μ_i − μ_j‖₂ of member means) and the true one-step error
  /// ‖μ̄ − y‖₂ (over the S values). NaN if either is constant (e.g. K = 1).
  double disagreement_error_spearman = kNaN;
  /// ROC AUC of the disagreement as a detector of large errors (positive: error above its
  /// median). 0.5 = no better than chance.
  double disagreement_error_auc = kNaN;
  double mean_disagreement = kNaN;  ///< mean over transitions of the disagreement
  double mean_error = kNaN;         ///< mean over transitions of ‖μ̄ − y‖₂
  /// Everything as JSON.
  nlohmann::json to_json() const;
};

/// Midranks of x (1-based; tied values share the mean of their ranks), e.g. {3, 1, 3} →
/// {2.5, 1, 2.5}.
std::vector<double> midranks(const std::vector<double>& x);

/// Spearman's rank correlation: the Pearson correlation of the midranks of x and y (ties
/// handled). NaN if n < 2 or either has no spread. ConfigError if the sizes differ.
double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y);

/// Area under the ROC curve of `score` for the labels `positive` (nonzero = positive): the
/// probability that a random positive scores above a random negative, ties counting ½ (the
/// Mann–Whitney U / (n₊ n₋), from midranks). NaN if either class is empty. ConfigError if the
/// sizes differ.
double roc_auc(const std::vector<double>& score, const std::vector<std::uint8_t>& positive);

/// The trusted horizon: the largest H such that model_curve[h−1] < fraction and
/// model_curve[h−1] < linear_curve[h−1] for every h ≤ H (0 if step 1 fails; a NaN entry ends it).
/// Curves are per step, in σ_s² units. ConfigError if their lengths differ.
int trusted_horizon(const std::vector<double>& model_curve, const std::vector<double>& linear_curve,
                    double fraction);

/// Metrics of a self-model on evaluation episodes (see evaluate_self_model).
struct ModelMetrics {
  std::vector<int> horizons;                  ///< H values of the open-loop errors
  std::vector<std::int64_t> open_loop_starts;  ///< rollouts that reached each H
  std::vector<std::string> state_names;
  std::int64_t transitions = 0;  ///< evaluation transitions
  int episodes = 0;              ///< evaluation episodes
  PredictorErrors model;         ///< the self-model (ensemble mean)
  PredictorErrors no_change;     ///< baseline s' = s
  PredictorErrors linear;        ///< baseline LinearDynamics fitted on the training data
  /// With MetricsOptions::clipped_rollouts: the model's and the linear baseline's open-loop
  /// errors with every predicted state clipped to the training range (one-step errors unclipped).
  std::optional<PredictorErrors> model_clipped, linear_clipped;
  /// With MetricsOptions::random_member_rollouts: the model's one-step and open-loop errors with
  /// one member drawn per column and step (the imagined env's member_mode: random), and with
  /// clipped_rollouts also its open-loop errors clipped like model_clipped.
  std::optional<PredictorErrors> model_random_member, model_random_member_clipped;
  /// Per horizon: mean over values and starts of the across-member variance of the predicted
  /// state along the model's open-loop rollouts, in (σ_s)² units like open_loop_mse (0 if K = 1).
  std::vector<double> disagreement;
  /// Calibration of the predicted uncertainty and error detection by disagreement (one step).
  UncertaintyMetrics uncertainty;
  /// Open-loop error (σ_s² units, mean over values and starts) at every step 1..max(horizons)
  /// of the model and of the linear baseline (NaN where no start reaches the step).
  std::vector<double> model_curve, linear_curve;
  double trusted_fraction = 0.5;  ///< MetricsOptions::trusted_fraction used for h*
  /// h*: the largest H at which model_curve stays below trusted_fraction and below
  /// linear_curve at every step 1..H (0: not even one step); see trusted_horizon().
  int trusted_horizon = 0;
  /// Everything as JSON (per-channel errors keyed by state value name).
  nlohmann::json to_json() const;
};

/// Evaluates `model` on the episodes of `eval` (e.g. the hold-out split, or another
/// collection): one-step errors on every transition, open-loop rollouts (ensemble mean, real
/// actions) from every start_stride-th step of each episode up to the largest H that fits in
/// the episode, the two baselines (the linear one fitted on `train`), and the uncertainty
/// metrics (UncertaintyMetrics). ConfigError if the datasets' layout differs from the model's.
ModelMetrics evaluate_self_model(const SelfModel& model, const Dataset& train, const Dataset& eval,
                                 const MetricsOptions& options = {});

/// h* of `model` on the hold-out episodes of its own fit (evaluate_self_model(model,
/// split.train, split.holdout, options).trusted_horizon): the branch length
/// dyna.rollout_length_auto uses.
int measure_trusted_horizon(const SelfModel& model, const DatasetSplit& split, const MetricsOptions& options = {});

}  // namespace selfmodel
