# Protocol v2 at CI scale (issue 13): the second `repro` case of tests/experiment/sweep_repro.cpp.
# Written, with its claim and `enforce: true`, before its first run (2026-12-18, on top of git
# b73570a).
# Protocol as configs/paper_v2.yaml (robots, arms, metric, axes: see there) with 5 seeds,
# |D| = 1000 only, and 200000 imagined steps for both self-model arms. The budget was chosen from
# the time budget alone, before any result: 80 self-model cells x ~7 s (200k imagined steps at
# ~30 us + fits) ~ 560 core-s ~ 5 min with 2 jobs, beside the ~4 min of configs/ci.yaml, so the
# whole .ci/run stays well under 25 min on 2 cores.
#
# The claim (the repro case enforces it while `enforce` is true): the iterative arm's
# normalised gain (R_sm - R_mf) / (R_ref - R_rand) has a positive slope on DoF along the
# morphology axis (the six robots of protocol v1), and the slope's bootstrap 95 % CI (resampling
# seeds) lies above 0. If a run does not meet it, `enforce` becomes false with the figures and
# the reason written here; the claim itself is not rewritten.
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped4, quadruped8, quadruped12, humanoid]
seeds: 5
transitions: [1000]
tasks: [walk]
arms: [self_model, self_model_iterative, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 200000
  eval_every: 0
  iterative:
    rounds: 2
reference_file: reference_returns.yaml
axes:
  morphology: [hopper, walker2d, half_cheetah, ant, quadruped12, humanoid]
  same_body: [quadruped4, quadruped8, quadruped12]
repro:
  # Not enforced: the first run does not meet the claim. First run (2026-12-18, git b900fd4,
  # `selfmodel-sweep run --config configs/ci_v2.yaml --jobs 2`, 160 cells in 326 s on 2 idle
  # cores): the iterative arm's normalised gain against DoF on the morphology axis has slope
  # 0.00099 per DoF, bootstrap 95 % CI [-0.0055, 0.0075], R^2 0.003, p = 0.92; per robot (DoF:
  # gain) hopper 3: 0.138, half_cheetah 6: -0.025, walker2d 6: 0.181, ant 8: 0.024,
  # quadruped12 12: 0.230, humanoid 17: 0.069. Plain Dyna's slope is -0.0005 [-0.015, 0.009].
  # The same-body axis has no normalised gain yet (no R_ref for quadruped4/8); in metres both
  # arms' benefit there rises with DoF (plain 0.042 m/DoF, CI [0.001, 0.096], p = 0.13;
  # iterative 0.048, CI [0.021, 0.074], p = 0.39; n = 3 robots). The test still runs the sweep and prints the figures; the claim, seeds
  # and budgets were not changed. docs/results.md, "Protocol v2".
  # 2026-12-22 (the repro case in the fresh-clone .ci/run of git 85e05bc, R_ref of
  # every robot on today's code): still not met. Iterative arm, morphology axis: slope 0.0041 per
  # DoF, bootstrap 95 % CI [-0.0033, 0.0120], R^2 0.077, p = 0.59. Plain Dyna: -0.0002
  # [-0.0113, 0.0095]. At paper scale (configs/paper_v2.yaml, 10 seeds, 300k imagined) the same
  # claim is met: 0.0089 [0.0029, 0.0152], R^2 0.293.
  enforce: false
  # Sanity claims (issue 30), always enforced by the repro case, written here before their first
  # run (2026-12-24, on top of git f739d01): both self-model arms walk further than random
  # actions on the real robot: per seed, R_arm − R_rand averaged over the eight robots (both
  # evaluated on the same start states), with a bootstrap 95 % CI over the 5 seeds above 0.
  above_random: [self_model, self_model_iterative]
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
  slope_ci_above: true
