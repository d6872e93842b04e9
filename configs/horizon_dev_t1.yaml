# Development round T1 of the self-model-horizon work (docs/runs/horizon_dev/README.md, written
# before the round): at |D| = 10k, which combination of fit (one-step or the multi-step fit
# chosen in round M1) and imagined-episode length (full 100-step episodes, branches of the
# model's trusted horizon h*, fixed branches of 10) transfers best, on top of the iterative mode
# (configs/transfer_v1.yaml's choice: 2 rounds of the policy's own episodes under the same |D|).
# Development seeds only: root seed 100 (seed indices 0-2), never the test seeds' root 0.
#   selfmodel-sweep run --config configs/horizon_dev_t1.yaml --out DIR --jobs 2
seed: 100
robots: [hopper, walker2d, half_cheetah, ant, quadruped12]
seeds: 3
data_sizes: [10000]
tasks: [walk]
arms: [self_model_iterative, iter_auto, iter_r4, iter_ms, iter_ms_auto, iter_ms_k10, model_free, random]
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
  iter_auto: {arm: self_model_iterative, set: {dyna.rollout_length_auto: true}}
  iter_r4: {arm: self_model_iterative, set: {dyna.iterative.rounds: 4}}
  iter_ms:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
  iter_ms_auto:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
      dyna.rollout_length_auto: true
  iter_ms_k10:
    arm: self_model_iterative
    set:
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
      dyna.rollout_length: 10
repro:
  enforce: false  # a development round, not the paper's claim
