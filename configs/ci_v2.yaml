# Protocol v2 at CI scale (issue 13): meant as the second `repro` case of
# tests/experiment/sweep_repro.cpp. Written, with its claim, before its first run (session 6,
# 2026-12-18, on top of git b73570a); session 6 did not run it (its CPU went to issue 12's
# benchmark), so the repro case is added together with its first run, next.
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
data_sizes: [1000]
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
  enforce: true
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
  slope_ci_above: true
