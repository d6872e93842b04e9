# Test benchmark of the self-model-horizon work at |D| = 100k (issue 24, item 5), written and
# committed before any of its cells ran. Test seeds 0-4 of root seed 0, run once; nothing here
# is tuned on them. It is configs/horizon_test.yaml (|D| = 1k and 10k, run before) with the |D|
# axis at 100k and one change, below, to the `horizon` arm.
#
# Robots, task, episodes, evaluation, imagined steps, arms: as configs/horizon_test.yaml.
# The one change: the `horizon` arm's fits run to convergence (model.max_samples 1e9, so that
# patience, not the 2.5M-sample budget, stops every member: issue 24, item 2). The development
# fits at |D| = 100k (docs/runs/horizon_dev/README.md, "Fits to convergence at |D| = 100k",
# hopper, seed 100) stopped on patience after 77-115 epochs, where the budget stops at 28; the
# multi-step fit to convergence gave H = 25 0.347 (linear 0.569). The other self-model arms keep
# their settings (today's choice is configs/transfer_v1.yaml as it stands; plain Dyna the
# paper's), so their fits stop on the budget at 28 epochs as in protocol v2.
# Targets of issue 24 that this file checks (robots hopper, walker2d, half_cheetah, ant,
# quadruped12): mean normalised score of the horizon arm >= 0.5; horizon >= model-free PPO
# (paired) on >= 3 of 5; imagined/real <= 1.5 on >= 4 of 5.
# Cost: each cell of the horizon arm fits three models (rounds 0-2 of the iterative mode) to
# convergence, minutes each; the run is resumable (same binary) and can be sharded.
#   selfmodel-sweep run --config configs/horizon_test_d100k.yaml --out DIR --jobs 2
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
seeds: 5
transitions: [100000]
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
variants:
  horizon:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10, max_samples: 1000000000}
axes:
  morphology: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
repro:
  enforce: false  # a benchmark, not the paper's claim
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
