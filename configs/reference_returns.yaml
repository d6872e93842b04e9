# R_ref per robot: model-free PPO at 1M real steps (walk, 100-step episodes, CleanRL defaults,
# 1 env), mean of 10 deterministic real episodes per seed (selfmodel-eval, same seed), mean over
# seeds 0 1 2 (scripts/reference_returns.sh, REF_SEEDS="0 1 2"); per robot the 95 % t-interval
# half-width over the seeds and each seed's return, in metres per 100-step episode.
# hopper, walker2d, half_cheetah, ant, quadruped12: session 5 (the session-5 build; quadruped12's
# third seed added in session 6 from the same runs):
#   hopper: 4.807 4.252 4.437 -> 4.499 ± 0.703 (95 % t)
#   walker2d: 3.301 3.310 3.200 -> 3.270 ± 0.151 (95 % t)
#   half_cheetah: 3.874 4.249 4.272 -> 4.132 ± 0.555 (95 % t)
#   ant: 3.240 3.369 3.149 -> 3.252 ± 0.275 (95 % t)
#   quadruped12: 1.567 2.351 2.243 -> 2.053 ± 1.056 (95 % t)
# quadruped4, quadruped8, humanoid: session 8 (2026-12-18, git f36da3d, `bash
# scripts/reference_returns.sh /work/runs/reference quadruped4 quadruped8 humanoid`, about 1.5 CPU-
# minutes per quadruped run and 2.6 per humanoid run); humanoid replaces the earlier one-seed
# value 1.952:
#   quadruped4: 0.906 0.893 0.946 -> 0.915 ± 0.069 (95 % t)
#   quadruped8: 2.594 2.865 2.963 -> 2.807 ± 0.474 (95 % t)
#   humanoid: 2.888 2.125 3.114 -> 2.709 ± 1.287 (95 % t)
reference:
  hopper: 4.498553247283634
  walker2d: 3.27045214532599
  half_cheetah: 4.131764836454966
  ant: 3.252496002872762
  quadruped4: 0.9148624033830712
  quadruped8: 2.80718592987378
  quadruped12: 2.053408858342675
  humanoid: 2.7090104112197992
