// Episodes recorded for the viewer: real (replayed), imagined (posed) and from CSV files.
#include "selfmodel/experiment/view_record.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/bullet_env.hpp"
#include "selfmodel/experiment/replay.hpp"

namespace selfmodel {

namespace {

std::array<double, 6> torso_of(const RobotReading& r) {
  return {r.position[0], r.position[1], r.position[2], r.rpy[0], r.rpy[1], r.rpy[2]};
}

void running_return(const std::vector<double>& rewards, std::size_t frames, std::vector<double>& out) {
  out.assign(frames, 0.0);
  for (std::size_t t = 1; t < frames; ++t)
    out[t] = out[t - 1] + (t - 1 < rewards.size() ? rewards[t - 1] : 0.0);
}

// The torso COM position of every imagined frame (see pose_imagined_states).
std::vector<std::array<double, 3>> integrate_torso(const StateLayout& layout, double dt, const Eigen::MatrixXd& states,
                                                   const std::array<double, 3>& start, double yaw) {
  const int v = layout.offset("v");
  const std::optional<int> z = layout.find("z");
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<std::array<double, 3>> out;
  std::array<double, 3> p = start;
  for (Eigen::Index t = 0; t < states.cols(); ++t) {
    const auto x = states.col(t);
    if (t > 0) {  // Rz(yaw) maps the yaw-aligned velocity back to the world
      p[0] += (c * x[v] - s * x[v + 1]) * dt;
      p[1] += (s * x[v] + c * x[v + 1]) * dt;
      p[2] = z ? x[*z] : p[2] + x[v + 2] * dt;
    } else if (z) {
      p[2] = x[*z];
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

ViewScene make_view_scene(const RobotModel& robot, const std::string& title, double dt) {
  ViewScene s;
  s.title = title;
  s.robot = robot.name();
  s.dt = dt;
  for (const LinkInfo& l : robot.links()) s.link_names.push_back(l.name);
  s.foot_names = robot.foot_links();
  s.shapes = link_shapes(robot);
  s.torso_link = robot.torso_link_index();
  return s;
}

std::vector<ViewTrack> record_real_tracks(std::shared_ptr<const RobotModel> robot, const WorldOptions& env,
                                          std::uint64_t seed, const std::vector<PairedEpisode>& episodes,
                                          const std::string& label, int group) {
  if (!robot) throw std::invalid_argument("record_real_tracks: robot is null");
  const StateLayout layout(*robot, env.state);
  BulletEnv replay(robot, env.physics, layout);
  const Rng root = Rng(seed).derive("env");  // BulletVecEnv::reset's streams
  std::vector<ViewTrack> out;
  Eigen::VectorXd obs(layout.dim());
  RobotReading reading;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const PairedEpisode& e = episodes[i];
    if (e.real_states.rows() != layout.dim() || e.real_actions.rows() != robot->num_motors() ||
        e.real_states.cols() != e.real_actions.cols() + 1)
      throw ConfigError("record_real_tracks: episode " + std::to_string(i) + " has states " +
                        std::to_string(e.real_states.rows()) + " x " + std::to_string(e.real_states.cols()) +
                        " and actions " + std::to_string(e.real_actions.rows()) + " x " +
                        std::to_string(e.real_actions.cols()) + ", expected " + std::to_string(layout.dim()) +
                        " x (T+1) and " + std::to_string(robot->num_motors()) + " x T");
    ViewTrack tr;
    tr.label = label;
    tr.group = group;
    tr.episode = static_cast<int>(i);
    Rng rng = root.derive(static_cast<std::uint64_t>(i));
    replay.reset(env.reset_mode, rng);
    const Eigen::Index frames = e.real_states.cols();
    tr.contacts.resize(robot->num_feet(), frames);
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (t > 0) replay.step(e.real_actions.col(t - 1));
      replay.observe(obs);
      // A non-finite real step keeps the last valid state; the replay shows that state too.
      if (obs != e.real_states.col(t) && obs.allFinite())
        throw std::logic_error("record_real_tracks: the replay of episode " + std::to_string(i) +
                               " left the recorded states at step " + std::to_string(t));
      tr.frames.emplace_back();
      replay.link_poses(tr.frames.back());
      replay.read(reading);
      tr.torso.push_back(torso_of(reading));
      tr.contacts.col(t) = reading.contacts;
    }
    running_return(e.real_rewards, static_cast<std::size_t>(frames), tr.returns);
    out.push_back(std::move(tr));
  }
  return out;
}

std::vector<std::vector<Pose>> pose_imagined_states(const RobotModel& robot, const StateLayout& layout,
                                                    double dt, const Eigen::MatrixXd& states,
                                                    const std::array<double, 3>& start_position,
                                                    double start_yaw) {
  if (layout.options().kind != StateKind::kSelfModel)
    throw ConfigError("posing imagined states needs the selfmodel state kind (q, qd, v, roll, pitch), found '" +
                      to_string(layout.options().kind) + "'");
  if (states.rows() != layout.dim() || layout.num_motors() != robot.num_motors())
    throw ConfigError("pose_imagined_states: expected " + std::to_string(layout.dim()) + " state values of robot '" +
                      robot.name() + "', found " + std::to_string(states.rows()));
  const int q = layout.offset("q"), roll = layout.offset("roll"), pitch = layout.offset("pitch");
  const auto positions = integrate_torso(layout, dt, states, start_position, start_yaw);
  std::vector<std::vector<Pose>> out(static_cast<std::size_t>(states.cols()));
  for (Eigen::Index t = 0; t < states.cols(); ++t) {
    const auto x = states.col(t);
    const Pose torso{positions[static_cast<std::size_t>(t)], quaternion_from_rpy(x[roll], x[pitch], start_yaw)};
    forward_kinematics(robot, torso, x.segment(q, robot.num_motors()), out[static_cast<std::size_t>(t)]);
  }
  return out;
}

ViewTrack imagined_track(const RobotModel& robot, const StateLayout& layout, double dt,
                         const PairedEpisode& episode, const ViewTrack& real, const std::string& label) {
  if (real.torso.empty()) throw ConfigError("imagined_track: the real track has no frames");
  const auto& t0 = real.torso.front();
  ViewTrack tr;
  tr.label = label;
  tr.group = real.group;
  tr.episode = real.episode;
  tr.imagined = true;
  tr.frames = pose_imagined_states(robot, layout, dt, episode.imagined_states, {t0[0], t0[1], t0[2]}, t0[5]);
  const std::size_t frames = tr.frames.size();
  const int roll = layout.offset("roll"), pitch = layout.offset("pitch");
  const auto positions = integrate_torso(layout, dt, episode.imagined_states, {t0[0], t0[1], t0[2]}, t0[5]);
  for (std::size_t t = 0; t < frames; ++t) {
    const auto col = episode.imagined_states.col(static_cast<Eigen::Index>(t));
    tr.torso.push_back({positions[t][0], positions[t][1], positions[t][2], col[roll], col[pitch], t0[5]});
  }
  running_return(episode.imagined_rewards, frames, tr.returns);
  if (const std::optional<int> feet = layout.find("feet")) {
    tr.contacts.resize(layout.num_feet(), static_cast<Eigen::Index>(frames));
    for (std::size_t t = 0; t < frames; ++t)
      tr.contacts.col(static_cast<Eigen::Index>(t)) =
          episode.imagined_states.col(static_cast<Eigen::Index>(t)).segment(*feet, layout.num_feet());
  } else {
    tr.contacts.resize(0, static_cast<Eigen::Index>(frames));
  }
  tr.error.assign(frames, std::numeric_limits<double>::quiet_NaN());
  tr.error[0] = 0.0;
  for (std::size_t t = 1; t < frames && t - 1 < episode.open_loop_error.size(); ++t)
    tr.error[t] = episode.open_loop_error[t - 1];
  return tr;
}

ViewTrack trajectory_track(const std::filesystem::path& path, const RobotModel& robot, const std::string& label,
                           int group) {
  const Trajectory traj = read_trajectory_csv(path);
  auto column = [&](const std::string& name, bool required) -> int {
    for (std::size_t c = 0; c < traj.columns.size(); ++c)
      if (traj.columns[c] == name) return static_cast<int>(c);
    if (required)
      throw ConfigError(path.string() + ":1: expected a column '" + name + "' (a selfmodel-replay trajectory of robot '" +
                        robot.name() + "'), found none");
    return -1;
  };
  std::array<int, 6> pose_cols{};
  const char* pose_names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) pose_cols[static_cast<std::size_t>(k)] = column(pose_names[k], true);
  std::vector<int> q_cols;
  for (const std::string& m : robot.motor_names()) q_cols.push_back(column("q_" + m, true));
  std::vector<int> contact_cols;
  for (const std::string& f : robot.foot_links()) contact_cols.push_back(column("contact_" + f, false));
  const int return_col = column("return", false);
  if (traj.rows.rows() == 0) throw ConfigError(path.string() + ": expected at least one trajectory row");
  ViewTrack tr;
  tr.label = label;
  tr.group = group;
  const Eigen::Index frames = traj.rows.rows();
  tr.contacts.setZero(robot.num_feet(), frames);
  Eigen::VectorXd q(robot.num_motors());
  for (Eigen::Index t = 0; t < frames; ++t) {
    const auto row = traj.rows.row(t);
    std::array<double, 6> torso{};
    for (std::size_t k = 0; k < 6; ++k) torso[k] = row[pose_cols[k]];
    for (std::size_t m = 0; m < q_cols.size(); ++m) q[static_cast<Eigen::Index>(m)] = row[q_cols[m]];
    if (!std::isfinite(torso[0] + torso[1] + torso[2] + torso[3] + torso[4] + torso[5]) || !q.allFinite())
      throw ConfigError(path.string() + ": data row " + std::to_string(t + 1) + ": expected finite poses and joint positions");
    tr.torso.push_back(torso);
    tr.frames.emplace_back();
    forward_kinematics(robot, {{torso[0], torso[1], torso[2]}, quaternion_from_rpy(torso[3], torso[4], torso[5])}, q,
                       tr.frames.back());
    for (std::size_t f = 0; f < contact_cols.size(); ++f)
      if (contact_cols[f] >= 0) tr.contacts(static_cast<Eigen::Index>(f), t) = row[contact_cols[f]];
    tr.returns.push_back(return_col >= 0 ? row[return_col] : 0.0);
  }
  return tr;
}

}  // namespace selfmodel
