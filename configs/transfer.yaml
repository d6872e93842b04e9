# The transfer configuration: how PPO trains inside the self-model so that the policy works on
# the real robot. Use:
#   selfmodel-train-policy --env model --config configs/transfer.yaml --robot R --task walk \
#       --data D --set model.transitions=|D| --steps N --seed S --out DIR
# (--data: random-motion data with at least |D| transitions; the iterative mode spends exactly
# |D| = model.transitions real transitions: the first half of D as random motion, the rest as
# real episodes of the current policy, and fits its models itself.) Everything not set here is
# at its default.
#
# It is configs/transfer_v1.yaml (the iterative mode with 2 rounds, chosen in development round 2
# of docs/dyna.md; its reasons are written there) with the self-model fitted for the horizon the
# policy uses it at, chosen in the development rounds of docs/runs/horizon_dev/README.md (seeds
# 100-102, rules written before each round):
#  * model: round M2's `w1ms10`. A one-step fit first, early-stopped on the one-step error as
#    before; then the 10-step unrolled loss (step h weighs 0.9^(h-1)), early-stopped and its
#    members kept on the held-out open-loop error over 1..25 steps, gradient norm clipped at 10.
#    At |D| = 10k it kept the one-step error within 3 % of the one-step fit's and brought the
#    25-step error below the linear model's on all five robots (model/linear 0.81; the one-step
#    fit 1.11), at about 3x the fit time (30 s against 11 s of CPU).
#  * imagined episodes: full 100-step episodes from the episode starts, as before. Round T1 (|D| =
#    10k, 3 seeds) ranked iter_auto (one-step fit, branches of h*) 0.213, this arm 0.205,
#    iter_ms_auto 0.195 in mean normalised score, today's choice 0.108 and model-free PPO 0.128;
#    the rule's tie-break within 0.02 (lowest mean imagined/real ratio) chose this one (3.47
#    against 5.04 and 3.65). The tie-break is fragile (docs/runs/horizon_dev/README.md, T1).
model:
  rollout_loss:
    horizon: 10
    decay: 0.9
    warm_start_selection: one_step
  selection_horizon: 25
  grad_clip: 10
dyna:
  ppo:
    total_steps: 300032
  iterative:
    rounds: 2
