#pragma once
/// @file
/// Random-motion datasets: transitions (s, a, s') grouped into episodes, on disk as an
/// uncompressed .npz that numpy reads directly (docs/data-format.md).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace selfmodel {

/// Transitions of one robot, episode by episode, in collection order.
struct Dataset {
  std::string robot;                     ///< robot name
  std::string layout_signature;          ///< StateLayout::signature() of the states
  std::vector<std::string> state_names;  ///< one per state value (StateLayout::value_names())
  std::vector<std::string> action_names;  ///< motor names, action order
  double control_dt = 0.0;               ///< seconds per transition
  std::uint64_t seed = 0;                ///< seed the data was collected with
  Eigen::MatrixXd states;       ///< (state_dim × N) state before each transition
  Eigen::MatrixXd actions;      ///< (action_dim × N) actions in [−1, 1]
  Eigen::MatrixXd next_states;  ///< (state_dim × N) state after each transition
  /// Episode boundaries: episode e holds transitions [episode_begin[e], episode_begin[e+1]).
  /// Size E+1, first 0, last N. The start state of episode e is states.col(episode_begin[e]).
  std::vector<std::int64_t> episode_begin;
  /// (N) 1 where the episode ended early there (numerical failure); time-limit ends are 0.
  std::vector<std::uint8_t> terminated;

  int state_dim() const { return static_cast<int>(states.rows()); }
  int action_dim() const { return static_cast<int>(actions.rows()); }
  std::int64_t num_transitions() const { return static_cast<std::int64_t>(states.cols()); }
  int num_episodes() const { return static_cast<int>(episode_begin.size()) - 1; }
  /// Throws FormatError if the shapes, boundaries or values are inconsistent or non-finite.
  void validate(const std::string& where = "dataset") const;
};

/// Writes a dataset atomically as an uncompressed .npz (docs/data-format.md): arrays states
/// (N × state_dim, f8), actions (N × action_dim, f8), next_states (N × state_dim, f8),
/// episode_begin (E+1, i8), terminated (N, u1), and meta (u1 bytes of a JSON object with the
/// format name and version, robot, layout signature, names, control_dt, seed, plus `provenance`:
/// the resolved config, git revision and library versions of the run that made it).
void save_dataset(const std::filesystem::path& path, const Dataset& data,
                  const nlohmann::json& provenance = nlohmann::json::object());

/// Reads a dataset written by save_dataset. Throws FormatError naming the file and the problem
/// (not a dataset, unsupported version, missing array, shape mismatch, non-finite value, bad
/// episode boundaries, corrupt or truncated archive).
Dataset load_dataset(const std::filesystem::path& path);

/// The meta JSON object stored in a dataset file (including provenance).
nlohmann::json read_dataset_meta(const std::filesystem::path& path);

}  // namespace selfmodel
