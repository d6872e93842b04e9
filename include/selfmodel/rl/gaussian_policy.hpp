#pragma once
/// @file
/// The PPO actor-critic: a diagonal Gaussian policy with a state-independent log σ (the actor),
/// a separate value network (the critic), and the observation normaliser both see. The policy
/// file holds all three, so a trained policy is self-contained: load it and call act().
///
/// Layout: observations are obs_dim × N (one column per environment or sample), actions
/// action_dim × N. Raw observations go in; the policy normalises them with its RunningMeanStd.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

namespace selfmodel {

class Rng;

/// Architecture and initialisation of the actor and critic (defaults: CleanRL's
/// ppo_continuous_action, which are also the paper's 2×64 tanh).
struct PolicyNetOptions {
  std::vector<int> hidden = {64, 64};  ///< hidden widths, shared by actor and critic
  Activation activation = Activation::kTanh;  ///< hidden activation (identity, tanh, relu, silu)
  double init_log_std = 0.0;           ///< initial log σ of every action dimension
  bool orthogonal_init = true;         ///< orthogonal weights, zero biases (else PyTorch default)
  double hidden_gain = 1.4142135623730951;  ///< orthogonal gain of hidden layers (√2)
  double actor_output_gain = 0.01;     ///< orthogonal gain of the actor's output layer
  double critic_output_gain = 1.0;     ///< orthogonal gain of the critic's output layer
  double obs_clip = 10.0;              ///< normalised observations are clipped to ±obs_clip (0: off)
  double obs_eps = 1e-8;               ///< variance floor of the observation normaliser
  /// Throws ConfigError naming the bad field.
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("hidden", hidden, "hidden layer widths of actor and critic", Range::at_least(1));
    v("activation", activation, "hidden activation: identity, tanh, relu or silu", EnumStyle::kQuoted);
    v("init_log_std", init_log_std, "initial log standard deviation of the actions");
    v("orthogonal_init", orthogonal_init, "orthogonal initialisation (false: PyTorch default)");
    v("hidden_gain", hidden_gain, "orthogonal gain of hidden layers", Range::positive());
    v("actor_output_gain", actor_output_gain, "orthogonal gain of the action-mean layer",
      Range::positive());
    v("critic_output_gain", critic_output_gain, "orthogonal gain of the value layer",
      Range::positive());
    v("obs_clip", obs_clip, "clip of normalised observations (0: no clip)", Range::non_negative());
    v("obs_eps", obs_eps, "variance floor of the observation normaliser", Range::positive());
  }
};

/// Actor (action mean μ(s), log σ) + critic (V(s)) + observation normaliser, in double.
/// Not thread-safe: act()/value() use internal scratch (one policy per thread).
class GaussianPolicy {
 public:
  /// An empty policy (obs_dim() == 0); load or construct one before use.
  GaussianPolicy() = default;
  /// A freshly initialised policy for obs_dim inputs and action_dim outputs; draws the actor's
  /// then the critic's initial weights from `rng`. ConfigError on bad options or dims < 1.
  GaussianPolicy(int obs_dim, int action_dim, const PolicyNetOptions& options, Rng& rng);

  /// Length of the observation vector.
  int obs_dim() const { return static_cast<int>(normalizer_.dim()); }
  /// Number of actions.
  int action_dim() const { return static_cast<int>(log_std_.size()); }

  /// Actions for raw observations obs (obs_dim × N): the mean μ (deterministic) or μ + σ·ε with
  /// ε ~ N(0, I) drawn from `rng` column by column. actions: action_dim × N, unclipped (the
  /// env, or the caller, clips to [−1, 1]). Uses the normaliser without updating it.
  void act(const Eigen::Ref<const Eigen::MatrixXd>& obs, bool deterministic, Rng& rng,
           Eigen::Ref<Eigen::MatrixXd> actions);
  /// As act(), also returning log π(a|s) (N) of the sampled actions, and taking already
  /// normalised observations (PPO's rollout path).
  void sample_normalized(const Eigen::Ref<const Eigen::MatrixXd>& obs_norm, Rng& rng,
                         Eigen::Ref<Eigen::MatrixXd> actions, Eigen::Ref<Eigen::VectorXd> log_prob);
  /// Value estimates V(s) (N) for already normalised observations (obs_dim × N).
  void value_normalized(const Eigen::Ref<const Eigen::MatrixXd>& obs_norm,
                        Eigen::Ref<Eigen::VectorXd> values);
  /// Value estimates V(s) (N) for raw observations.
  void value(const Eigen::Ref<const Eigen::MatrixXd>& obs, Eigen::Ref<Eigen::VectorXd> values);

  /// log N(a; μ, diag σ²) summed over action dimensions, per column: actions, mean
  /// (action_dim × N) → out (N).
  static void log_prob(const Eigen::Ref<const Eigen::MatrixXd>& actions,
                       const Eigen::Ref<const Eigen::MatrixXd>& mean,
                       const Eigen::Ref<const Eigen::VectorXd>& log_std,
                       Eigen::Ref<Eigen::VectorXd> out);
  /// Entropy of the Gaussian (nats), the same for every state: Σ_k (½ + ½ log 2π + log σ_k).
  double entropy() const;

  /// The action-mean network (obs_dim → action_dim) and the value network (obs_dim → 1).
  Mlp<double>& actor() { return actor_; }
  /// The mean network, read-only.
  const Mlp<double>& actor() const { return actor_; }
  /// The value network (normalised observation → V).
  Mlp<double>& critic() { return critic_; }
  /// The value network, read-only.
  const Mlp<double>& critic() const { return critic_; }
  /// log σ (action_dim), writable.
  Eigen::VectorXd& log_std() { return log_std_; }
  /// State-independent log standard deviation per action, read-only.
  const Eigen::VectorXd& log_std() const { return log_std_; }
  /// The observation normaliser (updated by PPO during training; frozen after loading).
  RunningMeanStd& normalizer() { return normalizer_; }
  /// The observation normaliser, read-only.
  const RunningMeanStd& normalizer() const { return normalizer_; }
  /// Free-form provenance stored in the file (robot, task, layout signature, training steps).
  nlohmann::json& metadata() { return metadata_; }
  /// Free-form metadata saved with the policy, read-only.
  const nlohmann::json& metadata() const { return metadata_; }

  /// The whole policy as a versioned byte string (see save_policy for the layout).
  std::string serialize() const;
  /// Parses serialize() output. FormatError naming `source` on any mismatch. The normaliser
  /// comes back frozen (evaluation must not change it; call normalizer().set_frozen(false) to
  /// continue training).
  static GaussianPolicy deserialize(std::string_view bytes, const std::string& source = "<memory>");

 private:
  void ensure_scratch(Eigen::Index n);
  Mlp<double> actor_, critic_;
  Eigen::VectorXd log_std_;
  RunningMeanStd normalizer_;
  nlohmann::json metadata_ = nlohmann::json::object();
  // Scratch for act()/value() (not part of the policy's state).
  MlpWorkspace<double> actor_ws_, critic_ws_;
  Eigen::MatrixXd obs_scratch_;
};

/// Current policy file format version.
inline constexpr std::uint32_t kPolicyFormatVersion = 1;

/// Writes the policy atomically. Layout (little-endian): magic "SMPOL\r\n\x1a" (8 bytes),
/// version u32, payload length u64, payload, CRC-32 of the payload u32. Payload: obs_dim u32,
/// action_dim u32, actor (serialize_mlp bytes, length-prefixed), critic (same), log σ
/// (action_dim f64), the normaliser (RunningMeanStd::write), metadata JSON (length-prefixed).
void save_policy(const std::filesystem::path& path, const GaussianPolicy& policy);
/// Reads save_policy output (IoError if unreadable, FormatError naming the path if corrupt).
/// The normaliser is frozen.
GaussianPolicy load_policy(const std::filesystem::path& path);

}  // namespace selfmodel
