"""Round T4's table (docs/runs/horizon_dev/README.md): per robot, the real return (10 mean-action
episodes) and imagined/real of horizon_k10 and of the full-episode horizon cell T3 took its model
from, normalised with the same cell index's random return (R_ref: configs/reference_returns.yaml).
    /usr/bin/python3 docs/runs/horizon_dev/t4/table.py T4_DIR HORIZON_CELLS_DIR
T4_DIR: the sweep's --out; HORIZON_CELLS_DIR holds ROBOT_horizon/result.json."""
import json
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from transfer_summary import reference  # noqa: E402

t4, cells = sys.argv[1], sys.argv[2]
ref = reference(os.path.join(ROOT, "configs/reference_returns.yaml"))


def cell(robot, arm):
    p = os.path.join(t4, "cells", robot, "walk", "d100000", "s0", arm, "result.json")
    return json.load(open(p)) if os.path.exists(p) else None


print("| robot | horizon (full episodes): real / normalised / imagined÷real | horizon_k10 | transfer_v1 | model_free | random |")
print("|---|---|---|---|---|---|")
sums = {"horizon": [], "horizon_k10": [], "self_model_iterative": [], "model_free": []}
above = 0
for robot in ["hopper", "walker2d", "half_cheetah", "ant", "quadruped12"]:
    rnd = cell(robot, "random")
    h = json.load(open(os.path.join(cells, robot + "_horizon", "result.json")))
    row = {"horizon": h, "horizon_k10": cell(robot, "horizon_k10"),
           "self_model_iterative": cell(robot, "self_model_iterative"), "model_free": cell(robot, "model_free")}
    out = []
    for arm, r in row.items():
        if r is None or rnd is None:
            out.append("")
            continue
        n = (r["mean_return"] - rnd["mean_return"]) / (ref[robot] - rnd["mean_return"])
        sums[arm].append(n)
        im = r.get("imagined_eval")
        ratio = f" / ×{im['mean_return'] / r['mean_return']:.2f}" if isinstance(im, dict) and r["mean_return"] > 0 else ""
        out.append(f"{r['mean_return']:.2f} / {n:.2f}{ratio}")
    if row["horizon_k10"] is not None and row["horizon_k10"]["mean_return"] > h["mean_return"]:
        above += 1
    print(f"| {robot} | " + " | ".join(out) + f" | {rnd['mean_return']:.2f} |" if rnd else f"| {robot} | (running) |")
print()
for arm, v in sums.items():
    if v:
        print(f"* {arm}: mean normalised {sum(v) / len(v):.3f} over {len(v)} robots")
print(f"* horizon_k10 above horizon (real return) on {above} robots")
