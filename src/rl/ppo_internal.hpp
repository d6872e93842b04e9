// Private to src/rl (and its tests and benchmarks, which see src/): the internals of a PPO
// update that train_ppo uses and users of the library do not need: the minibatch, the loss and
// its gradient, the optimiser state, the update's scratch and ppo_update itself. Kept out of
// include/ so that rl/ppo.hpp shows only the options, train_ppo and its summary.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"
#include "selfmodel/rl/ppo.hpp"

namespace selfmodel {

class Rng;

/// One PPO minibatch (B samples), gathered from a rollout. Observations are normalised and
/// stored in the nets' scalar type S; the rest is double (the loss's per-sample math is double
/// for both S).
template <typename S>
struct PpoBatchT {
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> obs;  ///< obs_dim × B
  Eigen::MatrixXd actions;     ///< action_dim × B, raw sampled actions
  Eigen::VectorXd log_probs;   ///< log π_old(a|s) (B)
  Eigen::VectorXd advantages;  ///< GAE advantages (B), not yet normalised
  Eigen::VectorXd returns;     ///< λ-returns (B), the value targets
  Eigen::VectorXd values;      ///< V_old(s) (B)
  /// Sizes every member for B samples.
  void resize(int obs_dim, int action_dim, Eigen::Index batch) {
    obs.resize(obs_dim, batch);
    actions.resize(action_dim, batch);
    log_probs.resize(batch);
    advantages.resize(batch);
    returns.resize(batch);
    values.resize(batch);
  }
};
/// PpoBatchT in double precision.
using PpoBatch = PpoBatchT<double>;

/// Loss terms of one minibatch (means over its samples).
struct PpoLossTerms {
  double loss = 0;           ///< policy_loss − ent_coef·entropy + vf_coef·value_loss
  double policy_loss = 0;    ///< clipped surrogate, mean of max(−A·r, −A·clip(r))
  double value_loss = 0;     ///< ½ mean of (clipped) squared value error
  double entropy = 0;        ///< mean policy entropy (nats)
  double approx_kl = 0;      ///< mean((r − 1) − log r), Schulman's low-variance KL estimator
  double old_approx_kl = 0;  ///< mean(−log r)
  double clip_fraction = 0;  ///< fraction of samples with |r − 1| > clip_coef
};

/// Gradients of the loss, laid out as the parameters (flat Mlp layout for actor and critic,
/// in the nets' scalar type S; log σ in double).
template <typename S>
struct PpoGradientsT {
  Eigen::Matrix<S, Eigen::Dynamic, 1> actor, critic;
  Eigen::VectorXd log_std;
  /// Sizes and zeroes for a policy.
  void reset(const GaussianPolicy& policy) {
    actor.setZero(policy.actor().num_params());
    critic.setZero(policy.critic().num_params());
    log_std.setZero(policy.action_dim());
  }
};
/// PpoGradientsT in double precision.
using PpoGradients = PpoGradientsT<double>;

/// Scratch of ppo_loss (network workspaces and per-sample buffers), sized for one batch size.
template <typename S>
struct PpoLossWorkspaceT {
  MlpWorkspace<S> actor, critic;
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> d_mean;   // action_dim × B
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> d_value;  // 1 × B
  Eigen::VectorXd adv;                                       // B
  Eigen::VectorXd inv_std, d_log_std;                        // action_dim
};
/// PpoLossWorkspaceT in double precision.
using PpoLossWorkspace = PpoLossWorkspaceT<double>;

/// The PPO loss of `batch` under `policy`'s actor, log σ and critic, with options' clip_coef,
/// clip_value_loss, norm_adv, ent_coef and vf_coef. If `grads` is non-null the gradient of
/// `loss` w.r.t. every parameter is ADDED into it (call grads->reset first). Exposed for
/// gradient checks and for trainers other than train_ppo. Always double (ignores
/// options.update_precision).
PpoLossTerms ppo_loss(const GaussianPolicy& policy, const PpoBatch& batch,
                      const PpoOptions& options, PpoLossWorkspace& ws, PpoGradients* grads);

/// The same loss for nets of scalar type S (float or double): actor (obs_dim → action_dim),
/// critic (obs_dim → 1), log σ (action_dim), batch of B ≥ 1 samples. One implementation
/// serves both precisions, so the double gradient checks cover the float path's math; only the
/// networks' forward/backward run in S. grads->actor/critic must have the nets' sizes and
/// grads->log_std action_dim.
template <typename S>
PpoLossTerms ppo_loss(const Mlp<S>& actor, const Mlp<S>& critic, const Eigen::VectorXd& log_std,
                      const PpoBatchT<S>& batch, const PpoOptions& options,
                      PpoLossWorkspaceT<S>& ws, PpoGradientsT<S>* grads);
/// ppo_loss in single precision (instantiated in ppo.cpp).
extern template PpoLossTerms ppo_loss<float>(const Mlp<float>&, const Mlp<float>&,
                                             const Eigen::VectorXd&, const PpoBatchT<float>&,
                                             const PpoOptions&, PpoLossWorkspaceT<float>&,
                                             PpoGradientsT<float>*);
/// ppo_loss in double precision (instantiated in ppo.cpp).
extern template PpoLossTerms ppo_loss<double>(const Mlp<double>&, const Mlp<double>&,
                                              const Eigen::VectorXd&, const PpoBatchT<double>&,
                                              const PpoOptions&, PpoLossWorkspaceT<double>&,
                                              PpoGradientsT<double>*);

struct RolloutBuffer;

/// Adam state of actor, critic and log σ (one optimiser over all of them is equivalent: Adam
/// is per-parameter), with options' lr and adam_eps. The float update keeps its actor/critic
/// moments in actor_f/critic_f (float, as its weights); log σ always uses log_std (double).
struct PpoOptimizer {
  /// Adam states sized for `policy`'s parameters, with `options`' learning rate.
  PpoOptimizer(const GaussianPolicy& policy, const PpoOptions& options);
  /// Sets the learning rate of all of them.
  void set_lr(double lr);
  Adam<double> actor, critic, log_std;
  Adam<float> actor_f, critic_f;
};

/// Scratch of ppo_update (shuffled batch, loss workspace, gradients, permutation, and the
/// float copies of the nets the float update trains). Opaque: its buffers are ppo_update's
/// own (src/rl/ppo_update.cpp); they are sized on the first call and reused after it. Movable,
/// not copyable.
class PpoUpdateScratch {
 public:
  /// Empty scratch (no buffer sized yet).
  PpoUpdateScratch();
  ~PpoUpdateScratch();
  /// Moves the buffers.
  PpoUpdateScratch(PpoUpdateScratch&&) noexcept;
  /// Moves the buffers.
  PpoUpdateScratch& operator=(PpoUpdateScratch&&) noexcept;
  /// The buffers (defined in the implementation).
  struct Impl;
  /// Internal: the buffers, for ppo_update.
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// What ppo_update did.
struct PpoUpdateResult {
  PpoLossTerms last;              ///< loss terms of the last minibatch
  double approx_kl = 0, old_approx_kl = 0, clip_fraction = 0;  ///< means over minibatches run
  double grad_norm = 0;           ///< mean pre-clip global gradient norm
  int epochs_run = 0;             ///< epochs completed
  int minibatches = 0;            ///< minibatch steps taken
  bool non_finite = false;        ///< stopped at a non-finite loss/gradient (that step skipped)
};

/// The optimisation half of one PPO update: `options.epochs` passes over the buffer's
/// buf.size() samples (advantages and returns already computed by buf.finish), each split into
/// min(num_minibatches, size) shuffled minibatches of near-equal size (permutations drawn from
/// `rng`); per minibatch: ppo_loss, global gradient-norm clip, Adam step. Stops the epochs
/// early when options.target_kl is set and the last minibatch's approx KL exceeds it. With
/// options.update_precision kFloat the actor and critic are copied to float nets at the start,
/// trained in float (Adam moments in optimizer.actor_f/critic_f) and copied back at the end
/// (exactly: the weights stay float-representable). Allocation-free after the first call.
PpoUpdateResult ppo_update(GaussianPolicy& policy, const RolloutBuffer& buf, const PpoOptions& options,
                           PpoOptimizer& optimizer, Rng& rng, PpoUpdateScratch& scratch, int threads = 1);

}  // namespace selfmodel
