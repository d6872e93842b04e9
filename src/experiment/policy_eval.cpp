#include "selfmodel/experiment/policy_eval.hpp"

#include <algorithm>
#include <sstream>

#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel {

namespace {

// Builds the env and trajectory observer, then runs `run(env, observer)`.
template <class Run>
RealEvalResult run_real_eval(const std::shared_ptr<const RobotModel>& robot, const BulletEnvOptions& env,
                             const TaskOptions& task, const RealEvalOptions& options, Run run) {
  BulletEnvOptions eo = env;
  eo.num_envs = std::max(1, std::min(options.num_envs, options.episodes));
  eo.threads = options.threads;
  const StateLayout layout(*robot, eo.state);
  BulletVecEnv venv(robot, eo, make_task(*robot, layout, eo.physics.control_dt, task));
  RealEvalResult out;
  EvalObserver observer;
  if (options.record_trajectories) {
    out.trajectories.resize(static_cast<std::size_t>(options.episodes));
    observer = [&](int i, int episode, int step) {
      if (episode >= options.episodes) return;
      TorsoTrajectory& tr = out.trajectories[static_cast<std::size_t>(episode)];
      tr.episode = episode;
      const auto p = venv.world(i).torso_position();
      tr.t.push_back(step * venv.control_dt());
      tr.x.push_back(p[0]);
      tr.y.push_back(p[1]);
      tr.z.push_back(p[2]);
    };
  }
  out.evaluation = run(venv, observer);
  return out;
}

}  // namespace

RealEvalResult evaluate_in_real_env(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& env,
                                    const TaskOptions& task, GaussianPolicy& policy,
                                    const RealEvalOptions& options, std::uint64_t seed) {
  return run_real_eval(robot, env, task, options, [&](VecEnv& venv, const EvalObserver& observer) {
    return evaluate_policy(venv, policy, options.episodes, seed, options.deterministic, observer);
  });
}

ActionFunction baseline_actions(Baseline baseline, std::uint64_t seed) {
  if (baseline == Baseline::kZero)
    return [](const Eigen::MatrixXd&, Eigen::MatrixXd& act) { act.setZero(); };
  auto rng = std::make_shared<Rng>(Rng(seed).derive("eval/noise"));
  return [rng](const Eigen::MatrixXd&, Eigen::MatrixXd& act) {
    for (Eigen::Index j = 0; j < act.cols(); ++j)
      for (Eigen::Index i = 0; i < act.rows(); ++i) act(i, j) = rng->uniform(-1.0, 1.0);
  };
}

RealEvalResult evaluate_baseline_in_real_env(std::shared_ptr<const RobotModel> robot,
                                             const BulletEnvOptions& env, const TaskOptions& task,
                                             Baseline baseline, const RealEvalOptions& options,
                                             std::uint64_t seed) {
  return run_real_eval(robot, env, task, options, [&](VecEnv& venv, const EvalObserver& observer) {
    return evaluate_actions(venv, baseline_actions(baseline, seed), options.episodes, seed, observer);
  });
}

void write_trajectories_csv(const std::filesystem::path& path,
                            const std::vector<TorsoTrajectory>& trajectories) {
  std::ostringstream o;
  o.precision(9);
  o << "episode,step,t,x,y,z\n";
  for (const TorsoTrajectory& tr : trajectories)
    for (std::size_t k = 0; k < tr.t.size(); ++k)
      o << tr.episode << ',' << k << ',' << tr.t[k] << ',' << tr.x[k] << ',' << tr.y[k] << ',' << tr.z[k] << '\n';
  write_atomic(path, o.str());
}

void write_trajectory_plots(const std::filesystem::path& dir,
                            const std::vector<TorsoTrajectory>& trajectories, const std::string& title) {
  std::vector<SvgSeries> path, height;
  for (const TorsoTrajectory& tr : trajectories) {
    const std::string label = trajectories.size() <= 10 ? "episode " + std::to_string(tr.episode) : "";
    path.push_back({label, tr.x, tr.y, "", false});
    height.push_back({label, tr.t, tr.z, "", false});
  }
  SvgPlotOptions po;
  po.title = title + ": torso path seen from above";
  po.x_label = "x (m)";
  po.y_label = "y (m)";
  po.equal_aspect = true;
  write_svg_line_plot(dir / "path.svg", path, po);
  SvgPlotOptions ho;
  ho.title = title + ": torso height";
  ho.x_label = "time (s)";
  ho.y_label = "z (m)";
  write_svg_line_plot(dir / "height.svg", height, ho);
}

}  // namespace selfmodel
