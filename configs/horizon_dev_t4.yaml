# Development round T4 of the self-model-horizon work (docs/runs/horizon_dev/README.md, written
# before the round): at |D| = 100k, the horizon arm (configs/horizon_test_d100k.yaml) with
# imagined branches of 10 steps from real states (round T3's candidate) against the same arm on
# full 100-step episodes. Development root seed 100, cell s0 only (one seed: a check of T3's
# fixed-model result in the whole iterative arm, not an estimate).
#   selfmodel-sweep run --config configs/horizon_dev_t4.yaml --out DIR --jobs 2
# The full-episode `horizon` cells it is compared with are not run again: they are the cells T3
# took its models from (selfmodel-train-policy --sweep configs/horizon_test_d100k.yaml --seed 100
# --cell ROBOT/walk/d100000/s0/horizon), whose random data and evaluation start states are
# these cells' (the seeds derive from the root seed, the robot and the seed index).
seed: 100
robots: [hopper, walker2d, half_cheetah, ant, quadruped12]
seeds: 1
transitions: [100000]
tasks: [walk]
arms: [horizon_k10, self_model_iterative, model_free, random]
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
  horizon_k10:  # configs/horizon_test_d100k.yaml's horizon arm plus branches of 10
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10, max_samples: 1000000000}
      dyna.rollout_length: 10
axes:
  morphology: [hopper, walker2d, half_cheetah, ant, quadruped12]
repro:
  enforce: false  # a development round, not the paper's claim
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
