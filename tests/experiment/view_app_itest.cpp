// Smoke test of selfmodel-view with tiny settings: a page and a filmstrip from a policy, exit
// codes and messages for bad input (filmstrip options too), nothing written then, --force.
#include <gtest/gtest.h>

#include <filesystem>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"
#include "support/app_runner.hpp"

using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
namespace fs = std::filesystem;

TEST(ViewApp, WritesThePageAndRefusesBadInput) {
  const fs::path d = selfmodel::test_support::scratch_dir("view_app");
  auto robot = selfmodel::load_robot("hopper");
  const selfmodel::StateLayout layout(*robot, selfmodel::StateOptions{});
  selfmodel::Rng rng(1);
  selfmodel::GaussianPolicy p(layout.dim(), robot->num_motors(), selfmodel::PolicyNetOptions{}, rng);
  p.metadata()["robot"] = "hopper";
  p.metadata()["layout_signature"] = layout.signature();
  selfmodel::save_policy(d / "p.smpol", p);
  const std::string tiny = " --set task.walk.episode_steps=10 --episodes 2 ";
  auto r = run_app_binary("selfmodel-view", "--policy " + q(d / "p.smpol") + tiny + "--filmstrip " + q(d / "f.svg") +
                                                " --out " + q(d / "v.html"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 tracks, up to 11 frames"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(d / "v.html"), 100000u);  // three.js inlined
  EXPECT_NE(selfmodel::test_support::slurp(d / "f.svg").find("step 10"), std::string::npos);
  // Existing output: refused (I/O error), then replaced with --force.
  r = run_app_binary("selfmodel-view", "--policy " + q(d / "p.smpol") + tiny + "--out " + q(d / "v.html"));
  EXPECT_EQ(r.code, 5) << r.err;
  r = run_app_binary("selfmodel-view", "--policy " + q(d / "p.smpol") + tiny + "--force --out " + q(d / "v.html"));
  EXPECT_EQ(r.code, 0) << r.err;
  // The hopper's policy on the ant: a config error naming the policy file; nothing written.
  r = run_app_binary("selfmodel-view", "--robot ant --policy " + q(d / "p.smpol") + tiny + "--out " + q(d / "ant.html"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find((d / "p.smpol").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "ant.html"));
  // A filmstrip step of 0 and an episode that was not recorded: config errors naming the flag.
  for (const std::string bad : {"--filmstrip-every 0", "--filmstrip-episode 2"}) {
    r = run_app_binary("selfmodel-view", "--policy " + q(d / "p.smpol") + tiny + bad + " --filmstrip " + q(d / "g.svg") +
                                             " --out " + q(d / "g.html"));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--filmstrip-e"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "g.html") || fs::exists(d / "g.svg")) << bad;
  }
  // Neither a policy nor a trajectory; a label count that does not match.
  r = run_app_binary("selfmodel-view", "--robot hopper --out " + q(d / "x.html"));
  EXPECT_EQ(r.code, 2) << r.err;
  r = run_app_binary("selfmodel-view", "--policy " + q(d / "p.smpol") + " --label a --label b" + tiny + "--out " + q(d / "x.html"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--label"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.html"));
  fs::remove_all(d);
}
