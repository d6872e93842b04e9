// A value the user typed on the command line is never replaced by a default: typed values that
// equal a variable's "unset" value (0, "", -1) reach the range check and are refused with the
// valid range, exit code 2, and no output written (issue 15: `--steps 0` used to collect 10000).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/app_runner.hpp"

namespace fs = std::filesystem;
using selfmodel::test_support::AppResult;
using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
using selfmodel::test_support::scratch_dir;

namespace {

// Expects exit code 2 and every one of `needles` in stderr.
void expect_refused(const AppResult& r, std::initializer_list<const char*> needles, const std::string& what) {
  EXPECT_EQ(r.code, 2) << what << "\nstderr: " << r.err;
  for (const char* n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << what << ": expected '" << n << "' in: " << r.err;
}

}  // namespace

TEST(AppFlags, CollectRefusesTypedZeroSteps) {
  const fs::path d = scratch_dir("flags_collect");
  const fs::path out = d / "x.npz";
  expect_refused(run_app_binary("selfmodel-collect", "--robot hopper --steps 0 -q --out " + q(out)),
                 {"collect.steps = 0", ">= 1", "at --steps 0"}, "--steps 0");
  expect_refused(run_app_binary("selfmodel-collect", "--robot hopper --steps -3 -q --out " + q(out)),
                 {"collect.steps", ">= 1"}, "--steps -3");
  expect_refused(run_app_binary("selfmodel-collect", "--robot hopper --steps 5 --threads 0 -q --out " + q(out)),
                 {"threads", ">= 1"}, "--threads 0");
  EXPECT_FALSE(fs::exists(out)) << "a refused command wrote " << out;
  // A typed empty robot name is an error, not the default robot.
  const AppResult r = run_app_binary("selfmodel-collect", "--robot '' --steps 5 -q --out " + q(out));
  EXPECT_NE(r.code, 0) << "--robot '' collected with the default robot: " << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(AppFlags, TrainPolicyRefusesTypedZeros) {
  const fs::path d = scratch_dir("flags_train_policy");
  const std::string base = "--env real --robot hopper --task walk -q --out " + q(d / "run");
  expect_refused(run_app_binary("selfmodel-train-policy", base + " --steps 0"), {"ppo.total_steps = 0", "at --steps 0"}, "--steps 0");
  expect_refused(run_app_binary("selfmodel-train-policy", base + " --num-envs 0"), {"num_envs", ">= 1"}, "--num-envs 0");
  expect_refused(run_app_binary("selfmodel-train-policy", base + " --threads 0"), {"threads", ">= 1"}, "--threads 0");
  expect_refused(run_app_binary("selfmodel-train-policy", base + " --transitions 0"), {"--transitions", ">= 1", "found 0"},
                 "--transitions 0");
  // --budget, the deprecated name, is still read (and named in its errors); both at once are refused.
  const AppResult old_name = run_app_binary("selfmodel-train-policy", base + " --budget 0");
  expect_refused(old_name, {"--budget", ">= 1", "found 0"}, "--budget 0");
  EXPECT_NE(old_name.err.find("--budget is deprecated, read as --transitions"), std::string::npos) << old_name.err;
  expect_refused(run_app_binary("selfmodel-train-policy", base + " --budget 8 --transitions 8"),
                 {"--budget and --transitions are both given"}, "--budget 8 --transitions 8");
  expect_refused(run_app_binary("selfmodel-train-policy",
                                "--env model --robot hopper --task walk --data x.npz --eval-every -1 -q --out " + q(d / "m")),
                 {"eval_every", "-1"}, "--eval-every -1");
  EXPECT_FALSE(fs::exists(d / "run" / "policy.smpol"));
}

TEST(AppFlags, EvalRefusesTypedEmptyRobotAndZeroEpisodes) {
  AppResult r = run_app_binary("selfmodel-eval", "--baseline zero --robot '' --task walk --episodes 1 -q");
  EXPECT_NE(r.code, 0) << "--robot '' evaluated something: " << r.out;
  r = run_app_binary("selfmodel-eval", "--baseline zero --robot hopper --task walk --episodes 0 -q");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--episodes"), std::string::npos) << r.err;
}

TEST(AppFlags, SweepRefusesZeroJobs) {
  const AppResult r = run_app_binary("selfmodel-sweep", "status --jobs 0");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
}
