# A tiny sweep for the integration, app and MPI tests: 2 robots, 2 seeds, tiny budgets (the
# figures mean nothing; only the machinery is tested).
seed: 3
robots: [hopper, ant]
seeds: 2
transitions: [200]
tasks: [walk]
arms: [self_model, model_free, random]
episode_steps: 100
eval_episodes: 2
model:
  ensemble: 2
  hidden: [32, 32]
  max_epochs: 3
dyna:
  ppo:
    total_steps: 1024
    num_steps: 64
    epochs: 2
  model_env:
    num_envs: 8
  eval_episodes: 2
bootstrap_resamples: 50
repro:
  enforce: false
