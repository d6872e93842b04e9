#include "selfmodel/model/dataset.hpp"

#include <cmath>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

void Dataset::validate(const std::string& where) const {
  auto fail = [&](const std::string& what) { throw FormatError(where + ": " + what); };
  const std::int64_t n = num_transitions();
  if (actions.cols() != n || next_states.cols() != n)
    fail("expected states, actions and next_states with the same number of transitions, found " +
         std::to_string(n) + ", " + std::to_string(actions.cols()) + ", " +
         std::to_string(next_states.cols()));
  if (next_states.rows() != states.rows())
    fail("expected next_states with " + std::to_string(states.rows()) + " rows, found " +
         std::to_string(next_states.rows()));
  if (static_cast<int>(state_names.size()) != state_dim())
    fail("expected " + std::to_string(state_dim()) + " state names, found " +
         std::to_string(state_names.size()));
  if (static_cast<int>(action_names.size()) != action_dim())
    fail("expected " + std::to_string(action_dim()) + " action names, found " +
         std::to_string(action_names.size()));
  if (static_cast<std::int64_t>(terminated.size()) != n)
    fail("expected " + std::to_string(n) + " terminated flags, found " +
         std::to_string(terminated.size()));
  if (episode_begin.size() < 2 || episode_begin.front() != 0 || episode_begin.back() != n)
    fail("expected episode boundaries from 0 to " + std::to_string(n));
  for (std::size_t e = 1; e < episode_begin.size(); ++e)
    if (episode_begin[e] <= episode_begin[e - 1])
      fail("episode boundaries must increase strictly; episode " + std::to_string(e - 1) +
           " is empty or negative");
  auto check_finite = [&](const Eigen::MatrixXd& m, const char* name) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        if (!std::isfinite(m(i, j)))
          fail(std::string("non-finite value in ") + name + " at transition " + std::to_string(j) +
               ", value " + std::to_string(i));
  };
  check_finite(states, "states");
  check_finite(actions, "actions");
  check_finite(next_states, "next_states");
  if (!(control_dt > 0.0)) fail("expected control_dt > 0, found " + std::to_string(control_dt));
}

}  // namespace selfmodel
