#include "selfmodel/model/dataset.hpp"

#include <cmath>

#include <algorithm>
#include <numeric>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/npy.hpp"
#include "selfmodel/core/rng.hpp"

namespace selfmodel {

void Dataset::validate(const std::string& where) const {
  auto fail = [&](const std::string& what) { throw FormatError(where + ": " + what); };
  const std::int64_t n = num_transitions();
  if (actions.cols() != n || next_states.cols() != n)
    fail("expected states, actions and next_states with the same number of transitions, found " +
         std::to_string(n) + ", " + std::to_string(actions.cols()) + ", " +
         std::to_string(next_states.cols()));
  if (next_states.rows() != states.rows())
    fail("expected next_states with " + std::to_string(states.rows()) + " rows, found " +
         std::to_string(next_states.rows()));
  if (static_cast<int>(state_names.size()) != state_dim())
    fail("expected " + std::to_string(state_dim()) + " state names, found " +
         std::to_string(state_names.size()));
  if (static_cast<int>(action_names.size()) != action_dim())
    fail("expected " + std::to_string(action_dim()) + " action names, found " +
         std::to_string(action_names.size()));
  if (static_cast<std::int64_t>(terminated.size()) != n)
    fail("expected " + std::to_string(n) + " terminated flags, found " +
         std::to_string(terminated.size()));
  if (episode_begin.size() < 2 || episode_begin.front() != 0 || episode_begin.back() != n)
    fail("expected episode boundaries from 0 to " + std::to_string(n));
  for (std::size_t e = 1; e < episode_begin.size(); ++e)
    if (episode_begin[e] <= episode_begin[e - 1])
      fail("episode boundaries must increase strictly; episode " + std::to_string(e - 1) +
           " is empty or negative");
  auto check_finite = [&](const Eigen::MatrixXd& m, const char* name) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        if (!std::isfinite(m(i, j)))
          fail(std::string("non-finite value in ") + name + " at transition " + std::to_string(j) +
               ", value " + std::to_string(i));
  };
  check_finite(states, "states");
  check_finite(actions, "actions");
  check_finite(next_states, "next_states");
  if (!(control_dt > 0.0)) fail("expected control_dt > 0, found " + std::to_string(control_dt));
}

Dataset Dataset::first_transitions(std::int64_t n) const {
  if (n < 1) throw ConfigError("expected at least 1 transition to keep, found " + std::to_string(n));
  const std::int64_t total = num_transitions();
  if (n >= total) return *this;
  Dataset d = *this;
  d.states = states.leftCols(n);
  d.actions = actions.leftCols(n);
  d.next_states = next_states.leftCols(n);
  d.terminated.assign(terminated.begin(), terminated.begin() + n);
  d.episode_begin.clear();
  for (std::int64_t b : episode_begin) {
    if (b >= n) break;
    d.episode_begin.push_back(b);
  }
  d.episode_begin.push_back(n);  // the episode holding transition n-1 ends there
  return d;
}

Dataset concatenate_datasets(const Dataset& a, const Dataset& b) {
  if (a.num_transitions() == 0) return b;
  if (b.num_transitions() == 0) return a;
  if (a.robot != b.robot || a.layout_signature != b.layout_signature ||
      a.state_names != b.state_names || a.action_names != b.action_names ||
      a.control_dt != b.control_dt)
    throw ConfigError("concatenate_datasets: datasets of robot '" + a.robot + "' (layout '" +
                      a.layout_signature + "') and '" + b.robot + "' (layout '" +
                      b.layout_signature + "') differ in robot, layout, names or control_dt");
  Dataset d = a;
  const Eigen::Index na = a.num_transitions(), nb = b.num_transitions();
  d.states.conservativeResize(Eigen::NoChange, na + nb);
  d.actions.conservativeResize(Eigen::NoChange, na + nb);
  d.next_states.conservativeResize(Eigen::NoChange, na + nb);
  d.states.rightCols(nb) = b.states;
  d.actions.rightCols(nb) = b.actions;
  d.next_states.rightCols(nb) = b.next_states;
  d.terminated.insert(d.terminated.end(), b.terminated.begin(), b.terminated.end());
  d.episode_begin.pop_back();
  for (std::int64_t e : b.episode_begin) d.episode_begin.push_back(na + e);
  return d;
}

Dataset Dataset::select_episodes(const std::vector<int>& episodes) const {
  const int num = num_episodes();
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(std::max(num, 0)), 0);
  std::int64_t n = 0;
  for (int e : episodes) {
    if (e < 0 || e >= num)
      throw ConfigError("expected episode indices in [0, " + std::to_string(num) + "), found " +
                        std::to_string(e));
    if (seen[static_cast<std::size_t>(e)]++)
      throw ConfigError("episode " + std::to_string(e) + " selected twice");
    n += episode_length(e);
  }
  Dataset d;
  d.robot = robot;
  d.layout_signature = layout_signature;
  d.state_names = state_names;
  d.action_names = action_names;
  d.control_dt = control_dt;
  d.seed = seed;
  d.states.resize(states.rows(), n);
  d.actions.resize(actions.rows(), n);
  d.next_states.resize(next_states.rows(), n);
  d.terminated.reserve(static_cast<std::size_t>(n));
  d.episode_begin.reserve(episodes.size() + 1);
  std::int64_t at = 0;
  for (int e : episodes) {
    const std::int64_t b = episode_begin[e], len = episode_length(e);
    d.episode_begin.push_back(at);
    d.states.middleCols(at, len) = states.middleCols(b, len);
    d.actions.middleCols(at, len) = actions.middleCols(b, len);
    d.next_states.middleCols(at, len) = next_states.middleCols(b, len);
    d.terminated.insert(d.terminated.end(), terminated.begin() + b, terminated.begin() + b + len);
    at += len;
  }
  d.episode_begin.push_back(at);
  return d;
}

DatasetSplit split_by_episode(const Dataset& data, double holdout_fraction, Rng& rng) {
  const int num = data.num_episodes();
  if (num < 2)
    throw ConfigError("splitting by episode needs at least 2 episodes, found " +
                      std::to_string(num) + " (collect more data or use a shorter episode length)");
  if (!(holdout_fraction > 0.0 && holdout_fraction < 1.0))
    throw ConfigError("expected holdout_fraction in (0, 1), found " + std::to_string(holdout_fraction));
  const int hold = std::clamp(static_cast<int>(std::lround(holdout_fraction * num)), 1, num - 1);
  // Partial Fisher-Yates with our own Rng, so the split is identical on every platform.
  std::vector<int> order(static_cast<std::size_t>(num));
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < hold; ++i) {
    const int j = i + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(num - i)));
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
  }
  DatasetSplit split;
  split.holdout_episodes.assign(order.begin(), order.begin() + hold);
  split.train_episodes.assign(order.begin() + hold, order.end());
  std::sort(split.holdout_episodes.begin(), split.holdout_episodes.end());
  std::sort(split.train_episodes.begin(), split.train_episodes.end());
  split.train = data.select_episodes(split.train_episodes);
  split.holdout = data.select_episodes(split.holdout_episodes);
  return split;
}

}  // namespace selfmodel

namespace selfmodel {

namespace {

constexpr const char* kDatasetFormat = "selfmodel-dataset";
constexpr int kDatasetVersion = 1;

NpyArray columns_as_rows(const Eigen::MatrixXd& m) {
  // Our matrices are (dim × N) column-major, which is exactly numpy's row-major (N, dim).
  return NpyArray::from<double>({static_cast<std::int64_t>(m.cols()), static_cast<std::int64_t>(m.rows())},
                                m.data());
}

Eigen::MatrixXd rows_as_columns(const NpyArray& a, const std::string& where, std::int64_t n,
                                std::int64_t dim) {
  if (a.dtype != "f8" || a.shape.size() != 2 || a.shape[0] != n || a.shape[1] != dim)
    throw FormatError(where + ": expected a float64 array of shape (" + std::to_string(n) + ", " +
                      std::to_string(dim) + ")");
  Eigen::MatrixXd m(dim, n);
  const std::vector<double> v = a.values<double>();
  std::copy(v.begin(), v.end(), m.data());
  return m;
}

const NpyArray& member(const std::map<std::string, NpyArray>& z, const std::string& name,
                       const std::string& file) {
  auto it = z.find(name);
  if (it == z.end())
    throw FormatError(file + ": not a selfmodel dataset (expected an array '" + name + "')");
  return it->second;
}

nlohmann::json parse_meta(const std::map<std::string, NpyArray>& z, const std::string& file) {
  const NpyArray& m = member(z, "meta", file);
  if (m.dtype != "u1" || m.shape.size() != 1)
    throw FormatError(file + ": expected 'meta' as a 1-d uint8 array of JSON text");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(std::string(m.data.begin(), m.data.end()));
  } catch (const std::exception& e) {
    throw FormatError(file + ": 'meta' is not valid JSON: " + e.what());
  }
  if (!meta.is_object() || meta.value("format", "") != kDatasetFormat)
    throw FormatError(file + ": expected meta.format '" + std::string(kDatasetFormat) + "'");
  if (meta.value("version", -1) != kDatasetVersion)
    throw FormatError(file + ": unsupported dataset version " + meta.value("version", nlohmann::json()).dump() +
                      " (this build reads version " + std::to_string(kDatasetVersion) + ")");
  return meta;
}

}  // namespace

void save_dataset(const std::filesystem::path& path, const Dataset& data,
                  const nlohmann::json& provenance) {
  data.validate("dataset for '" + path.string() + "'");
  nlohmann::json meta = {{"format", kDatasetFormat},
                         {"version", kDatasetVersion},
                         {"robot", data.robot},
                         {"layout_signature", data.layout_signature},
                         {"state_names", data.state_names},
                         {"action_names", data.action_names},
                         {"control_dt", data.control_dt},
                         {"seed", data.seed},
                         {"provenance", provenance}};
  const std::string text = meta.dump();
  std::vector<std::pair<std::string, NpyArray>> members;
  members.emplace_back("states", columns_as_rows(data.states));
  members.emplace_back("actions", columns_as_rows(data.actions));
  members.emplace_back("next_states", columns_as_rows(data.next_states));
  members.emplace_back("episode_begin", NpyArray::from<std::int64_t>(data.episode_begin));
  members.emplace_back("terminated", NpyArray::from<std::uint8_t>(data.terminated));
  members.emplace_back(
      "meta", NpyArray::from<std::uint8_t>({static_cast<std::int64_t>(text.size())},
                                           reinterpret_cast<const std::uint8_t*>(text.data())));
  write_npz(path, members);
}

nlohmann::json read_dataset_meta(const std::filesystem::path& path) {
  return parse_meta(read_npz(path), path.string());
}

Dataset load_dataset(const std::filesystem::path& path) {
  const std::string file = path.string();
  const auto z = read_npz(path);
  const nlohmann::json meta = parse_meta(z, file);
  Dataset d;
  try {
    d.robot = meta.at("robot").get<std::string>();
    d.layout_signature = meta.at("layout_signature").get<std::string>();
    d.state_names = meta.at("state_names").get<std::vector<std::string>>();
    d.action_names = meta.at("action_names").get<std::vector<std::string>>();
    d.control_dt = meta.at("control_dt").get<double>();
    d.seed = meta.at("seed").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(file + ": bad dataset meta: " + e.what());
  }
  const auto dim = static_cast<std::int64_t>(d.state_names.size());
  const auto m = static_cast<std::int64_t>(d.action_names.size());
  const NpyArray& s = member(z, "states", file);
  if (s.shape.size() != 2) throw FormatError(file + ": expected 'states' to be 2-d");
  const std::int64_t n = s.shape[0];
  d.states = rows_as_columns(s, file + ": states", n, dim);
  d.actions = rows_as_columns(member(z, "actions", file), file + ": actions", n, m);
  d.next_states = rows_as_columns(member(z, "next_states", file), file + ": next_states", n, dim);
  const NpyArray& eb = member(z, "episode_begin", file);
  if (eb.dtype != "i8" || eb.shape.size() != 1)
    throw FormatError(file + ": expected 'episode_begin' as a 1-d int64 array");
  d.episode_begin = eb.values<std::int64_t>();
  const NpyArray& term = member(z, "terminated", file);
  if (term.dtype != "u1" || term.shape.size() != 1)
    throw FormatError(file + ": expected 'terminated' as a 1-d uint8 array");
  d.terminated = term.values<std::uint8_t>();
  d.validate(file);  // shapes, boundaries and finiteness: refuse non-finite data at load
  return d;
}

}  // namespace selfmodel
