// selfmodel-train-policy SIGKILLed at random moments: ppo.csv and dyna.csv must then hold whole
// rows only, each equal (but for ppo.csv's timing columns) to the same row of an uninterrupted
// run. (scripts/kill_resume.sh policy does the same at a larger scale.)
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "selfmodel/core/csv_log.hpp"
#include "selfmodel/core/io.hpp"
#include "support/app_runner.hpp"

extern char** environ;

namespace fs = std::filesystem;
using selfmodel::CsvLog;
using selfmodel::read_csv_log;
using selfmodel::test_support::app_binary;
using selfmodel::test_support::q;
using selfmodel::test_support::run_app_binary;
using selfmodel::test_support::scratch_dir;

namespace {

// The rows without ppo.csv's wall-clock columns.
std::vector<std::vector<std::string>> deterministic_rows(const CsvLog& log) {
  std::vector<std::vector<std::string>> out;
  for (const auto& r : log.rows) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (log.header[i] != "steps_per_s" && log.header[i] != "env_s" && log.header[i] != "learner_s")
        kept.push_back(r[i]);
    out.push_back(std::move(kept));
  }
  return out;
}

// Starts `app args...` without a shell (so that its pid is the app's).
pid_t spawn(const fs::path& app, std::vector<std::string> args) {
  args.insert(args.begin(), app.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

}  // namespace

TEST(TrainPolicyKill, KilledRunsLeaveOnlyWholeRowsOfTheUninterruptedRun) {
  const fs::path d = scratch_dir("train_policy_kill");
  const fs::path data = d / "hopper.npz", ref = d / "reference", run = d / "killed";
  fs::remove(data);
  fs::remove_all(ref);
  fs::remove_all(run);
  ASSERT_EQ(run_app_binary("selfmodel-collect", "--robot hopper --steps 400 --seed 1 -q --out " + q(data)).code, 0);
  const std::vector<std::string> args = {
      "--env", "model", "--robot", "hopper", "--task", "walk", "--data", data.string(), "--steps", "8192",
      "--seed", "1", "-q", "--set", "model.hidden=[16]", "--set", "model.ensemble=2", "--set",
      "model.max_epochs=3", "--set", "dyna.eval_episodes=2", "--eval-every", "1", "--set",
      "dyna.model_env.num_envs=4", "--set", "dyna.ppo.num_steps=256", "--force", "--out"};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> ref_args = args;
  ref_args.push_back(ref.string());
  const pid_t ref_pid = spawn(app_binary("selfmodel-train-policy"), ref_args);
  ASSERT_GT(ref_pid, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(ref_pid, &status, 0), ref_pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double ref_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto ref_ppo = deterministic_rows(read_csv_log(ref / "ppo.csv"));
  const auto ref_dyna = read_csv_log(ref / "dyna.csv").rows;
  ASSERT_EQ(ref_ppo.size(), 8u);  // 8192 / (4 envs x 256 steps)
  ASSERT_EQ(ref_dyna.size(), 8u);

  std::mt19937 rng(15);
  std::uniform_real_distribution<double> when(0.1, 1.0);
  int killed_with_rows = 0;
  for (int k = 0; k < 6; ++k) {
    std::vector<std::string> a = args;
    a.push_back(run.string());
    const pid_t pid = spawn(app_binary("selfmodel-train-policy"), a);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(when(rng) * ref_ms));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    for (const char* name : {"ppo.csv", "dyna.csv"}) {
      if (!fs::exists(run / name)) continue;
      const std::string text = selfmodel::read_file(run / name);
      ASSERT_FALSE(text.empty()) << name;
      EXPECT_EQ(text.back(), '\n') << "kill " << k << ": " << name << " ends in a torn row";
      const CsvLog log = read_csv_log(run / name);
      const auto got = std::string(name) == "ppo.csv" ? deterministic_rows(log) : log.rows;
      const auto& want = std::string(name) == "ppo.csv" ? ref_ppo : ref_dyna;
      ASSERT_LE(got.size(), want.size()) << name;
      for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], want[i]) << "kill " << k << ", " << name << " row " << i;
      if (std::string(name) == "ppo.csv" && !got.empty() && got.size() < want.size()) ++killed_with_rows;
    }
  }
  EXPECT_GT(killed_with_rows, 0) << "no kill landed while ppo.csv was growing";
}
