#!/usr/bin/env python3
"""Markdown table of scripts/ppo_locomotion.sh results: per task/robot/seed the mean return of
the first update's episodes (the initial policy), of the last 20 training episodes, and the
deterministic evaluation (10 episodes, 95% CI). Usage: ppo_locomotion_summary.py OUT_DIR"""
import csv, json, pathlib, sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ppo_locomotion")
print("| task | robot | seed | env steps | first update return | last-20 training return | eval return (95% CI) | wall (min) |")
print("|---|---|---|---|---|---|---|---|")
for summ in sorted(root.glob("*/*/seed*/train/summary.json")):
    run = summ.parent
    task, robot, seed = run.parts[-4], run.parts[-3], run.parts[-2][4:]
    s = json.loads(summ.read_text())
    rows = list(csv.DictReader(open(run / "ppo.csv")))
    first = rows[0]["episode_return"] if rows else "nan"
    ev_path = run.parent / "eval" / "summary.json"
    ev = "not run"
    if ev_path.exists():
        e = json.loads(ev_path.read_text())
        lo, hi = e["ci95"]
        ev = f"{e['mean_return']:.3g} [{lo:.3g}, {hi:.3g}]"
    fr = s.get("final_return")
    print(f"| {task} | {robot} | {seed} | {s['env_steps']} | {float(first):.3g} | "
          f"{fr if fr is None else format(fr, '.3g')} | {ev} | {s['wall_s'] / 60:.1f} |")
