# The first transfer configuration (issue 12; protocol v2's self_model_iterative arm), kept so
# that protocol v2 stays reproducible; configs/transfer.yaml is its successor (the multi-step
# self-model fit). How PPO trains inside the self-model so that the policy works on the real
# robot. Use:
#   selfmodel-train-policy --env model --config configs/transfer_v1.yaml --robot R --task walk \
#       --data D --set model.transitions=|D| --steps N --seed S --out DIR
# (--data: random-motion data with at least |D| transitions; the iterative mode spends exactly
# |D| = model.transitions real transitions: the first half of D as random motion, the rest as
# real episodes of the current policy, and fits its models itself.) Everything not set here is
# at its default.
#
# Chosen by development round 2 (docs/dyna.md, "Development round 2"): seeds 100-104, hopper and
# half_cheetah, |D| = 10k, 300032 imagined steps, decision rule written before the runs (highest
# mean over the two robots of the mean normalised score (R - R_rand) / (R_ref - R_rand)). This
# file replaces an earlier one-seed choice (penalty 0.01), which had been run on test
# seed 0 of hopper only; that test run played no part in this choice. Mean normalised score
# (hopper | half_cheetah | average), 5 seeds each:
#   iter (2 rounds)          0.254 | 0.149 | 0.202   <- chosen
#   iter + penalty 0.01      0.257 | 0.086 | 0.172
#   model-free PPO, same |D| 0.129 | 0.123 | 0.126
#   penalty 0.003            0.143 | 0.097 | 0.120
#   plain Dyna               0.131 | 0.100 | 0.115
#   gaussian + max-sigma 0.01 0.162 | 0.067 | 0.115
#   penalty 0.01             0.167 | 0.055 | 0.111
#   HALT c 0.5, kappa -1     0.141 | 0.081 | 0.111
#   gaussian members         0.101 | 0.051 | 0.076
#   penalty 0.03             0.100 | 0.026 | 0.063
# Reasons:
#  * iterative self-modelling, 2 rounds, half of |D| as random motion, sampled (noisy) actions
#    in the policy's real episodes (the defaults of dyna.iterative): the best arm on both robots'
#    average and the only one clearly above model-free PPO on half of its budget in real data;
#    the refits on the policy's own states shrink the model error where the policy goes.
#  * no uncertainty penalty or HALT: every penalty lost real return on half_cheetah (0.10 plain
#    against 0.03-0.10 penalised) while helping hopper; added to the iterative mode (iterpen01)
#    it helped hopper by 0.003 and cost half_cheetah 0.06. HALT changed little (c = 0.5 fires
#    rarely; smaller c with kappa = 0 rewarded halting in the one-seed trial).
#  * deterministic members (the paper's, K = 5): gaussian members (K = 7, E = 5) transferred
#    worse with and without the max-sigma penalty.
#  * the paper's 2m+5 state, full 100-step episodes from the episode starts, random member per
#    step (the defaults); 300032 imagined steps (a multiple of the 16 imagined envs), the budget
#    of every development run: not tuned. --steps overrides it.
dyna:
  ppo:
    total_steps: 300032
  iterative:
    rounds: 2
