#pragma once
/// @file
/// Replaying a fixed action sequence on a robot and recording its trajectory with the columns of
/// the PyBullet reference trajectories (shared/reference/pybullet_trajectories/README.md), so
/// that any user can compare the port with PyBullet or with a real robot's log.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/core/csv.hpp"
#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/env/bullet_env.hpp"

namespace selfmodel {

/// A trajectory: one row per control step, named columns (core/csv.hpp).
using Trajectory = CsvTable;

/// Applies `actions` (T × num_motors, row t = action of control step t, motor order) from a reset
/// in `mode` (kZero: all joints zero as the reference runs; kNoisy: the robot's seeded reset) and
/// records T+1 rows: step, x, y, z (torso COM, m), roll, pitch, yaw (rad), vx, vy, vz (torso COM
/// world velocity, m/s), q_<motor>, qd_<motor>, contact_<foot>, tau_<motor> (torque applied in
/// the step ending at that row). A non-finite state stops the replay early (fewer rows).
/// Throws ConfigError if `actions` has not one column per motor, std::invalid_argument for a
/// null robot.
Trajectory replay_actions(std::shared_ptr<const RobotModel> robot, const Eigen::MatrixXd& actions,
                          ResetMode mode, std::uint64_t seed, const PhysicsOptions& physics = {});

/// Reads an action CSV: a header row of motor names in the robot's motor order, then one row per
/// control step with values in [−1, 1]. Throws ConfigError naming the file, line and column of
/// the first problem (wrong header, wrong count, non-number, non-finite, out of range).
Eigen::MatrixXd read_action_csv(const std::filesystem::path& path, const RobotModel& robot);

/// Writes a trajectory as CSV (header, then rows with 9 significant digits), atomically
/// (write_csv_table). Throws IoError if the file cannot be written.
void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory);

/// Reads a numeric CSV with a header row (e.g. a reference trajectory) with read_csv_table.
/// Throws FormatError naming the file and line of the first malformed row.
Trajectory read_trajectory_csv(const std::filesystem::path& path);

/// Sizes of a replay written by replay_actions_file.
struct ReplayFileSummary {
  Eigen::Index steps = 0;  ///< control steps in the action file
  Eigen::Index rows = 0;   ///< trajectory rows written (steps + 1 unless the state became non-finite)
};

/// selfmodel-replay's run: refuses an existing out.path unless out.force (refuse_overwrite),
/// loads `robot` (name or .yaml/.urdf path), reads `actions` (read_action_csv), replays them
/// from a reset in `mode` with `seed` (replay_actions, default physics) and writes the
/// trajectory to out.path (write_trajectory_csv). Throws RobotError, ConfigError (bad action
/// file) or IoError.
ReplayFileSummary replay_actions_file(const std::string& robot, const std::filesystem::path& actions,
                                      const RunOutput& out, ResetMode mode, std::uint64_t seed);

}  // namespace selfmodel
