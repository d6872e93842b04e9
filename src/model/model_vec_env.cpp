#include "selfmodel/model/model_vec_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

namespace {

std::string shape(Eigen::Index r, Eigen::Index c) {
  return std::to_string(r) + " x " + std::to_string(c);
}

}  // namespace

void ModelEnvOptions::validate() const {
  if (num_envs < 1)
    throw ConfigError("model_env.num_envs: expected an integer >= 1, found " +
                      std::to_string(num_envs));
  if (member < 0)
    throw ConfigError("model_env.member: expected an integer >= 0, found " + std::to_string(member));
  if (!(clip_margin >= 0.0) || !std::isfinite(clip_margin))
    throw ConfigError("model_env.clip_margin: expected a finite number >= 0, found " +
                      std::to_string(clip_margin));
  if (!(disagreement_penalty >= 0.0) || !std::isfinite(disagreement_penalty))
    throw ConfigError("model_env.disagreement_penalty: expected a finite number >= 0, found " +
                      std::to_string(disagreement_penalty));
  if (rollout_length < 0)
    throw ConfigError("model_env.rollout_length: expected an integer >= 0 (0 = the task's "
                      "episode length), found " + std::to_string(rollout_length));
  if (!(halt_threshold >= 0.0) || !std::isfinite(halt_threshold))
    throw ConfigError("model_env.halt_threshold: expected a finite number >= 0 (0 = off), found " +
                      std::to_string(halt_threshold));
  if (!std::isfinite(halt_reward))
    throw ConfigError("model_env.halt_reward: expected a finite number, found " +
                      std::to_string(halt_reward));
  if (!(uncertainty_penalty >= 0.0) || !std::isfinite(uncertainty_penalty))
    throw ConfigError("model_env.uncertainty_penalty: expected a finite number >= 0 (0 = off), "
                      "found " + std::to_string(uncertainty_penalty));
}

GuardStats GuardStats::since(const GuardStats& e) const {
  GuardStats d;
  d.steps = steps - e.steps;
  d.halts = halts - e.halts;
  d.penalty_sum = penalty_sum - e.penalty_sum;
  d.disagreement_sum = disagreement_sum - e.disagreement_sum;
  d.measured = measured - e.measured;
  return d;
}

void max_pairwise_disagreement(const MemberPredictions& m, Eigen::Ref<Eigen::VectorXd> d) {
  const Eigen::Index b = m.cols;
  if (d.size() != b)
    throw ConfigError("max_pairwise_disagreement: d has " + std::to_string(d.size()) +
                      " values for " + std::to_string(b) + " columns");
  const std::size_t k_count = m.mean.size();
  for (Eigen::Index j = 0; j < b; ++j) {
    double best = 0.0;
    for (std::size_t p = 0; p < k_count; ++p)
      for (std::size_t q = p + 1; q < k_count; ++q) {
        const double dist = (m.mean[p].col(j) - m.mean[q].col(j)).cast<double>().squaredNorm();
        best = std::max(best, dist);
      }
    d[j] = std::sqrt(best);
  }
}

namespace {

/// u(s, a) of every column (see Uncertainty), into u (B).
void uncertainty_of(const MemberPredictions& m, Uncertainty kind, const Eigen::VectorXd& pairwise,
                    Eigen::Ref<Eigen::VectorXd> u) {
  const Eigen::Index b = m.cols;
  const std::size_t k_count = m.mean.size();
  switch (kind) {
    case Uncertainty::kMaxPairwise:
      u = pairwise.head(b);
      return;
    case Uncertainty::kMeanSpread:
      for (Eigen::Index j = 0; j < b; ++j) {
        const Eigen::Index s = m.mean[0].rows();
        double total = 0.0;
        for (Eigen::Index i = 0; i < s; ++i) {
          double sum = 0.0, sq = 0.0;
          for (std::size_t k = 0; k < k_count; ++k) {
            const double y = m.mean[k](i, j);
            sum += y;
            sq += y * y;
          }
          const double mean = sum / static_cast<double>(k_count);
          total += std::max(sq / static_cast<double>(k_count) - mean * mean, 0.0);
        }
        u[j] = std::sqrt(total);
      }
      return;
    case Uncertainty::kMaxSigma:
      for (Eigen::Index j = 0; j < b; ++j) {
        double best = 0.0;
        for (std::size_t k = 0; k < k_count; ++k)
          best = std::max(best, m.stddev[k].col(j).cast<double>().squaredNorm());
        u[j] = std::sqrt(best);
      }
      return;
  }
}

}  // namespace

DisagreementStats measure_disagreement(const SelfModel& model, const Dataset& data,
                                       std::int64_t transitions) {
  model.check_layout(data.layout_signature, "the dataset");
  if (transitions < 0 || data.num_transitions() < 1)
    throw ConfigError("measure_disagreement: expected a non-empty dataset and transitions >= 0");
  const Eigen::Index n = transitions > 0 ? std::min<Eigen::Index>(transitions, data.num_transitions())
                                         : data.num_transitions();
  PredictWorkspace ws;
  MemberPredictions mp;
  const Eigen::Index chunk = 1024;
  model.prepare(ws, chunk);
  std::vector<double> all(static_cast<std::size_t>(n));
  Eigen::VectorXd d(chunk);
  for (Eigen::Index at = 0; at < n; at += chunk) {
    const Eigen::Index c = std::min(chunk, n - at);
    model.predict_members(data.states.middleCols(at, c), data.actions.middleCols(at, c), mp, ws);
    max_pairwise_disagreement(mp, d.head(c));
    for (Eigen::Index j = 0; j < c; ++j) all[static_cast<std::size_t>(at + j)] = d[j];
  }
  DisagreementStats st;
  st.count = n;
  double sum = 0.0;
  for (double x : all) sum += x;
  st.mean = sum / static_cast<double>(n);
  std::sort(all.begin(), all.end());
  auto q = [&](double f) {
    return all[static_cast<std::size_t>(std::min<double>(static_cast<double>(n - 1),
                                                         std::floor(f * static_cast<double>(n - 1))))];
  };
  st.p50 = q(0.5);
  st.p90 = q(0.9);
  st.p99 = q(0.99);
  st.max = all.back();
  return st;
}

void ModelEnvData::validate(int state_dim) const {
  if (start_states.rows() != state_dim || start_states.cols() < 1)
    throw ConfigError("ModelEnvData: start_states must be " + std::to_string(state_dim) +
                      " x M with M >= 1, got " + shape(start_states.rows(), start_states.cols()));
  if (state_min.size() != state_dim || state_max.size() != state_dim)
    throw ConfigError("ModelEnvData: state_min and state_max must have " +
                      std::to_string(state_dim) + " values, got " +
                      std::to_string(state_min.size()) + " and " + std::to_string(state_max.size()));
  if (dataset_states.size() > 0 && dataset_states.rows() != state_dim)
    throw ConfigError("ModelEnvData: dataset_states must have " + std::to_string(state_dim) +
                      " rows, got " + shape(dataset_states.rows(), dataset_states.cols()));
  if (!start_states.allFinite() || !dataset_states.allFinite() || !state_min.allFinite() ||
      !state_max.allFinite() || !std::isfinite(disagreement_max) || disagreement_max < 0.0)
    throw ConfigError("ModelEnvData: non-finite start state or bound");
  for (int k = 0; k < state_dim; ++k)
    if (state_min[k] > state_max[k])
      throw ConfigError("ModelEnvData: state_min > state_max for value " + std::to_string(k));
}

ModelEnvData model_env_data(const Dataset& data, std::int64_t transitions) {
  if (data.num_transitions() < 1 || data.num_episodes() < 1)
    throw ConfigError("model_env_data: the dataset is empty");
  if (transitions < 0)
    throw ConfigError("model_env_data: transitions must be >= 0, got " + std::to_string(transitions));
  const Dataset* d = &data;
  Dataset cut;
  if (transitions > 0 && transitions < data.num_transitions()) {
    cut = data.first_transitions(transitions);
    d = &cut;
  }
  ModelEnvData out;
  const int e = d->num_episodes();
  out.start_states.resize(d->state_dim(), e);
  for (int k = 0; k < e; ++k)
    out.start_states.col(k) = d->states.col(static_cast<Eigen::Index>(d->episode_begin[k]));
  out.dataset_states = d->states;
  out.state_min = d->states.rowwise().minCoeff().cwiseMin(d->next_states.rowwise().minCoeff());
  out.state_max = d->states.rowwise().maxCoeff().cwiseMax(d->next_states.rowwise().maxCoeff());
  return out;
}

ModelEnvData model_env_data(const Dataset& data, std::int64_t transitions, const SelfModel& model) {
  ModelEnvData out = model_env_data(data, transitions);
  out.disagreement_max = measure_disagreement(model, data, transitions).max;
  return out;
}

ModelVecEnv::ModelVecEnv(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
                         ModelEnvData data, const ModelEnvOptions& options)
    : model_(std::move(model)), task_(std::move(task)), data_(std::move(data)), options_(options) {
  // Null pointers are the caller's mistake, not bad user input.
  if (!model_) throw std::invalid_argument("ModelVecEnv: model is null");
  if (!task_) throw std::invalid_argument("ModelVecEnv: task is null");
  options_.validate();
  model_->check_layout(task_->layout().signature(), "the task");
  if (task_->requires_real_info())
    throw ConfigError("ModelVecEnv: task '" + task_->name() +
                      "' needs quantities only the real env knows; it cannot run in a self-model");
  if (std::abs(task_->dt() - model_->control_dt()) > 1e-12 * std::max(1.0, task_->dt()))
    throw ConfigError("ModelVecEnv: the task's dt (" + std::to_string(task_->dt()) +
                      " s) is not the model's control_dt (" +
                      std::to_string(model_->control_dt()) + " s)");
  if (options_.member_mode == MemberMode::kFixed && options_.member >= model_->ensemble_size())
    throw ConfigError("model_env.member: " + std::to_string(options_.member) +
                      " is not a member of an ensemble of " +
                      std::to_string(model_->ensemble_size()));
  const int s = model_->state_dim(), a = model_->action_dim(), n = options_.num_envs;
  data_.validate(s);
  if (options_.start == StartMode::kDatasetStates && data_.dataset_states.cols() < 1)
    throw ConfigError("model_env.start: dataset_states needs ModelEnvData::dataset_states "
                      "(model_env_data fills it), found none");
  max_steps_ = task_->max_episode_steps();
  if (options_.rollout_length > 0) max_steps_ = std::min(max_steps_, options_.rollout_length);
  if (options_.clip_states) {
    const Eigen::VectorXd margin = options_.clip_margin * (data_.state_max - data_.state_min);
    lo_ = data_.state_min - margin;
    hi_ = data_.state_max + margin;
  } else {
    lo_ = Eigen::VectorXd::Constant(s, -std::numeric_limits<double>::infinity());
    hi_ = Eigen::VectorXd::Constant(s, std::numeric_limits<double>::infinity());
  }
  // HALT and the member-spread penalties measure disagreement between members; max_sigma alone
  // works with one probabilistic member.
  const bool needs_pairs =
      options_.halt_threshold > 0.0 ||
      (options_.uncertainty_penalty > 0.0 && options_.uncertainty != Uncertainty::kMaxSigma);
  if (needs_pairs && model_->ensemble_size() < 2)
    throw ConfigError("model_env.halt_threshold / uncertainty_penalty: ensemble disagreement "
                      "needs at least 2 members, the model has " +
                      std::to_string(model_->ensemble_size()));
  if (options_.uncertainty == Uncertainty::kMaxSigma && options_.uncertainty_penalty > 0.0 &&
      !model_->probabilistic())
    throw ConfigError("model_env.uncertainty: max_sigma needs a probabilistic self-model "
                      "(model.member: gaussian); this model's members are deterministic");
  halt_limit_ = std::numeric_limits<double>::infinity();
  if (options_.halt_threshold > 0.0) {
    if (!(data_.disagreement_max > 0.0))
      throw ConfigError("model_env.halt_threshold: the HALT threshold is relative to the model's "
                        "largest disagreement on its data, which is not calibrated "
                        "(ModelEnvData::disagreement_max = 0; set it from measure_disagreement)");
    halt_limit_ = options_.halt_threshold * data_.disagreement_max;
  }
  model_->prepare(ws_, n);
  obs_.setZero(s, n);
  if (options_.needs_members()) {
    Eigen::MatrixXd probe = Eigen::MatrixXd::Zero(s, n);
    model_->predict_members(probe, Eigen::MatrixXd::Zero(a, n), members_, ws_);  // sizes members_
    composed_.setZero(s, n);
    disagreement_.setZero(n);
    uncertainty_.setZero(n);
  }
  act_.setZero(a, n);
  if (options_.disagreement_penalty > 0.0) {
    mean_.setZero(s, n);
    spread_.setZero(s, n);
  }
  memory_.resize(static_cast<std::size_t>(n));
  rngs_.assign(static_cast<std::size_t>(n), Rng(0));
  returns_.assign(static_cast<std::size_t>(n), 0.0);
  lengths_.assign(static_cast<std::size_t>(n), 0);
}

ModelVecEnv::ModelVecEnv(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
                         const Dataset& data, const ModelEnvOptions& options,
                         std::int64_t transitions)
    : ModelVecEnv(
          [&] {
            if (model) model->check_layout(data.layout_signature, "the dataset");
            return model;
          }(),
          std::move(task), model_env_data(data, transitions), options) {}

void ModelVecEnv::reset_one(int i, Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::MatrixXd& starts =
      options_.start == StartMode::kDatasetStates ? data_.dataset_states : data_.start_states;
  const auto m = static_cast<std::uint64_t>(starts.cols());
  const auto k = static_cast<Eigen::Index>(rngs_[static_cast<std::size_t>(i)].uniform_int(m));
  out = starts.col(k);
  task_->begin_episode(out.data(), nullptr, memory_[static_cast<std::size_t>(i)]);
  returns_[static_cast<std::size_t>(i)] = 0.0;
  lengths_[static_cast<std::size_t>(i)] = 0;
}

void ModelVecEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) {
  const int n = num_envs();
  if (obs.rows() != obs_dim() || obs.cols() != n)
    throw ConfigError("ModelVecEnv::reset: obs must be " + shape(obs_dim(), n) + ", got " +
                      shape(obs.rows(), obs.cols()));
  const Rng root = Rng(seed).derive("env");
  for (int i = 0; i < n; ++i)
    rngs_[static_cast<std::size_t>(i)] = root.derive(static_cast<std::uint64_t>(i));
  member_rng_ = Rng(seed).derive("model_env").derive("member");
  for (int i = 0; i < n; ++i) reset_one(i, obs_.col(i));
  obs = obs_;
  was_reset_ = true;
}

void ModelVecEnv::step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) {
  const int n = num_envs(), s = obs_dim();
  if (actions.rows() != action_dim() || actions.cols() != n)
    throw ConfigError("ModelVecEnv::step: actions must be " + shape(action_dim(), n) + ", got " +
                      shape(actions.rows(), actions.cols()));
  if (!was_reset_) throw ConfigError("ModelVecEnv::step: call reset() first");
  out.resize(s, n);
  act_ = actions.cwiseMax(-1.0).cwiseMin(1.0);
  const bool guarded = options_.needs_members();
  if (guarded) {
    predict_guarded(out.obs);
  } else switch (options_.member_mode) {
    case MemberMode::kRandom:
      model_->predict(obs_, act_, out.obs, ws_, PredictMode::kRandomMember, 0, &member_rng_);
      break;
    case MemberMode::kMean:
      model_->predict(obs_, act_, out.obs, ws_, PredictMode::kMean);
      break;
    case MemberMode::kFixed:
      model_->predict(obs_, act_, out.obs, ws_, PredictMode::kMember, options_.member);
      break;
  }
  const bool penalize = options_.disagreement_penalty > 0.0;
  if (penalize) model_->predict_with_spread(obs_, act_, mean_, spread_, ws_);
  const bool halting = options_.halt_threshold > 0.0;
  const double lambda = options_.uncertainty_penalty;
  const int max_steps = max_steps_;
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    auto next = out.obs.col(i);
    const bool failed = !next.allFinite() || (penalize && !spread_.col(i).allFinite()) ||
                        (guarded && !(std::isfinite(disagreement_[i]) && std::isfinite(uncertainty_[i])));
    double reward = 0.0;
    bool terminated = false;
    if (!failed) {
      next = next.cwiseMax(lo_).cwiseMin(hi_);
      TaskInput in;
      in.state = obs_.col(i).data();
      in.action = act_.col(i).data();
      in.next_state = next.data();
      in.action_dim = action_dim();
      in.real = nullptr;
      if (guarded) {
        guard_.disagreement_sum += disagreement_[i];
        ++guard_.measured;
      }
      if (halting && disagreement_[i] > halt_limit_) {
        // MOReL's absorbing HALT state: the episode ends here, no value is bootstrapped.
        reward = options_.halt_reward;
        terminated = true;
        ++guard_.halts;
      } else {
        const TaskOutput t = task_->evaluate(in, memory_[ui]);
        reward = t.reward;
        terminated = t.terminated;
        if (penalize) reward -= options_.disagreement_penalty * spread_.col(i).mean();
        if (lambda > 0.0) {
          const double pen = lambda * uncertainty_[i];
          reward -= pen;
          guard_.penalty_sum += pen;
        }
      }
    } else {
      // The prediction is meaningless: end the episode and report the last finite state.
      next = obs_.col(i);
    }
    if (out.record(i, reward, terminated, failed, max_steps, returns_[ui], lengths_[ui]))
      reset_one(i, next);
  }
  obs_ = out.obs;
  total_steps_ += n;
  guard_.steps += n;
}

void ModelVecEnv::predict_guarded(Eigen::Ref<Eigen::MatrixXd> next) {
  const int n = num_envs();
  model_->predict_members(obs_, act_, members_, ws_);
  const auto k_count = static_cast<std::uint64_t>(model_->ensemble_size());
  for (int j = 0; j < n; ++j) {
    switch (options_.member_mode) {
      case MemberMode::kRandom:
        composed_.col(j) = members_.mean[member_rng_.uniform_int(k_count)].col(j);
        break;
      case MemberMode::kMean: {
        composed_.col(j) = members_.mean[0].col(j);
        for (std::size_t k = 1; k < k_count; ++k) composed_.col(j) += members_.mean[k].col(j);
        composed_.col(j) *= 1.0f / static_cast<float>(k_count);
        break;
      }
      case MemberMode::kFixed:
        composed_.col(j) = members_.mean[static_cast<std::size_t>(options_.member)].col(j);
        break;
    }
  }
  model_->compose_next(obs_, composed_, next);
  max_pairwise_disagreement(members_, disagreement_);
  if (options_.uncertainty_penalty > 0.0)  // u is only the penalty's (HALT uses d)
    uncertainty_of(members_, options_.uncertainty, disagreement_, uncertainty_);
}

}  // namespace selfmodel
