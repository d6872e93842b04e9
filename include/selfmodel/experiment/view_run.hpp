#pragma once
/// @file
/// selfmodel-view's run (docs/viewer.md): policies run on the robot (and, with a self-model,
/// imagined from the same starts) or trajectory CSVs, recorded as link poses and written as one
/// self-contained HTML page and optionally a filmstrip SVG.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "selfmodel/core/run_dir.hpp"
#include "selfmodel/experiment/transfer_diagnostics.hpp"
#include "selfmodel/experiment/view_page.hpp"
#include "selfmodel/experiment/view_record.hpp"

namespace selfmodel {

/// What selfmodel-view shows.
struct ViewRequest {
  std::optional<std::string> robot;       ///< robot name or path; unset: the one the policies name
  std::vector<std::string> policies;      ///< policy files (.smpol), one lane each
  std::vector<std::string> trajectories;  ///< trajectory CSVs (selfmodel-replay format), one lane each
  std::vector<std::string> labels;        ///< lane labels, policies then trajectories (default: file names)
  std::optional<std::string> task;        ///< task.name override of the policies
  std::vector<std::string> sets;          ///< `key=value` overrides of the policies' settings
  int episodes = 1;                       ///< deterministic real episodes per policy (≥ 1)
  std::uint64_t seed = 0;                 ///< as selfmodel-eval's: episode i starts as its episode i (i < 10)
  std::string model;                      ///< self-model: each episode's imagined twin (needs `data`)
  std::string data;                       ///< the model's dataset (clip box of the imagined env)
  std::filesystem::path filmstrip;        ///< also write this filmstrip SVG (empty: none)
  FilmstripOptions filmstrip_options;     ///< panels every k frames, which episode, coordinate decimals
};

/// What write_view_file wrote.
struct ViewSummary {
  std::string robot;
  int tracks = 0;            ///< real, imagined and CSV tracks
  int max_frames = 0;        ///< frames of the longest track
  std::uintmax_t bytes = 0;  ///< size of the HTML page
};

/// The scene of a transfer diagnosis: each episode's real track (record_real_tracks with `env`
/// and `seed`, the diagnosis' own) and imagined track, labelled `label`. ConfigError if the
/// state layout cannot be posed (imagined_track).
ViewScene diagnosis_view_scene(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& env,
                               std::uint64_t seed, const TransferDiagnosis& diagnosis,
                               const std::string& label, const std::string& title);

/// selfmodel-view: refuses existing outputs (out.path, request.filmstrip) unless out.force,
/// records every policy's episodes (and imagined twins with request.model) and every trajectory,
/// then writes the page (and the filmstrip) atomically. Nothing is written if anything fails.
/// Throws ConfigError (no policy or trajectory, episodes < 1, bad filmstrip options or a filmstrip
/// episode not recorded, labels not matching, policies of
/// different robots, a policy or model for another robot or layout, a CSV without the needed
/// columns, each naming the file), RobotError, FormatError, IoError.
ViewSummary write_view_file(const ViewRequest& request, const RunOutput& out);

}  // namespace selfmodel
