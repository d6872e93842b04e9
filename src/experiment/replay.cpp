#include "selfmodel/experiment/replay.hpp"

#include <cmath>
#include <stdexcept>

#include "selfmodel/core/csv.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/env/bullet_env.hpp"

namespace selfmodel {

Trajectory replay_actions(std::shared_ptr<const RobotModel> robot, const Eigen::MatrixXd& actions,
                          ResetMode mode, std::uint64_t seed, const PhysicsOptions& physics) {
  if (!robot) throw std::invalid_argument("replay_actions: robot is null");
  const int m = robot->num_motors(), f = robot->num_feet();
  if (actions.cols() != m)
    throw ConfigError("replay_actions: expected " + std::to_string(m) + " action columns for robot '" +
                      robot->name() + "', found " + std::to_string(actions.cols()));
  Trajectory traj;
  traj.columns = {"step", "x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz"};
  const auto motors = robot->motor_names();
  for (const auto& n : motors) traj.columns.push_back("q_" + n);
  for (const auto& n : motors) traj.columns.push_back("qd_" + n);
  for (const auto& n : robot->foot_links()) traj.columns.push_back("contact_" + n);
  for (const auto& n : motors) traj.columns.push_back("tau_" + n);

  BulletEnv env(robot, physics, StateLayout(*robot, StateOptions{}));  // the layout is not used
  Rng rng = Rng(seed).derive("replay");
  env.reset(mode, rng);
  const Eigen::Index steps = actions.rows();
  traj.rows.setZero(steps + 1, static_cast<Eigen::Index>(traj.columns.size()));
  Eigen::VectorXd a(m);
  RobotReading r;
  Eigen::Index filled = 0;
  auto record = [&](Eigen::Index t) {
    auto row = traj.rows.row(t);
    env.read(r);
    int k = 0;
    row[k++] = static_cast<double>(t);
    for (double x : r.position) row[k++] = x;
    for (double x : r.rpy) row[k++] = x;
    for (double x : r.linear_velocity) row[k++] = x;
    for (int i = 0; i < m; ++i) row[k++] = r.q[i];
    for (int i = 0; i < m; ++i) row[k++] = r.qd[i];
    for (int i = 0; i < f; ++i) row[k++] = r.contacts[i];
    for (int i = 0; i < m; ++i) row[k++] = r.torques[i];
    filled = t + 1;
  };
  record(0);
  for (Eigen::Index t = 0; t < steps; ++t) {
    a = actions.row(t).transpose();
    if (!env.step(a)) break;
    record(t + 1);
  }
  traj.rows.conservativeResize(filled, Eigen::NoChange);
  return traj;
}

Trajectory read_trajectory_csv(const std::filesystem::path& path) { return read_csv_table(path); }

Eigen::MatrixXd read_action_csv(const std::filesystem::path& path, const RobotModel& robot) {
  CsvTable t;
  try {
    t = read_csv_table(path);
  } catch (const FormatError& e) {
    throw ConfigError(e.what());  // an action file is user input (exit code 2), same message
  }
  const auto motors = robot.motor_names();
  if (t.columns != motors) {
    std::string want, got;
    for (const auto& n : motors) want += (want.empty() ? "" : ",") + n;
    for (const auto& n : t.columns) got += (got.empty() ? "" : ",") + n;
    throw ConfigError(path.string() + ":1: expected the header '" + want + "' (robot '" +
                      robot.name() + "' motor order), found '" + got + "'");
  }
  for (Eigen::Index r = 0; r < t.rows.rows(); ++r)
    for (Eigen::Index c = 0; c < t.rows.cols(); ++c) {
      const double v = t.rows(r, c);
      if (!std::isfinite(v) || v < -1.0 || v > 1.0)
        throw ConfigError(path.string() + ": data row " + std::to_string(r + 1) + ", column '" +
                          t.columns[static_cast<std::size_t>(c)] +
                          "': expected a finite action in [-1, 1], found " + std::to_string(v));
    }
  if (t.rows.rows() == 0) throw ConfigError(path.string() + ": expected at least one action row");
  return t.rows;
}

void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory) {
  write_csv_table(path, trajectory);
}

ReplayFileSummary replay_actions_file(const std::string& robot, const std::filesystem::path& actions,
                                      const RunOutput& out, ResetMode mode, std::uint64_t seed) {
  refuse_overwrite(out.path, out.force);
  auto robot_model = load_robot(robot);
  const Eigen::MatrixXd acts = read_action_csv(actions, *robot_model);
  const Trajectory traj = replay_actions(robot_model, acts, mode, seed);
  write_trajectory_csv(out.path, traj);
  ReplayFileSummary summary;
  summary.steps = acts.rows();
  summary.rows = traj.rows.rows();
  return summary;
}

}  // namespace selfmodel
