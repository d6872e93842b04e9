#include "selfmodel/model/model_vec_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
      !state_max.allFinite())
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

ModelVecEnv::ModelVecEnv(std::shared_ptr<const SelfModel> model, std::shared_ptr<const Task> task,
                         ModelEnvData data, const ModelEnvOptions& options)
    : model_(std::move(model)), task_(std::move(task)), data_(std::move(data)), options_(options) {
  if (!model_) throw ConfigError("ModelVecEnv: model is null");
  if (!task_) throw ConfigError("ModelVecEnv: task is null");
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
  model_->prepare(ws_, n);
  obs_.setZero(s, n);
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
  switch (options_.member_mode) {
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
  const int max_steps = max_steps_;
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    auto next = out.obs.col(i);
    const bool failed = !next.allFinite() || (penalize && !spread_.col(i).allFinite());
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
      const TaskOutput t = task_->evaluate(in, memory_[ui]);
      reward = t.reward;
      terminated = t.terminated;
      if (penalize) reward -= options_.disagreement_penalty * spread_.col(i).mean();
    } else {
      // The prediction is meaningless: end the episode and report the last finite state.
      next = obs_.col(i);
    }
    if (out.record(i, reward, terminated, failed, max_steps, returns_[ui], lengths_[ui]))
      reset_one(i, next);
  }
  obs_ = out.obs;
  total_steps_ += n;
}

}  // namespace selfmodel
