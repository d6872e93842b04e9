#pragma once
/// @file
/// The apps' handle on PPO's update threads (rl/ppo_threads.hpp) and the self-model fit's
/// threads (model/fit_threads.hpp); the apps include only core/ and experiment/.
namespace selfmodel {

/// set_ppo_update_threads(threads): every later PPO update in this process runs on 1 or 2
/// threads (the same bytes either way). ConfigError naming `flag` if threads < 1.
void set_update_threads_flag(int threads, const char* flag);

/// set_fit_threads(threads): every later self-model fit in this process runs its ensemble
/// members on up to `threads` threads (the same bytes either way). ConfigError naming `flag` if
/// threads < 1.
void set_fit_threads_flag(int threads, const char* flag);

}  // namespace selfmodel
