// selfmodel-view's run: record the requested episodes and write the page.
#include "selfmodel/experiment/view_run.hpp"

#include "experiment/eval_setup_internal.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/experiment/view_page.hpp"
#include "selfmodel/rl/evaluate.hpp"

namespace selfmodel {

namespace {

void add_tracks(ViewScene& scene, std::vector<ViewTrack> tracks) {
  for (ViewTrack& t : tracks) scene.tracks.push_back(std::move(t));
}

}  // namespace

ViewScene diagnosis_view_scene(std::shared_ptr<const RobotModel> robot, const BulletEnvOptions& env,
                               std::uint64_t seed, const TransferDiagnosis& diagnosis,
                               const std::string& label, const std::string& title) {
  ViewScene scene = make_view_scene(*robot, title, env.physics.control_dt);
  const StateLayout layout(*robot, env.state);
  std::vector<ViewTrack> real = record_real_tracks(robot, env, seed, diagnosis.episodes, label, 0);
  for (std::size_t i = 0; i < real.size(); ++i) {
    ViewTrack ghost = imagined_track(*robot, layout, env.physics.control_dt, diagnosis.episodes[i], real[i],
                                     label + " (imagined)");
    scene.tracks.push_back(std::move(real[i]));
    scene.tracks.push_back(std::move(ghost));
  }
  return scene;
}

ViewSummary write_view_file(const ViewRequest& req, const RunOutput& out) {
  if (req.policies.empty() && req.trajectories.empty())
    throw ConfigError("expected at least one --policy FILE or --trajectory CSV");
  if (req.episodes < 1) throw ConfigError("--episodes: expected >= 1, found " + std::to_string(req.episodes));
  const std::size_t lanes = req.policies.size() + req.trajectories.size();
  if (!req.labels.empty() && req.labels.size() != lanes)
    throw ConfigError("expected one --label per --policy and --trajectory (" + std::to_string(lanes) + "), found " +
                      std::to_string(req.labels.size()));
  if (!req.model.empty() && (req.data.empty() || req.policies.empty()))
    throw ConfigError("--model (imagined episodes) needs --data and at least one --policy");
  req.filmstrip_options.validate();
  refuse_overwrite(out.path, out.force);
  if (!req.filmstrip.empty()) refuse_overwrite(req.filmstrip, out.force);
  auto label = [&](std::size_t lane, const std::string& file) {
    return req.labels.empty() ? std::filesystem::path(file).filename().string() : req.labels[lane];
  };

  // Start where selfmodel-eval's episodes start (its first round; up to its 10 envs), so that a
  // page or filmstrip shows the episodes of an eval run's traces with the same seed.
  const std::uint64_t reset_seed = eval_reset_seed(req.seed);
  std::optional<ViewScene> scene;
  std::shared_ptr<const RobotModel> robot;
  for (std::size_t p = 0; p < req.policies.size(); ++p) {
    const std::string& file = req.policies[p];
    eval_detail::PolicySetup setup = eval_detail::load_policy_setup(file, req.robot, req.task, req.sets);
    if (robot && setup.robot->name() != robot->name())
      throw ConfigError(file + ": expected a policy of robot '" + robot->name() + "' (the first policy's), found '" +
                        setup.robot->name() + "'");
    if (!robot) {
      robot = setup.robot;
      scene = make_view_scene(*robot, robot->name() + " / " + enum_to_string(setup.task.name),
                              setup.env.physics.control_dt);
    }
    const int group = static_cast<int>(p);
    if (!req.model.empty()) {
      const eval_detail::ModelSetup ms = eval_detail::load_model_setup(req.model, req.data, setup);
      const TransferDiagnosis d = diagnose_transfer(setup.robot, setup.env, ms.task, ms.model, ms.data, ms.options,
                                                    setup.policy, req.episodes, reset_seed);
      ViewScene s = diagnosis_view_scene(setup.robot, setup.env, reset_seed, d, label(p, file), scene->title);
      for (ViewTrack& t : s.tracks) t.group = group;
      add_tracks(*scene, std::move(s.tracks));
    } else {
      const StateLayout layout(*setup.robot, setup.env.state);
      auto task = make_task(*setup.robot, layout, setup.env.physics.control_dt, setup.task);
      const auto episodes = run_policy_episodes(setup.robot, setup.env, task, setup.policy, req.episodes, reset_seed);
      add_tracks(*scene, record_real_tracks(setup.robot, setup.env, reset_seed, episodes, label(p, file), group));
    }
  }
  if (!req.trajectories.empty()) {
    if (!robot) {
      if (!req.robot) throw ConfigError("--trajectory needs --robot (the CSV does not name its robot)");
      robot = load_robot(*req.robot);
      scene = make_view_scene(*robot, robot->name() + " / trajectory", PhysicsOptions{}.control_dt);
    }
    for (std::size_t k = 0; k < req.trajectories.size(); ++k) {
      const std::size_t lane = req.policies.size() + k;
      scene->tracks.push_back(trajectory_track(req.trajectories[k], *robot, label(lane, req.trajectories[k]),
                                               static_cast<int>(lane)));
    }
  }
  const std::string page = view_html(*scene);
  const std::string strip = req.filmstrip.empty() ? std::string() : filmstrip_svg(*scene, req.filmstrip_options);
  write_atomic(out.path, page);
  if (!req.filmstrip.empty()) write_atomic(req.filmstrip, strip);
  ViewSummary s;
  s.robot = robot->name();
  s.tracks = static_cast<int>(scene->tracks.size());
  for (const ViewTrack& t : scene->tracks) s.max_frames = std::max(s.max_frames, static_cast<int>(t.frames.size()));
  s.bytes = page.size();
  return s;
}

}  // namespace selfmodel
