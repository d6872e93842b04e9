// The optimisation half of PPO: the loss and its hand-written gradient (ppo_loss), the Adam
// states (PpoOptimizer) and the epochs over one rollout (ppo_update). The rollout collection
// and the training loop are in ppo.cpp.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "env/shard_pool.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/rl/ppo.hpp"
#include "selfmodel/rl/ppo_threads.hpp"
#include "rl/ppo_internal.hpp"
#include "selfmodel/rl/rollout_buffer.hpp"

namespace selfmodel {

// The buffers of ppo_update, one set per precision of the nets.
struct PpoUpdateScratch::Impl {
  template <typename S>
  struct Part {
    PpoBatchT<S> batch;     // the whole rollout in this epoch's shuffled order
    PpoBatchT<S> unsorted;  // the rollout in sample order k = t·N + i, obs already in S
    PpoLossWorkspaceT<S> loss;
    PpoGradientsT<S> grads;
  };
  Part<double> d;
  Part<float> f;
  Mlp<float> actor_f, critic_f;  // the float update's copies of the policy's nets
  std::vector<Eigen::Index> perm;
  std::unique_ptr<ShardPool> pool;  // update_threads > 1: item 0 the actor, item 1 the critic
};

PpoUpdateScratch::PpoUpdateScratch() : impl_(std::make_unique<Impl>()) {}
PpoUpdateScratch::~PpoUpdateScratch() = default;
PpoUpdateScratch::PpoUpdateScratch(PpoUpdateScratch&&) noexcept = default;
PpoUpdateScratch& PpoUpdateScratch::operator=(PpoUpdateScratch&&) noexcept = default;

namespace {

// Runs fn(0) (the actor's part) and fn(1) (the critic's) on the pool's threads, or one after
// the other without one. The two touch disjoint nets, workspaces, gradients and Adam states,
// and neither part's arithmetic depends on where it runs, so the bytes do not depend on the
// thread count.
template <class F>
void actor_and_critic(ShardPool* pool, const F& fn) {
  if (pool) {
    pool->run(fn);
  } else {
    fn(0);
    fn(1);
  }
}

// The loss over one minibatch given as column views (a minibatch is a column range of the
// shuffled rollout: no per-minibatch gather). The networks run in S; the per-sample math
// (log-prob, ratio, clipping, value error) is double for both S, so the float path loses
// precision only in the network outputs, and the double gradient checks cover its logic.
template <typename S>
PpoLossTerms loss_core(const Mlp<S>& actor, const Mlp<S>& critic, const Eigen::VectorXd& log_std,
                       const Eigen::Ref<const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>>& obs,
                       const Eigen::Ref<const Eigen::MatrixXd>& actions,
                       const Eigen::Ref<const Eigen::VectorXd>& old_log_probs,
                       const Eigen::Ref<const Eigen::VectorXd>& advantages,
                       const Eigen::Ref<const Eigen::VectorXd>& returns,
                       const Eigen::Ref<const Eigen::VectorXd>& old_values, const PpoOptions& options,
                       PpoLossWorkspaceT<S>& ws, PpoGradientsT<S>* grads, ShardPool* pool = nullptr) {
  const Eigen::Index B = obs.cols();
  const int K = static_cast<int>(log_std.size());
  if (B < 1) throw std::invalid_argument("ppo_loss: empty batch");
  if (ws.actor.max_batch() < B || !ws.actor.fits(actor.spec())) ws.actor.resize(actor.spec(), B);
  if (ws.critic.max_batch() < B || !ws.critic.fits(critic.spec()))
    ws.critic.resize(critic.spec(), B);
  // Sized for the largest batch seen; minibatches of other sizes use the leading columns.
  if (ws.d_mean.rows() != K || ws.d_mean.cols() < B) ws.d_mean.resize(K, B);
  if (ws.d_value.cols() < B) ws.d_value.resize(1, B);
  if (ws.adv.size() < B) ws.adv.resize(B);
  if (ws.inv_std.size() != K) {
    ws.inv_std.resize(K);
    ws.d_log_std.resize(K);
  }
  auto adv = ws.adv.head(B);
  adv = advantages;
  if (options.norm_adv && B > 1) {
    // torch's Tensor.std() is the unbiased (n − 1) estimate.
    const double mu = adv.mean();
    const double sd = std::sqrt((adv.array() - mu).square().sum() / static_cast<double>(B - 1));
    adv = (adv.array() - mu) / (sd + 1e-8);
  }
  using ConstMap = typename Mlp<S>::ConstMatrixMap;
  const S* out[2] = {nullptr, nullptr};
  actor_and_critic(pool, [&](int i) {
    out[i] = i == 0 ? actor.forward(obs, ws.actor).data() : critic.forward(obs, ws.critic).data();
  });
  const ConstMap mean(out[0], actor.spec().output_dim(), B);
  const ConstMap value(out[1], 1, B);
  // Scalar std::exp: GCC 12 warns falsely inside Eigen's AVX-512 exp (as for GCC bug 105593).
  Eigen::VectorXd& inv_std = ws.inv_std;
  for (int k = 0; k < K; ++k) inv_std[k] = std::exp(-log_std[k]);
  const double log_norm = log_std.sum() + K * 0.91893853320467274178;
  const double c = options.clip_coef;
  const double inv_b = 1.0 / static_cast<double>(B);

  PpoLossTerms t;
  Eigen::VectorXd& d_log_std = ws.d_log_std;
  d_log_std.setZero();
  for (Eigen::Index j = 0; j < B; ++j) {
    double sq = 0.0;
    for (int k = 0; k < K; ++k) {
      const double z = (actions(k, j) - static_cast<double>(mean(k, j))) * inv_std[k];
      sq += z * z;
    }
    const double lp = -0.5 * sq - log_norm;
    const double log_ratio = lp - old_log_probs[j];
    const double r = std::exp(log_ratio);
    t.old_approx_kl += -log_ratio;
    t.approx_kl += (r - 1.0) - log_ratio;
    if (std::abs(r - 1.0) > c) t.clip_fraction += 1.0;
    const double a = adv[j];
    const double pg1 = -a * r;
    const double pg2 = -a * std::clamp(r, 1.0 - c, 1.0 + c);
    // d max(pg1, pg2) / d log π: the unclipped branch, or the clipped one (zero slope outside
    // the clip interval). d r / d log π = r.
    double d_lp = 0.0;
    if (pg1 >= pg2) {
      t.policy_loss += pg1;
      d_lp = -a * r;
    } else {
      t.policy_loss += pg2;
      d_lp = (r >= 1.0 - c && r <= 1.0 + c) ? -a * r : 0.0;
    }
    d_lp *= inv_b;
    for (int k = 0; k < K; ++k) {
      const double z = (actions(k, j) - static_cast<double>(mean(k, j))) * inv_std[k];
      ws.d_mean(k, j) = static_cast<S>(d_lp * z * inv_std[k]);  // ∂ log π / ∂ μ_k = z / σ
      d_log_std[k] += d_lp * (z * z - 1.0);                     // ∂ log π / ∂ log σ_k = z² − 1
    }
    const double v = static_cast<double>(value(0, j));
    const double e1 = v - returns[j];
    double dv = e1;
    if (options.clip_value_loss) {
      const double dvo = v - old_values[j];
      const double e2 = old_values[j] + std::clamp(dvo, -c, c) - returns[j];
      if (e1 * e1 >= e2 * e2) {
        t.value_loss += 0.5 * e1 * e1;
      } else {
        t.value_loss += 0.5 * e2 * e2;
        dv = (dvo >= -c && dvo <= c) ? e2 : 0.0;
      }
    } else {
      t.value_loss += 0.5 * e1 * e1;
    }
    ws.d_value(0, j) = static_cast<S>(options.vf_coef * dv * inv_b);
  }
  t.policy_loss *= inv_b;
  t.value_loss *= inv_b;
  t.approx_kl *= inv_b;
  t.old_approx_kl *= inv_b;
  t.clip_fraction *= inv_b;
  // State-independent σ: every sample has the same entropy Σ_k (½ + ½ log 2π + log σ_k).
  t.entropy = log_std.sum() + static_cast<double>(K) * (0.5 + 0.91893853320467274178);
  t.loss = t.policy_loss - options.ent_coef * t.entropy + options.vf_coef * t.value_loss;
  if (grads) {
    actor_and_critic(pool, [&](int i) {
      if (i == 0)
        actor.backward(ws.actor, ws.d_mean.leftCols(B), grads->actor);
      else
        critic.backward(ws.critic, ws.d_value.leftCols(B), grads->critic);
    });
    grads->log_std.array() += d_log_std.array() - options.ent_coef;
  }
  return t;
}

}  // namespace

template <typename S>
PpoLossTerms ppo_loss(const Mlp<S>& actor, const Mlp<S>& critic, const Eigen::VectorXd& log_std,
                      const PpoBatchT<S>& batch, const PpoOptions& options,
                      PpoLossWorkspaceT<S>& ws, PpoGradientsT<S>* grads) {
  return loss_core<S>(actor, critic, log_std, batch.obs, batch.actions, batch.log_probs,
                      batch.advantages, batch.returns, batch.values, options, ws, grads);
}
template PpoLossTerms ppo_loss<float>(const Mlp<float>&, const Mlp<float>&, const Eigen::VectorXd&,
                                      const PpoBatchT<float>&, const PpoOptions&,
                                      PpoLossWorkspaceT<float>&, PpoGradientsT<float>*);
template PpoLossTerms ppo_loss<double>(const Mlp<double>&, const Mlp<double>&,
                                       const Eigen::VectorXd&, const PpoBatchT<double>&,
                                       const PpoOptions&, PpoLossWorkspaceT<double>&,
                                       PpoGradientsT<double>*);

PpoLossTerms ppo_loss(const GaussianPolicy& policy, const PpoBatch& batch,
                      const PpoOptions& options, PpoLossWorkspace& ws, PpoGradients* grads) {
  return ppo_loss<double>(policy.actor(), policy.critic(), policy.log_std(), batch, options, ws,
                          grads);
}

PpoOptimizer::PpoOptimizer(const GaussianPolicy& policy, const PpoOptions& options) {
  AdamOptions adam;
  adam.lr = options.lr;
  adam.eps = options.adam_eps;
  actor = Adam<double>(policy.actor().num_params(), adam);
  critic = Adam<double>(policy.critic().num_params(), adam);
  log_std = Adam<double>(policy.action_dim(), adam);
  actor_f = Adam<float>(policy.actor().num_params(), adam);
  critic_f = Adam<float>(policy.critic().num_params(), adam);
}

void PpoOptimizer::set_lr(double lr) {
  actor.set_lr(lr);
  critic.set_lr(lr);
  log_std.set_lr(lr);
  actor_f.set_lr(lr);
  critic_f.set_lr(lr);
}

namespace {

// Σ g² of a gradient block, accumulated in double. For float, Eigen does not vectorise
// g.cast<double>().squaredNorm() (it was ~10 % of the float update); float partial sums over
// chunks of 256 are vectorised and exact enough for a clip threshold (relative ~1e-6).
double sum_squares(const Eigen::VectorXd& g) { return g.squaredNorm(); }
double sum_squares(const Eigen::VectorXf& g) {
  double s = 0.0;
  constexpr Eigen::Index kChunk = 256;
  for (Eigen::Index i = 0; i < g.size(); i += kChunk)
    s += static_cast<double>(g.segment(i, std::min(kChunk, g.size() - i)).squaredNorm());
  return s;
}

// torch.nn.utils.clip_grad_norm_ over actor, log σ and critic (as nn's clip_grad_norm).
template <typename S>
double clip_gradients(double max_norm, PpoGradientsT<S>& g) {
  // Summed in clip_grad_norm's order, so the double path is unchanged bit for bit.
  const double norm =
      std::sqrt(sum_squares(g.actor) + (g.log_std.squaredNorm() + (sum_squares(g.critic) + 0.0)));
  if (std::isfinite(norm) && norm > max_norm) {
    const double s = max_norm / (norm + 1e-6);
    g.actor *= static_cast<S>(s);
    g.critic *= static_cast<S>(s);
    g.log_std *= s;
  }
  return norm;
}

// The epochs of ppo_update for nets of scalar type S (the policy's own double nets, or float
// copies of them).
template <typename S>
PpoUpdateResult update_epochs(Mlp<S>& actor, Mlp<S>& critic, Eigen::VectorXd& log_std,
                              const RolloutBuffer& buf, const PpoOptions& options,
                              Adam<S>& adam_actor, Adam<S>& adam_critic, Adam<double>& adam_log_std,
                              Rng& rng, std::vector<Eigen::Index>& perm,
                              PpoUpdateScratch::Impl::Part<S>& sc, ShardPool* pool) {
  PpoUpdateResult res;
  const Eigen::Index nb = buf.size();
  const int obs_dim = static_cast<int>(buf.obs.rows());
  const int act_dim = static_cast<int>(buf.actions.rows());
  const Eigen::Index M = std::min<Eigen::Index>(options.num_minibatches, nb);
  perm.resize(static_cast<std::size_t>(nb));
  PpoBatchT<S>& sh = sc.batch;
  if (sh.obs.rows() != obs_dim || sh.actions.rows() != act_dim || sh.obs.cols() < nb)
    sh.resize(obs_dim, act_dim, nb);
  if (sc.grads.actor.size() != actor.num_params() || sc.grads.critic.size() != critic.num_params() ||
      sc.grads.log_std.size() != act_dim) {
    sc.grads.actor.resize(actor.num_params());
    sc.grads.critic.resize(critic.num_params());
    sc.grads.log_std.resize(act_dim);
  }
  // Once per update: the rollout in flat sample order with obs converted to S, so the
  // per-epoch shuffle is plain indexed copies (no k / N, k % N, no repeated conversion).
  PpoBatchT<S>& un = sc.unsorted;
  if (un.obs.rows() != obs_dim || un.actions.rows() != act_dim || un.obs.cols() < nb)
    un.resize(obs_dim, act_dim, nb);
  un.obs.leftCols(nb) = buf.obs.leftCols(nb).template cast<S>();
  for (Eigen::Index k = 0; k < nb; ++k) {
    un.advantages[k] = buf.advantage(k);
    un.returns[k] = buf.return_(k);
    un.values[k] = buf.value(k);
  }
  double kl_sum = 0.0, okl_sum = 0.0, cf_sum = 0.0, gn_sum = 0.0;
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    std::iota(perm.begin(), perm.end(), Eigen::Index{0});
    for (Eigen::Index k = nb - 1; k > 0; --k)  // Fisher–Yates with our own Rng
      std::swap(perm[static_cast<std::size_t>(k)],
                perm[rng.uniform_int(static_cast<std::uint64_t>(k + 1))]);
    // One gather per epoch into shuffled order; minibatch m is then columns [b0, b1).
    for (Eigen::Index q = 0; q < nb; ++q) {
      const Eigen::Index s = perm[static_cast<std::size_t>(q)];
      sh.obs.col(q) = un.obs.col(s);
      sh.actions.col(q) = buf.actions.col(s);
      sh.log_probs[q] = buf.log_probs[s];
      sh.advantages[q] = un.advantages[s];
      sh.returns[q] = un.returns[s];
      sh.values[q] = un.values[s];
    }
    for (Eigen::Index m = 0; m < M; ++m) {
      const Eigen::Index b0 = m * nb / M, b1 = (m + 1) * nb / M, B = b1 - b0;
      sc.grads.actor.setZero();
      sc.grads.critic.setZero();
      sc.grads.log_std.setZero();
      const PpoLossTerms lt =
          loss_core<S>(actor, critic, log_std, sh.obs.middleCols(b0, B), sh.actions.middleCols(b0, B),
                       sh.log_probs.segment(b0, B), sh.advantages.segment(b0, B),
                       sh.returns.segment(b0, B), sh.values.segment(b0, B), options, sc.loss,
                       &sc.grads, pool);
      const double gn = clip_gradients(options.max_grad_norm, sc.grads);
      if (!std::isfinite(lt.loss) || !std::isfinite(gn)) {
        res.non_finite = true;
        break;
      }
      actor_and_critic(pool, [&](int i) {
        if (i == 0)
          adam_actor.step(actor.params(), sc.grads.actor);
        else
          adam_critic.step(critic.params(), sc.grads.critic);
      });
      adam_log_std.step(log_std, sc.grads.log_std);
      res.last = lt;
      kl_sum += lt.approx_kl;
      okl_sum += lt.old_approx_kl;
      cf_sum += lt.clip_fraction;
      gn_sum += gn;
      ++res.minibatches;
    }
    if (res.non_finite) break;
    res.epochs_run = epoch + 1;
    if (options.target_kl && res.last.approx_kl > *options.target_kl) break;
  }
  if (res.minibatches > 0) {
    res.approx_kl = kl_sum / res.minibatches;
    res.old_approx_kl = okl_sum / res.minibatches;
    res.clip_fraction = cf_sum / res.minibatches;
    res.grad_norm = gn_sum / res.minibatches;
  }
  return res;
}

// float ← double copy of a net's weights, reusing `dst` when it has the right spec.
void copy_to_float(const Mlp<double>& src, Mlp<float>& dst) {
  if (dst.spec() != src.spec() || dst.num_params() != src.num_params()) dst = Mlp<float>(src.spec());
  dst.params() = src.params().cast<float>();
}

}  // namespace

namespace {
std::atomic<int> g_update_threads{1};
}  // namespace

void set_ppo_update_threads(int threads) {
  if (threads < 1)
    throw ConfigError("PPO update threads: expected an integer >= 1, found " + std::to_string(threads));
  g_update_threads.store(threads, std::memory_order_relaxed);
}

int ppo_update_threads() { return g_update_threads.load(std::memory_order_relaxed); }

PpoUpdateResult ppo_update(GaussianPolicy& policy, const RolloutBuffer& buf, const PpoOptions& options,
                           PpoOptimizer& opt, Rng& rng, PpoUpdateScratch& scratch, int threads) {
  PpoUpdateScratch::Impl& sc = scratch.impl();
  if (buf.size() < 1) return {};
  if (threads < 1)
    throw ConfigError("ppo_update: expected update threads >= 1, found " + std::to_string(threads));
  // Two parts (actor, critic): more threads than that would idle.
  const int use = std::min(threads, 2);
  if (use == 1)
    sc.pool.reset();
  else if (!sc.pool || sc.pool->threads() != use)
    sc.pool = std::make_unique<ShardPool>(use, 2);
  ShardPool* pool = sc.pool.get();
  if (options.update_precision == PpoPrecision::kDouble)
    return update_epochs<double>(policy.actor(), policy.critic(), policy.log_std(), buf, options,
                                 opt.actor, opt.critic, opt.log_std, rng, sc.perm, sc.d, pool);
  copy_to_float(policy.actor(), sc.actor_f);
  copy_to_float(policy.critic(), sc.critic_f);
  const PpoUpdateResult res = update_epochs<float>(sc.actor_f, sc.critic_f, policy.log_std(), buf,
                                                   options, opt.actor_f, opt.critic_f, opt.log_std,
                                                   rng, sc.perm, sc.f, pool);
  // Exact: float → double loses nothing, so the next update's copy_to_float round-trips.
  policy.actor().params() = sc.actor_f.params().cast<double>();
  policy.critic().params() = sc.critic_f.params().cast<double>();
  return res;
}

}  // namespace selfmodel
