# Protocol v2 of the DoF question (issue 13), paper scale. Written, with docs/results.md
# "Protocol v2", before any of its runs (2026-12-18, on top of git b73570a;
# the settings below are not to be changed after its first run).
#
# Question: does the benefit of a self-model over model-free PPO on the same real data grow
# with the robot's DoF, once the self-model arm is one whose policies transfer (issue 12)?
#
# Robots: the six of protocol v1 (hopper 3, walker2d 6, half_cheetah 6, ant 8, quadruped12 12,
#   humanoid 17 DoF) and quadruped4, quadruped8: with quadruped12 they vary the DoF on one body
#   (same torso and leg layout), which separates DoF from morphology.
# |D| = 1000 (the paper's) and 10000 random-motion transitions; seeds 0..9 (test seeds: nothing
#   in this file was tuned on them); walk task, 100-step episodes, 10 deterministic real
#   evaluation episodes per policy.
# Arms:
#   self_model            the paper's plain Dyna (protocol v1): K = 5 ensemble on D, PPO inside it.
#   self_model_iterative  the configuration chosen in issue 12 (configs/transfer.yaml): the
#                         iterative mode with 2 rounds under the same |D| (half of D as random
#                         motion, then 2 rounds of real episodes of the current policy, the
#                         model refitted between rounds), deterministic K = 5 members, no guard.
#                         The chosen configuration *is* the iterative mode, so "the chosen
#                         configuration" and "its iterative variant" are this one arm.
#   model_free            PPO on exactly |D| real steps.   random: uniform random actions.
# Imagined budget: 300032 steps for both self-model arms, the budget at which configs/
#   transfer.yaml was chosen (development seeds 100-104); v1's plain Dyna used 1M, and docs/
#   dyna.md measured it losing real return the longer it trains. Not tuned here.
# Primary metric: the normalised gain (R_sm - R_mf) / (R_ref - R_rand) per self-model arm (finite
#   when R_mf ~ 0); the paper's improvement % and R_sm - R_mf in metres beside it. R_ref from
#   reference_returns.yaml: quadruped4 and quadruped8 need theirs computed first (scripts/
#   reference_returns.sh, seeds 0-2, 1M real steps) and humanoid's recomputed (one seed of
#   older physics today); until then their normalised gain is reported as unavailable.
# Regressions on DoF with bootstrap CIs (2000 replicates, resampling seeds) and p-values, for the
#   morphology axis (the six robots) and the same-body axis (quadruped4, 8, 12) separately, for
#   each self-model arm; also over all eight robots.
# The claim the repro check reads (reported here, enforced only in the CI-scale configs/
#   ci_v2.yaml): at |D| = 1000 (the first group), the iterative arm's normalised gain has a
#   positive slope on DoF along the morphology axis, with its bootstrap 95 % CI above 0.
# Budget: <= 2 h on the 2-core machine with --jobs 2 (estimate before the run: 320 self-model
#   cells x ~25 s + 320 cheap cells ~ 1.2 h); the measured wall time goes into docs/results.md.
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped4, quadruped8, quadruped12, humanoid]
seeds: 10
transitions: [1000, 10000]
tasks: [walk]
arms: [self_model, self_model_iterative, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 300032
  eval_every: 0
  iterative:
    rounds: 2
reference_file: reference_returns.yaml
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
  enforce: false
  metric: normalised_gain
  arm: self_model_iterative
  axis: morphology
  min_r2: 0.0
  min_slope: 0.0
  slope_ci_above: true
