#include "selfmodel/model/model_metrics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>

#include "selfmodel/core/error.hpp"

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

namespace {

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
             std::vector<std::vector<double>>& mse_per_channel, std::vector<double>* dis) {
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

nlohmann::json ModelMetrics::to_json() const {
  return {{"units",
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
          {"disagreement", disagreement}};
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
  Eigen::MatrixXd pred(s, eval.num_transitions());
  for (Index at = 0; at < eval.num_transitions(); at += chunk) {
    const Index c = std::min(chunk, eval.num_transitions() - at);
    model.predict(eval.states.middleCols(at, c), eval.actions.middleCols(at, c),
                  pred.middleCols(at, c), ws);
  }
  one_step(eval, pred, dy_std, m.model);
  one_step(eval, eval.states, dy_std, m.no_change);
  one_step(eval, lin.predict(eval.states, eval.actions), dy_std, m.linear);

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
          m.model.open_loop_mse, m.model.open_loop_mse_per_channel, &m.disagreement);
  rollout(eval, starts, options.horizons, s_inv_std,
          [](const Eigen::MatrixXd& cs, const Eigen::MatrixXd&, Eigen::MatrixXd& nx,
             Eigen::MatrixXd*) { nx = cs; },
          m.no_change.open_loop_mse, m.no_change.open_loop_mse_per_channel, nullptr);
  rollout(eval, starts, options.horizons, s_inv_std,
          [&](const Eigen::MatrixXd& cs, const Eigen::MatrixXd& ca, Eigen::MatrixXd& nx,
              Eigen::MatrixXd*) { nx = lin.predict(cs, ca); },
          m.linear.open_loop_mse, m.linear.open_loop_mse_per_channel, nullptr);
  return m;
}

}  // namespace selfmodel
