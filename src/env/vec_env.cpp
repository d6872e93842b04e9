#include "selfmodel/env/vec_env.hpp"

namespace selfmodel {

void VecStep::resize(int obs_dim, int num_envs) {
  if (obs.rows() == obs_dim && obs.cols() == num_envs) return;
  obs.setZero(obs_dim, num_envs);
  final_obs.setZero(obs_dim, num_envs);
  reward.setZero(num_envs);
  terminated.assign(static_cast<std::size_t>(num_envs), 0);
  truncated.assign(static_cast<std::size_t>(num_envs), 0);
  numerical_failure.assign(static_cast<std::size_t>(num_envs), 0);
  episode_return.setZero(num_envs);
  episode_length.assign(static_cast<std::size_t>(num_envs), 0);
}

bool VecStep::record(int i, double r, bool term, bool failed, int max_episode_steps,
                     double& running_return, int& running_length) {
  const auto ui = static_cast<std::size_t>(i);
  term = term || failed;
  running_return += r;
  ++running_length;
  const bool trunc = !term && running_length >= max_episode_steps;
  reward[i] = r;
  terminated[ui] = term;
  truncated[ui] = trunc;
  numerical_failure[ui] = failed;
  if (!term && !trunc) return false;
  final_obs.col(i) = obs.col(i);
  episode_return[i] = running_return;
  episode_length[ui] = running_length;
  return true;
}

}  // namespace selfmodel
