#pragma once
/// @file
/// Episodes recorded for the 3D viewer (docs/viewer.md): every link's world pose per control
/// step of a real episode (replayed on a BulletEnv from the same reset), of the same policy's
/// imagined episode in a self-model (joint positions from the predicted state, the torso pose
/// integrated from the predicted velocities), or of a recorded trajectory CSV.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/experiment/transfer_diagnostics.hpp"
#include "selfmodel/sim/link_geometry.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// One recorded motion of the robot: F frames (frame 0 = the start, frame t = after step t).
struct ViewTrack {
  std::string label;      ///< shown in the page ("policy.smpol", "imagined", a CSV name)
  int group = 0;          ///< lane: tracks of different groups are drawn side by side
  int episode = 0;        ///< episode index within the group
  bool imagined = false;  ///< drawn as a translucent ghost
  std::vector<std::vector<Pose>> frames;  ///< frames[t][link]: world pose of each link frame
  /// F values: torso centre of mass x, y, z (m) and roll, pitch, yaw (rad) of each frame.
  std::vector<std::array<double, 6>> torso;
  std::vector<double> returns;  ///< F values: return so far (0 at frame 0)
  Eigen::MatrixXd contacts;     ///< num_feet × F foot contact flags (0 × F when unknown)
  std::vector<double> error;    ///< F values: open-loop error of an imagined frame (NaN: none); empty for real tracks
};

/// Everything the page draws: the robot's shapes and the tracks.
struct ViewScene {
  std::string title;
  std::string robot;                            ///< robot name
  double dt = 0.0165;                           ///< seconds per frame (control step)
  std::vector<std::string> link_names;          ///< RobotModel::links() order
  std::vector<std::string> foot_names;          ///< contact rows of ViewTrack::contacts
  std::vector<std::vector<LinkShape>> shapes;   ///< per link (link_shapes)
  int torso_link = 0;                           ///< index of the torso link (the camera follows it)
  std::vector<ViewTrack> tracks;
};

/// An empty scene of `robot` (names and shapes), `dt` s per frame.
ViewScene make_view_scene(const RobotModel& robot, const std::string& title, double dt);

/// The real tracks of `episodes` (run_policy_episodes or diagnose_transfer output, run on
/// BulletVecEnv with `env` and `seed`): each episode's actions are replayed on a BulletEnv reset
/// as BulletVecEnv resets env i, recording the link poses and foot contacts of every frame.
/// Throws std::logic_error if a replayed state differs from the recorded one (the replay would
/// not show the episode), ConfigError if an episode's shapes do not fit the robot.
std::vector<ViewTrack> record_real_tracks(std::shared_ptr<const RobotModel> robot, const WorldOptions& env,
                                          std::uint64_t seed, const std::vector<PairedEpisode>& episodes,
                                          const std::string& label, int group);

/// Link poses of imagined states (layout().dim() × F, kind kSelfModel; the robot the layout was
/// built for): joint positions from channel "q", roll and pitch from the state, yaw held at
/// `start_yaw` (the state has no yaw rate), the torso centre of mass at `start_position` at frame
/// 0 and then moved by Rz(start_yaw)·(v_x, v_y)·dt per step with the velocity of the new state
/// (as the walk task scores it), its height from channel "z" if present, else integrated from v_z
/// (as the jump task does). Throws ConfigError for another state kind or a size mismatch.
std::vector<std::vector<Pose>> pose_imagined_states(const RobotModel& robot, const StateLayout& layout,
                                                    double dt, const Eigen::MatrixXd& states,
                                                    const std::array<double, 3>& start_position,
                                                    double start_yaw);

/// The imagined track of a diagnosed episode (imagined_states, imagined_rewards, the open-loop
/// error per frame), posed by pose_imagined_states from the torso position and yaw of `real`'s
/// first frame (the real track of the same episode). Throws ConfigError as pose_imagined_states.
ViewTrack imagined_track(const RobotModel& robot, const StateLayout& layout, double dt,
                         const PairedEpisode& episode, const ViewTrack& real, const std::string& label);

/// A track from a trajectory CSV in selfmodel-replay's format (columns x, y, z, roll, pitch, yaw
/// of the torso centre of mass and q_<motor> for every motor; contact_<foot> and `return` used
/// when present), posed by forward_kinematics. Throws ConfigError naming the file and the first
/// missing column, FormatError for a malformed CSV, IoError if unreadable.
ViewTrack trajectory_track(const std::filesystem::path& path, const RobotModel& robot, const std::string& label,
                           int group);

}  // namespace selfmodel
