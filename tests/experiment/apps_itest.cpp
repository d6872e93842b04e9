// Smoke tests of selfmodel-collect and selfmodel-replay with tiny settings: outputs, exit codes
// and one-line errors for bad input, and that an existing output is never clobbered.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/npy.hpp"
#include "selfmodel/experiment/replay.hpp"
#include "selfmodel/model/dataset.hpp"
#include "support/app_runner.hpp"

namespace fs = std::filesystem;
using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
using selfmodel::test_support::scratch_dir;

TEST(CollectApp, WritesADatasetAndRefusesToOverwrite) {
  const fs::path d = scratch_dir("collect_app");
  const fs::path out = d / "hopper.npz";
  fs::remove(out);
  auto r = run_app_binary("selfmodel-collect", "--robot hopper --steps 150 --seed 3 --quiet --out " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const selfmodel::Dataset data = selfmodel::load_dataset(out);
  EXPECT_EQ(data.num_transitions(), 150);
  EXPECT_EQ(data.num_episodes(), 2);
  EXPECT_EQ(data.seed, 3u);
  const auto meta = selfmodel::read_dataset_meta(out);
  EXPECT_TRUE(meta["provenance"].contains("git_revision"));
  EXPECT_NE(meta["provenance"]["config"].get<std::string>().find("steps: 150"), std::string::npos);

  const auto before = fs::file_size(out);
  r = run_app_binary("selfmodel-collect", "--robot hopper --steps 10 --quiet --out " + q(out));
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(out), before);
  r = run_app_binary("selfmodel-collect", "--robot hopper --steps 10 --quiet --force --out " + q(out));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(selfmodel::load_dataset(out).num_transitions(), 10);
}

TEST(CollectApp, SameSeedSameBytes) {
  const fs::path d = scratch_dir("collect_det");
  for (const char* name : {"a.npz", "b.npz", "c.npz"}) fs::remove(d / name);
  ASSERT_EQ(run_app_binary("selfmodel-collect", "--robot ant --steps 60 --seed 1 -q --out " + q(d / "a.npz")).code, 0);
  ASSERT_EQ(run_app_binary("selfmodel-collect", "--robot ant --steps 60 --seed 1 --threads 2 -q --out " + q(d / "b.npz")).code, 0);
  ASSERT_EQ(run_app_binary("selfmodel-collect", "--robot ant --steps 60 --seed 2 -q --out " + q(d / "c.npz")).code, 0);
  const auto a = selfmodel::read_npz(d / "a.npz"), b = selfmodel::read_npz(d / "b.npz"),
             c = selfmodel::read_npz(d / "c.npz");
  for (const char* k : {"states", "actions", "next_states", "episode_begin"}) {
    EXPECT_EQ(a.at(k).data, b.at(k).data) << k;
  }
  EXPECT_NE(a.at("states").data, c.at("states").data);
}

TEST(CollectApp, BadInputGivesOneLineErrorsAndExitCodes) {
  const fs::path d = scratch_dir("collect_bad");
  auto r = run_app_binary("selfmodel-collect", "--robot no_such_robot --steps 5 --out " + q(d / "x.npz"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("no_such_robot"), std::string::npos);
  r = run_app_binary("selfmodel-collect", "--robot hopper --set collect.stepz=5 --out " + q(d / "x.npz"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("stepz"), std::string::npos) << r.err;
  r = run_app_binary("selfmodel-collect", "--robot hopper --set collect.steps=-5 --out " + q(d / "x.npz"));
  EXPECT_EQ(r.code, 2) << r.err;
  r = run_app_binary("selfmodel-collect", "--robot hopper");  // --out missing
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.npz"));
}

TEST(ReplayApp, ZeroActionsReproduceTheReferenceInitialRowAndFreeFall) {
  const fs::path d = scratch_dir("replay_app");
  const fs::path actions = d / "zero.csv", out = d / "traj.csv";
  {
    std::ofstream f(actions);
    f << "thigh_joint,leg_joint,foot_joint\n";
    for (int t = 0; t < 5; ++t) f << "0,0,0\n";
  }
  fs::remove(out);
  const auto r = run_app_binary("selfmodel-replay", "--robot hopper --actions " + q(actions) + " --out " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const selfmodel::Trajectory t = selfmodel::read_trajectory_csv(out);
  ASSERT_EQ(t.rows.rows(), 6);
  EXPECT_EQ(t.rows(0, t.column("z")), 1.25);
  // Free fall with Bullet's linear damping (reference README): z(5) = 1.21503316.
  EXPECT_NEAR(t.rows(5, t.column("z")), 1.21503316, 1e-8);
}

TEST(ReplayApp, BadActionFilesAreRejectedWithFileAndLine) {
  const fs::path d = scratch_dir("replay_bad");
  const fs::path actions = d / "bad.csv";
  {
    std::ofstream f(actions);
    f << "thigh_joint,leg_joint,foot_joint\n0,0,0\n0,1.5,0\n";
  }
  auto r = run_app_binary("selfmodel-replay", "--robot hopper --actions " + q(actions) + " --out " + q(d / "t.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("[-1, 1]"), std::string::npos) << r.err;
  {
    std::ofstream f(actions);
    f << "leg_joint,thigh_joint,foot_joint\n0,0,0\n";
  }
  r = run_app_binary("selfmodel-replay", "--robot hopper --actions " + q(actions) + " --out " + q(d / "t.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(":1:"), std::string::npos) << r.err;
  {
    std::ofstream f(actions);
    f << "thigh_joint,leg_joint,foot_joint\n0,zero,0\n";
  }
  r = run_app_binary("selfmodel-replay", "--robot hopper --actions " + q(actions) + " --out " + q(d / "t.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(":2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "t.csv"));
}

TEST(TrainPolicyApp, ModelEnvFitsTrainsInTheModelAndEvaluatesInTheRealEnv) {
  const fs::path d = scratch_dir("train_policy_model_app");
  const fs::path data = d / "hopper.npz", run = d / "run", run2 = d / "run_jump";
  fs::remove(data);
  fs::remove_all(run);
  fs::remove_all(run2);
  auto r = run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 1 --quiet --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  // --data alone: fit a small model first, keep it in the run directory.
  r = run_app_binary("selfmodel-train-policy",
                     "--env model --robot hopper --task walk --data " + q(data) +
                         " --steps 2048 --seed 1 --quiet --set model.hidden=[32] --set model.ensemble=2"
                         " --set model.max_epochs=3 --set dyna.eval_episodes=3 --eval-every 1 --set dyna.model_env.num_envs=4"
                         " --set dyna.ppo.num_steps=256 --out " + q(run));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"model.smself", "policy.smpol", "ppo.csv", "summary.json", "config.yaml",
                        "dyna.csv", "dyna.svg"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  {
    // One evaluation row per update (2048 steps / (4 envs x 256 steps) = 2 updates).
    std::ifstream dc(run / "dyna.csv");
    std::string line;
    int rows = -1;
    while (std::getline(dc, line)) ++rows;
    EXPECT_EQ(rows, 2);
  }
  std::ifstream in(run / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["env"], "model");
  EXPECT_EQ(s["real_eval"]["episodes"], 3);
  EXPECT_EQ(s["imagined_eval"]["episodes"], 3);
  EXPECT_TRUE(s.contains("imagined_minus_real"));
  // The same model trains another task with no new data.
  r = run_app_binary("selfmodel-train-policy",
                     "--env model --robot hopper --task jump --data " + q(data) + " --model " +
                         q(run / "model.smself") +
                         " --steps 2048 --seed 1 --quiet --set dyna.eval_episodes=2 --rollout-length 10 --out " + q(run2));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(run2 / "model.smself"));
  // Baselines for the results table and Figure 5: random actions and no policy.
  r = run_app_binary("selfmodel-eval", "--baseline zero --robot hopper --task walk --episodes 2 --seed 1 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"baseline\": \"zero\""), std::string::npos) << r.out;
  r = run_app_binary("selfmodel-eval", "--baseline sometimes --robot hopper --task walk -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--baseline"), std::string::npos) << r.err;
  // --env model without --data is a one-line config error.
  r = run_app_binary("selfmodel-train-policy", "--env model --robot hopper --steps 2048 --quiet --out " +
                                                   q(d / "run_bad"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--data"), std::string::npos) << r.err;
}

TEST(TrainPolicyApp, TransferConfigIterativeModeAndDiagnostics) {
  const fs::path d = scratch_dir("train_policy_transfer_app");
  const fs::path data = d / "hopper.npz", run = d / "t", iter = d / "iter", diag = d / "diag";
  for (const fs::path& p : {run, iter, diag}) fs::remove_all(p);
  fs::remove(data);
  auto r = run_app_binary("selfmodel-collect", "--robot hopper --steps 600 --seed 2 --quiet --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string tiny =
      " --set model.hidden=[32] --set model.ensemble=2 --set model.max_epochs=3 --set dyna.eval_episodes=2"
      " --set dyna.model_env.num_envs=4 --set dyna.ppo.num_steps=128 --quiet";
  // The README's transfer command, with the shipped config and tiny settings on top: the run
  // uses the shipped file's settings (whichever it chose) and spends exactly |D| real steps.
  const fs::path shipped_path = fs::path(SELFMODEL_SOURCE_DIR) / "configs/transfer.yaml";
  r = run_app_binary("selfmodel-train-policy",
                     "--env model --config " + q(shipped_path) + " --robot hopper --task walk --data " + q(data) +
                         " --set model.transitions=500 --steps 1536 --seed 0" + tiny + " --out " + q(run));
  ASSERT_EQ(r.code, 0) << r.err;
  {
    const selfmodel::Config shipped = selfmodel::Config::from_file(shipped_path.string());
    const selfmodel::Config used = selfmodel::Config::from_file((run / "config.yaml").string());
    for (const char* k : {"dyna.iterative.rounds", "dyna.rollout_length"})
      if (shipped.has(k)) {
        EXPECT_EQ(std::stoi(used.scalar(k)), std::stoi(shipped.scalar(k))) << k;
      }
    for (const char* k : {"dyna.model_env.uncertainty_penalty", "dyna.model_env.halt_threshold"})
      if (shipped.has(k)) {
        EXPECT_EQ(std::stod(used.scalar(k)), std::stod(shipped.scalar(k))) << k;
      }
    std::ifstream in(run / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_EQ(s["transitions"], 500);
  }
  // The guards on a plain Dyna run: HALT calibrated on the data, the penalty, their columns.
  const fs::path guarded = d / "guarded";
  fs::remove_all(guarded);
  r = run_app_binary("selfmodel-train-policy",
                     "--env model --robot hopper --task walk --data " + q(data) +
                         " --set model.transitions=500 --steps 1024 --seed 0 --set dyna.model_env.uncertainty_penalty=0.01"
                         " --set dyna.model_env.halt_threshold=0.5 --set dyna.model_env.halt_reward=-1" + tiny +
                         " --out " + q(guarded));
  ASSERT_EQ(r.code, 0) << r.err;
  {
    std::ifstream dc(guarded / "dyna.csv");
    std::string header;
    std::getline(dc, header);
    EXPECT_NE(header.find("halt_rate,mean_penalty,mean_disagreement"), std::string::npos) << header;
    std::ifstream in(guarded / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_EQ(s["transitions"], 500);
    EXPECT_GT(s["disagreement_on_data"]["max"].get<double>(), 0.0);
  }
  // Iterative mode: exactly |D| real transitions, rounds.csv, the final model and the real data.
  r = run_app_binary("selfmodel-train-policy",
                     "--env model --robot hopper --task walk --data " + q(data) +
                         " --set model.transitions=400 --set dyna.iterative.rounds=2 --steps 1536 --seed 0" + tiny +
                         " --out " + q(iter));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"rounds.csv", "real_data.npz", "model.smself", "policy.smpol", "dyna.csv"})
    EXPECT_TRUE(fs::exists(iter / f)) << f;
  {
    std::ifstream in(iter / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_EQ(s["transitions"], 400);
    ASSERT_EQ(s["rounds"].size(), 3u);
    EXPECT_EQ(s["rounds"][2]["real_transitions"], 400);
    EXPECT_EQ(selfmodel::load_dataset(iter / "real_data.npz").num_transitions(), 400);
  }
  // --model with the iterative mode is refused (it fits its own models).
  r = run_app_binary("selfmodel-train-policy", "--env model --robot hopper --data " + q(data) + " --model " +
                                                   q(iter / "model.smself") +
                                                   " --set dyna.iterative.rounds=2 --quiet --out " + q(d / "bad"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("dyna.iterative.rounds"), std::string::npos) << r.err;
  // Diagnostics of the transfer run.
  r = run_app_binary("selfmodel-eval", "--policy " + q(run / "policy.smpol") + " --model " +
                                           q(run / "model.smself") + " --data " + q(data) +
                                           " --episodes 2 --seed 0 -q --out " + q(diag));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"diagnostics.csv", "paired_trajectories.csv", "errors.svg", "returns.svg", "view.html"})
    EXPECT_TRUE(fs::exists(diag / f)) << f;
  EXPECT_NE(selfmodel::test_support::slurp(diag / "view.html").find("\"imagined\":true"), std::string::npos);
  EXPECT_NE(r.out.find("\"diagnosis\""), std::string::npos) << r.out;
  {
    // The diagnosis runs the evaluation's own episodes: the same real return.
    std::ifstream in(diag / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_NEAR(s["diagnosis"]["real_return"].get<double>(), s["mean_return"].get<double>(), 1e-9) << s.dump();
  }
  r = run_app_binary("selfmodel-eval", "--policy " + q(run / "policy.smpol") + " --model " +
                                           q(run / "model.smself") + " --episodes 2 -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--model"), std::string::npos) << r.err;
}
