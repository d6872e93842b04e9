# The DoF-versus-benefit sweep at the paper's scale (issue 7 protocol, fixed before any result):
# six robots (DoF 3, 6, 6, 8, 12, 17), walk task with 100-step episodes, |D| = 1000 random-motion
# transitions per (robot, seed), 10 seeds (0..9); self-model arm: a K = 5 ensemble fitted on D,
# PPO trained in it for 1,000,000 imagined steps (train_dyna, 16 imagined envs x 128 steps per
# update), evaluated on the real robot; model-free arm: PPO on exactly |D| = 1000 real steps
# (ppo_options_for_budget); random actions for reference; 10 deterministic real episodes each.
#   selfmodel-sweep run --config configs/paper.yaml --out /work/runs/paper --jobs 2
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
seeds: 10
transitions: [1000]
tasks: [walk]
arms: [self_model, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 1000000
  eval_every: 0
reference_file: reference_returns.yaml
repro:
  enforce: false
  min_r2: 0.8
  min_slope: 0.0
  metric: improvement_pct
