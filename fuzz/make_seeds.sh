#!/usr/bin/env bash
# Regenerates the binary seeds in fuzz/seeds/ (a small dataset, self-model and policy file and an
# action CSV) with the programs of a normal build: bash fuzz/make_seeds.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
b=${1:-build}/apps
t=$(mktemp -d)
mkdir -p fuzz/seeds/npz fuzz/seeds/self_model fuzz/seeds/policy fuzz/seeds/actions_csv
"$b/selfmodel-collect" --robot hopper --steps 300 --seed 1 -q --force --out fuzz/seeds/npz/hopper300.npz
"$b/selfmodel-train-model" --data fuzz/seeds/npz/hopper300.npz --out fuzz/seeds/self_model/tiny.model \
  --set model.hidden=[8] --set model.ensemble=2 --set model.max_epochs=2 -q --force
rm -f fuzz/seeds/self_model/tiny.model.metrics.json
"$b/selfmodel-train-policy" --env real --robot hopper --task walk --transitions 256 --set ppo.policy.hidden=[8] \
  --seed 1 -q --out "$t/ppo" || "$b/selfmodel-train-policy" --env real --robot hopper --task walk --transitions 256 \
  --seed 1 -q --out "$t/ppo"
cp "$t/ppo/policy.smpol" fuzz/seeds/policy/hopper.smpol
printf 'thigh_joint,leg_joint,foot_joint\n0,0,0\n0.5,-0.25,1\n-1,1,0.125\n' > fuzz/seeds/actions_csv/hopper.csv
rm -rf "$t"
ls -l fuzz/seeds/*
