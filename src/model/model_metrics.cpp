#include "selfmodel/model/model_metrics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/stats.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/nn/loss.hpp"

namespace selfmodel {

using Eigen::Index;

LinearDynamics LinearDynamics::fit(const Dataset& train, const SelfModel& model, double ridge) {
  model.check_layout(train.layout_signature, "training data");
  LinearDynamics lin;
  lin.in_mean_ = model.input_normalizer().mean();
  lin.in_inv_std_ = model.input_normalizer().stddev().cwiseInverse();
  lin.dy_mean_ = model.target_normalizer().mean();
  lin.dy_std_ = model.target_normalizer().stddev();
  const int s = train.state_dim(), a = train.action_dim();
  const Index n = train.num_transitions();
  Eigen::MatrixXd z(s + a + 1, n);
  z.topRows(s) = train.states;
  z.middleRows(s, a) = train.actions;
  z.topRows(s + a) = ((z.topRows(s + a).colwise() - lin.in_mean_).array().colwise() *
                      lin.in_inv_std_.array()).matrix();
  z.row(s + a).setOnes();
  const Eigen::MatrixXd y =
      (((train.next_states - train.states).colwise() - lin.dy_mean_).array().colwise() /
       lin.dy_std_.array()).matrix();
  Eigen::MatrixXd gram = z * z.transpose();
  gram.diagonal().array() += ridge * static_cast<double>(n);
  // W = Y Zᵀ (Z Zᵀ + λI)⁻¹, solved as (Z Zᵀ + λI) Wᵀ = Z Yᵀ.
  lin.w_ = gram.ldlt().solve(z * y.transpose()).transpose();
  return lin;
}

Eigen::MatrixXd LinearDynamics::predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                        const Eigen::Ref<const Eigen::MatrixXd>& actions) const {
  const Index s = states.rows(), a = actions.rows();
  if (s + a + 1 != w_.cols() || states.cols() != actions.cols())
    throw ConfigError("LinearDynamics::predict: shape mismatch");
  Eigen::MatrixXd z(s + a, states.cols());
  z.topRows(s) = states;
  z.bottomRows(a) = actions;
  z = ((z.colwise() - in_mean_).array().colwise() * in_inv_std_.array()).matrix();
  Eigen::MatrixXd y = w_.leftCols(s + a) * z;
  y.colwise() += w_.col(s + a);
  return states + ((y.array().colwise() * dy_std_.array()).colwise() + dy_mean_.array()).matrix();
}

std::vector<double> midranks(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && x[order[j]] == x[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 … j
    for (std::size_t k = i; k < j; ++k) r[order[k]] = rank;
    i = j;
  }
  return r;
}

double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw ConfigError("spearman_correlation: " + std::to_string(x.size()) + " and " +
                      std::to_string(y.size()) + " values");
  const std::size_t n = x.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> rx = midranks(x), ry = midranks(y);
  const double mean = 0.5 * static_cast<double>(n + 1);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx == 0.0 || syy == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return sxy / std::sqrt(sxx * syy);
}

double roc_auc(const std::vector<double>& score, const std::vector<std::uint8_t>& positive) {
  if (score.size() != positive.size())
    throw ConfigError("roc_auc: " + std::to_string(score.size()) + " scores and " +
                      std::to_string(positive.size()) + " labels");
  const std::vector<double> r = midranks(score);
  double rank_sum = 0.0, n_pos = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (positive[i] != 0) {
      rank_sum += r[i];
      n_pos += 1.0;
    }
  const double n_neg = static_cast<double>(r.size()) - n_pos;
  if (n_pos == 0.0 || n_neg == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (rank_sum - n_pos * (n_pos + 1.0) / 2.0) / (n_pos * n_neg);
}

nlohmann::json UncertaintyMetrics::to_json() const {
  return {{"units", "normalised s'-s (each value / its training std)"},
          {"probabilistic", probabilistic},
          {"member_nll", member_nll},
          {"nll_mixture", nll_mixture},
          {"nll_moment_matched", nll_moment_matched},
          {"coverage_1sigma", coverage_1sigma},
          {"coverage_2sigma", coverage_2sigma},
          {"disagreement_error_spearman", disagreement_error_spearman},
          {"disagreement_error_auc", disagreement_error_auc},
          {"mean_disagreement", mean_disagreement},
          {"mean_error", mean_error}};
}

namespace {

/// UncertaintyMetrics of `model` on every transition of `d` (chunks of `chunk` columns).
UncertaintyMetrics uncertainty_metrics(const SelfModel& model, const Dataset& d, Index chunk) {
  const int s = model.state_dim();
  const std::size_t k_count = static_cast<std::size_t>(model.ensemble_size());
  const Index n = d.num_transitions();
  const Eigen::VectorXd dy_mean = model.target_normalizer().mean();
  const Eigen::VectorXd dy_std = model.target_normalizer().stddev();
  UncertaintyMetrics u;
  u.probabilistic = model.probabilistic();
  PredictWorkspace ws;
  model.prepare(ws, chunk);
  MemberPredictions mp;
  Eigen::VectorXd dis(chunk);
  std::vector<double> disagreement(static_cast<std::size_t>(n)), error(static_cast<std::size_t>(n));
  std::vector<double> member_nll(k_count, 0.0);
  double nll_mix = 0.0, nll_mm = 0.0, in1 = 0.0, in2 = 0.0;
  std::vector<double> log_terms(k_count);
  for (Index at = 0; at < n; at += chunk) {
    const Index c = std::min(chunk, n - at);
    model.predict_members(d.states.middleCols(at, c), d.actions.middleCols(at, c), mp, ws);
    max_pairwise_disagreement(mp, dis.head(c));
    for (Index j = 0; j < c; ++j) {
      const Index t = at + j;
      double err2 = 0.0;
      for (int i = 0; i < s; ++i) {
        const double y = (d.next_states(i, t) - d.states(i, t) - dy_mean[i]) / dy_std[i];
        double sum = 0.0, sq = 0.0, var_within = 0.0;
        for (std::size_t k = 0; k < k_count; ++k) {
          const double mu = mp.mean[k](i, j);
          sum += mu;
          sq += mu * mu;
          const double sd = mp.stddev[k](i, j);
          var_within += sd * sd;
        }
        const double kd = static_cast<double>(k_count);
        const double mean = sum / kd;
        const double var = var_within / kd + std::max(sq / kd - mean * mean, 0.0);
        const double e = y - mean;
        err2 += e * e;
        const double sd_total = std::sqrt(var);
        if (std::abs(e) <= sd_total) in1 += 1.0;
        if (std::abs(e) <= 2.0 * sd_total) in2 += 1.0;
        if (!u.probabilistic) continue;
        nll_mm += 0.5 * (e * e / var + std::log(var)) + kHalfLog2Pi;
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < k_count; ++k) {
          const double sd = mp.stddev[k](i, j);
          const double r = y - static_cast<double>(mp.mean[k](i, j));
          const double lv = 2.0 * std::log(sd);
          const double nll = 0.5 * (r * r / (sd * sd) + lv) + kHalfLog2Pi;
          member_nll[k] += nll;
          log_terms[k] = -nll;
          top = std::max(top, -nll);
        }
        double acc = 0.0;
        for (double l : log_terms) acc += std::exp(l - top);
        nll_mix -= top + std::log(acc / kd);
      }
      error[static_cast<std::size_t>(t)] = std::sqrt(err2);
      disagreement[static_cast<std::size_t>(t)] = dis[j];
    }
  }
  const double values = static_cast<double>(n) * s;
  u.coverage_1sigma = in1 / values;
  u.coverage_2sigma = in2 / values;
  if (u.probabilistic) {
    for (double& v : member_nll) v /= values;
    u.member_nll = member_nll;
    u.nll_mixture = nll_mix / values;
    u.nll_moment_matched = nll_mm / values;
  }
  double dsum = 0.0, esum = 0.0;
  for (Index t = 0; t < n; ++t) {
    dsum += disagreement[static_cast<std::size_t>(t)];
    esum += error[static_cast<std::size_t>(t)];
  }
  u.mean_disagreement = dsum / static_cast<double>(n);
  u.mean_error = esum / static_cast<double>(n);
  u.disagreement_error_spearman = spearman_correlation(disagreement, error);
  const double error_median = median(error);
  std::vector<std::uint8_t> large(error.size());
  for (std::size_t t = 0; t < error.size(); ++t) large[t] = error[t] > error_median ? 1 : 0;
  u.disagreement_error_auc = roc_auc(disagreement, large);
  return u;
}

using StepFn = std::function<void(const Eigen::MatrixXd& s, const Eigen::MatrixXd& a,
                                  Eigen::MatrixXd& next, Eigen::MatrixXd* spread)>;

struct Start {
  Index t0;   // first transition
  int length;  // steps available (≤ max horizon)
};

/// Open-loop rollouts from `starts` (sorted by length, longest first) with `step`; adds the
/// per-horizon MSE in σ_s units (and disagreement if requested) into `mse` / `dis`.
void rollout(const Dataset& d, const std::vector<Start>& starts, const std::vector<int>& horizons,
             const Eigen::VectorXd& inv_std, const StepFn& step, std::vector<double>& mse,
             std::vector<std::vector<double>>& mse_per_channel, std::vector<double>* dis,
             std::vector<double>* curve) {
  const int s = d.state_dim(), a = d.action_dim();
  const int h_max = *std::max_element(horizons.begin(), horizons.end());
  const Index n = static_cast<Index>(starts.size());
  Eigen::MatrixXd cur(s, n), act(a, n), next(s, n), spread(s, n);
  for (Index j = 0; j < n; ++j) cur.col(j) = d.states.col(starts[static_cast<std::size_t>(j)].t0);
  // Horizons no episode reaches stay NaN (null in JSON), not a misleading 0.
  mse.assign(horizons.size(), std::numeric_limits<double>::quiet_NaN());
  mse_per_channel.assign(horizons.size(),
                         std::vector<double>(static_cast<std::size_t>(s),
                                             std::numeric_limits<double>::quiet_NaN()));
  if (dis) dis->assign(horizons.size(), std::numeric_limits<double>::quiet_NaN());
  if (curve) curve->assign(static_cast<std::size_t>(h_max), std::numeric_limits<double>::quiet_NaN());
  Index active = n;
  for (int h = 1; h <= h_max; ++h) {
    while (active > 0 && starts[static_cast<std::size_t>(active - 1)].length < h) --active;
    if (active == 0) break;
    for (Index j = 0; j < active; ++j)
      act.col(j) = d.actions.col(starts[static_cast<std::size_t>(j)].t0 + h - 1);
    Eigen::MatrixXd cs = cur.leftCols(active), ca = act.leftCols(active), nx(s, active),
                    sp(s, active);
    step(cs, ca, nx, dis ? &sp : nullptr);
    cur.leftCols(active) = nx;
    if (curve) {
      double sum = 0.0;
      for (Index j = 0; j < active; ++j) {
        const auto real = d.next_states.col(starts[static_cast<std::size_t>(j)].t0 + h - 1);
        sum += ((nx.col(j) - real).array() * inv_std.array()).square().sum();
      }
      (*curve)[static_cast<std::size_t>(h) - 1] = sum / static_cast<double>(active * s);
    }
    for (std::size_t hi = 0; hi < horizons.size(); ++hi) {
      if (horizons[hi] != h) continue;
      double dsum = 0.0;
      Eigen::ArrayXd per = Eigen::ArrayXd::Zero(s);
      for (Index j = 0; j < active; ++j) {
        const auto real = d.next_states.col(starts[static_cast<std::size_t>(j)].t0 + h - 1);
        per += ((nx.col(j) - real).array() * inv_std.array()).square();
        if (dis) dsum += (sp.col(j).array() * inv_std.array()).square().sum();
      }
      per /= static_cast<double>(active);
      mse[hi] = per.mean();
      mse_per_channel[hi].assign(per.data(), per.data() + s);
      if (dis) (*dis)[hi] = dsum / static_cast<double>(active * s);
    }
  }
}

// The model's next-state predictions (S x T) for every transition of `d`, in chunks of `chunk`
// columns (`ws` prepared for them): the ensemble mean, or with `draws` one member drawn per column.
Eigen::MatrixXd predict_transitions(const SelfModel& model, const Dataset& d, Index chunk, PredictWorkspace& ws,
                                    Rng* draws) {
  Eigen::MatrixXd pred(d.state_dim(), d.num_transitions());
  for (Index at = 0; at < d.num_transitions(); at += chunk) {
    const Index c = std::min(chunk, d.num_transitions() - at);
    model.predict(d.states.middleCols(at, c), d.actions.middleCols(at, c), pred.middleCols(at, c), ws,
                  draws ? PredictMode::kRandomMember : PredictMode::kMean, 0, draws);
  }
  return pred;
}

void one_step(const Dataset& d, const Eigen::MatrixXd& pred, const Eigen::VectorXd& dy_std,
              PredictorErrors& out) {
  const Eigen::ArrayXXd e =
      ((pred - d.next_states).array().colwise() / dy_std.array()).square();
  const Eigen::VectorXd per = e.rowwise().mean().matrix();
  out.one_step_mse_per_channel.assign(per.data(), per.data() + per.size());
  out.one_step_mse = per.mean();
}

nlohmann::json by_name(const std::vector<double>& v, const std::vector<std::string>& names) {
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) per[names[i]] = v[i];
  return per;
}

nlohmann::json errors_json(const PredictorErrors& e, const std::vector<std::string>& names) {
  nlohmann::json open = nlohmann::json::array();
  for (const auto& v : e.open_loop_mse_per_channel) open.push_back(by_name(v, names));
  return {{"one_step_mse", e.one_step_mse},
          {"one_step_mse_per_channel", by_name(e.one_step_mse_per_channel, names)},
          {"open_loop_mse", e.open_loop_mse},
          {"open_loop_mse_per_channel", open}};
}

}  // namespace

int trusted_horizon(const std::vector<double>& model_curve, const std::vector<double>& linear_curve,
                    double fraction) {
  if (model_curve.size() != linear_curve.size())
    throw ConfigError("trusted_horizon: the model's and the linear model's curves differ in length");
  int h = 0;
  for (std::size_t i = 0; i < model_curve.size(); ++i) {
    const double e = model_curve[i];
    if (!(e < fraction) || !(e < linear_curve[i])) break;  // NaN (no start reached it) stops too
    h = static_cast<int>(i) + 1;
  }
  return h;
}

int measure_trusted_horizon(const SelfModel& model, const DatasetSplit& split, const MetricsOptions& options) {
  return evaluate_self_model(model, split.train, split.holdout, options).trusted_horizon;
}

nlohmann::json ModelMetrics::to_json() const {
  nlohmann::json j = {{"units",
           {{"one_step_mse", "mean over values of ((predicted - real) / std of s'-s)^2"},
            {"open_loop_mse", "mean over values of ((predicted - real) / std of s)^2 after H steps"},
            {"disagreement", "mean over values of the across-member variance / var of s"}}},
          {"transitions", transitions},
          {"episodes", episodes},
          {"horizons", horizons},
          {"open_loop_starts", open_loop_starts},
          {"model", errors_json(model, state_names)},
          {"no_change", errors_json(no_change, state_names)},
          {"linear", errors_json(linear, state_names)},
          {"disagreement", disagreement},
          {"uncertainty", uncertainty.to_json()},
          {"trusted_horizon",
           {{"h_star", trusted_horizon},
            {"fraction", trusted_fraction},
            {"rule", "largest H with the model's open-loop error below fraction and below the linear model's at "
                     "every step 1..H"},
            {"model_curve", model_curve},
            {"linear_curve", linear_curve}}}};
  // Written only when computed, so that default metrics files keep their keys.
  if (model_clipped) j["model_clipped"] = errors_json(*model_clipped, state_names);
  if (linear_clipped) j["linear_clipped"] = errors_json(*linear_clipped, state_names);
  if (model_random_member) j["model_random_member"] = errors_json(*model_random_member, state_names);
  if (model_random_member_clipped)
    j["model_random_member_clipped"] = errors_json(*model_random_member_clipped, state_names);
  return j;
}

ModelMetrics evaluate_self_model(const SelfModel& model, const Dataset& train, const Dataset& eval,
                                 const MetricsOptions& options) {
  model.check_layout(eval.layout_signature, "evaluation data");
  model.check_layout(train.layout_signature, "training data");
  eval.validate("evaluation data");
  if (options.horizons.empty()) throw ConfigError("metrics.horizons: expected at least one H");
  validate(options, "metrics");
  const int s = model.state_dim();
  ModelMetrics m;
  m.horizons = options.horizons;
  m.state_names = model.state_names();
  m.transitions = eval.num_transitions();
  m.episodes = eval.num_episodes();
  const Eigen::VectorXd dy_std = model.target_normalizer().stddev();
  const Eigen::VectorXd s_inv_std = model.input_normalizer().stddev().head(s).cwiseInverse();
  const LinearDynamics lin = LinearDynamics::fit(train, model);

  // One-step errors over every transition (chunks keep the workspace small).
  PredictWorkspace ws;
  const Index chunk = 1024;
  model.prepare(ws, chunk);
  one_step(eval, predict_transitions(model, eval, chunk, ws, nullptr), dy_std, m.model);
  one_step(eval, eval.states, dy_std, m.no_change);
  one_step(eval, lin.predict(eval.states, eval.actions), dy_std, m.linear);
  m.uncertainty = uncertainty_metrics(model, eval, chunk);
  // Random-member draws: fixed streams, one for the one-step errors and one for each rollout (the
  // clipped rollout draws the same members as the unclipped one).
  const Rng member_draws = Rng(0).derive("metrics.random_member");
  if (options.random_member_rollouts) {
    Rng draws = member_draws.derive("one_step");
    m.model_random_member.emplace();
    one_step(eval, predict_transitions(model, eval, chunk, ws, &draws), dy_std, *m.model_random_member);
  }

  // Open-loop rollouts.
  const int h_max = *std::max_element(options.horizons.begin(), options.horizons.end());
  std::vector<Start> starts;
  for (int e = 0; e < eval.num_episodes(); ++e)
    for (Index t = 0; t < eval.episode_length(e); t += options.start_stride)
      starts.push_back({eval.episode_begin[static_cast<std::size_t>(e)] + t,
                        static_cast<int>(std::min<Index>(h_max, eval.episode_length(e) - t))});
  std::stable_sort(starts.begin(), starts.end(),
                   [](const Start& x, const Start& y) { return x.length > y.length; });
  for (int h : options.horizons)
    m.open_loop_starts.push_back(std::count_if(
        starts.begin(), starts.end(), [h](const Start& st) { return st.length >= h; }));
  model.prepare(ws, static_cast<Index>(starts.size()));
  rollout(eval, starts, options.horizons, s_inv_std,
          [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx,
              Eigen::MatrixXd* sp) { model.predict_with_spread(cs, ca, nx, *sp, ws); },
          m.model.open_loop_mse, m.model.open_loop_mse_per_channel, &m.disagreement, &m.model_curve);
  rollout(eval, starts, options.horizons, s_inv_std,
          [](const Eigen::MatrixXd& cs, const Eigen::MatrixXd&, Eigen::MatrixXd& nx,
             Eigen::MatrixXd*) { nx = cs; },
          m.no_change.open_loop_mse, m.no_change.open_loop_mse_per_channel, nullptr, nullptr);
  rollout(eval, starts, options.horizons, s_inv_std,
          [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx,
              Eigen::MatrixXd*) { nx = lin.predict(cs, ca); },
          m.linear.open_loop_mse, m.linear.open_loop_mse_per_channel, nullptr, &m.linear_curve);
  // The imagined env's box (clipped_rollouts): model_env_data's range of the training data ±
  // margin · range.
  Eigen::VectorXd box_lo, box_hi;
  if (options.clipped_rollouts) {
    const ModelEnvData env_data = model_env_data(train);
    const Eigen::VectorXd pad = options.clip_margin * (env_data.state_max - env_data.state_min);
    box_lo = env_data.state_min - pad;
    box_hi = env_data.state_max + pad;
  }
  auto clip = [&](Eigen::MatrixXd& nx) {
    nx = nx.cwiseMax(box_lo.replicate(1, nx.cols())).cwiseMin(box_hi.replicate(1, nx.cols()));
  };
  // The model's open-loop errors as `predict_step` rolls it out, clipped to the box or not.
  auto model_rollout = [&](PredictorErrors& e, bool clipped, const auto& predict_step) {
    rollout(eval, starts, options.horizons, s_inv_std,
            [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx, Eigen::MatrixXd*) {
              predict_step(cs, ca, nx);
              if (clipped) clip(nx);
            },
            e.open_loop_mse, e.open_loop_mse_per_channel, nullptr, nullptr);
  };
  Eigen::MatrixXd spread;
  // The same ensemble-mean path as the unclipped rollout (its spread unused).
  auto mean_step = [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx) {
    spread.resize(nx.rows(), nx.cols());
    model.predict_with_spread(cs, ca, nx, spread, ws);
  };
  Rng rollout_draws;
  auto member_step = [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx) {
    model.predict(cs, ca, nx, ws, PredictMode::kRandomMember, 0, &rollout_draws);
  };
  if (options.clipped_rollouts) {
    m.model_clipped = m.model;
    m.linear_clipped = m.linear;
    model_rollout(*m.model_clipped, true, mean_step);
    rollout(eval, starts, options.horizons, s_inv_std,
            [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx, Eigen::MatrixXd*) {
              nx = lin.predict(cs, ca);
              clip(nx);
            },
            m.linear_clipped->open_loop_mse, m.linear_clipped->open_loop_mse_per_channel, nullptr, nullptr);
  }
  if (options.random_member_rollouts) {
    rollout_draws = member_draws.derive("open_loop");
    model_rollout(*m.model_random_member, false, member_step);
    if (options.clipped_rollouts) {
      m.model_random_member_clipped = m.model_random_member;
      rollout_draws = member_draws.derive("open_loop");
      model_rollout(*m.model_random_member_clipped, true, member_step);
    }
  }
  m.trusted_fraction = options.trusted_fraction;
  m.trusted_horizon = trusted_horizon(m.model_curve, m.linear_curve, options.trusted_fraction);
  return m;
}

}  // namespace selfmodel
