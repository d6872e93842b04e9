#!/usr/bin/env python3
"""Per robot, 95 % t-intervals over seeds of a multi-step fit against the one-step fit and the
linear model, from the metrics files of scripts/self_model_variants.sh.

    /usr/bin/python3 scripts/model_ci.py DIR SIZE [--robots R ...] [--seeds S ...]
                                       [--fit w1ms10] [--base onestep]

For each robot: the fit's open-loop error relative to the base fit's (fit / base - 1) at
H = 1, 10, 25 and the fit's error minus the linear model's at H = 10, 25, 100 (state-variance
units; below 0 = better than linear), on the evaluation collections (the "eval" block of
DIR/ROBOT.sSEED.dSIZE.VARIANT.model.metrics.json). Defaults: the seven robots and test seeds
0-4 of docs/runs/horizon_test. Only the standard library (t intervals from paired_arms.py).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired_arms import t_interval  # noqa: E402

def option(argv, name, default):
    if name not in argv:
        return default
    i = argv.index(name) + 1
    values = []
    while i < len(argv) and not argv[i].startswith("--"):
        values.append(argv[i])
        i += 1
    return values


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    out, size = argv[1], argv[2]
    robots = option(argv, "--robots", "hopper walker2d half_cheetah ant quadruped12 humanoid laikago".split())
    seeds = option(argv, "--seeds", "0 1 2 3 4".split())
    fit = option(argv, "--fit", ["w1ms10"])[0]
    base = option(argv, "--base", ["onestep"])[0]

    def metrics(robot, seed, variant):
        with open("%s/%s.s%s.d%s.%s.model.metrics.json" % (out, robot, seed, size, variant)) as f:
            return json.load(f)["eval"]

    print("Per robot over seeds %s at |D| = %s (mean [95 %% t-interval]): %s's open-loop error relative "
          "to %s's (%s / %s - 1) at H = 1, 10, 25, and %s minus the linear model at H = 10, 25, 100 "
          "(state-variance units; below 0 = better than linear)." %
          (" ".join(seeds), size, fit, base, fit, base, fit))
    print()
    print("| robot | H=1 vs %s | H=10 vs %s | H=25 vs %s | H=10 − linear | H=25 − linear | H=100 − linear |"
          % (base, base, base))
    print("|---|---|---|---|---|---|---|")
    for r in robots:
        rel = {h: [] for h in (1, 10, 25)}
        lin = {h: [] for h in (10, 25, 100)}
        for s in seeds:
            m, b = metrics(r, s, fit), metrics(r, s, base)
            at = lambda e, who, h: e[who]["open_loop_mse"][e["horizons"].index(h)]
            for h in rel:
                rel[h].append(at(m, "model", h) / at(b, "model", h) - 1.0)
            for h in lin:
                lin[h].append(at(m, "model", h) - at(m, "linear", h))
        cells = []
        for h in (1, 10, 25):
            mu, lo, hi = t_interval(rel[h])
            cells.append("%+.0f %% [%+.0f, %+.0f]" % (100 * mu, 100 * lo, 100 * hi))
        for h in (10, 25, 100):
            mu, lo, hi = t_interval(lin[h])
            cells.append("%+.3f [%+.3f, %+.3f]" % (mu, lo, hi))
        print("| %s | %s |" % (r, " | ".join(cells)))


if __name__ == "__main__":
    main(sys.argv)
