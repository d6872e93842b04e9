# The Dyna results of docs/dyna.md (issue 6) as a sweep: for ant and half_cheetah, 5 seeds and
# |D| = 1k, 10k, 100k, the real return (walk task, 10 deterministic episodes) of (a) PPO inside a
# self-model fitted on |D| random-motion transitions (self_model), (a') the same with MBPO-style
# 10-step rollouts branched from any dataset state (mbpo10), (b) PPO on the same |D| real steps
# (model_free) and (c) uniform random actions (random). Replaces the run and summary steps of
# scripts/dyna_results.sh:
#   selfmodel-sweep run --config configs/dyna_results.yaml --out DIR --jobs 2
# report.md's per-arm table gives (a), (b), (c), (a) - (b) and (a) - (c) paired by seed, the
# imagined return and imagined - real, each with its 95 % Student-t interval over seeds; the
# mbpo10 row gives (a') - (a) and (a') - (b). As for configs/transfer_bench.yaml, each cell has
# its own training seed (the script shared one fit per robot, seed and |D|).
seed: 0
robots: [ant, half_cheetah]
seeds: 5
transitions: [1000, 10000, 100000]
tasks: [walk]
arms: [self_model, mbpo10, model_free, random]
episode_steps: 100
eval_episodes: 10
dyna:
  ppo:
    total_steps: 1000000
  eval_every: 0
reference_file: reference_returns.yaml
variants:
  mbpo10: {arm: self_model, set: {dyna.rollout_length: 10}}
repro:
  enforce: false
