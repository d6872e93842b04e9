#include "selfmodel/experiment/update_threads.hpp"

#include <string>

#include "selfmodel/core/error.hpp"
#include "selfmodel/model/fit_threads.hpp"
#include "selfmodel/rl/ppo_threads.hpp"

namespace selfmodel {

void set_update_threads_flag(int threads, const char* flag) {
  if (threads < 1)
    throw ConfigError(std::string(flag) + ": expected an integer >= 1 (threads of each PPO update), found " +
                      std::to_string(threads));
  set_ppo_update_threads(threads);
}

void set_fit_threads_flag(int threads, const char* flag) {
  if (threads < 1)
    throw ConfigError(std::string(flag) + ": expected an integer >= 1 (threads of each self-model fit), found " +
                      std::to_string(threads));
  set_fit_threads(threads);
}

}  // namespace selfmodel
