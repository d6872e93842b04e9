# Protocol v2 at paper scale with the self-model-horizon arm added (issue 24, item 6): exactly
# configs/paper_v2.yaml (its pre-registered claim, on the self_model_iterative arm, unchanged)
# plus one labelled additional arm, `horizon` = configs/transfer.yaml (the iterative mode with
# the multi-step fit chosen in docs/runs/horizon_dev/README.md). Written before its run; the
# run reuses the finished cells of configs/horizon_test.yaml (test seeds 0-4 of the same root
# seed give the same cells) and adds seeds 5-9, quadruped4 and quadruped8.
#   selfmodel-sweep run --config configs/paper_v2_horizon.yaml --out DIR --jobs 2
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped4, quadruped8, quadruped12, humanoid]
seeds: 10
# data_sizes: the |D| axis under its older key (read as `transitions`); the binary of its run predates the rename
data_sizes: [1000, 10000]
tasks: [walk]
arms: [self_model, self_model_iterative, horizon, model_free, random]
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
      model: {rollout_loss: {horizon: 10, decay: 0.9, warm_start_selection: one_step}, selection_horizon: 25, grad_clip: 10}
axes:
  morphology: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
  same_body: [quadruped4, quadruped8, quadruped12]
repro:
  # Reported only at this scale (the CI-scale configs/ci_v2.yaml is the enforced case).
  # The run (2026-12-22, git 35472a8, 640 cells in 48 min 12 s wall, 5157 s CPU, `--jobs 2`),
  # merged with configs/reference_returns.yaml as of 2a46724: the claim is met. The iterative
  # arm's normalised gain on the morphology axis at |D| = 1000 has slope 0.0089 per DoF,
  # bootstrap 95 % CI [0.0029, 0.0152], R^2 0.293 (paper 0.90), OLS p = 0.27 over the six
  # robots' means. Per robot (DoF: gain): hopper 3: 0.095, half_cheetah 6: -0.033,
  # walker2d 6: 0.081, ant 8: 0.032, quadruped12 12: 0.207, humanoid 17: 0.135. Plain Dyna:
  # 0.0035 [-0.0059, 0.0110]. docs/results.md has the tables; docs/runs/paper_v2 the record.
  # This file's run (2026-12-24, git 2238f0e, 800 cells, quadrupeds on MG996R servos, 7408 s
  # CPU): the claim is NOT met: slope 0.0047 per DoF, bootstrap 95 % CI [-0.0020, 0.0122],
  # R^2 0.170, p = 0.42; the five other robots' gains are unchanged, quadruped12's is 0.049.
  # docs/results.md, "Protocol v2 at paper scale on the servo quadrupeds"; docs/runs/paper_v2_horizon.
  enforce: false
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
  slope_ci_above: true
