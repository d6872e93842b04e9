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

class Rng;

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

  /// Length of a state vector (rows of states).
  int state_dim() const { return static_cast<int>(states.rows()); }
  /// Number of actions per transition (rows of actions).
  int action_dim() const { return static_cast<int>(actions.rows()); }
  /// Number of transitions (columns of states).
  std::int64_t num_transitions() const { return static_cast<std::int64_t>(states.cols()); }
  /// Number of episodes (episode_begin holds one more entry, the end).
  int num_episodes() const { return static_cast<int>(episode_begin.size()) - 1; }
  /// Throws FormatError if the shapes, boundaries or values are inconsistent or non-finite.
  void validate(const std::string& where = "dataset") const;
  /// Number of transitions in episode e (0 ≤ e < num_episodes()).
  std::int64_t episode_length(int e) const { return episode_begin[e + 1] - episode_begin[e]; }

  /// The first `n` transitions in collection order (1 ≤ n; n ≥ num_transitions() gives a copy),
  /// cutting the episode that holds transition n−1 short. This is how a sweep varies |D| on one
  /// collection: the first 1000 transitions of a 100k dataset are exactly a 1000-step
  /// collection with the same seed. ConfigError if n < 1.
  Dataset first_transitions(std::int64_t n) const;
  /// The episodes with the given indices (each in [0, num_episodes()), any order, no repeats),
  /// concatenated in the order given; metadata is copied. ConfigError on a bad index or repeat.
  Dataset select_episodes(const std::vector<int>& episodes) const;
};

/// `a` followed by `b` (episodes of b after those of a; metadata of a). ConfigError unless both
/// have the same robot, layout signature, names and control_dt. An empty `a` (no transitions)
/// gives b.
Dataset concatenate_datasets(const Dataset& a, const Dataset& b);

/// A split of a dataset into training and hold-out parts, by whole episodes.
struct DatasetSplit {
  Dataset train;                      ///< the training episodes, in collection order
  Dataset holdout;                    ///< the hold-out episodes, in collection order
  std::vector<int> train_episodes;    ///< indices (in the source) of the training episodes, sorted
  std::vector<int> holdout_episodes;  ///< indices of the hold-out episodes, sorted
};

/// Splits `data` by episode, never by transition: round(holdout_fraction · E) episodes (at least
/// 1, and at least 1 left for training) chosen uniformly without replacement with `rng` go to
/// the hold-out part, the rest to training. Deterministic for the rng state. ConfigError if the
/// dataset has fewer than 2 episodes or holdout_fraction is not in (0, 1).
DatasetSplit split_by_episode(const Dataset& data, double holdout_fraction, Rng& rng);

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
