#include "experiment/transition_recorder.hpp"

#include "selfmodel/core/error.hpp"
#include "selfmodel/env/state_layout.hpp"

namespace selfmodel::iterative_detail {

TransitionRecorder::TransitionRecorder(const BulletVecEnv& env, const std::string& robot,
                                       const std::vector<std::string>& action_names, std::int64_t steps,
                                       std::uint64_t seed)
    : steps_(steps) {
  const int s = env.obs_dim(), a = env.action_dim();
  d_.robot = robot;
  d_.layout_signature = env.layout().signature();
  d_.state_names = env.layout().value_names();
  d_.action_names = action_names;
  d_.control_dt = env.control_dt();
  d_.seed = seed;
  d_.states.resize(s, steps);
  d_.actions.resize(a, steps);
  d_.next_states.resize(s, steps);
  d_.terminated.assign(static_cast<std::size_t>(steps), 0);
  d_.episode_begin = {0};
}

void TransitionRecorder::add(const Eigen::Ref<const Eigen::VectorXd>& obs,
                             const Eigen::Ref<const Eigen::VectorXd>& action, const VecStep& out) {
  if (t_ >= steps_) throw Error("TransitionRecorder: more than " + std::to_string(steps_) + " transitions");
  const std::int64_t t = t_++;
  d_.states.col(t) = obs;
  d_.actions.col(t) = action;
  const bool done = out.done(0);
  d_.next_states.col(t) = done ? out.final_obs.col(0) : out.obs.col(0);
  if (out.terminated[0]) d_.terminated[static_cast<std::size_t>(t)] = 1;
  if (done && t + 1 < steps_) d_.episode_begin.push_back(t + 1);
  if (done) returns_.push_back(out.episode_return[0]);
}

Dataset TransitionRecorder::finish() {
  if (t_ != steps_)
    throw Error("TransitionRecorder: " + std::to_string(t_) + " of " + std::to_string(steps_) +
                " transitions recorded");
  d_.episode_begin.push_back(steps_);
  d_.validate("policy data");
  return std::move(d_);
}

RecordingVecEnv::RecordingVecEnv(BulletVecEnv& env, TransitionRecorder& recorder) : env_(env), recorder_(recorder) {
  if (env.num_envs() != 1) throw Error("RecordingVecEnv: expected an env of one world");
}

void RecordingVecEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) {
  env_.reset(seed, obs);
  obs_ = obs.col(0);
}

void RecordingVecEnv::step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) {
  act_ = actions.col(0).cwiseMax(-1.0).cwiseMin(1.0);
  env_.step(act_, out);
  recorder_.add(obs_, act_, out);
  obs_ = out.obs.col(0);
}

}  // namespace selfmodel::iterative_detail
