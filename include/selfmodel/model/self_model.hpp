#pragma once
/// @file
/// The self-model: an ensemble of K MLPs that predicts a robot's next state from its state and
/// action, trained only on random motion (docs/self-model.md).
///
/// Each member maps the normalised input x = norm_in([s; a]) to the normalised state change
/// y = norm_dy(s' − s); a prediction is s + denorm_dy(y). The normalisers hold the training
/// set's per-channel mean and variance (double precision, epsilon-guarded so constant channels
/// never divide by zero); the networks run in float for speed.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/progress.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

namespace selfmodel {

class Rng;
class StateLayout;

/// What an ensemble member predicts.
enum class MemberType {
  /// The normalised Δs itself, trained with MSE (the paper's model; default).
  kDeterministic,
  /// A Gaussian over the normalised Δs: a mean and a soft-bounded log-variance per value
  /// (2S outputs), trained with the Gaussian NLL (PETS / MBPO / mbrl-lib).
  kGaussian,
};

/// YAML names of MemberType values ("deterministic", "gaussian").
inline const EnumNames<MemberType>& enum_names(MemberType) {
  static const EnumNames<MemberType> names{{MemberType::kDeterministic, "deterministic"},
                                           {MemberType::kGaussian, "gaussian"}};
  return names;
}

/// Gaussian members: initial upper and lower log-variance bounds (per value, learned) and the
/// weight of the penalty kGaussianBoundPenalty · (Σ max_logvar − Σ min_logvar) added to the
/// training loss (the values of PETS and mbrl-lib).
constexpr double kGaussianMaxLogvarInit = 0.5;
constexpr double kGaussianMinLogvarInit = -10.0;
constexpr double kGaussianBoundPenalty = 0.01;

/// What selects the weights of a multi-step fit's one-step warm start.
enum class WarmStartSelection {
  kHorizon,  ///< the fit's selection error (model.selection_horizon), as the multi-step phase
  kOneStep,  ///< the one-step hold-out MSE: the warm start is today's one-step fit exactly
};

/// YAML names of WarmStartSelection values ("horizon", "one_step").
inline const EnumNames<WarmStartSelection>& enum_names(WarmStartSelection) {
  static const EnumNames<WarmStartSelection> names{{WarmStartSelection::kHorizon, "horizon"},
                                                   {WarmStartSelection::kOneStep, "one_step"}};
  return names;
}

/// The multi-step (unrolled) training loss (config section `model.rollout_loss`; SLBO, TD-MPC):
/// from a real state each member is fed its own predictions with the real actions for H steps
/// and the loss is Σ_h ρ^(h−1) ‖(ŝ_h − s_h)/σ_Δ‖², masked at episode ends, normalised so that
/// H = 1 is the one-step MSE of the normalised Δs (docs/self-model.md, "Multi-step fits"). An
/// epoch of it trains on ⌈N/H⌉ windows (about N network steps, as a one-step epoch).
struct RolloutLossOptions {
  int horizon = 1;         ///< H, steps per window (1 = the one-step loss, the paper's fit)
  double decay = 1.0;      ///< ρ > 0: step h's error weighs ρ^(h−1)
  /// Fit with the one-step loss first (to its own early stop), then continue from those weights
  /// with the H-step loss; the one-step weights are kept if no H-step epoch improves the
  /// selection error.
  bool warm_start = true;
  /// What early-stops the warm start: the fit's selection error (horizon) or the one-step MSE
  /// (one_step: the warm start is the one-step fit, and the multi-step phase starts from its
  /// best one-step weights, scored on the selection error).
  WarmStartSelection warm_start_selection = WarmStartSelection::kHorizon;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("horizon", horizon, "H: steps each training window is unrolled (1 = one-step loss)", Range::closed(1, 1000));
    v("decay", decay, "rho: step h of a window weighs rho^(h-1)", Range::positive());
    v("warm_start", warm_start, "fit with the one-step loss first, then continue with the H-step loss");
    v("warm_start_selection", warm_start_selection,
      "what early-stops the warm start: horizon (the selection error) or one_step (the one-step MSE)");
  }
};

/// Options of fit_self_model (config section `model`). Defaults and their measurement:
/// docs/self-model.md.
struct SelfModelOptions {
  /// |D|: train on the first `transitions` transitions of the dataset (0 = all of them). The
  /// hold-out episodes are taken from these |D| transitions, so the model sees no more real data.
  std::int64_t transitions = 0;
  double holdout_fraction = 0.1;   ///< fraction of the episodes held out (by episode, ≥ 1)
  std::vector<int> hidden = {256, 256};  ///< hidden layer widths
  Activation activation = Activation::kSilu;  ///< hidden activation: relu, tanh, silu or identity
  int ensemble = 5;                 ///< K, members of the ensemble (K = 1 is the paper's model)
  bool bootstrap = true;            ///< each member trains on its own bootstrap resample (K > 1)
  int batch_size = 256;             ///< minibatch size (transitions)
  int max_epochs = 500;             ///< upper bound on epochs (passes over a member's data)
  /// Budget of training samples per member: epochs = min(max_epochs, ⌈max_samples / N_train⌉).
  /// This bounds the fit time for large |D| (100k: 28 epochs) while small |D| gets many epochs
  /// (early stopping ends those first). See docs/self-model.md for the measurement.
  std::int64_t max_samples = 2500000;
  int patience = 15;                ///< epochs without hold-out improvement before a member stops
  double lr = 1e-3;                 ///< Adam learning rate
  double weight_decay = 1e-5;       ///< decoupled (AdamW) weight decay
  double grad_clip = 0.0;           ///< global gradient-norm clip (0 = off)
  double input_eps = 1e-6;          ///< variance floor of the (s, a) normaliser
  double target_eps = 1e-8;        ///< variance floor of the Δs normaliser
  /// Member type: deterministic (MSE; the paper's) or gaussian (mean and log-variance, NLL).
  MemberType member = MemberType::kDeterministic;
  /// E: after fitting keep only the E members with the lowest hold-out loss (MSE for
  /// deterministic, NLL for gaussian members), in member-index order. 0 = keep all K.
  int elites = 0;
  /// Multi-step training loss (horizon 1 = off).
  RolloutLossOptions rollout_loss;
  /// Standard deviation of Gaussian noise added to every normalised input while training
  /// (0 = off); a regulariser against the model's own compounding errors.
  double input_noise = 0.0;
  /// H_sel: early stopping, elite selection and the reported hold-out loss use the held-out
  /// open-loop error averaged over steps 1..H_sel (windows from every hold-out transition, or
  /// every ⌊N_holdout/2000⌋-th beyond 2000, masked at episode ends, in σ_Δ units) instead of the
  /// one-step MSE (1).
  int selection_horizon = 1;
  /// Throws ConfigError naming the first bad field (ranges, an activation outside the enum,
  /// elites > ensemble, a multi-step option with gaussian members).
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("transitions", transitions, "|D|: use the first N transitions of the data (0 = all)",
      Range::non_negative());
    v("holdout_fraction", holdout_fraction, "fraction of episodes held out for early stopping",
      Range::open(0.0, 1.0));
    v("hidden", hidden, "hidden layer widths", Range::at_least(1));
    v("activation", activation, "hidden activation: relu, tanh, silu or identity", EnumStyle::kQuoted);
    v("ensemble", ensemble, "K, the number of ensemble members", Range::closed(1, 64));
    v("bootstrap", bootstrap, "each member trains on its own bootstrap resample (K > 1)");
    v("batch_size", batch_size, "minibatch size", Range::at_least(1));
    v("max_epochs", max_epochs, "upper bound on epochs per member", Range::at_least(1));
    v("max_samples", max_samples,
      "training samples per member; epochs = min(max_epochs, ceil(max_samples / N_train))",
      Range::at_least(1));
    v("patience", patience, "epochs without hold-out improvement before stopping a member",
      Range::at_least(1));
    v("lr", lr, "Adam learning rate", Range::positive());
    v("weight_decay", weight_decay, "AdamW decoupled weight decay", Range::non_negative());
    v("grad_clip", grad_clip, "global gradient-norm clip (0 = off)", Range::non_negative());
    v("input_eps", input_eps, "variance floor of the input normaliser", Range::positive());
    v("target_eps", target_eps, "variance floor of the target normaliser", Range::positive());
    v("member", member,
      "member type: deterministic (MSE, the paper's) or gaussian (mean + log-variance, NLL)");
    v("elites", elites, "keep the E members of lowest hold-out loss (0 = all K)",
      Range::closed(0, 64));
    v.section("rollout_loss", rollout_loss, "multi-step training loss (horizon 1 = one-step)");
    v("input_noise", input_noise, "std of Gaussian noise on the normalised inputs while training (0 = off)",
      Range::non_negative());
    v("selection_horizon", selection_horizon,
      "early stopping and elites on the held-out open-loop error over steps 1..H (1 = one-step MSE)",
      Range::closed(1, 1000));
  }
};

/// How predict() combines the ensemble.
enum class PredictMode {
  kMean,          ///< average of all members' normalised Δs (K products per layer)
  kMember,        ///< one chosen member for every column
  kRandomMember,  ///< each column uses a member drawn uniformly from an Rng (TS1 sampling)
};

/// Scratch space of SelfModel::predict for batches up to a size; allocation happens only in
/// resize() (or when a larger batch or another model shape is seen). One per thread.
class PredictWorkspace {
 public:
  PredictWorkspace() = default;

 private:
  friend class SelfModel;
  Eigen::Index capacity_ = 0;
  MlpSpec spec_;
  MlpWorkspace<float> mlp_;
  Eigen::MatrixXf x_;    // normalised inputs (in × B)
  Eigen::MatrixXf xg_;   // gathered inputs of one member (in × B)
  Eigen::MatrixXf acc_;  // accumulated normalised Δs (out × B)
  Eigen::MatrixXf sq_;   // accumulated squares (spread)
  std::vector<int> member_of_;       // member per column (random mode)
  std::vector<int> cols_;            // columns grouped by member
  std::vector<int> group_begin_;     // K+1 offsets into cols_
};

/// Every member's prediction of one batch, in normalised Δs units (each value divided by the
/// training set's Δs standard deviation, so the channels are comparable): what the guards of the
/// imagined env measure disagreement on. Filled by SelfModel::predict_members; the matrices are
/// resized only when the batch grows.
struct MemberPredictions {
  /// K matrices of S × B: member k's predicted mean of the normalised Δs.
  std::vector<Eigen::MatrixXf> mean;
  /// K matrices of S × B: member k's predicted standard deviation of the normalised Δs
  /// (all zeros for deterministic members).
  std::vector<Eigen::MatrixXf> stddev;
  Eigen::Index cols = 0;  ///< B, the columns of the last batch
};

/// Result of fitting: what happened per member and why it stopped.
struct FitSummary {
  std::int64_t transitions = 0;           ///< |D| used (train + hold-out)
  std::int64_t train_transitions = 0;
  std::int64_t holdout_transitions = 0;
  std::vector<int> train_episodes;        ///< episode indices (within the first |D|) trained on
  std::vector<int> holdout_episodes;      ///< episode indices held out
  std::vector<int> epochs;                ///< epochs run, per member
  /// Epoch (1-based) of the kept weights, per member; negative: epoch of the multi-step phase.
  std::vector<int> best_epoch;
  /// Hold-out loss of each member's kept weights (all K members, elites or not): MSE of the
  /// normalised Δs for deterministic members, mean Gaussian NLL per value (nats, including
  /// ½ log 2π) for gaussian members; see `loss`.
  std::vector<double> best_holdout_loss;
  /// Hold-out MSE of the normalised Δs (mean head) of each member's kept weights (all K).
  std::vector<double> best_holdout_mse;
  /// What best_holdout_loss measures: "mse", "nll", or "open_loop" (the held-out open-loop
  /// error over steps 1..selection_horizon, σ_Δ units).
  std::string loss = "mse";
  int selection_horizon = 1;              ///< H_sel of the selection (1 = one-step)
  /// Epochs of the multi-step loss per member (empty when rollout_loss.horizon = 1); `epochs`
  /// then counts the one-step epochs of the warm start.
  std::vector<int> rollout_epochs;
  /// Indices (0-based, ascending) of the members kept in the model: the elites, or all K.
  std::vector<int> elites;
  std::vector<std::string> stop_reason;   ///< "patience" or "max_epochs", per member
  /// Hold-out MSE (normalised Δs) of the mean of the kept members' (mean) predictions.
  double ensemble_holdout_loss = 0.0;
  double seconds = 0.0;                   ///< wall time of the fit
  /// Process CPU time of the fit (std::clock; the fit is single-threaded, so on a loaded
  /// machine this is close to the wall time an idle core would give).
  double cpu_seconds = 0.0;
  /// Everything above as JSON.
  nlohmann::json to_json() const;
};

/// A trained ensemble with its normalisers and the state layout it was trained on. Immutable
/// after fitting or loading; predict() is const and thread-safe with one workspace per thread.
class SelfModel {
 public:
  SelfModel() = default;

  /// State dimension S.
  int state_dim() const { return state_dim_; }
  /// Action dimension A.
  int action_dim() const { return action_dim_; }
  /// Number of ensemble members K (after elite selection: E).
  int ensemble_size() const { return static_cast<int>(members_.size()); }
  /// What the members predict (deterministic Δs or a Gaussian over it).
  MemberType member_type() const { return member_type_; }
  /// True for gaussian members (each predicts a standard deviation as well as a mean).
  bool probabilistic() const { return member_type_ == MemberType::kGaussian; }
  /// The architecture shared by the members: (S+A) → hidden… → S for deterministic members,
  /// → 2S for gaussian ones (rows 0…S−1 the mean, rows S…2S−1 the raw log-variance of the
  /// normalised Δs, before soft_bounded_logvar with max_logvar/min_logvar).
  const MlpSpec& spec() const { return members_.front().spec(); }
  /// Member k (0 ≤ k < K).
  const Mlp<float>& member(int k) const { return members_.at(static_cast<std::size_t>(k)); }
  /// Gaussian member k's learned upper / lower log-variance bounds (S values, normalised Δs
  /// units). ConfigError for a deterministic model or a bad k.
  const Eigen::VectorXf& max_logvar(int k) const;
  /// Lower soft bound of member k's log-variance head (normalised Δs; gaussian members).
  const Eigen::VectorXf& min_logvar(int k) const;
  /// Normaliser of the input [s; a] (S+A channels).
  const RunningMeanStd& input_normalizer() const { return input_norm_; }
  /// Normaliser of the target s' − s (S channels).
  const RunningMeanStd& target_normalizer() const { return target_norm_; }
  /// StateLayout::signature() of the states this model predicts.
  const std::string& layout_signature() const { return layout_signature_; }
  /// Robot name, state value names and action names of the training data.
  const std::string& robot() const { return robot_; }
  /// One name per state value (StateLayout::value_names of the data).
  const std::vector<std::string>& state_names() const { return state_names_; }
  /// One name per action (the robot's motors).
  const std::vector<std::string>& action_names() const { return action_names_; }
  /// Seconds per transition of the training data.
  double control_dt() const { return control_dt_; }
  /// Free-form JSON saved with the model: options, seed, fit summary, provenance.
  const nlohmann::json& info() const { return info_; }
  /// Free-form metadata saved with the model (mutable).
  nlohmann::json& info() { return info_; }

  /// Sizes `ws` for batches of up to `max_batch` columns (the only allocating call on the
  /// predict path).
  void prepare(PredictWorkspace& ws, Eigen::Index max_batch) const;

  /// Predicts next states. states: S × B, actions: A × B (B ≥ 1; actions are used as given,
  /// clip them to [−1, 1] first if needed), next_states: S × B (may be the states matrix itself,
  /// for in-place stepping; must not alias actions).
  /// mode kMean averages all members, kMember uses member `member`, kRandomMember draws one
  /// member per column from `rng` (required then) and runs each drawn member once on its
  /// columns. Allocation-free once `ws` is prepared for B columns. ConfigError on shape errors,
  /// a bad member index or a missing rng.
  void predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
               const Eigen::Ref<const Eigen::MatrixXd>& actions,
               Eigen::Ref<Eigen::MatrixXd> next_states, PredictWorkspace& ws,
               PredictMode mode = PredictMode::kMean, int member = 0, Rng* rng = nullptr) const;

  /// The ensemble mean (as predict with kMean) and, per value, the standard deviation across
  /// members of the predicted next state (S × B, physical units; 0 for K = 1): the ensemble
  /// disagreement.
  void predict_with_spread(const Eigen::Ref<const Eigen::MatrixXd>& states,
                           const Eigen::Ref<const Eigen::MatrixXd>& actions,
                           Eigen::Ref<Eigen::MatrixXd> next_states,
                           Eigen::Ref<Eigen::MatrixXd> spread, PredictWorkspace& ws) const;

  /// Every member's prediction of the batch (states S × B, actions A × B) in normalised Δs
  /// units, into `out` (see MemberPredictions): the mean and, for gaussian members, the
  /// standard deviation exp(logvar / 2) (zeros for deterministic members). One forward pass
  /// per member over all B columns.
  /// Allocation-free once `ws` and `out` have seen B columns. ConfigError on shape errors.
  void predict_members(const Eigen::Ref<const Eigen::MatrixXd>& states,
                       const Eigen::Ref<const Eigen::MatrixXd>& actions, MemberPredictions& out,
                       PredictWorkspace& ws) const;

  /// next(:, j) = states(:, j) + denormalised Δs, for a normalised Δs column per state column
  /// (dy_normalised S × B, e.g. a column of MemberPredictions::mean). `next` may alias `states`.
  void compose_next(const Eigen::Ref<const Eigen::MatrixXd>& states,
                    const Eigen::Ref<const Eigen::MatrixXf>& dy_normalised,
                    Eigen::Ref<Eigen::MatrixXd> next) const;

  /// Convenience: predict with a temporary workspace (allocates).
  Eigen::MatrixXd predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
                          const Eigen::Ref<const Eigen::MatrixXd>& actions,
                          PredictMode mode = PredictMode::kMean, int member = 0,
                          Rng* rng = nullptr) const;

  /// Throws ConfigError unless `layout` has this model's signature (a model trained on one
  /// robot or state layout must not be used with another).
  void check_layout(const StateLayout& layout) const;
  /// As above for a signature string; `what` names the other side in the message.
  void check_layout(const std::string& signature, const std::string& what) const;

  /// The model as a self-contained byte string: magic "SMSELF\r\n" (8 bytes), version u32,
  /// payload length u64, payload, CRC-32 u32. Payload: JSON meta (layout, names, info), the two
  /// normalisers, K and each member as an embedded serialize_mlp() string; version 2 (written
  /// for gaussian members only, so deterministic models keep their version-1 bytes) appends the
  /// member type u8 and, per member, max_logvar and min_logvar as f32 × S each.
  std::string serialize() const;
  /// Parses serialize() output (versions 1 and 2); FormatError naming `source` on bad magic,
  /// version, CRC, truncation, inconsistent shapes or non-finite parameters.
  static SelfModel deserialize(std::string_view bytes, const std::string& source = "<memory>");

 private:
  friend SelfModel fit_self_model(const DatasetSplit&, const SelfModelOptions&, std::uint64_t,
                                  const ProgressCallback&, FitSummary*);
  void normalize_inputs(const Eigen::Ref<const Eigen::MatrixXd>& states,
                        const Eigen::Ref<const Eigen::MatrixXd>& actions,
                        PredictWorkspace& ws) const;
  void check_shapes(const Eigen::Ref<const Eigen::MatrixXd>& states,
                    const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::Index out_rows,
                    Eigen::Index out_cols) const;

  int state_dim_ = 0, action_dim_ = 0;
  MemberType member_type_ = MemberType::kDeterministic;
  std::vector<Mlp<float>> members_;
  std::vector<Eigen::VectorXf> max_logvar_, min_logvar_;  // per gaussian member (S each)
  RunningMeanStd input_norm_, target_norm_;
  Eigen::VectorXd in_mean_, in_inv_std_, dy_mean_, dy_std_;  // cached from the normalisers
  std::string layout_signature_, robot_;
  std::vector<std::string> state_names_, action_names_;
  double control_dt_ = 0.0;
  nlohmann::json info_ = nlohmann::json::object();
  void refresh_cache();
};

/// The split fit_self_model(data, options, seed) trains on: the first options.transitions
/// transitions (all if 0) split by episode with Rng(seed).derive("model").derive("split").
/// ConfigError if options.transitions exceeds the data or there are fewer than 2 episodes.
DatasetSplit split_for_fit(const Dataset& data, const SelfModelOptions& options,
                           std::uint64_t seed);

/// Fits a self-model on `data`: keeps the first options.transitions transitions, splits them
/// by episode (Rng(seed).derive("model").derive("split")), and trains on the training part with
/// early stopping on the hold-out part (see the overload). Deterministic for a seed: identical
/// model bytes. ConfigError on bad options or too little data.
SelfModel fit_self_model(const Dataset& data, const SelfModelOptions& options, std::uint64_t seed,
                         const ProgressCallback& progress = {}, FitSummary* summary = nullptr);

/// Fits on an explicit split. Normalisers from split.train; member k initialises, bootstraps
/// and shuffles from Rng(seed).derive("model").derive("member").derive(k); Adam with weight
/// decay on minibatches of the member's bootstrap resample; after every epoch each member's
/// hold-out loss (MSE of normalised Δs, or the Gaussian NLL for gaussian members) is measured
/// and its best weights kept; a member stops after `patience` epochs without improvement.
/// Gaussian members' log-variance bounds start at kGaussianMaxLogvarInit/kGaussianMinLogvarInit
/// and are learned with their own Adam (same lr, no weight decay). With options.elites = E > 0
/// only the E members of lowest hold-out loss are kept (ties: lower index first), in index
/// order. Progress: stage "fit", one event per epoch with metrics "train" and "holdout" (mean
/// over active members). options.transitions is ignored.
SelfModel fit_self_model(const DatasetSplit& split, const SelfModelOptions& options,
                         std::uint64_t seed, const ProgressCallback& progress = {},
                         FitSummary* summary = nullptr);

/// Writes model.serialize() to `path` atomically (IoError on failure).
void save_self_model(const std::filesystem::path& path, const SelfModel& model);
/// Reads a model file (IoError if unreadable, FormatError naming the path if corrupt). If
/// `expected_layout` is given, ConfigError (naming the path) unless the model was trained on that layout.
SelfModel load_self_model(const std::filesystem::path& path,
                          const StateLayout* expected_layout = nullptr);

}  // namespace selfmodel
