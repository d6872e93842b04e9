#include "selfmodel/model/self_model.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <numeric>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/nn/adam.hpp"
#include "selfmodel/nn/loss.hpp"
#include "selfmodel/nn/serialize.hpp"

namespace selfmodel {

using Eigen::Index;

// ---------------------------------------------------------------------------------------------
// Options and summary

void SelfModelOptions::validate() const {
  selfmodel::validate(*this, "model");
  if (hidden.empty()) throw ConfigError("model.hidden: expected at least one hidden layer");
  try {
    parse_activation(activation);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("model.activation: ") + e.what());
  }
}

nlohmann::json FitSummary::to_json() const {
  return {{"transitions", transitions},
          {"train_transitions", train_transitions},
          {"holdout_transitions", holdout_transitions},
          {"train_episodes", train_episodes},
          {"holdout_episodes", holdout_episodes},
          {"epochs", epochs},
          {"best_epoch", best_epoch},
          {"best_holdout_loss", best_holdout_loss},
          {"stop_reason", stop_reason},
          {"ensemble_holdout_loss", ensemble_holdout_loss},
          {"seconds", seconds},
          {"cpu_seconds", cpu_seconds}};
}

// ---------------------------------------------------------------------------------------------
// Prediction

void SelfModel::refresh_cache() {
  in_mean_ = input_norm_.mean();
  in_inv_std_ = input_norm_.stddev().cwiseInverse();
  dy_mean_ = target_norm_.mean();
  dy_std_ = target_norm_.stddev();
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
    acc = members_[0].forward(x, ws.mlp_);
    for (int k = 1; k < k_count; ++k) acc += members_[static_cast<std::size_t>(k)].forward(x, ws.mlp_);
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
  for (const Mlp<float>& m : members_) {
    const auto y = m.forward(x, ws.mlp_);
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
  for (std::size_t k = 0; k < k_count; ++k) {
    if (out.mean[k].rows() != state_dim_ || out.mean[k].cols() < b) {
      out.mean[k].resize(state_dim_, b);
      out.stddev[k].setZero(state_dim_, b);
    }
    out.mean[k].leftCols(b) = members_[k].forward(x, ws.mlp_);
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

// ---------------------------------------------------------------------------------------------
// Fitting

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

/// MSE of member predictions on (X, Y) evaluated in chunks (no allocation beyond ws).
double eval_loss(const Mlp<float>& net, const Eigen::MatrixXf& X, const Eigen::MatrixXf& Y,
                 MlpWorkspace<float>& ws) {
  const Index n = X.cols(), chunk = ws.max_batch();
  double sum = 0.0;
  for (Index at = 0; at < n; at += chunk) {
    const Index c = std::min(chunk, n - at);
    const auto out = net.forward(X.middleCols(at, c), ws);
    sum += mse_value(out, Y.middleCols(at, c)) * static_cast<double>(c);
  }
  return sum / static_cast<double>(n);
}

struct MemberState {
  Mlp<float> net, best;
  Adam<float> adam;
  Rng rng{0};
  std::vector<Index> idx;
  double best_loss = std::numeric_limits<double>::infinity();
  int best_epoch = 0, epochs = 0, since_best = 0;
  bool active = true;
  std::string stop_reason = "max_epochs";
};

}  // namespace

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
  const MlpSpec spec(sizes, parse_activation(options.activation), Activation::kIdentity);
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
    m.idx.resize(static_cast<std::size_t>(n));
    if (options.bootstrap && k_count > 1) {
      for (auto& i : m.idx) i = static_cast<Index>(m.rng.uniform_int(static_cast<std::uint64_t>(n)));
    } else {
      std::iota(m.idx.begin(), m.idx.end(), Index{0});
    }
  }

  MlpWorkspace<float> ws(spec, std::max<Index>(batch, 1024));
  Eigen::MatrixXf xb(s + a, batch), yb(s, batch), dyb(s, batch);
  Eigen::VectorXf grad(spec.num_params());
  for (int epoch = 1; epoch <= max_epochs; ++epoch) {
    double train_sum = 0.0, hold_sum = 0.0;
    int active = 0;
    for (MemberState& m : members) {
      if (!m.active) continue;
      ++active;
      // Fisher-Yates shuffle of this member's (bootstrap) indices with its own stream.
      for (Index i = n - 1; i > 0; --i)
        std::swap(m.idx[static_cast<std::size_t>(i)],
                  m.idx[static_cast<std::size_t>(m.rng.uniform_int(static_cast<std::uint64_t>(i + 1)))]);
      double loss_sum = 0.0;
      for (Index at = 0; at < n; at += batch) {
        const Index c = std::min(batch, n - at);
        for (Index j = 0; j < c; ++j) {
          const Index src = m.idx[static_cast<std::size_t>(at + j)];
          xb.col(j) = X.col(src);
          yb.col(j) = Y.col(src);
        }
        const auto out = m.net.forward(xb.leftCols(c), ws);
        loss_sum += mse_loss(out, yb.leftCols(c), dyb.leftCols(c)) * static_cast<double>(c);
        grad.setZero();
        m.net.backward(ws, dyb.leftCols(c), grad);
        if (options.grad_clip > 0.0) clip_grad_norm(options.grad_clip, grad);
        m.adam.step(m.net.params(), grad);
      }
      m.epochs = epoch;
      train_sum += loss_sum / static_cast<double>(n);
      const double h = eval_loss(m.net, Xh, Yh, ws);
      if (!std::isfinite(h)) {
        m.active = false;
        m.stop_reason = "non_finite";
        continue;
      }
      if (h < m.best_loss) {
        m.best_loss = h;
        m.best_epoch = epoch;
        m.best.params() = m.net.params();
        m.since_best = 0;
      } else if (++m.since_best >= options.patience) {
        m.active = false;
        m.stop_reason = "patience";
      }
      hold_sum += m.best_loss;
    }
    if (active == 0) break;
    report_progress(progress, {"fit", epoch, max_epochs, "epochs",
                               {{"train", train_sum / active}, {"holdout", hold_sum / active}}});
    bool any = false;
    for (const MemberState& m : members) any = any || m.active;
    if (!any) break;
  }
  for (MemberState& m : members) {
    if (m.best_epoch == 0)
      throw Error("fit_self_model: member training produced only non-finite hold-out losses");
    model.members_.push_back(m.best);
  }

  // The ensemble's hold-out loss (mean of members in normalised units).
  Eigen::MatrixXf acc = Eigen::MatrixXf::Zero(s, Xh.cols());
  {
    const Index chunk = ws.max_batch();
    for (const Mlp<float>& net : model.members_)
      for (Index at = 0; at < Xh.cols(); at += chunk) {
        const Index c = std::min(chunk, Xh.cols() - at);
        acc.middleCols(at, c) += net.forward(Xh.middleCols(at, c), ws);
      }
    acc /= static_cast<float>(k_count);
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
      sm.stop_reason.push_back(m.stop_reason);
    }
    sm.ensemble_holdout_loss = mse_value(acc, Yh);
    sm.seconds = now_seconds() - t0;
    sm.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  model.info_ = {{"seed", seed}, {"options", to_json(options)}};
  return model;
}

// ---------------------------------------------------------------------------------------------
// Files

namespace {

constexpr char kMagic[8] = {'S', 'M', 'S', 'E', 'L', 'F', '\r', '\n'};
constexpr std::uint32_t kVersion = 1;

}  // namespace

std::string SelfModel::serialize() const {
  if (members_.empty()) throw ConfigError("SelfModel::serialize: the model is empty");
  const nlohmann::json meta = {{"state_dim", state_dim_},
                               {"action_dim", action_dim_},
                               {"layout_signature", layout_signature_},
                               {"robot", robot_},
                               {"state_names", state_names_},
                               {"action_names", action_names_},
                               {"control_dt", control_dt_},
                               {"info", info_}};
  BinaryWriter p;
  p.str(meta.dump());
  input_norm_.write(p);
  target_norm_.write(p);
  p.u32(static_cast<std::uint32_t>(members_.size()));
  for (const Mlp<float>& m : members_) p.str(serialize_mlp(m));
  return seal_envelope(std::string_view(kMagic, sizeof kMagic), kVersion, p.data());
}

SelfModel SelfModel::deserialize(std::string_view bytes, const std::string& source) {
  const std::string_view payload =
      open_envelope(bytes, source, std::string_view(kMagic, sizeof kMagic), kVersion, "self-model");

  BinaryReader r(payload, source);
  SelfModel m;
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(r.str("meta", 64u << 20));
    m.state_dim_ = meta.at("state_dim").get<int>();
    m.action_dim_ = meta.at("action_dim").get<int>();
    m.layout_signature_ = meta.at("layout_signature").get<std::string>();
    m.robot_ = meta.at("robot").get<std::string>();
    m.state_names_ = meta.at("state_names").get<std::vector<std::string>>();
    m.action_names_ = meta.at("action_names").get<std::vector<std::string>>();
    m.control_dt_ = meta.at("control_dt").get<double>();
    m.info_ = meta.at("info");
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(source + ": bad self-model meta: " + e.what());
  }
  if (m.state_dim_ < 1 || m.action_dim_ < 1 ||
      static_cast<int>(m.state_names_.size()) != m.state_dim_ ||
      static_cast<int>(m.action_names_.size()) != m.action_dim_)
    throw FormatError(source + ": inconsistent self-model dimensions");
  m.input_norm_ = RunningMeanStd::read(r);
  m.target_norm_ = RunningMeanStd::read(r);
  if (m.input_norm_.dim() != m.state_dim_ + m.action_dim_ || m.target_norm_.dim() != m.state_dim_)
    throw FormatError(source + ": normaliser dimensions do not match the state/action sizes");
  const std::uint32_t k = r.u32("ensemble size");
  if (k < 1 || k > 1024) r.fail("implausible ensemble size " + std::to_string(k));
  std::vector<int> sizes;
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::string blob = r.str("ensemble member", std::size_t{1} << 31);
    Mlp<float> net = deserialize_mlp<float>(blob, source + " (member " + std::to_string(i) + ")");
    if (net.spec().input_dim() != m.state_dim_ + m.action_dim_ ||
        net.spec().output_dim() != m.state_dim_ || (i > 0 && net.spec() != m.members_[0].spec()))
      throw FormatError(source + ": member " + std::to_string(i) + " has architecture " +
                        net.spec().to_string() + ", which does not fit the model");
    if (!net.params().allFinite())
      throw FormatError(source + ": member " + std::to_string(i) + " has non-finite parameters");
    m.members_.push_back(std::move(net));
  }
  r.expect_end();
  if (!m.input_norm_.mean().allFinite() || !m.input_norm_.var().allFinite() ||
      !m.target_norm_.mean().allFinite() || !m.target_norm_.var().allFinite())
    throw FormatError(source + ": non-finite normaliser statistics");
  m.refresh_cache();
  return m;
}

void save_self_model(const std::filesystem::path& path, const SelfModel& model) {
  write_atomic(path, model.serialize());
}

SelfModel load_self_model(const std::filesystem::path& path, const StateLayout* expected_layout) {
  SelfModel m = SelfModel::deserialize(read_file(path), path.string());
  if (expected_layout) m.check_layout(*expected_layout);
  return m;
}

}  // namespace selfmodel
