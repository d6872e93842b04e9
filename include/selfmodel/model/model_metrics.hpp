#pragma once
/// @file
/// How good a self-model is, measured on hold-out episodes: one-step error, open-loop error
/// over H steps, and the same for two baselines any model must beat ("nothing changes" and a
/// linear least-squares model), plus the ensemble disagreement (docs/self-model.md).
#include <Eigen/Core>
#include <cstdint>
#include <string>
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
  template <class V>
  void visit(V& v) {
    v("horizons", horizons, "open-loop horizons in steps", Range::at_least(1));
    v("start_stride", start_stride, "steps between open-loop start points", Range::at_least(1));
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
  /// Per horizon: mean over values and starts of the across-member variance of the predicted
  /// state along the model's open-loop rollouts, in (σ_s)² units like open_loop_mse (0 if K = 1).
  std::vector<double> disagreement;
  /// Everything as JSON (per-channel errors keyed by state value name).
  nlohmann::json to_json() const;
};

/// Evaluates `model` on the episodes of `eval` (e.g. the hold-out split, or another
/// collection): one-step errors on every transition, open-loop rollouts (ensemble mean, real
/// actions) from every start_stride-th step of each episode up to the largest H that fits in
/// the episode, and the two baselines (the linear one fitted on `train`). ConfigError if the
/// datasets' layout differs from the model's.
ModelMetrics evaluate_self_model(const SelfModel& model, const Dataset& train, const Dataset& eval,
                                 const MetricsOptions& options = {});

}  // namespace selfmodel
