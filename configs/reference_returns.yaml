# R_ref per robot for the sweep's normalised gain (R_sm - R_mf) / (R_ref - R_rand): model-free
# PPO at 1M real steps (walk, 100-step episodes, CleanRL defaults, 1 env, seed 0), mean of 10
# deterministic real episodes (selfmodel-eval, seed 0), in metres per 100-step episode.
# Produced by: bash scripts/reference_returns.sh /work/runs/reference (2026-12-13; humanoid added
# later the same day by `bash scripts/reference_returns.sh /work/runs/reference humanoid`).
# One seed per robot. null (quadruped4/8: not run): that robot's normalised gain is reported as
# unavailable.
reference:
  hopper: 6.778548920851568
  walker2d: 3.239913740420511
  half_cheetah: 4.4919776237960845
  ant: 3.1299897734625244
  quadruped4: null
  quadruped8: null
  quadruped12: 2.4242681956526857
  humanoid: 1.951553412444968
