# The paper's low- versus high-data discussion: the same protocol as configs/ci.yaml (5 seeds,
# the CI imagined budget) at |D| = 200, 1000, 10k and 100k random-motion transitions. |D| starts
# at 200, not 100: the self-model fit holds out whole 100-step episodes, so it needs at least two.
# Every |D| of a (robot, seed) uses a prefix of the same collection (the data seed ignores |D|).
# Costly: the 100k cells fit for ~40 s each and the model-free arm takes 100k real steps.
#   selfmodel-sweep run --config configs/data_sweep.yaml --out /work/runs/data_sweep --jobs 2
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
seeds: 5
transitions: [200, 1000, 10000, 100000]
tasks: [walk]
arms: [self_model, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 200000
  eval_every: 0
reference_file: reference_returns.yaml
repro:
  enforce: false
  metric: improvement_pct
