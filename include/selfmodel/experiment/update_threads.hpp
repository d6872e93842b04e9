#pragma once
/// @file
/// The apps' handle on PPO's update threads (rl/ppo_threads.hpp; the apps include only core/
/// and experiment/).
namespace selfmodel {

/// set_ppo_update_threads(threads): every later PPO update in this process runs on 1 or 2
/// threads (the same bytes either way). ConfigError naming `flag` if threads < 1.
void set_update_threads_flag(int threads, const char* flag);

}  // namespace selfmodel
