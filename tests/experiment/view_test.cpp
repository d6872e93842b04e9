// The viewer's recordings (experiment/view_record.hpp) and its run (view_run.hpp): recorded poses
// equal the World's, imagined poses equal the model's predictions posed by forward kinematics,
// bad input names the file and writes nothing, same arguments give the same bytes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/experiment/policy_eval.hpp"
#include "selfmodel/experiment/replay.hpp"
#include "selfmodel/experiment/view_page.hpp"
#include "selfmodel/experiment/view_run.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/world.hpp"
#include "support/app_runner.hpp"
#include "support/hopper_model_fixture.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

GaussianPolicy random_policy(const RobotModel& robot, std::uint64_t seed) {
  const StateLayout layout(robot, StateOptions{});
  Rng rng(seed);
  PolicyNetOptions o;
  o.hidden = {8};
  o.actor_output_gain = 1.0;  // visible motion
  GaussianPolicy p(layout.dim(), robot.num_motors(), o, rng);
  p.metadata()["robot"] = robot.name();
  p.metadata()["layout_signature"] = layout.signature();
  return p;
}

fs::path saved_policy(const fs::path& dir, const std::string& robot, std::uint64_t seed) {
  const fs::path f = dir / (robot + std::to_string(seed) + ".smpol");
  save_policy(f, random_policy(*load_robot(robot), seed));
  return f;
}

// Two 15-step episodes of a hopper policy.
ViewRequest two_hopper_episodes(const fs::path& policy) {
  ViewRequest r;
  r.policies = {policy.string()};
  r.sets = {"task.walk.episode_steps=15"};
  r.episodes = 2;
  return r;
}

void expect_same_pose(const Pose& a, const Pose& b, double tol, const std::string& where) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.position[k], b.position[k], tol) << where;
  if (tol == 0.0) {  // bit for bit
    EXPECT_EQ(a.orientation, b.orientation) << where;
    return;
  }
  const Eigen::Quaterniond qa(a.orientation[3], a.orientation[0], a.orientation[1], a.orientation[2]);
  const Eigen::Quaterniond qb(b.orientation[3], b.orientation[0], b.orientation[1], b.orientation[2]);
  EXPECT_LT(qa.angularDistance(qb), tol) << where;
}

// The real tracks' link poses are those of BulletVecEnv's worlds at every step it shows (the
// last state of an episode is replaced by the auto-reset there, so steps 0..T-1).
void expect_recorded_poses_equal_world(const std::string& name) {
  auto robot = load_robot(name);
  BulletEnvOptions env;
  const StateLayout layout(*robot, env.state);
  TaskOptions to;
  to.walk.episode_steps = 25;
  auto task = make_task(*robot, layout, env.physics.control_dt, to);
  const GaussianPolicy policy = random_policy(*robot, 3);
  const auto episodes = run_policy_episodes(robot, env, task, policy, 2, 11);
  const auto tracks = record_real_tracks(robot, env, 11, episodes, "p", 0);
  ASSERT_EQ(tracks.size(), 2u);
  BulletEnvOptions eo = env;
  eo.num_envs = 2;
  BulletVecEnv vec(robot, eo, task);
  Eigen::MatrixXd obs(vec.obs_dim(), 2), act(vec.action_dim(), 2);
  vec.reset(11, obs);
  std::vector<Pose> poses;
  VecStep step;
  double moved = 0.0;
  for (int t = 0; t < 25; ++t) {
    for (int i = 0; i < 2; ++i) {
      const ViewTrack& tr = tracks[static_cast<std::size_t>(i)];
      ASSERT_EQ(tr.frames.size(), 26u);
      vec.world(i).link_poses(poses);
      for (std::size_t l = 0; l < poses.size(); ++l)
        expect_same_pose(tr.frames[static_cast<std::size_t>(t)][l], poses[l], 0.0,
                         name + " episode " + std::to_string(i) + " step " + std::to_string(t) + " link " + std::to_string(l));
      moved = std::max(moved, std::abs(tr.frames[static_cast<std::size_t>(t)].back().position[2] - tr.frames[0].back().position[2]));
      act.col(i) = episodes[static_cast<std::size_t>(i)].real_actions.col(t);
    }
    vec.step(act, step);
  }
  EXPECT_GT(moved, 1e-3) << "the robot should move";
}

}  // namespace

TEST(ViewRecord, RealPosesEqualTheWorldsHopper) { expect_recorded_poses_equal_world("hopper"); }
TEST(ViewRecord, RealPosesEqualTheWorldsAnt) { expect_recorded_poses_equal_world("ant"); }

TEST(ViewRecord, ImaginedPosesAreTheModelsPredictionsPosedByForwardKinematics) {
  const auto& f = test_support::hopper();
  BulletEnvOptions env;
  const StateLayout layout(*f.robot, env.state);
  TaskOptions to;
  to.walk.episode_steps = 20;
  auto task = make_task(*f.robot, layout, env.physics.control_dt, to);
  const GaussianPolicy policy = random_policy(*f.robot, 5);
  ModelEnvOptions mo;
  mo.member_mode = MemberMode::kMean;
  const TransferDiagnosis d = diagnose_transfer(f.robot, env, task, f.model, model_env_data(f.data), mo, policy, 1, 4);
  const ViewScene scene = diagnosis_view_scene(f.robot, env, 4, d, "p", "t");
  ASSERT_EQ(scene.tracks.size(), 2u);
  const ViewTrack& real = scene.tracks[0];
  const ViewTrack& ghost = scene.tracks[1];
  ASSERT_FALSE(real.imagined);
  ASSERT_TRUE(ghost.imagined);
  const Eigen::MatrixXd& s = d.episodes[0].imagined_states;
  ASSERT_EQ(ghost.frames.size(), static_cast<std::size_t>(s.cols()));
  // The torso pose integrated here, independently: yaw from the real start, v rotated into the world.
  const int q = layout.offset("q"), v = layout.offset("v"), roll = layout.offset("roll"), pitch = layout.offset("pitch");
  const double yaw = real.torso[0][5], dt = env.physics.control_dt;
  Eigen::Vector3d p(real.torso[0][0], real.torso[0][1], real.torso[0][2]);
  std::vector<Pose> fk;
  for (Eigen::Index t = 0; t < s.cols(); ++t) {
    if (t > 0) p += Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(s(v, t), s(v + 1, t), s(v + 2, t)) * dt;
    const Eigen::Quaterniond o = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(s(pitch, t), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(s(roll, t), Eigen::Vector3d::UnitX());
    forward_kinematics(*f.robot, {{p.x(), p.y(), p.z()}, {o.x(), o.y(), o.z(), o.w()}},
                       s.col(t).segment(q, f.robot->num_motors()), fk);
    for (std::size_t l = 0; l < fk.size(); ++l)
      expect_same_pose(ghost.frames[static_cast<std::size_t>(t)][l], fk[l], 1e-9, "imagined step " + std::to_string(t));
  }
  // Frame 0 is the real start: the ghost's links sit on the real robot's.
  for (std::size_t l = 0; l < fk.size(); ++l)
    if (!scene.shapes[l].empty()) expect_same_pose(ghost.frames[0][l], real.frames[0][l], 1e-6, "start");
  // The error curve is the open-loop error per step.
  ASSERT_EQ(ghost.error.size(), ghost.frames.size());
  EXPECT_EQ(ghost.error[1], d.episodes[0].open_loop_error[0]);
}

TEST(ViewRecord, PosingRefusesAnotherStateKind) {
  auto robot = load_robot("hopper");
  StateOptions so;
  so.kind = StateKind::kPybullet;
  const StateLayout layout(*robot, so);
  EXPECT_THROW(pose_imagined_states(*robot, layout, 0.0165, Eigen::MatrixXd::Zero(layout.dim(), 2), {0, 0, 1}, 0.0),
               ConfigError);
}

TEST(ViewRun, SameArgumentsSameBytesOtherSeedOtherBytes) {
  const fs::path d = test_support::scratch_dir("view_det");
  ViewRequest r = two_hopper_episodes(saved_policy(d, "hopper", 1));
  r.filmstrip = d / "a.svg";
  r.filmstrip_options.every = 5;
  write_view_file(r, {d / "a.html", false, {}});
  r.filmstrip = d / "b.svg";
  const ViewSummary s = write_view_file(r, {d / "b.html", false, {}});
  EXPECT_EQ(s.tracks, 2);
  EXPECT_EQ(s.max_frames, 16);
  EXPECT_EQ(s.bytes, fs::file_size(d / "a.html"));
  EXPECT_EQ(read_file(d / "a.html"), read_file(d / "b.html"));
  EXPECT_EQ(read_file(d / "a.svg"), read_file(d / "b.svg"));
  r.seed = 9;
  r.filmstrip.clear();
  write_view_file(r, {d / "c.html", false, {}});
  EXPECT_NE(read_file(d / "a.html"), read_file(d / "c.html"));
  // An existing page is refused without force, replaced with it.
  EXPECT_THROW(write_view_file(r, {d / "c.html", false, {}}), IoError);
  write_view_file(r, {d / "c.html", true, {}});
  fs::remove_all(d);
}

// The page's episodes are selfmodel-eval's with the same seed: the torso of every frame it
// shows is the one evaluate_in_real_env records (4 decimals in the page).
TEST(ViewRun, RealEpisodesAreSelfmodelEvalsEpisodes) {
  const fs::path d = test_support::scratch_dir("view_eval");
  const fs::path pol = saved_policy(d, "hopper", 2);
  ViewRequest r = two_hopper_episodes(pol);
  r.seed = 7;
  write_view_file(r, {d / "v.html", false, {}});
  const std::string page = read_file(d / "v.html");
  const std::string open = "<script type=\"application/json\" id=\"view-data\">";
  const std::size_t a = page.find(open), b = page.find("</script>", a);
  ASSERT_NE(a, std::string::npos);
  const nlohmann::json scene = nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
  TaskOptions to;
  to.walk.episode_steps = 15;
  RealEvalOptions eo;
  eo.episodes = 2;
  eo.record_trajectories = true;
  GaussianPolicy policy = load_policy(pol);
  const RealEvalResult eval = evaluate_in_real_env(load_robot("hopper"), BulletEnvOptions{}, to, policy, eo, 7);
  ASSERT_EQ(scene["tracks"].size(), 2u);
  double moved = 0.0;
  for (std::size_t e = 0; e < 2; ++e) {
    const TorsoTrajectory& tr = eval.trajectories[e];
    const nlohmann::json& torso = scene["tracks"][e]["torso"];
    ASSERT_EQ(tr.x.size(), 15u);  // steps 0..14: the last state is replaced by the reset there
    for (std::size_t t = 0; t < tr.x.size(); ++t) {
      EXPECT_NEAR(torso[t][0].get<double>(), tr.x[t], 6e-5) << "episode " << e << " step " << t;
      EXPECT_NEAR(torso[t][2].get<double>(), tr.z[t], 6e-5) << "episode " << e << " step " << t;
      moved = std::max(moved, std::abs(tr.z[t] - tr.z[0]));
    }
  }
  EXPECT_GT(moved, 1e-3) << "the robot should move";
  fs::remove_all(d);
}

TEST(ViewRun, BadInputNamesTheFileAndWritesNothing) {
  const fs::path d = test_support::scratch_dir("view_bad");
  const fs::path out = d / "view.html";
  auto expect_refused = [&](const ViewRequest& r, const std::string& needle, const std::string& needle2) {
    try {
      write_view_file(r, {out, false, {}});
      ADD_FAILURE() << "expected ConfigError mentioning " << needle;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle2), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out));
  };
  // A hopper policy shown on the ant.
  const fs::path hop = saved_policy(d, "hopper", 1);
  ViewRequest r;
  r.policies = {hop.string()};
  r.robot = "ant";
  expect_refused(r, hop.string(), "state layout");
  // A CSV without the joint columns.
  const fs::path csv = d / "traj.csv";
  write_atomic(csv, "step,x,y,z,roll,pitch,yaw\n0,0,0,1,0,0,0\n");
  ViewRequest c;
  c.robot = "hopper";
  c.trajectories = {csv.string()};
  expect_refused(c, csv.string(), "q_thigh_joint");
  // A self-model of another state layout (the hopper's) for an ant policy.
  const fs::path ant = saved_policy(d, "ant", 2);
  const fs::path model = d / "hopper.smself";
  save_self_model(model, *test_support::hopper().model);
  const fs::path data = d / "hopper.npz";
  save_dataset(data, test_support::hopper().data);
  ViewRequest m;
  m.policies = {ant.string()};
  m.model = model.string();
  m.data = data.string();
  m.sets = {"task.walk.episode_steps=5"};
  expect_refused(m, model.string(), "layout");
  // Policies of two robots in one page.
  ViewRequest two;
  two.policies = {hop.string(), ant.string()};
  two.sets = {"task.walk.episode_steps=5"};
  expect_refused(two, ant.string(), "robot 'hopper'");
  fs::remove_all(d);
}

TEST(ViewRun, TrajectoryCsvIsPosedByForwardKinematics) {
  const fs::path d = test_support::scratch_dir("view_csv");
  auto robot = load_robot("ant");
  const Eigen::MatrixXd actions = Eigen::MatrixXd::Constant(12, robot->num_motors(), 0.5);
  const Trajectory traj = replay_actions(robot, actions, ResetMode::kZero, 0);
  write_trajectory_csv(d / "t.csv", traj);
  const ViewTrack tr = trajectory_track(d / "t.csv", *robot, "t", 0);
  ASSERT_EQ(tr.frames.size(), 13u);
  // The CSV keeps 9 digits: the posed links are the World's to about 1e-7 m.
  World w(robot);
  Rng rng(0);
  w.reset(ResetMode::kZero, rng);
  std::vector<Pose> poses;
  for (int t = 0; t <= 12; ++t) {
    if (t > 0) w.step(actions.row(t - 1).transpose());
    w.link_poses(poses);
    for (std::size_t l = 0; l < poses.size(); ++l) expect_same_pose(tr.frames[static_cast<std::size_t>(t)][l], poses[l], 1e-6, "csv step " + std::to_string(t));
  }
  fs::remove_all(d);
}
