# Development round T2 of the self-model-horizon work (docs/runs/horizon_dev/README.md, written
# before the round): a first measurement of the hybrid (dyna.iterative.ppo_on_real: PPO also
# trains on the iterative rounds' real episodes) on top of T1's choice (configs/transfer.yaml),
# at |D| = 10k. Exploratory: no choice is made from it; a choice needs more seeds.
# Development seeds only: root seed 100 (seed indices 0-2), never the test seeds' root 0.
#   selfmodel-sweep run --config configs/horizon_dev_t2.yaml --out DIR --jobs 2
seed: 100
robots: [hopper, walker2d, half_cheetah, ant, quadruped12]
seeds: 3
transitions: [10000]
tasks: [walk]
arms: [iter_ms, iter_ms_hybrid, model_free, random]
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
  iter_ms:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
  iter_ms_hybrid:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
      dyna.iterative.ppo_on_real: true
repro:
  enforce: false  # a development round, not the paper's claim
