#pragma once
// The Ant-sized self-model and task of bench_dyna and bench_shares: fit_self_model's defaults
// (K = 5, 29 -> 256 -> 256 -> 21 SiLU, float) fitted for one epoch on 1000 random-motion Ant
// transitions (the weights do not change the cost), walk task; and the transfer guards.
#include <cstdint>
#include <memory>

#include <benchmark/benchmark.h>

#include "selfmodel/experiment/collect.hpp"
#include "selfmodel/experiment/dyna.hpp"

namespace selfmodel_bench {

using namespace selfmodel;

struct AntModel {
  Dataset data;
  std::shared_ptr<const SelfModel> model;
  std::shared_ptr<const Task> task;
};

inline const AntModel& ant() {
  static const AntModel a = [] {
    AntModel x;
    auto robot = load_robot("ant");
    CollectOptions c;
    c.steps = 1000;
    x.data = collect_random_motion(robot, c, 0);
    SelfModelOptions o;
    o.max_epochs = 1;
    x.model = std::make_shared<const SelfModel>(fit_self_model(x.data, o, 0));
    x.task = make_task(*robot, StateLayout(*robot, StateOptions{}), x.model->control_dt(), TaskOptions{});
    return x;
  }();
  return a;
}

inline void guard(ModelEnvOptions& o, bool on) {
  if (!on) return;
  o.halt_threshold = 1.0;
  o.halt_reward = 0.0;
  o.uncertainty_penalty = 0.01;
}

/// Seconds summed over a benchmark's iterations of imagined PPO, by part (PpoSummary's timings).
struct PpoTimes {
  double env_s = 0, inf_s = 0, upd_s = 0, wall = 0;
  std::int64_t steps_per_iteration = 0;  ///< imagined steps of one train_ppo call
};

/// Runs train_ppo in `env` once per benchmark iteration (10 updates of options.ppo's batch,
/// seed = iteration index) and sums its timings: the loop bench_dyna and bench_shares share.
inline PpoTimes timed_imagined_ppo(benchmark::State& state, ModelVecEnv& env, const PpoOptions& ppo) {
  PpoOptions o = ppo;
  o.total_steps = static_cast<std::int64_t>(env.num_envs()) * o.num_steps * 10;
  PpoTimes t;
  t.steps_per_iteration = o.total_steps;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const PpoResult r = train_ppo(env, o, seed++);
    t.env_s += r.summary.env_s;
    t.inf_s += r.summary.inference_s;
    t.upd_s += r.summary.update_s;
    t.wall += r.summary.wall_s;
  }
  return t;
}

}  // namespace selfmodel_bench
