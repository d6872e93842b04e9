// fit_self_model: training of deterministic (MSE) and gaussian (NLL) ensemble members, early
// stopping on the hold-out episodes, elite selection; the members' epochs on fit_threads()
// threads.
#include "selfmodel/model/self_model.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <functional>
#include <numeric>
#include <optional>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/fit_threads.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "env/shard_pool.hpp"
#include "model/rollout_loss.hpp"

namespace selfmodel {

using Eigen::Index;
namespace {

Eigen::MatrixXd stack_inputs(const Dataset& d) {
  Eigen::MatrixXd x(d.state_dim() + d.action_dim(), d.num_transitions());
  x.topRows(d.state_dim()) = d.states;
  x.bottomRows(d.action_dim()) = d.actions;
  return x;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Hold-out losses of one member on (X, Y), evaluated in chunks (no allocation beyond ws).
struct HoldoutLoss {
  double mse = 0.0;  ///< MSE of the (mean) prediction, normalised Δs
  double nll = 0.0;  ///< mean Gaussian NLL per value (gaussian members; 0 otherwise)
};

/// `bounds` = [max_logvar; min_logvar] (2S) for a gaussian member, nullptr for a deterministic
/// one.
HoldoutLoss eval_loss(const Mlp<float>& net, const Eigen::VectorXf* bounds,
                      const Eigen::MatrixXf& X, const Eigen::MatrixXf& Y,
                      MlpWorkspace<float>& ws) {
  const Index n = X.cols(), chunk = ws.max_batch(), s = Y.rows();
  HoldoutLoss sum;
  for (Index at = 0; at < n; at += chunk) {
    const Index c = std::min(chunk, n - at);
    const auto out = net.forward(X.middleCols(at, c), ws);
    if (bounds == nullptr) {
      sum.mse += mse_value(out, Y.middleCols(at, c)) * static_cast<double>(c);
    } else {
      sum.mse += mse_value(out.topRows(s), Y.middleCols(at, c)) * static_cast<double>(c);
      sum.nll += gaussian_nll_value(out.topRows(s), out.bottomRows(s), Y.middleCols(at, c),
                                    bounds->head(s), bounds->tail(s)) *
                 static_cast<double>(c);
    }
  }
  return {sum.mse / static_cast<double>(n), sum.nll / static_cast<double>(n)};
}

/// Indices (ascending) of the `e` members of lowest loss (ties: lower index first); all if
/// e = 0.
std::vector<int> choose_elites(const std::vector<double>& loss, int e) {
  std::vector<int> order(loss.size());
  std::iota(order.begin(), order.end(), 0);
  if (e <= 0 || e >= static_cast<int>(loss.size())) return order;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return loss[static_cast<std::size_t>(a)] < loss[static_cast<std::size_t>(b)];
  });
  order.resize(static_cast<std::size_t>(e));
  std::sort(order.begin(), order.end());
  return order;
}

struct MemberState {
  Mlp<float> net, best;
  Adam<float> adam;
  Eigen::VectorXf bounds, best_bounds;  // gaussian: [max_logvar; min_logvar] (2S)
  Adam<float> bounds_adam;
  Rng rng{0};
  std::vector<Index> idx;
  double best_loss = std::numeric_limits<double>::infinity();
  // best_epoch: 1-based epoch of the kept weights, negative for an epoch of the multi-step phase.
  int best_epoch = 0, epochs = 0, rollout_epochs = 0, since_best = 0;
  bool active = true;
  std::string stop_reason = "max_epochs";
};

// The buffers of one member's epoch, one set per thread. Every use writes them before reading,
// so which thread (and which earlier member) used them never changes what a member computes.
struct MemberScratch {
  MlpWorkspace<float> ws;
  Eigen::MatrixXf xb, yb, dyb;
  Eigen::VectorXf grad, bounds_grad;
  std::optional<rollout::RolloutWorkspace<float>> train_ws, sel_ws;
};

std::atomic<int> g_fit_threads{1};

}  // namespace

void set_fit_threads(int threads) {
  if (threads < 1)
    throw ConfigError("self-model fit threads: expected an integer >= 1, found " + std::to_string(threads));
  g_fit_threads.store(threads, std::memory_order_relaxed);
}

int fit_threads() { return g_fit_threads.load(std::memory_order_relaxed); }

DatasetSplit split_for_fit(const Dataset& data, const SelfModelOptions& options,
                           std::uint64_t seed) {
  options.validate();
  data.validate("training data");
  if (options.transitions > data.num_transitions())
    throw ConfigError("model.transitions = " + std::to_string(options.transitions) +
                      " but the dataset holds only " + std::to_string(data.num_transitions()) +
                      " transitions");
  const Dataset used =
      options.transitions > 0 ? data.first_transitions(options.transitions) : data;
  Rng split_rng = Rng(seed).derive("model").derive("split");
  return split_by_episode(used, options.holdout_fraction, split_rng);
}

SelfModel fit_self_model(const Dataset& data, const SelfModelOptions& options, std::uint64_t seed,
                         const ProgressCallback& progress, FitSummary* summary) {
  return fit_self_model(split_for_fit(data, options, seed), options, seed, progress, summary);
}

SelfModel fit_self_model(const DatasetSplit& split, const SelfModelOptions& options,
                         std::uint64_t seed, const ProgressCallback& progress,
                         FitSummary* summary) {
  const double t0 = now_seconds();
  const std::clock_t c0 = std::clock();
  options.validate();
  const Dataset& tr = split.train;
  const Dataset& ho = split.holdout;
  tr.validate("training split");
  ho.validate("hold-out split");
  if (ho.state_dim() != tr.state_dim() || ho.action_dim() != tr.action_dim() ||
      ho.layout_signature != tr.layout_signature)
    throw ConfigError("fit_self_model: training and hold-out splits differ in shape or layout");
  const int s = tr.state_dim(), a = tr.action_dim();
  const Index n = tr.num_transitions();

  SelfModel model;
  model.state_dim_ = s;
  model.action_dim_ = a;
  model.layout_signature_ = tr.layout_signature;
  model.robot_ = tr.robot;
  model.state_names_ = tr.state_names;
  model.action_names_ = tr.action_names;
  model.control_dt_ = tr.control_dt;

  // Normalisers from the training split only (the hold-out stays unseen).
  const Eigen::MatrixXd xin = stack_inputs(tr);
  const Eigen::MatrixXd dy = tr.next_states - tr.states;
  model.input_norm_ = RunningMeanStd(s + a, options.input_eps);
  model.input_norm_.update(xin);
  model.input_norm_.set_frozen(true);
  model.target_norm_ = RunningMeanStd(s, options.target_eps);
  model.target_norm_.update(dy);
  model.target_norm_.set_frozen(true);
  model.refresh_cache();

  auto normalised = [](const RunningMeanStd& norm, const Eigen::MatrixXd& m) {
    Eigen::MatrixXd y(m.rows(), m.cols());
    norm.normalize(m, y);
    return Eigen::MatrixXf(y.cast<float>());
  };
  const Eigen::MatrixXf X = normalised(model.input_norm_, xin);
  const Eigen::MatrixXf Y = normalised(model.target_norm_, dy);
  const Eigen::MatrixXf Xh = normalised(model.input_norm_, stack_inputs(ho));
  const Eigen::MatrixXf Yh = normalised(model.target_norm_, Eigen::MatrixXd(ho.next_states - ho.states));

  std::vector<int> sizes;
  sizes.push_back(s + a);
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(s);
  const bool gaussian = options.member == MemberType::kGaussian;
  if (gaussian) sizes.back() = 2 * s;  // mean and raw log-variance heads
  const MlpSpec spec(sizes, options.activation, Activation::kIdentity);
  const int k_count = options.ensemble;
  const Index batch = std::min<Index>(options.batch_size, n);
  const int max_epochs = static_cast<int>(
      std::min<Index>(options.max_epochs, (options.max_samples + n - 1) / n));
  AdamOptions adam_opts;
  adam_opts.lr = options.lr;
  adam_opts.weight_decay = options.weight_decay;
  std::vector<MemberState> members(static_cast<std::size_t>(k_count));
  const Rng member_root = Rng(seed).derive("model").derive("member");
  for (int k = 0; k < k_count; ++k) {
    MemberState& m = members[static_cast<std::size_t>(k)];
    m.rng = member_root.derive(static_cast<std::uint64_t>(k));
    m.net = Mlp<float>(spec, m.rng);
    m.best = m.net;
    m.adam = Adam<float>(m.net.num_params(), adam_opts);
    if (gaussian) {
      m.bounds.resize(2 * s);
      m.bounds.head(s).setConstant(static_cast<float>(kGaussianMaxLogvarInit));
      m.bounds.tail(s).setConstant(static_cast<float>(kGaussianMinLogvarInit));
      m.best_bounds = m.bounds;
      AdamOptions bound_opts = adam_opts;
      bound_opts.weight_decay = 0.0;  // the bounds have their own penalty
      m.bounds_adam = Adam<float>(2 * s, bound_opts);
    }
    m.idx.resize(static_cast<std::size_t>(n));
    if (options.bootstrap && k_count > 1) {
      for (auto& i : m.idx) i = static_cast<Index>(m.rng.uniform_int(static_cast<std::uint64_t>(n)));
    } else {
      std::iota(m.idx.begin(), m.idx.end(), Index{0});
    }
  }

  // Multi-step training and selection (deterministic members; SelfModelOptions::validate).
  const int horizon = options.rollout_loss.horizon, h_sel = options.selection_horizon;
  const bool multi = horizon > 1;
  rollout::Normalisers<float> norms;
  rollout::RolloutData<float> rd_train, rd_hold;
  if (multi || h_sel > 1) norms = rollout::Normalisers<float>::from(model.input_norm_, model.target_norm_, s);
  if (h_sel > 1) rd_hold = rollout::make_rollout_data<float>(ho, Xh);
  if (multi) rd_train = rollout::make_rollout_data<float>(tr, X);

  // Members train in parallel, one epoch of every active member per round (a fixed partition
  // with stealing; each member's result depends only on its own state and stream, never on the
  // scratch's earlier contents, so the scratch is per thread: at H_sel = 25 one is ~100 MB).
  const int threads = std::min(fit_threads(), k_count);
  std::optional<ShardPool> pool;
  if (threads > 1) pool.emplace(threads, k_count);
  std::vector<MemberScratch> scratch;
  scratch.reserve(static_cast<std::size_t>(threads));
  for (int k = 0; k < threads; ++k) {
    MemberScratch& sc = scratch.emplace_back(MemberScratch{
        MlpWorkspace<float>(spec, std::max<Index>(batch, 1024)), Eigen::MatrixXf(s + a, batch),
        Eigen::MatrixXf(s, batch), Eigen::MatrixXf(spec.output_dim(), batch),
        Eigen::VectorXf(spec.num_params()), Eigen::VectorXf(gaussian ? 2 * s : 0), {}, {}});
    if (h_sel > 1) sc.sel_ws.emplace(spec, s, h_sel, 1024);
    if (multi) sc.train_ws.emplace(spec, s, horizon, batch);
  }
  // fn(member k, scratch of the thread that runs it).
  auto for_each_member = [&](const auto& fn) {
    if (pool)
      pool->run([&](int k, int thread) { fn(k, scratch[static_cast<std::size_t>(thread)]); });
    else
      for (int k = 0; k < k_count; ++k) fn(k, scratch.front());
  };
  // The hold-out loss that early stopping and the elites use.
  // Windows start at every hold-out transition up to 2000 windows, every k-th beyond (k fixed by
  // the hold-out size alone).
  const int sel_stride = static_cast<int>(std::max<Index>(1, ho.num_transitions() / 2000));
  // One-step warm start of a multi-step fit selected on the one-step MSE (warm_start_selection).
  bool one_step_selection = false;
  auto selection_loss = [&](const MemberState& m, MemberScratch& sc) {
    if (h_sel > 1 && !one_step_selection)
      return rollout::open_loop_error(m.net, rd_hold, norms, h_sel, sel_stride, *sc.sel_ws);
    const HoldoutLoss hl = eval_loss(m.net, gaussian ? &m.bounds : nullptr, Xh, Yh, sc.ws);
    return gaussian ? hl.nll : hl.mse;
  };
  const float noise = static_cast<float>(options.input_noise);

  // One epoch of the one-step loss for member m; returns the mean training loss.
  auto one_step_epoch = [&](MemberState& m, MemberScratch& sc) {
    MlpWorkspace<float>& ws = sc.ws;
    Eigen::MatrixXf &xb = sc.xb, &yb = sc.yb, &dyb = sc.dyb;
    Eigen::VectorXf &grad = sc.grad, &bounds_grad = sc.bounds_grad;
    double loss_sum = 0.0;
    for (Index at = 0; at < n; at += batch) {
      const Index c = std::min(batch, n - at);
      for (Index j = 0; j < c; ++j) {
        const Index src = m.idx[static_cast<std::size_t>(at + j)];
        xb.col(j) = X.col(src);
        yb.col(j) = Y.col(src);
      }
      if (noise > 0)
        for (Index j = 0; j < c; ++j)
          for (Index r = 0; r < xb.rows(); ++r) xb(r, j) += noise * static_cast<float>(m.rng.normal());
      const auto out = m.net.forward(xb.leftCols(c), ws);
      if (gaussian) {
        auto d_out = dyb.leftCols(c);
        loss_sum += gaussian_nll_loss(out.topRows(s), out.bottomRows(s), yb.leftCols(c),
                                      m.bounds.head(s), m.bounds.tail(s),
                                      kGaussianBoundPenalty, d_out.topRows(s),
                                      d_out.bottomRows(s), bounds_grad.head(s),
                                      bounds_grad.tail(s)) *
                    static_cast<double>(c);
      } else {
        loss_sum += mse_loss(out, yb.leftCols(c), dyb.leftCols(c)) * static_cast<double>(c);
      }
      grad.setZero();
      m.net.backward(ws, dyb.leftCols(c), grad);
      if (options.grad_clip > 0.0) {
        if (gaussian)
          clip_grad_norm_if_over(options.grad_clip, grad, bounds_grad);
        else
          clip_grad_norm_if_over(options.grad_clip, grad);
      }
      m.adam.step(m.net.params(), grad);
      if (gaussian) m.bounds_adam.step(m.bounds, bounds_grad);
    }
    return loss_sum / static_cast<double>(n);
  };
  // One epoch of the H-step loss: ⌈N/H⌉ windows starting at the first of the member's shuffled
  // (bootstrap) transitions, so that an epoch costs about as many network steps as a one-step
  // epoch (N) and the multi-step phase's patience counts in the same units.
  static_assert(sizeof(Index) == sizeof(std::int64_t), "window starts are passed as int64");
  const Index windows = (n + horizon - 1) / horizon;
  auto rollout_epoch = [&](MemberState& m, MemberScratch& sc) {
    double loss_sum = 0.0;
    Eigen::VectorXf& grad = sc.grad;
    for (Index at = 0; at < windows; at += batch) {
      const Index c = std::min(batch, windows - at);
      grad.setZero();
      loss_sum += rollout::rollout_loss<float>(m.net, rd_train, norms,
                                        reinterpret_cast<const std::int64_t*>(m.idx.data() + at), c, horizon,
                                        options.rollout_loss.decay, options.input_noise, &m.rng, *sc.train_ws, grad) *
                  static_cast<double>(c);
      if (options.grad_clip > 0.0) clip_grad_norm_if_over(options.grad_clip, grad);
      m.adam.step(m.net.params(), grad);
    }
    return loss_sum / static_cast<double>(windows);
  };
  // Epochs of one phase: every active member trains an epoch, is scored on the hold-out
  // selection loss, keeps its best weights and stops after `patience` epochs without a gain.
  auto run_phase = [&](const std::function<double(MemberState&, MemberScratch&)>& epoch_fn, bool rollout_phase,
                       const char* stage) {
    struct EpochResult {
      double train = 0.0, best = 0.0;
      bool trained = false, finite = false;
    };
    std::vector<EpochResult> results(static_cast<std::size_t>(k_count));
    for (int epoch = 1; epoch <= max_epochs; ++epoch) {
      for_each_member([&](int k, MemberScratch& sc) {
        MemberState& m = members[static_cast<std::size_t>(k)];
        EpochResult& r = results[static_cast<std::size_t>(k)];
        r = EpochResult{};
        if (!m.active) return;
        r.trained = true;
        // Fisher-Yates shuffle of this member's (bootstrap) indices with its own stream.
        for (Index i = n - 1; i > 0; --i)
          std::swap(m.idx[static_cast<std::size_t>(i)],
                    m.idx[static_cast<std::size_t>(m.rng.uniform_int(static_cast<std::uint64_t>(i + 1)))]);
        r.train = epoch_fn(m, sc);
        (rollout_phase ? m.rollout_epochs : m.epochs) = epoch;
        const double h = selection_loss(m, sc);
        if (!std::isfinite(h)) {
          m.active = false;
          m.stop_reason = "non_finite";
          return;
        }
        if (h < m.best_loss) {
          m.best_loss = h;
          m.best_epoch = rollout_phase ? -epoch : epoch;
          m.best.params() = m.net.params();
          if (gaussian) m.best_bounds = m.bounds;
          m.since_best = 0;
        } else if (++m.since_best >= options.patience) {
          m.active = false;
          m.stop_reason = "patience";
        }
        r.finite = true;
        r.best = m.best_loss;
      });
      // The epoch's means, summed in member order whatever the threads.
      double train_sum = 0.0, hold_sum = 0.0;
      int active = 0;
      for (const EpochResult& r : results) {
        if (!r.trained) continue;
        ++active;
        train_sum += r.train;
        if (r.finite) hold_sum += r.best;
      }
      if (active == 0) break;
      report_progress(progress, {stage, epoch, max_epochs, "epochs",
                                 {{"train", train_sum / active}, {"holdout", hold_sum / active}}});
      bool any = false;
      for (const MemberState& m : members) any = any || m.active;
      if (!any) break;
    }
  };
  one_step_selection = multi && options.rollout_loss.warm_start_selection == WarmStartSelection::kOneStep;
  if (!multi || options.rollout_loss.warm_start) run_phase(one_step_epoch, false, "fit");
  if (multi) {
    // Continue from each member's best one-step weights (or its initialisation), with a fresh
    // optimiser; the one-step weights stay the best until an H-step epoch beats them.
    const bool rescore = one_step_selection;
    one_step_selection = false;
    for_each_member([&](int k, MemberScratch& sc) {
      MemberState& m = members[static_cast<std::size_t>(k)];
      if (m.best_epoch != 0) m.net.params() = m.best.params();
      if (rescore && m.best_epoch != 0) m.best_loss = selection_loss(m, sc);  // the warm start on H_sel
      m.adam = Adam<float>(m.net.num_params(), adam_opts);
      m.active = m.stop_reason != "non_finite";
      m.since_best = 0;
      m.stop_reason = "max_epochs";
    });
    run_phase(rollout_epoch, true, "fit_rollout");
  }
  std::vector<double> best_losses;
  for (MemberState& m : members) {
    if (m.best_epoch == 0 && !std::isfinite(m.best_loss))
      throw Error("fit_self_model: member training produced only non-finite hold-out losses");
    best_losses.push_back(m.best_loss);
  }
  const std::vector<int> kept = choose_elites(best_losses, options.elites);
  model.member_type_ = options.member;
  for (int k : kept) {
    const MemberState& m = members[static_cast<std::size_t>(k)];
    model.members_.push_back(m.best);
    if (gaussian) {
      model.max_logvar_.push_back(m.best_bounds.head(s));
      model.min_logvar_.push_back(m.best_bounds.tail(s));
    }
  }

  // The ensemble's hold-out loss (mean of the kept members in normalised units).
  Eigen::MatrixXf acc = Eigen::MatrixXf::Zero(s, Xh.cols());
  MlpWorkspace<float>& ws = scratch.front().ws;
  {
    const Index chunk = ws.max_batch();
    for (const Mlp<float>& net : model.members_)
      for (Index at = 0; at < Xh.cols(); at += chunk) {
        const Index c = std::min(chunk, Xh.cols() - at);
        acc.middleCols(at, c) += net.forward(Xh.middleCols(at, c), ws).topRows(s);
      }
    acc /= static_cast<float>(model.members_.size());
  }
  if (summary) {
    FitSummary& sm = *summary;
    sm = FitSummary{};
    sm.train_transitions = n;
    sm.holdout_transitions = ho.num_transitions();
    sm.transitions = n + ho.num_transitions();
    sm.train_episodes = split.train_episodes;
    sm.holdout_episodes = split.holdout_episodes;
    for (const MemberState& m : members) {
      sm.epochs.push_back(m.epochs);
      sm.best_epoch.push_back(m.best_epoch);
      sm.best_holdout_loss.push_back(m.best_loss);
      sm.best_holdout_mse.push_back(gaussian || h_sel > 1
                                        ? eval_loss(m.best, gaussian ? &m.best_bounds : nullptr, Xh, Yh, ws).mse
                                        : m.best_loss);
      sm.stop_reason.push_back(m.stop_reason);
    }
    sm.loss = h_sel > 1 ? "open_loop" : (gaussian ? "nll" : "mse");
    sm.selection_horizon = h_sel;
    if (multi)
      for (const MemberState& m : members) sm.rollout_epochs.push_back(m.rollout_epochs);
    sm.elites = kept;
    sm.ensemble_holdout_loss = mse_value(acc, Yh);
    sm.seconds = now_seconds() - t0;
    sm.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  nlohmann::json opts = to_json(options);
  // Keys added with gaussian members are written only when not at their defaults, so that a
  // deterministic fit's file keeps the bytes it had before they existed.
  if (options.member == MemberType::kDeterministic) opts.erase("member");
  if (options.elites == 0) opts.erase("elites");
  if (options.rollout_loss.horizon == 1) opts.erase("rollout_loss");
  if (options.input_noise == 0.0) opts.erase("input_noise");
  if (options.selection_horizon == 1) opts.erase("selection_horizon");
  model.info_ = {{"seed", seed}, {"options", opts}};
  return model;
}

}  // namespace selfmodel
