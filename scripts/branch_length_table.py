#!/usr/bin/env python3
"""Real and imagined return of PPO trained on a fixed self-model with imagined branches of K
steps (round T3, docs/runs/horizon_dev/README.md): a table from runs laid out as
DIR/ROBOT/k<K>_s<SEED>/summary.json (`selfmodel-train-policy --env model --rollout-length K`).

    /usr/bin/python3 scripts/branch_length_table.py DIR RANDOM_RETURNS.json configs/reference_returns.yaml

Per robot and K: the mean real return over the seeds with its 95 % t-interval, the mean imagined
return, their ratio (of the means), and the normalised score (R - R_rand) / (R_ref - R_rand)
(R_rand from RANDOM_RETURNS.json, a {robot: return} map; R_ref from the reference file). Then
per K the mean over the robots of the mean normalised score, its difference from K = 0 and on
how many robots the mean real return is above K = 0's.
"""
import json
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from transfer_summary import ci, reference  # noqa: E402  (t-interval half-width; R_ref map)


def main(root, random_path, ref_path):
    rand = json.load(open(random_path))
    ref = reference(ref_path)
    runs = {}  # robot -> K -> [(real, imagined)]
    for robot in sorted(os.listdir(root)):
        d = os.path.join(root, robot)
        if not os.path.isdir(d) or robot not in rand:
            continue
        for name in os.listdir(d):
            m = re.fullmatch(r"k(\d+)_s(\d+)", name)
            f = os.path.join(d, name, "summary.json")
            if not m or not os.path.exists(f):
                continue
            s = json.load(open(f))
            runs.setdefault(robot, {}).setdefault(int(m.group(1)), []).append(
                (s["real_eval"]["mean_return"], s["imagined_eval"]["mean_return"]))
    ks = sorted({k for r in runs.values() for k in r})
    print("| robot | K | seeds | real return (95 % CI) | imagined | imagined / real | normalised |")
    print("|---|---|---|---|---|---|---|")
    norm = {}  # K -> robot -> mean normalised
    real = {}
    for robot, byk in runs.items():
        for k in ks:
            if k not in byk:
                continue
            xs = [r for r, _ in byk[k]]
            im = statistics.mean(i for _, i in byk[k])
            m, h = ci(xs)
            n = (m - rand[robot]) / (ref[robot] - rand[robot])
            norm.setdefault(k, {})[robot] = n
            real.setdefault(k, {})[robot] = m
            ratio = f"{im / m:.2f}" if m > 0 else "n/a"  # undefined for a return <= 0
            print(f"| {robot} | {k} | {len(xs)} | {m:.3f} ± {h:.3f} | {im:.3f} | {ratio} | {n:.3f} |")
    print()
    print("| K | robots | mean normalised | minus K = 0 | robots above K = 0 (real return) |")
    print("|---|---|---|---|---|")
    base = norm.get(0, {})
    for k in ks:
        robots = sorted(norm[k])
        mn = statistics.mean(norm[k][r] for r in robots)
        common = [r for r in robots if r in base]
        diff = statistics.mean(norm[k][r] - base[r] for r in common) if common else float("nan")
        above = sum(1 for r in common if real[k][r] > real[0][r])
        print(f"| {k} | {len(robots)} | {mn:.3f} | {diff:+.3f} | {above} of {len(common)} |")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
