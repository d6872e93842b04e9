// selfmodel-train-policy: trains a PPO policy on a robot and task and writes a run directory
// (config.yaml, run.json, ppo.csv per update, learning_curve.svg, policy.smpol, summary.json).
// With --env model PPO trains inside a self-model (loaded with --model or fitted on --data and
// saved as model.smself) by train_dyna, which evaluates the policy in the imagined and in the
// real env (dyna.csv, dyna.svg: the two returns side by side). The run itself is train_policy_run (experiment/train_policy.hpp).
// With --sweep FILE --cell KEY it runs one sweep cell's plan instead (train_policy_cell_to_dir):
// the cell's figures to the byte, plus the policy file and curves a sweep cell does not keep.
#include <iostream>

#include "app_common.hpp"
#include "selfmodel/experiment/train_policy.hpp"
#include "selfmodel/experiment/update_threads.hpp"

int main(int argc, char** argv) {
  using namespace selfmodel;
  app::App app("selfmodel-train-policy",
               "Trains a PPO policy (Gaussian actor, value critic, CleanRL defaults) on a robot and "
               "task; writes the policy, per-update diagnostics and a learning curve to --out.");
  std::string env_kind, robot, task, model_path, data_path, sweep_path, cell_key;
  std::int64_t steps = 0, transitions = 0, budget = 0;
  int num_envs = 0, threads = 0, eval_every = -1, rollout_length = -1, update_threads = 1,
      fit_threads = 1;
  app.cli().add_option("--env", env_kind, "real (Bullet) | model (the learned self-model)");
  app.cli().add_option("--model", model_path, "--env model: self-model file (env.model_file)");
  app.cli().add_option("--data", data_path,
                       "--env model: dataset for start states and clip box; fits a model on it "
                       "when --model is not given (env.data)");
  app.cli().add_option("--robot", robot, "robot name (hopper, ant, ...) or .yaml/.urdf path");
  app.cli().add_option("--task", task, "walk | jump | pybullet");
  app.cli().add_option("--steps", steps, "environment steps in total (ppo.total_steps)");
  app.cli().add_option("--transitions", transitions,
                       "|D|, a small real-data budget: exactly N real env steps with ~256 samples per "
                       "update (4 envs x 64 steps, 4 minibatches; overrides --steps)");
  app.cli().add_option("--budget", budget, "deprecated name of --transitions");
  app.cli().add_option("--num-envs", num_envs, "environments stepped together (env.num_envs)");
  app.cli().add_option("--threads", threads, "env worker threads (env.threads)");
  app.cli().add_option("--update-threads", update_threads,
                       "threads of each PPO update: 1 or 2 (actor and critic in parallel; the same "
                       "result bytes for any value)");
  app.cli().add_option("--fit-threads", fit_threads,
                       "threads of each self-model fit: up to one per ensemble member (the same "
                       "model bytes for any value)");
  app.cli().add_option("--eval-every", eval_every,
                       "--env model: evaluate in the real and imagined env every K updates "
                       "(dyna.eval_every; 0 = final only)");
  app.cli().add_option("--rollout-length", rollout_length,
                       "--env model: MBPO-style k-step rollouts branched from any dataset state "
                       "(dyna.rollout_length; 0 = full episodes)");
  app.cli().add_option("--sweep", sweep_path, "with --cell: the sweep config (--set and --seed apply to it)")
      ->check(CLI::ExistingFile);
  app.cli().add_option("--cell", cell_key,
                       "run the sweep cell KEY (robot/task/d<|D|>/s<seed>/<arm>) from its plan, as "
                       "selfmodel-sweep runs it");

  return app::run_app(argc, argv, app, [&](app::App& a) {
    set_update_threads_flag(update_threads, "--update-threads");
    set_fit_threads_flag(fit_threads, "--fit-threads");
    if (a.given("--cell") || a.given("--sweep")) {
      if (!a.given("--cell") || !a.given("--sweep"))
        throw ConfigError("--cell and --sweep go together: --sweep FILE --cell robot/task/d<|D|>/s<seed>/<arm>");
      for (const char* flag : {"--config", "--env", "--robot", "--task", "--model", "--data", "--steps", "--transitions", "--budget",
                               "--num-envs", "--threads", "--eval-every", "--rollout-length"})
        if (a.given(flag))
          throw ConfigError(std::string(flag) + ": not with --cell (the cell's settings come from --sweep; "
                            "change them with --set)");
      std::vector<std::string> sets = a.flags().sets;
      if (a.flags().has_seed) sets.push_back("seed=" + std::to_string(a.flags().seed));
      const SweepConfig sweep = load_sweep_config(sweep_path, sets);
      const RunOutput out = a.run_output();
      const TrainPolicyResult res = train_policy_cell_to_dir(sweep, cell_key, out, a.progress());
      std::cout << "wrote " << out.path.string() << ": cell " << cell_key << ", real return "
                << res.real_eval->ci.estimate << " (" << sweep.eval_episodes << " episodes)\n";
      return res.ppo.stop_reason == PpoStopReason::kNonFiniteLoss ? 1 : 0;
    }
    Config config = a.load_config();
    a.override_if_given(config, "--env", "env.kind", env_kind);
    a.override_if_given(config, "--robot", "robot", robot);
    a.override_if_given(config, "--task", "task.name", task);
    a.override_if_given(config, "--model", "env.model_file", model_path);
    a.override_if_given(config, "--data", "env.data", data_path);
    // --steps and --num-envs go to the trainer that runs: PPO on the robot or PPO in the model.
    const bool model_kind = config.has("env.kind") && config.scalar("env.kind") == "model";
    a.override_if_given(config, "--steps", model_kind ? "dyna.ppo.total_steps" : "ppo.total_steps", std::to_string(steps));
    a.override_if_given(config, "--num-envs", model_kind ? "dyna.model_env.num_envs" : "env.num_envs",
                        std::to_string(num_envs));
    a.override_if_given(config, "--eval-every", "dyna.eval_every", std::to_string(eval_every));
    a.override_if_given(config, "--rollout-length", "dyna.rollout_length", std::to_string(rollout_length));
    a.override_if_given(config, "--threads", "env.threads", std::to_string(threads));
    std::string transitions_flag = "--transitions";
    if (a.given("--budget")) {
      if (a.given("--transitions"))
        throw ConfigError("--budget and --transitions are both given; they are one setting: keep --transitions "
                          "(--budget is its deprecated name)");
      log_warn("--budget is deprecated, read as --transitions (rename it)");
      transitions = budget;
      transitions_flag = "--budget";
    }
    if (a.given(transitions_flag) && transitions < 1)
      throw ConfigError(transitions_flag + ": expected an integer >= 1 (real env steps), found " +
                        std::to_string(transitions));
    const TrainPolicyConfig cfg = load_train_policy_config(config, a.given(transitions_flag) ? transitions : 0);

    const RunOutput out = a.run_output();
    const TrainPolicyResult res = train_policy_to_dir(cfg, out, a.progress());
    if (res.imagined_eval && res.real_eval)
      std::cout << "imagined return " << res.imagined_eval->ci.estimate << ", real return "
                << res.real_eval->ci.estimate << " (" << cfg.dyna.eval_episodes << " episodes each)\n";
    std::cout << "wrote " << out.path.string() << ": " << res.ppo.message
              << "; mean return of the last episodes " << res.ppo.final_return << "\n";
    return res.ppo.stop_reason == PpoStopReason::kNonFiniteLoss ? 1 : 0;
  });
}
