# The transfer configuration (issue 12): how PPO trains inside the self-model so that the policy
# works on the real robot. Use:
#   selfmodel-train-policy --env model --config configs/transfer.yaml --robot R --task walk \
#       --data D --steps N --seed S --out DIR
# (--data: random-motion data; the model is fitted on its first model.transitions = |D|, or pass
# --model M fitted on the same |D|.) Everything not set here is at its default.
#
# Chosen on development seed 100 only, hopper, |D| = 10k, 300k imagined steps, BEFORE any test
# seed (0-9) was run; the development protocol of issue 12 (seeds 100-104, hopper and
# half_cheetah) is NOT complete: one seed of hopper, plus one half_cheetah run in progress when
# this file was written. Every development run is in docs/dyna.md ("Development runs").
# Real return of the final policy (10 episodes, mean-action), random actions -0.38:
#   plain Dyna 0.73 | penalty 0.003: 0.92 | 0.01: 1.27 | 0.03: 0.95 |
#   HALT c = 0.25, kappa = 0: -0.04 | HALT c = 0.5, kappa = -1: 0.81
# Reasons:
#  * uncertainty_penalty 0.01 with u = max_pairwise (MOReL's disagreement d, normalised units):
#    the best of the three penalties on the development run, in the middle of the bracket
#    (0.003 too weak: imagined return stays at 4.2 m, 0.03 too strong: imagined return < 0).
#  * no HALT: with kappa = 0 halting is a reward wherever the return to go is negative (the
#    hopper's backward falls) and the policy learned to seek disagreement; with kappa = -1 and
#    c = 0.5 it fired on 0.04 % of steps and changed little (0.81 against plain 0.73). The data's
#    largest disagreement is an outlier (11.7 against a mean of about 2.4 on policy states).
#  * deterministic members (the paper's, K = 5): probabilistic members were not yet compared in
#    a transfer run.
#  * the paper's 2m+5 state, full 100-step episodes from the episode starts, random member per
#    step (the defaults).
#  * iterative mode off: its development run could not finish on the loaded machine.
#  * 300032 imagined steps (a multiple of the 16 imagined envs): the budget of every
#    development run; earlier runs (docs/dyna.md, Results) lost real return with more imagined
#    training. --steps overrides it.
dyna:
  ppo:
    total_steps: 300032
  model_env:
    uncertainty_penalty: 0.01
    uncertainty: "max_pairwise"
