# The DoF-versus-benefit sweep at CI scale: the issue-7 protocol (fixed before any result was
# seen) with 5 seeds and a smaller imagined-step budget. selfmodel-sweep runs an embedded copy of
# this file when called without arguments; the `repro` ctest runs it and checks the paper's claim.
#
# Protocol: six robots (DoF 3, 6, 6, 8, 12, 17), walk task with 100-step episodes, |D| = 1000
# random-motion transitions per (robot, seed), seeds 0..4. Self-model arm: a K = 5 ensemble fitted
# on D, PPO trained inside it (train_dyna, 16 imagined envs x 128 steps per update, CleanRL
# defaults otherwise), evaluated on the real robot. Model-free arm: PPO on exactly |D| = 1000 real
# steps (ppo_options_for_budget: 4 envs, ~256 samples per update). Random actions for reference.
# 10 deterministic (mean-action) real episodes per policy.
#
# Imagined budget, chosen from the time budget alone, before any benefit number was looked at:
# measured cost per self-model cell on this 2-core VM (CPU time, /usr/bin/time, 2026-12-13):
# collect 1000 steps 0.1-0.3 s, K = 5 fit 0.7-1.2 s, PPO in the model 1.3-1.7 s per 50k imagined
# steps (hopper ... humanoid), i.e. ~28-34 us per imagined step. The CI sweep must take <= 10 min
# on 2 cores (= 1200 core-s) with room for a slower or busier runner, so the target is ~half of
# that: 30 self-model cells x (400k x ~31 us + ~1.5 s) ~ 420 core-s, plus 60 cheap model-free and
# random cells (~0.5 s each) ~ 30 core-s: ~4 min of wall time with --jobs 2 on an idle machine.
# The paper used 1,000,000 imagined steps (configs/paper.yaml).
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
seeds: 5
transitions: [1000]
tasks: [walk]
arms: [self_model, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 400000
  eval_every: 0
reference_file: reference_returns.yaml
repro:
  # The paper's claim on the primary metric (improvement %): slope > 0 and R^2 >= 0.8.
  # Not enforced: the faithful implementation does not meet it. First full run of this config
  # (2026-12-13, git 0917207): slope 107 %/DoF, R^2 = 0.017 (bootstrap 95% CI 0.005-0.34),
  # p = 0.81; the figures, the per-robot table and the analysis are in docs/results.md. The test
  # still runs the sweep and prints the figures. Seeds, metric and budgets were not changed.
  enforce: false
  # Sanity claim (issue 30), always enforced by the repro case, written here before its first
  # run (2026-12-24, on top of git f739d01): the self-model arm walks further than random
  # actions on the real robot: per seed, R_sm − R_rand averaged over the six robots (both
  # evaluated on the same start states), with a bootstrap 95 % CI over the 5 seeds above 0.
  # A pipeline whose self-model policies are no better than random actions fails it.
  above_random: [self_model]
  min_r2: 0.8
  min_slope: 0.0
  metric: improvement_pct
