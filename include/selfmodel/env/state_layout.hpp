#pragma once
/// @file
/// The state vector: which named channels it holds and where. One StateLayout serves the real
/// env, the self-model (which predicts it) and the tasks (which compute rewards from it).
/// StateObserver (env/state_observer.hpp) fills one from a Bullet World.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel {

/// Which base state vector an environment emits.
enum class StateKind {
  /// The paper's self-model state, 2m+5 values: channels "q" (m joint positions, rad),
  /// "qd" (m joint velocities, rad/s), "v" (torso COM velocity x, y, z in the yaw-aligned frame,
  /// m/s), "roll", "pitch" (rad).
  kSelfModel,
  /// PyBullet's WalkerBase observation, 8+2m+f values, clipped to ±5 (WalkerBase.calc_state): "dz" (z −
  /// initial z), "sin_target", "cos_target", "v_scaled" (0.3 × yaw-frame velocity), "roll",
  /// "pitch", "joints" (interleaved scaled position and 0.1 × velocity), "contacts" (feet,
  /// one step late as in PyBullet).
  kPybullet,
};

/// YAML names of StateKind values ("selfmodel", "pybullet").
inline const EnumNames<StateKind>& enum_names(StateKind) {
  static const EnumNames<StateKind> names{{StateKind::kSelfModel, "selfmodel"},
                                          {StateKind::kPybullet, "pybullet"}};
  return names;
}

/// Options of the state vector. Extras are appended after the base channels.
struct StateOptions {
  StateKind kind = StateKind::kSelfModel;
  bool torso_height = false;   ///< append channel "z": torso COM height (m)
  bool foot_contacts = false;  ///< append channel "feet": current foot contact flags (0/1)
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("kind", kind, "selfmodel: the paper's 2m+5 state; pybullet: PyBullet's 8+2m+f observation");
    v("torso_height", torso_height, "append the torso height z (m)");
    v("foot_contacts", foot_contacts, "append the current foot contact flags");
  }
};

/// Parses "selfmodel" / "pybullet" (throws ConfigError listing the valid names).
StateKind parse_state_kind(std::string_view name);
/// The name of a StateKind as parse_state_kind accepts it.
std::string to_string(StateKind kind);

/// A named, contiguous group of values in the state vector.
struct StateChannel {
  std::string name;
  int offset = 0;
  int size = 0;
};

/// Names and offsets of the channels of a robot's state vector.
class StateLayout {
 public:
  /// The channels of `robot`'s state vector for `options` (base channels, then the extras).
  StateLayout(const RobotModel& robot, const StateOptions& options);

  /// Number of values in the state vector.
  int dim() const { return dim_; }
  /// The channels in vector order.
  const std::vector<StateChannel>& channels() const { return channels_; }
  /// The options the layout was built from.
  const StateOptions& options() const { return options_; }
  /// Number of motors m of the robot.
  int num_motors() const { return num_motors_; }
  /// Number of feet f of the robot.
  int num_feet() const { return num_feet_; }
  /// Offset of a channel, or nullopt if the layout has no such channel.
  std::optional<int> find(std::string_view channel) const;
  /// Offset of a channel; throws ConfigError naming the channel and the available ones.
  int offset(std::string_view channel) const;
  /// One name per value, e.g. "q/thigh_joint", "v/x", "roll" (for CSV headers and metrics).
  const std::vector<std::string>& value_names() const { return value_names_; }
  /// A string that identifies the layout (robot, kind, extras, value names): two layouts with
  /// equal signatures are interchangeable. Saved in datasets and models.
  const std::string& signature() const { return signature_; }

 private:
  void add(const std::string& name, const std::vector<std::string>& value_names);

  StateOptions options_;
  int num_motors_ = 0;
  int num_feet_ = 0;
  int dim_ = 0;
  std::vector<StateChannel> channels_;
  std::vector<std::string> value_names_;
  std::string signature_;
};

}  // namespace selfmodel
