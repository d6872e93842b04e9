// SelfModel: options, fit summary, prediction. Fitting: self_model_fit.cpp; files:
// self_model_io.cpp.
#include "selfmodel/model/self_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/nn/loss.hpp"

namespace selfmodel {

using Eigen::Index;

// ---------------------------------------------------------------------------------------------
// Options and summary

void SelfModelOptions::validate() const {
  selfmodel::validate(*this, "model");
  if (hidden.empty()) throw ConfigError("model.hidden: expected at least one hidden layer");
  if (elites > ensemble)
    throw ConfigError("model.elites: " + std::to_string(elites) +
                      " elites cannot be chosen from an ensemble of model.ensemble = " +
                      std::to_string(ensemble) + " members (0 = keep all)");
  if (member == MemberType::kGaussian && (rollout_loss.horizon > 1 || selection_horizon > 1))
    throw ConfigError("model.rollout_loss.horizon / model.selection_horizon: multi-step training and selection "
                      "are implemented for deterministic members; found member: gaussian");
}

nlohmann::json FitSummary::to_json() const {
  nlohmann::json j = {{"transitions", transitions},
          {"train_transitions", train_transitions},
          {"holdout_transitions", holdout_transitions},
          {"train_episodes", train_episodes},
          {"holdout_episodes", holdout_episodes},
          {"epochs", epochs},
          {"best_epoch", best_epoch},
          {"best_holdout_loss", best_holdout_loss},
          {"best_holdout_mse", best_holdout_mse},
          {"loss", loss},
          {"elites", elites},
          {"stop_reason", stop_reason},
          {"ensemble_holdout_loss", ensemble_holdout_loss},
          {"seconds", seconds},
          {"cpu_seconds", cpu_seconds}};
  // Written only when used, so that a one-step fit's summary keeps its bytes.
  if (selection_horizon > 1) j["selection_horizon"] = selection_horizon;
  if (!rollout_epochs.empty()) j["rollout_epochs"] = rollout_epochs;
  return j;
}

// ---------------------------------------------------------------------------------------------
// Prediction

void SelfModel::refresh_cache() {
  in_mean_ = input_norm_.mean();
  in_inv_std_ = input_norm_.stddev().cwiseInverse();
  dy_mean_ = target_norm_.mean();
  dy_std_ = target_norm_.stddev();
}

const Eigen::VectorXf& SelfModel::max_logvar(int k) const {
  if (!probabilistic() || k < 0 || k >= ensemble_size())
    throw ConfigError("SelfModel::max_logvar: member " + std::to_string(k) +
                      (probabilistic() ? " out of range" : " is not a gaussian member"));
  return max_logvar_[static_cast<std::size_t>(k)];
}

const Eigen::VectorXf& SelfModel::min_logvar(int k) const {
  if (!probabilistic() || k < 0 || k >= ensemble_size())
    throw ConfigError("SelfModel::min_logvar: member " + std::to_string(k) +
                      (probabilistic() ? " out of range" : " is not a gaussian member"));
  return min_logvar_[static_cast<std::size_t>(k)];
}

const MlpStack<float>& SelfModel::stack() const {
  // Built once per model; two threads racing here build equal stacks and one is kept.
  std::shared_ptr<const MlpStack<float>> s = std::atomic_load(&stack_);
  if (!s) {
    s = std::make_shared<const MlpStack<float>>(members_);
    std::atomic_store(&stack_, s);
  }
  return *s;
}

void SelfModel::prepare(PredictWorkspace& ws, Index max_batch) const {
  if (members_.empty()) throw ConfigError("SelfModel: the model is empty (fit or load one first)");
  max_batch = std::max<Index>(max_batch, 1);
  const MlpSpec& sp = spec();
  ws.capacity_ = max_batch;
  ws.spec_ = sp;
  ws.mlp_.resize(sp, max_batch);
  ws.x_.resize(sp.input_dim(), max_batch);
  ws.xg_.resize(sp.input_dim(), max_batch);
  ws.acc_.resize(sp.output_dim(), max_batch);
  ws.sq_.resize(sp.output_dim(), max_batch);
  ws.member_of_.assign(static_cast<std::size_t>(max_batch), 0);
  ws.cols_.assign(static_cast<std::size_t>(max_batch), 0);
  ws.group_begin_.assign(members_.size() + 1, 0);
  // Builds the stack of members (once per model) and sizes its buffers: one pass over zeros.
  ws.x_.setZero();
  stack().forward(ws.x_, ws.stack_);
}

void SelfModel::check_shapes(const Eigen::Ref<const Eigen::MatrixXd>& states,
                             const Eigen::Ref<const Eigen::MatrixXd>& actions, Index out_rows,
                             Index out_cols) const {
  if (members_.empty()) throw ConfigError("SelfModel: the model is empty (fit or load one first)");
  if (states.rows() != state_dim_ || actions.rows() != action_dim_ ||
      actions.cols() != states.cols() || states.cols() < 1 || out_rows != state_dim_ ||
      out_cols != states.cols())
    throw ConfigError("SelfModel::predict: expected states " + std::to_string(state_dim_) +
                      "×B, actions " + std::to_string(action_dim_) + "×B and output " +
                      std::to_string(state_dim_) + "×B with B ≥ 1, found " +
                      std::to_string(states.rows()) + "×" + std::to_string(states.cols()) + ", " +
                      std::to_string(actions.rows()) + "×" + std::to_string(actions.cols()) +
                      ", " + std::to_string(out_rows) + "×" + std::to_string(out_cols));
}

void SelfModel::normalize_inputs(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                 const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                 PredictWorkspace& ws) const {
  const Index b = states.cols();
  if (ws.capacity_ < b || ws.spec_ != spec() ||
      ws.group_begin_.size() != members_.size() + 1)
    prepare(ws, std::max(b, ws.capacity_));
  const int s = state_dim_;
  for (Index j = 0; j < b; ++j) {
    float* x = ws.x_.col(j).data();
    for (int i = 0; i < s; ++i)
      x[i] = static_cast<float>((states(i, j) - in_mean_[i]) * in_inv_std_[i]);
    for (int i = 0; i < action_dim_; ++i)
      x[s + i] = static_cast<float>((actions(i, j) - in_mean_[s + i]) * in_inv_std_[s + i]);
  }
}

void SelfModel::predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
                        const Eigen::Ref<const Eigen::MatrixXd>& actions,
                        Eigen::Ref<Eigen::MatrixXd> next_states, PredictWorkspace& ws,
                        PredictMode mode, int member, Rng* rng) const {
  check_shapes(states, actions, next_states.rows(), next_states.cols());
  const int k_count = ensemble_size();
  if (mode == PredictMode::kMember && (member < 0 || member >= k_count))
    throw ConfigError("SelfModel::predict: member " + std::to_string(member) +
                      " out of range [0, " + std::to_string(k_count) + ")");
  if (mode == PredictMode::kRandomMember && rng == nullptr)
    throw ConfigError("SelfModel::predict: PredictMode::kRandomMember needs an Rng");
  normalize_inputs(states, actions, ws);
  const Index b = states.cols();
  auto acc = ws.acc_.leftCols(b);
  const auto x = ws.x_.leftCols(b);
  float scale = 1.0f;
  if (mode == PredictMode::kMember || k_count == 1) {
    acc = members_[static_cast<std::size_t>(mode == PredictMode::kMember ? member : 0)]
              .forward(x, ws.mlp_);
  } else if (mode == PredictMode::kMean) {
    const auto y = stack().forward(x, ws.stack_);
    const Index out = spec().output_dim();
    acc = y.topRows(out);
    for (int k = 1; k < k_count; ++k) acc += y.middleRows(k * out, out);
    scale = 1.0f / static_cast<float>(k_count);
  } else {
    // Draw a member per column, group the columns by member (counting sort), and run each
    // drawn member once on its gathered columns: one product per layer per member used.
    std::vector<int>& gb = ws.group_begin_;
    std::fill(gb.begin(), gb.end(), 0);
    for (Index j = 0; j < b; ++j) {
      const int k = static_cast<int>(rng->uniform_int(static_cast<std::uint64_t>(k_count)));
      ws.member_of_[static_cast<std::size_t>(j)] = k;
      ++gb[static_cast<std::size_t>(k) + 1];
    }
    for (int k = 0; k < k_count; ++k) gb[static_cast<std::size_t>(k) + 1] += gb[static_cast<std::size_t>(k)];
    for (Index j = 0; j < b; ++j) {
      const auto k = static_cast<std::size_t>(ws.member_of_[static_cast<std::size_t>(j)]);
      ws.cols_[static_cast<std::size_t>(gb[k]++)] = static_cast<int>(j);
    }
    // gb[k] now holds the end of group k; group k starts at gb[k-1] (0 for k = 0).
    int begin = 0;
    for (int k = 0; k < k_count; ++k) {
      const int end = gb[static_cast<std::size_t>(k)];
      const int n = end - begin;
      if (n > 0) {
        for (int c = 0; c < n; ++c)
          ws.xg_.col(c) = x.col(ws.cols_[static_cast<std::size_t>(begin + c)]);
        const auto y = members_[static_cast<std::size_t>(k)].forward(ws.xg_.leftCols(n), ws.mlp_);
        for (int c = 0; c < n; ++c) acc.col(ws.cols_[static_cast<std::size_t>(begin + c)]) = y.col(c);
      }
      begin = end;
    }
  }
  for (Index j = 0; j < b; ++j)
    for (int i = 0; i < state_dim_; ++i)
      next_states(i, j) =
          states(i, j) + dy_mean_[i] + dy_std_[i] * static_cast<double>(acc(i, j) * scale);
}

void SelfModel::predict_with_spread(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                    const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                    Eigen::Ref<Eigen::MatrixXd> next_states,
                                    Eigen::Ref<Eigen::MatrixXd> spread,
                                    PredictWorkspace& ws) const {
  check_shapes(states, actions, next_states.rows(), next_states.cols());
  check_shapes(states, actions, spread.rows(), spread.cols());
  normalize_inputs(states, actions, ws);
  const Index b = states.cols();
  auto acc = ws.acc_.leftCols(b);
  auto sq = ws.sq_.leftCols(b);
  const auto x = ws.x_.leftCols(b);
  acc.setZero();
  sq.setZero();
  const auto all = stack().forward(x, ws.stack_);
  const Index out = spec().output_dim();
  for (int k = 0; k < ensemble_size(); ++k) {
    const auto y = all.middleRows(k * out, out);
    acc += y;
    sq.array() += y.array().square();
  }
  const double inv_k = 1.0 / static_cast<double>(ensemble_size());
  for (Index j = 0; j < b; ++j)
    for (int i = 0; i < state_dim_; ++i) {
      const double mean = static_cast<double>(acc(i, j)) * inv_k;
      const double var = std::max(static_cast<double>(sq(i, j)) * inv_k - mean * mean, 0.0);
      next_states(i, j) = states(i, j) + dy_mean_[i] + dy_std_[i] * mean;
      spread(i, j) = dy_std_[i] * std::sqrt(var);
    }
}

void SelfModel::predict_members(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                MemberPredictions& out, PredictWorkspace& ws) const {
  check_shapes(states, actions, states.rows(), states.cols());
  normalize_inputs(states, actions, ws);
  const Index b = states.cols();
  const auto k_count = static_cast<std::size_t>(ensemble_size());
  if (out.mean.size() != k_count) {
    out.mean.assign(k_count, Eigen::MatrixXf());
    out.stddev.assign(k_count, Eigen::MatrixXf());
  }
  const auto x = ws.x_.leftCols(b);
  const auto all = stack().forward(x, ws.stack_);
  const Index rows = spec().output_dim();
  for (std::size_t k = 0; k < k_count; ++k) {
    if (out.mean[k].rows() != state_dim_ || out.mean[k].cols() < b) {
      out.mean[k].resize(state_dim_, b);
      out.stddev[k].setZero(state_dim_, b);
    }
    const auto y = all.middleRows(static_cast<Index>(k) * rows, rows);
    out.mean[k].leftCols(b) = y.topRows(state_dim_);
    if (probabilistic()) {
      auto sd = out.stddev[k].leftCols(b);
      soft_bounded_logvar(y.bottomRows(state_dim_), max_logvar_[k], min_logvar_[k], sd);
      sd = (0.5f * sd.array()).exp().matrix();
    }
  }
  out.cols = b;
}

void SelfModel::compose_next(const Eigen::Ref<const Eigen::MatrixXd>& states,
                             const Eigen::Ref<const Eigen::MatrixXf>& dy_normalised,
                             Eigen::Ref<Eigen::MatrixXd> next) const {
  if (states.rows() != state_dim_ || dy_normalised.rows() != state_dim_ ||
      next.rows() != state_dim_ || dy_normalised.cols() != states.cols() ||
      next.cols() != states.cols())
    throw ConfigError("SelfModel::compose_next: expected states, dy and next of " +
                      std::to_string(state_dim_) + " rows and equal columns, found " +
                      std::to_string(states.rows()) + "x" + std::to_string(states.cols()) + ", " +
                      std::to_string(dy_normalised.rows()) + "x" +
                      std::to_string(dy_normalised.cols()) + ", " + std::to_string(next.rows()) +
                      "x" + std::to_string(next.cols()));
  for (Index j = 0; j < states.cols(); ++j)
    for (int i = 0; i < state_dim_; ++i)
      next(i, j) = states(i, j) + dy_mean_[i] +
                   dy_std_[i] * static_cast<double>(dy_normalised(i, j));
}

Eigen::MatrixXd SelfModel::predict(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                   const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                   PredictMode mode, int member, Rng* rng) const {
  PredictWorkspace ws;
  prepare(ws, states.cols());
  Eigen::MatrixXd out(state_dim_, states.cols());
  predict(states, actions, out, ws, mode, member, rng);
  return out;
}

void SelfModel::check_layout(const std::string& signature, const std::string& what) const {
  if (signature != layout_signature_)
    throw ConfigError("self-model trained on state layout '" + layout_signature_ +
                      "' cannot be used with " + what + " of layout '" + signature + "'");
}

void SelfModel::check_layout(const StateLayout& layout) const {
  check_layout(layout.signature(), "a robot");
}

}  // namespace selfmodel
