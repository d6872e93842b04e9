# R_ref per robot: model-free PPO at 1M real steps (walk, 100-step episodes, CleanRL defaults,
# 1 env), mean of 10 deterministic real episodes per seed (selfmodel-eval, same seed), mean over
# seeds 0 1 2 (scripts/reference_returns.sh, REF_SEEDS="0 1 2"); per robot the 95 % t-interval
# half-width over the seeds and each seed's return, in metres per 100-step episode.
# Every robot on the current code (the model-free runs are unchanged between git f36da3d and
# 35472a8: hopper seed 0 re-run at 35472a8 gives 8.282123178463886 again):
#   hopper, walker2d, half_cheetah, ant (git f36da3d, `bash scripts/reference_returns.sh
#   /work/runs/reference hopper walker2d half_cheetah ant`; their run directories were not kept,
#   so their means are of the per-seed returns as printed to 3 decimals):
#   hopper: 8.282 4.225 6.107 -> 6.205 ± 5.044 (95 % t)
#   walker2d: 2.472 3.340 3.197 -> 3.003 ± 1.156 (95 % t)
#   half_cheetah: 4.550 3.772 4.219 -> 4.180 ± 0.970 (95 % t)
#   ant: 3.142 3.291 3.032 -> 3.155 ± 0.323 (95 % t)
#   quadruped4, quadruped8, quadruped12 on MG996R position servos (the actuator revision,
#   git d43bf26, `bash scripts/reference_returns.sh /work/runs/reference quadruped4 quadruped8
#   quadruped12`, 2-3 CPU-minutes per run):
#   quadruped4: 0.510 0.690 0.608 -> 0.603 ± 0.225 (95 % t)
#   quadruped8: 1.147 1.163 1.203 -> 1.171 ± 0.071 (95 % t)
#   quadruped12: 1.089 1.229 1.099 -> 1.139 ± 0.193 (95 % t)
#   (as torque sources of 1.5 N m, git 35472a8 / f36da3d: quadruped4 0.915, quadruped8 2.807,
#   quadruped12 2.372)
#   humanoid (2026-12-18, git f36da3d, about 2.6 CPU-minutes per run):
#   humanoid: 2.888 2.125 3.114 -> 2.709 ± 1.287 (95 % t)
# Earlier values of older builds: git log -p configs/reference_returns.yaml.
# A mapping robot: R_ref; a robot absent (or null) has no normalised gain. Any robot name may be
# listed, shipped or added by file (its name is the file name without extension).
reference:
  hopper: 6.204666666666667
  walker2d: 3.003
  half_cheetah: 4.1803333333333335
  ant: 3.155
  quadruped4: 0.6026122895009521
  quadruped8: 1.17095714117181
  quadruped12: 1.1388944293169996
  humanoid: 2.7090104112197992
