#pragma once
/// @file
/// How many threads PPO's update may use in this process (a run-time resource, like the env's
/// worker threads, that never changes a result; not an option, so configs and their hashes do
/// not depend on it).
namespace selfmodel {

/// Sets the threads of every later PPO update in this process: 1 (the default) or 2 (the
/// actor's forward, backward and Adam step on one thread, the critic's on the other; more are
/// not used). The bytes of the trained policy are the same for every value. ConfigError if
/// threads < 1. The sweep leaves it at 1 (it runs one cell per core).
void set_ppo_update_threads(int threads);

/// The value set by set_ppo_update_threads (1 until then).
int ppo_update_threads();

}  // namespace selfmodel
