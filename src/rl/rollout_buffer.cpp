#include "selfmodel/rl/rollout_buffer.hpp"

#include <stdexcept>
#include <string>

namespace selfmodel {

void compute_gae(const Eigen::Ref<const Eigen::MatrixXd>& rewards,
                 const Eigen::Ref<const Eigen::MatrixXd>& values,
                 const Eigen::Ref<const Eigen::MatrixXd>& next_values,
                 const Eigen::Ref<const Eigen::MatrixXd>& terminated,
                 const Eigen::Ref<const Eigen::MatrixXd>& done, double gamma, double lambda,
                 Eigen::MatrixXd& advantages, Eigen::MatrixXd& returns) {
  const Eigen::Index T = rewards.rows(), N = rewards.cols();
  auto same = [&](const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.rows() == T && m.cols() == N; };
  if (!same(values) || !same(next_values) || !same(terminated) || !same(done))
    throw std::invalid_argument("compute_gae: every input must be " + std::to_string(T) + " × " +
                                std::to_string(N));
  advantages.resize(T, N);
  returns.resize(T, N);
  for (Eigen::Index i = 0; i < N; ++i) {
    double next_adv = 0.0;
    for (Eigen::Index t = T - 1; t >= 0; --t) {
      const double boot = terminated(t, i) != 0.0 ? 0.0 : next_values(t, i);
      const double delta = rewards(t, i) + gamma * boot - values(t, i);
      const double carry = done(t, i) != 0.0 ? 0.0 : next_adv;
      next_adv = delta + gamma * lambda * carry;
      advantages(t, i) = next_adv;
      returns(t, i) = next_adv + values(t, i);
    }
  }
}

RolloutBuffer::RolloutBuffer(int obs_dim, int action_dim, int num_envs_, int max_steps_)
    : num_envs(num_envs_), max_steps(max_steps_) {
  const Eigen::Index n = static_cast<Eigen::Index>(num_envs) * max_steps;
  obs.setZero(obs_dim, n);
  actions.setZero(action_dim, n);
  log_probs.setZero(n);
  rewards.setZero(max_steps, num_envs);
  values.setZero(max_steps, num_envs);
  next_values.setZero(max_steps, num_envs);
  terminated.setZero(max_steps, num_envs);
  done.setZero(max_steps, num_envs);
}

void RolloutBuffer::finish(double gamma, double lambda) {
  compute_gae(rewards.topRows(steps), values.topRows(steps), next_values.topRows(steps),
              terminated.topRows(steps), done.topRows(steps), gamma, lambda, advantages, returns);
}

}  // namespace selfmodel
