#include "selfmodel/experiment/collect.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/log.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/bullet_env.hpp"

namespace selfmodel {

void CollectOptions::validate() const {
  if (steps < 1) throw ConfigError("collect.steps: expected an integer >= 1, found " + std::to_string(steps));
  if (episode_steps < 1)
    throw ConfigError("collect.episode_steps: expected an integer >= 1, found " +
                      std::to_string(episode_steps));
  validate_worlds("collect");
}

namespace {

// One episode's transitions, before they are appended to the dataset.
struct EpisodeBuffer {
  Eigen::MatrixXd states, actions, next_states;
  int length = 0;
  bool failed = false;
};

void run_episode(BulletEnv& env, const CollectOptions& options, const Rng& root,
                 std::int64_t episode, EpisodeBuffer& buf) {
  Rng rng = root.derive(static_cast<std::uint64_t>(episode));
  const int m = env.robot().num_motors();
  env.reset(options.reset_mode, rng);
  Eigen::VectorXd s(buf.states.rows()), a(m);
  env.observe(s);
  buf.length = 0;
  buf.failed = false;
  for (int t = 0; t < options.episode_steps; ++t) {
    for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1.0, 1.0);
    const bool ok = env.step(a);
    auto next = buf.next_states.col(t);
    if (!ok) {
      buf.failed = true;
      break;
    }
    env.observe(next);
    if (!next.allFinite()) {
      buf.failed = true;
      break;
    }
    buf.states.col(t) = s;
    buf.actions.col(t) = a;
    s = next;
    ++buf.length;
  }
}

}  // namespace

Dataset collect_random_motion(std::shared_ptr<const RobotModel> robot, const CollectOptions& options,
                              std::uint64_t seed, const ProgressCallback& progress) {
  if (!robot) throw std::invalid_argument("collect_random_motion: robot is null");
  options.validate();
  const StateLayout layout(*robot, options.state);
  const int dim = layout.dim(), m = robot->num_motors();
  const Rng root = Rng(seed).derive("collect");

  Dataset data;
  data.robot = robot->name();
  data.layout_signature = layout.signature();
  data.state_names = layout.value_names();
  data.action_names = robot->motor_names();
  data.control_dt = options.physics.control_dt;
  data.seed = seed;
  data.states.resize(dim, options.steps);
  data.actions.resize(m, options.steps);
  data.next_states.resize(dim, options.steps);
  data.terminated.assign(static_cast<std::size_t>(options.steps), 0);
  data.episode_begin.push_back(0);

  const int workers = options.threads;
  std::vector<BulletEnv> envs;
  std::vector<EpisodeBuffer> bufs(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) {
    envs.emplace_back(robot, options.physics, layout);
    bufs[w].states.resize(dim, options.episode_steps);
    bufs[w].actions.resize(m, options.episode_steps);
    bufs[w].next_states.resize(dim, options.episode_steps);
  }

  std::int64_t filled = 0, episode = 0;
  while (filled < options.steps) {
    // A batch of `workers` episodes in parallel, appended in episode order.
#pragma omp parallel for schedule(static, 1) num_threads(workers) if (workers > 1)
    for (int w = 0; w < workers; ++w) run_episode(envs[w], options, root, episode + w, bufs[w]);
    for (int w = 0; w < workers && filled < options.steps; ++w) {
      const EpisodeBuffer& b = bufs[w];
      const std::int64_t take = std::min<std::int64_t>(b.length, options.steps - filled);
      if (take > 0) {
        data.states.middleCols(filled, take) = b.states.leftCols(take);
        data.actions.middleCols(filled, take) = b.actions.leftCols(take);
        data.next_states.middleCols(filled, take) = b.next_states.leftCols(take);
        filled += take;
        if (b.failed && take == b.length) data.terminated[static_cast<std::size_t>(filled - 1)] = 1;
        data.episode_begin.push_back(filled);
      }
    }
    episode += workers;
    if (progress) {
      ProgressEvent ev;
      ev.stage = "collect";
      ev.done = filled;
      ev.total = options.steps;
      progress(ev);
    }
  }
  data.validate("collected data");
  return data;
}

CollectFileSummary collect_to_file(const CollectRunConfig& cfg, const RunOutput& out,
                                   const ProgressCallback& progress) {
  refuse_overwrite(out.path, out.force);
  auto robot = load_robot(cfg.robot);
  log_info("collecting " + std::to_string(cfg.collect.steps) + " random-motion steps of '" +
           robot->name() + "' (seed " + std::to_string(cfg.seed) + ")");
  const Dataset data = collect_random_motion(robot, cfg.collect, cfg.seed, progress);
  nlohmann::json provenance = make_run_info(cfg.seed, out.command_line);
  provenance["config"] = to_yaml(cfg);
  save_dataset(out.path, data, provenance);
  CollectFileSummary summary;
  summary.transitions = data.num_transitions();
  summary.episodes = data.num_episodes();
  summary.state_dim = data.state_dim();
  summary.action_dim = data.action_dim();
  return summary;
}

}  // namespace selfmodel
