#pragma once
/// @file
/// PPO's rollout storage over N environments × T steps, and generalised advantage estimation.
///
/// Sample (t, i) — step t of environment i — lives in column t·N + i of every matrix, so one
/// step of all environments is a contiguous block of N columns.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace selfmodel {

/// GAE(γ, λ) advantages and λ-returns for T steps of N environments (all arrays T × N, row t =
/// step t). Semantics per sample:
///   values(t, i)      V(s_t), the value of the state the action was taken in;
///   next_values(t, i) the value of the successor state used for bootstrapping: V(s_{t+1}) if the
///                     episode goes on, V(final observation) if it was truncated by a time limit,
///                     anything (ignored) if it terminated;
///   terminated(t, i)  the episode ended by the task's rule: the successor is worth 0;
///   done(t, i)        the episode ended at t for any reason (terminated or truncated): the
///                     advantage recursion does not cross into the next episode.
///   δ_t = r_t + γ (1 − terminated_t) next_values_t − values_t
///   A_t = δ_t + γ λ (1 − done_t) A_{t+1}   (A_T = 0),   returns = A + values.
/// advantages and returns are resized to T × N.
void compute_gae(const Eigen::Ref<const Eigen::MatrixXd>& rewards,
                 const Eigen::Ref<const Eigen::MatrixXd>& values,
                 const Eigen::Ref<const Eigen::MatrixXd>& next_values,
                 const Eigen::Ref<const Eigen::MatrixXd>& terminated,
                 const Eigen::Ref<const Eigen::MatrixXd>& done, double gamma, double lambda,
                 Eigen::MatrixXd& advantages, Eigen::MatrixXd& returns);

/// Storage of one PPO rollout; allocated once for the largest rollout, reused every update.
struct RolloutBuffer {
  /// For `num_envs` environments and up to `max_steps` steps each.
  RolloutBuffer(int obs_dim, int action_dim, int num_envs, int max_steps);

  int num_envs = 0;
  int max_steps = 0;
  int steps = 0;  ///< steps stored in the current rollout (≤ max_steps); set by the collector

  Eigen::MatrixXd obs;         ///< normalised observations, obs_dim × (max_steps·N)
  Eigen::MatrixXd actions;     ///< raw (unclipped) sampled actions, action_dim × (max_steps·N)
  Eigen::VectorXd log_probs;   ///< log π_old(a|s), (max_steps·N)
  Eigen::MatrixXd rewards;     ///< scaled rewards, max_steps × N
  Eigen::MatrixXd values;      ///< V_old(s_t), max_steps × N
  Eigen::MatrixXd next_values; ///< bootstrap values (see compute_gae), max_steps × N
  Eigen::MatrixXd terminated;  ///< 0/1, max_steps × N
  Eigen::MatrixXd done;        ///< 0/1, max_steps × N
  Eigen::MatrixXd advantages;  ///< from compute_gae, steps × N
  Eigen::MatrixXd returns;     ///< from compute_gae, steps × N

  /// Number of samples in the current rollout (steps · N).
  Eigen::Index size() const { return static_cast<Eigen::Index>(steps) * num_envs; }
  /// Runs compute_gae over the first `steps` rows.
  void finish(double gamma, double lambda);
  /// Advantage / return / old value of flat sample index k = t·N + i.
  double advantage(Eigen::Index k) const { return advantages(k / num_envs, k % num_envs); }
  /// Return target of flat sample k (see advantage()).
  double return_(Eigen::Index k) const { return returns(k / num_envs, k % num_envs); }
  /// Value estimate of flat sample k (see advantage()).
  double value(Eigen::Index k) const { return values(k / num_envs, k % num_envs); }
};

}  // namespace selfmodel
