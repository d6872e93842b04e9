# The transfer benchmark (docs/dyna.md, "Transfer") as a sweep: does a policy trained inside the
# self-model work on the real robot, with which guard? Replaces the run and summary steps of
# scripts/transfer_bench.sh and scripts/transfer_summary.py:
#   selfmodel-sweep run --config configs/transfer_bench.yaml --out DIR --jobs 2
# report.md then holds, per (task, |D|), the per-arm table: real return, normalised score
# (R - R_rand) / (R_ref - R_rand), paired differences against random actions, model-free PPO
# and plain Dyna, imagined return, imagined / real and imagined - real, each a mean over seeds
# with its 95 % Student-t interval; then the arms ranked by their mean normalised score over the
# robots (the development rounds' decision rule).
#
# Arms (the script's names in brackets): self_model [plain]; self_model_iterative [iter, chosen:
# configs/transfer.yaml's choice, 2 rounds]; model_free [modelfree]; random; and the variants
# below. Pick a subset with --set 'arms=[...]' (development: --set 'robots=[hopper,
# half_cheetah]' --set seed=100 --set transitions=[10000]).
#
# As a sweep, every cell draws its streams from the root seed and its key (see cell_seeds): the
# arms of one robot and seed share the random-motion data and the evaluation resets, but each
# self-model arm fits its own model with its own seed (the script shared one fit per robot,
# seed and |D|). The figures of issue 12 therefore come from the script's runs, not from this
# file; the table logic is the same (see the sweep_summary tests).
seed: 0
robots: [hopper, walker2d, half_cheetah, ant, quadruped12]
seeds: 5
transitions: [1000, 10000, 100000]
tasks: [walk]
arms: [self_model_iterative, self_model, pen01, halt, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 300032  # the imagined-step budget of every transfer run (a multiple of 16 envs)
  eval_every: 0
  iterative:
    rounds: 2  # configs/transfer.yaml's choice; plain Dyna (self_model) ignores dyna.iterative
reference_file: reference_returns.yaml
variants:
  pen003: {arm: self_model, set: {dyna.model_env.uncertainty_penalty: 0.003}}
  pen01: {arm: self_model, set: {dyna.model_env.uncertainty_penalty: 0.01}}
  pen03: {arm: self_model, set: {dyna.model_env.uncertainty_penalty: 0.03}}
  halt: {arm: self_model, set: {dyna.model_env.halt_threshold: 0.5, dyna.model_env.halt_reward: -1}}
  iterpen01: {arm: self_model_iterative, set: {dyna.model_env.uncertainty_penalty: 0.01}}
  gauss: {arm: self_model, set: {model.member: gaussian, model.ensemble: 7, model.elites: 5}}
  gausspen01:
    arm: self_model
    set:
      model: {member: gaussian, ensemble: 7, elites: 5}
      dyna.model_env: {uncertainty_penalty: 0.01, uncertainty: max_sigma}
  richplain: {arm: self_model, set: {env.state: {torso_height: true, foot_contacts: true}}}
  richchosen: {arm: self_model_iterative, set: {env.state: {torso_height: true, foot_contacts: true}}}
repro:
  enforce: false  # a transfer benchmark, not the paper's claim
