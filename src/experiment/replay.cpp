#include "selfmodel/experiment/replay.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"

namespace selfmodel {

int Trajectory::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  throw ConfigError("trajectory has no column '" + name + "'");
}

Trajectory replay_actions(std::shared_ptr<const RobotModel> robot, const Eigen::MatrixXd& actions,
                          ResetMode mode, std::uint64_t seed, const PhysicsOptions& physics) {
  if (!robot) throw ConfigError("replay_actions: robot is null");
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

  World world(robot, physics);
  Rng rng = Rng(seed).derive("replay");
  world.reset(mode, rng);
  const Eigen::Index steps = actions.rows();
  traj.rows.setZero(steps + 1, static_cast<Eigen::Index>(traj.columns.size()));
  Eigen::VectorXd q(m), qd(m), tau(m), contacts(f), a(m);
  Eigen::Index filled = 0;
  auto record = [&](Eigen::Index t) {
    auto row = traj.rows.row(t);
    const auto p = world.torso_position();
    const auto rpy = world.torso_rpy();
    const auto v = world.torso_linear_velocity();
    world.motor_positions(q);
    world.motor_velocities(qd);
    world.foot_contacts(contacts);
    world.applied_torques(tau);
    int k = 0;
    row[k++] = static_cast<double>(t);
    for (double x : p) row[k++] = x;
    for (double x : rpy) row[k++] = x;
    for (double x : v) row[k++] = x;
    for (int i = 0; i < m; ++i) row[k++] = q[i];
    for (int i = 0; i < m; ++i) row[k++] = qd[i];
    for (int i = 0; i < f; ++i) row[k++] = contacts[i];
    for (int i = 0; i < m; ++i) row[k++] = tau[i];
    filled = t + 1;
  };
  record(0);
  for (Eigen::Index t = 0; t < steps; ++t) {
    a = actions.row(t).transpose();
    world.step(a);
    if (!world.numerically_ok()) break;
    record(t + 1);
  }
  traj.rows.conservativeResize(filled, Eigen::NoChange);
  return traj;
}

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    // Trim blanks and a trailing carriage return (files written on Windows).
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

template <class Err>
Trajectory read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Err("cannot open CSV file '" + path.string() + "'");
  Trajectory t;
  std::string line;
  int line_no = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto cells = split_csv_line(line);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw Err(path.string() + ":" + std::to_string(line_no) + ": expected " +
                std::to_string(t.columns.size()) + " values (one per header column), found " +
                std::to_string(cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!parse_double(cells[c], row[c]))
        throw Err(path.string() + ":" + std::to_string(line_no) + ": column " +
                  std::to_string(c + 1) + " ('" + t.columns[c] + "'): expected a number, found '" +
                  cells[c] + "'");
    rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw Err(path.string() + ": expected a header row, found an empty file");
  t.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      t.rows(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return t;
}

}  // namespace

Trajectory read_trajectory_csv(const std::filesystem::path& path) {
  return read_csv_table<FormatError>(path);
}

Eigen::MatrixXd read_action_csv(const std::filesystem::path& path, const RobotModel& robot) {
  const Trajectory t = read_csv_table<ConfigError>(path);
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
  write_atomic(path, [&](std::ostream& out) {
    for (std::size_t c = 0; c < trajectory.columns.size(); ++c)
      out << (c ? "," : "") << trajectory.columns[c];
    out << "\n";
    char buf[64];
    for (Eigen::Index r = 0; r < trajectory.rows.rows(); ++r) {
      for (Eigen::Index c = 0; c < trajectory.rows.cols(); ++c) {
        std::snprintf(buf, sizeof buf, "%.9g", trajectory.rows(r, c));
        out << (c ? "," : "") << buf;
      }
      out << "\n";
    }
  });
}

}  // namespace selfmodel
