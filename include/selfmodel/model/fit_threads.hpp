#pragma once
/// @file
/// How many threads fit_self_model may use in this process (a run-time resource, like PPO's
/// update threads, that never changes a result; not an option, so configs and their hashes do
/// not depend on it).
namespace selfmodel {

/// Sets the threads of every later fit_self_model in this process: 1 (the default) to K (one
/// ensemble member per thread; more than the ensemble size are not used). Each member trains
/// with its own random stream and scratch and the epoch's means are summed in member order,
/// so the fitted model's bytes are the same for every value. ConfigError if threads < 1. The
/// sweep leaves it at 1 (it runs one cell per core).
void set_fit_threads(int threads);

/// The value set by set_fit_threads (1 until then).
int fit_threads();

}  // namespace selfmodel
