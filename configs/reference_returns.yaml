# R_ref recomputed in session 5 (scripts/reference_returns.sh, REF_SEEDS="0 1 2", 1M real steps,
# the session-5 build; quadruped12's third seed finished after the session's notes and was added
# in session 6 from the same runs); per robot the mean over seeds; robots with fewer than 3 seeds
# keep the file's earlier one-seed value. Seeds:
#   hopper: 4.807 4.252 4.437 -> 4.499 ± 0.703 (95 % t)
#   walker2d: 3.301 3.310 3.200 -> 3.270 ± 0.151 (95 % t)
#   half_cheetah: 3.874 4.249 4.272 -> 4.132 ± 0.555 (95 % t)
#   ant: 3.240 3.369 3.149 -> 3.252 ± 0.275 (95 % t)
#   quadruped12: 1.567 2.351 2.243 -> 2.053 ± 1.056 (95 % t)
#   humanoid: 0 seed(s) ; earlier value kept
reference:
  hopper: 4.498553247283634
  walker2d: 3.27045214532599
  half_cheetah: 4.131764836454966
  ant: 3.252496002872762
  quadruped4: null
  quadruped8: null
  quadruped12: 2.053408858342675
  humanoid: 1.951553412444968
