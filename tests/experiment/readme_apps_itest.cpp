// The README's commands and claims, run as a user runs them (tiny settings): selfmodel-train-model
// and selfmodel-plot-curves (the two programs no other test ran), plus the claims about every
// program: --help, --config/--set where it has settings, outputs never overwritten without
// --force.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "selfmodel/core/io.hpp"
#include "selfmodel/model/self_model.hpp"
#include "support/app_runner.hpp"

namespace fs = std::filesystem;
using selfmodel::test_support::AppResult;
using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
using selfmodel::test_support::scratch_dir;

namespace {

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Tiny fit settings: 2 members of one 16-wide layer, 2 epochs.
const char* const kTinyFit = " --set model.hidden=[16] --set model.ensemble=2 --set model.max_epochs=2";

}  // namespace

// README: `selfmodel-collect ... --out ant.data` then `selfmodel-train-model --data ant.data --out
// ant.model --seed 0` ("Fit a self-model").
TEST(TrainModelApp, FitsAModelWritesMetricsAndRefusesToOverwrite) {
  const fs::path d = scratch_dir("train_model_app");
  const fs::path data = d / "hopper.data", model = d / "hopper.model", metrics = d / "hopper.model.metrics.json";
  for (const fs::path& p : {data, model, metrics}) fs::remove(p);
  AppResult r = run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 0 -q --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(model) + " --seed 0 -q" + kTinyFit);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("hold-out"), std::string::npos) << r.out;
  const selfmodel::SelfModel m = selfmodel::load_self_model(model);
  EXPECT_EQ(m.ensemble_size(), 2);
  std::ifstream in(metrics);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["robot"], "hopper");
  EXPECT_EQ(j["seed"], 0);
  EXPECT_TRUE(j["holdout"].is_object());

  // Never overwritten without --force; with it, replaced.
  const std::string before = selfmodel::read_file(model);
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(model) + " --seed 1 -q" + kTinyFit);
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(selfmodel::read_file(model), before);
  r = run_app_binary("selfmodel-train-model",
                     "--data " + q(data) + " --out " + q(model) + " --seed 1 -q --force" + kTinyFit);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(selfmodel::read_file(model), before);
}

// The saved model records its hold-out h*, and dyna.rollout_length_auto branches for it when the
// model is used as it is (docs/self-model.md, "The trusted horizon h*").
TEST(TrainModelApp, RecordsTheTrustedHorizonThatAutoBranchesUse) {
  const fs::path d = scratch_dir("train_model_app_hstar");
  const fs::path data = d / "hopper.data", model = d / "hopper.model", run = d / "policy";
  for (const fs::path& p : {data, model}) fs::remove(p);
  fs::remove_all(run);
  AppResult r = run_app_binary("selfmodel-collect", "--robot hopper --steps 600 --seed 2 -q --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(model) + " --seed 2 -q" + kTinyFit);
  ASSERT_EQ(r.code, 0) << r.err;
  const selfmodel::SelfModel m = selfmodel::load_self_model(model);
  std::ifstream in(fs::path(model.string() + ".metrics.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(m.info().contains("trusted_horizon"));
  const int h = m.info()["trusted_horizon"].get<int>();
  EXPECT_EQ(h, j["holdout"]["trusted_horizon"]["h_star"].get<int>());
  r = run_app_binary("selfmodel-train-policy", "--env model --model " + q(model) + " --data " + q(data) +
                                                   " --robot hopper --steps 2048 --seed 2 --out " +
                                                   q(run) + " --set dyna.rollout_length_auto=true");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("branched rollouts of h* = " + std::to_string(std::max(1, h)) + " steps"), std::string::npos)
      << r.err;
}

// --measure: a saved model measured again gives the fit's own hold-out figures (the split is
// rebuilt from the recorded settings), adds what metrics.* asks for, and refuses the wrong data,
// fit settings, an existing output and a model without a recorded fit.
TEST(TrainModelApp, MeasureRebuildsTheSplitAndRefusesBadInput) {
  const fs::path d = scratch_dir("train_model_measure");
  const fs::path data = d / "hopper.data", other = d / "other.data", model = d / "hopper.model",
                 out = d / "measured.json";
  for (const fs::path& p : {data, other, model, out, d / "bare.model"}) fs::remove(p);
  AppResult r = run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 0 -q --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 1 -q --out " + q(other));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(model) + " --seed 3 -q" + kTinyFit);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string measure = "--measure " + q(model) + " --data " + q(data) + " --out " + q(out) + " -q";
  r = run_app_binary("selfmodel-train-model", measure + " --set metrics.random_member_rollouts=true");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("member"), std::string::npos) << r.out;
  nlohmann::json fit, got;
  std::ifstream(fs::path(model.string() + ".metrics.json")) >> fit;
  std::ifstream(out) >> got;
  EXPECT_EQ(got["holdout"]["model"], fit["holdout"]["model"]);
  EXPECT_EQ(got["holdout"]["linear"], fit["holdout"]["linear"]);
  EXPECT_TRUE(got["holdout"].contains("model_random_member"));
  EXPECT_FALSE(fit["holdout"].contains("model_random_member"));
  EXPECT_EQ(got["seed"], 3);
  const std::string before = selfmodel::read_file(out);
  r = run_app_binary("selfmodel-train-model", measure);  // exists, no --force
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_EQ(selfmodel::read_file(out), before);
  r = run_app_binary("selfmodel-train-model", "--measure " + q(model) + " --data " + q(other) + " --out " +
                                                  q(d / "wrong.json") + " -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("seed 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seed 1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "wrong.json"));
  r = run_app_binary("selfmodel-train-model", measure + " --force --set model.ensemble=3");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("model.ensemble=3"), std::string::npos) << r.err;
  selfmodel::SelfModel bare = selfmodel::load_self_model(model);  // as a model fitted in-process
  bare.info().erase("provenance");
  selfmodel::save_self_model(d / "bare.model", bare);
  r = run_app_binary("selfmodel-train-model",
                     "--measure " + q(d / "bare.model") + " --data " + q(data) + " --out " + q(d / "old.json") + " -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("provenance.config"), std::string::npos) << r.err;
  EXPECT_EQ(selfmodel::read_file(out), before);
}

// --fit-threads: the members on 2 threads give the same model; fewer than 1 is refused before
// anything is written.
TEST(TrainModelApp, FitThreadsGiveTheSameModelAndZeroIsRefused) {
  const fs::path d = scratch_dir("train_model_threads");
  const fs::path data = d / "hopper.data", one = d / "one.model", two = d / "two.model", zero = d / "zero.model";
  for (const fs::path& p : {data, one, two, zero}) fs::remove(p);
  AppResult r = run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 0 -q --out " + q(data));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string fit = " --seed 0 -q --set model.hidden=[16] --set model.ensemble=3 --set model.max_epochs=3";
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(one) + fit);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(two) + fit + " --fit-threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const selfmodel::SelfModel a = selfmodel::load_self_model(one), b = selfmodel::load_self_model(two);
  ASSERT_EQ(a.ensemble_size(), 3);
  ASSERT_EQ(b.ensemble_size(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.member(k).params(), b.member(k).params()) << "member " << k;
  r = run_app_binary("selfmodel-train-model", "--data " + q(data) + " --out " + q(zero) + fit + " --fit-threads 0");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--fit-threads"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(zero));
}

// README: "--config FILE and --set key.sub=value ... unknown keys and wrong types are errors
// naming the key, file and line".
TEST(TrainModelApp, TakesConfigAndSetAndNamesBadKeys) {
  const fs::path d = scratch_dir("train_model_config");
  const fs::path cfg = d / "fit.yaml";
  write_text(cfg, "model:\n  ensemble: 3\n  hidden: [8]\n");
  AppResult r = run_app_binary("selfmodel-train-model", "--config " + q(cfg) + " --set model.ensemble=4 --print-config");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ensemble: 4"), std::string::npos) << r.out;  // --set wins over the file
  EXPECT_NE(r.out.find("[8]"), std::string::npos) << r.out;          // the file's value is kept
  write_text(cfg, "model:\n  ensemble: 3\n  hiddn: [8]\n");
  r = run_app_binary("selfmodel-train-model", "--config " + q(cfg) + " --print-config");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("hiddn"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(cfg.string() + ":3"), std::string::npos) << r.err;
  r = run_app_binary("selfmodel-train-model", "--set model.ensemble=many --print-config");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("model.ensemble"), std::string::npos) << r.err;
}

// README: ppo.csv learning curves into one SVG (selfmodel-plot-curves, docs/ppo.md), from a real
// selfmodel-train-policy run.
TEST(PlotCurvesApp, PlotsPpoCsvOfATrainPolicyRunAndRefusesToOverwrite) {
  const fs::path d = scratch_dir("plot_curves_app");
  const fs::path run = d / "run", svg = d / "curves.svg";
  fs::remove_all(run);
  fs::remove(svg);
  AppResult r = run_app_binary("selfmodel-train-policy",
                               "--env real --robot hopper --task walk --steps 512 --num-envs 2 --seed 0 -q "
                               "--set ppo.num_steps=64 --out " + q(run));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(run / "ppo.csv") + " --csv " + q(run / "ppo.csv") +
                                                  " --label a --label b --hline 0:zero --title t -q --out " + q(svg));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = selfmodel::read_file(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find(">a<"), std::string::npos);
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(run / "ppo.csv") + " -q --out " + q(svg));
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(selfmodel::read_file(svg), text);
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(run / "ppo.csv") + " -y value_loss --force -q --out " + q(svg));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(selfmodel::read_file(svg), text);
}

// The reading rule for a CSV log: a torn last line (no newline) is left out with a warning, any
// other malformed line or cell is an error naming the file, line and column.
TEST(PlotCurvesApp, IgnoresATornLastRowAndRejectsMalformedOnes) {
  const fs::path d = scratch_dir("plot_curves_torn");
  const fs::path csv = d / "log.csv", svg = d / "p.svg";
  write_text(csv, "env_steps,episode_return\n100,1.5\n200,2.5\n300,3.");
  fs::remove(svg);
  AppResult r = run_app_binary("selfmodel-plot-curves", "--csv " + q(csv) + " --out " + q(svg));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("unfinished last line"), std::string::npos) << r.err;
  write_text(csv, "env_steps,episode_return\n100,1.5\n200,2.5x\n");
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(csv) + " --force --out " + q(svg));
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find(csv.string() + ":3, column episode_return: expected a number, found '2.5x'"),
            std::string::npos) << r.err;
  write_text(csv, "env_steps,episode_return\n100\n");
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(csv) + " --force --out " + q(svg));
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find(csv.string() + ":2: expected 2"), std::string::npos) << r.err;
  write_text(csv, "env_steps,episode_return\n100,1.5\n");
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(csv) + " -y nope --force --out " + q(svg));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no column 'nope'"), std::string::npos) << r.err;
  r = run_app_binary("selfmodel-plot-curves", "--csv " + q(csv) + " --hline x:y --force --out " + q(svg));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--hline x:y"), std::string::npos) << r.err;
}

// README: "Every program takes --help, --config FILE and --set key.sub=value where it has
// settings" (selfmodel-eval: settings from the policy file plus --set; selfmodel-info: --set
// for --check-config; selfmodel-replay and selfmodel-plot-curves have none).
TEST(ReadmeClaims, EveryProgramTakesHelpAndConfigAndSetWhereItHasSettings) {
  struct Program {
    const char* name;
    bool config, set;
  };
  for (const Program& p : {Program{"selfmodel-collect", true, true}, Program{"selfmodel-train-model", true, true},
                           Program{"selfmodel-train-policy", true, true}, Program{"selfmodel-sweep", true, true},
                           Program{"selfmodel-eval", false, true}, Program{"selfmodel-info", false, true},
                           Program{"selfmodel-replay", false, false}, Program{"selfmodel-plot-curves", false, false}}) {
    const AppResult r = run_app_binary(p.name, "--help");
    EXPECT_EQ(r.code, 0) << p.name << ": " << r.err;
    EXPECT_EQ(r.out.find("--config") != std::string::npos, p.config) << p.name << "\n" << r.out;
    EXPECT_EQ(r.out.find("--set") != std::string::npos, p.set) << p.name << "\n" << r.out;
    EXPECT_NE(r.out.find("--version"), std::string::npos) << p.name;
  }
}
