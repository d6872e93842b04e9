# R_ref per robot for the sweep's normalised gain (R_sm - R_mf) / (R_ref - R_rand): model-free
# PPO at 1M real steps (walk, 100-step episodes, seed 0), mean of 10 deterministic real episodes.
# Produced by: bash scripts/reference_returns.sh > configs/reference_returns.yaml
# null: not run yet; the normalised gain of that robot is then reported as unavailable.
reference:
  hopper: null
  walker2d: null
  half_cheetah: null
  ant: null
  quadruped4: null
  quadruped8: null
  quadruped12: null
  humanoid: null
