# Test benchmark of the self-model-horizon work (issue 24, item 5), written before any of its
# runs. Test seeds 0-4 of root seed 0 (the seeds of configs/paper_v2.yaml's first five), run
# once; nothing here is tuned on them. Every setting below comes from configs/paper_v2.yaml
# (protocol v2) or from the development rounds on seeds 100+ (docs/runs/horizon_dev/README.md).
#
# Robots: the morphology axis of protocol v2 (hopper 3, walker2d 6, half_cheetah 6, ant 8,
#   quadruped12 12 on MG996R servos, humanoid 17 DoF); walk; 100-step episodes; 10 deterministic
#   real evaluation episodes; 300032 imagined steps for every self-model arm.
# |D| = 1000 and 10000. |D| = 100k is not in this file: its self-model arms cost minutes of fit
#   per cell (fits to convergence) and are a separate run.
# Arms:
#   horizon               the choice of development round T1 (added to `arms` once T1's rule,
#                         written before T1, has picked it; before any of its cells run here)
#   self_model_iterative  today's choice (configs/transfer_v1.yaml: iterative, 2 rounds)
#   self_model            plain Dyna (the paper's)
#   model_free            PPO on the same |D| real steps
#   random                uniform random actions
# Reported (docs/dyna.md, docs/self-model.md): real return with 95 % t-intervals over seeds,
#   the normalised score (R - R_rand) / (R_ref - R_rand), imagined/real return ratio, paired
#   differences against model_free and random. Targets of issue 24 that this file can check:
#   at 10k the new arm beats model-free PPO and random with a paired CI excluding 0 on >= 4 of
#   the 5 robots hopper, walker2d, half_cheetah, ant, quadruped12; at 1k it is no worse than
#   today's choice.
#   selfmodel-sweep run --config configs/horizon_test.yaml --out DIR --jobs 2
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
seeds: 5
# data_sizes (the |D| axis's older key, read as `transitions`): the binary of its run predates the rename
data_sizes: [1000, 10000]
tasks: [walk]
arms: [horizon, self_model_iterative, self_model, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 300032
  eval_every: 0
  iterative:
    rounds: 2
reference_file: reference_returns.yaml
# T1's choice (docs/runs/horizon_dev/README.md, "Round T1: outcome"): the iterative mode with the
# multi-step fit of round M2 (w1ms10), full imagined episodes.
variants:
  horizon:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
axes:
  morphology: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
repro:
  enforce: false  # a benchmark, not the paper's claim
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
