# The paper's physical-robot experiment redone in simulation: the 12-DoF quadruped12 at
# |D| = 6000 random-motion transitions (paper: +3000 % over model-free PPO given the same data),
# otherwise the paper-scale protocol (10 seeds, 1M imagined steps, 10 real episodes per policy).
# One robot: the regression on DoF is undefined (reported as n/a); read the per-robot table.
#   selfmodel-sweep run --config configs/quadruped12_d6000.yaml --out /work/runs/q12_d6000 --jobs 2
seed: 0
robots: [quadruped12]
seeds: 10
transitions: [6000]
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
  metric: improvement_pct
