#!/usr/bin/env python3
"""Round M3's clipped-rollout diagnostic: per variant, the mean over robots and seeds of the
open-loop error at H = 25 and 100 on the evaluation collections, unclipped and clipped (as the
imagined env clips), model and linear.

    /usr/bin/python3 docs/runs/horizon_dev/m3/clipped.py /work/runs/horizon_m3clip
"""
import json
import sys

ROBOTS = ["hopper", "walker2d", "half_cheetah", "ant", "quadruped12"]
SEEDS = [100, 101]
VARIANTS = ["onestep", "w1ms10", "w1ms10s100", "w1ms25s100"]


def main(out):
    print("| variant | robot | H = 25 model / linear | clipped | H = 100 model / linear | clipped |")
    print("|---|---|---|---|---|---|")
    for v in VARIANTS:
        for r in ROBOTS:
            acc = {k: [0.0, 0.0] for k in ("model", "linear", "model_clipped", "linear_clipped")}
            for s in SEEDS:
                e = json.load(open(f"{out}/{r}.s{s}.d10000.{v}.model.metrics.json"))["eval"]
                i25, i100 = e["horizons"].index(25), e["horizons"].index(100)
                for k in acc:
                    acc[k][0] += e[k]["open_loop_mse"][i25] / len(SEEDS)
                    acc[k][1] += e[k]["open_loop_mse"][i100] / len(SEEDS)
            f = lambda a, b: f"{a:.3g} / {b:.3g}"
            print(f"| {v} | {r} | {f(acc['model'][0], acc['linear'][0])} | {f(acc['model_clipped'][0], acc['linear_clipped'][0])} "
                  f"| {f(acc['model'][1], acc['linear'][1])} | {f(acc['model_clipped'][1], acc['linear_clipped'][1])} |")


if __name__ == "__main__":
    main(sys.argv[1])
