#!/usr/bin/env python3
"""The self-model's open-loop errors as PPO meets them, from scripts/measure_models.sh.

    /usr/bin/python3 scripts/member_table.py DIR [--robots R ...] [--seeds S ...]
                                             [--sizes N ...] [--variants V ...]

Per robot, |D| and variant: the mean over seeds of the open-loop error (state-variance units,
the "eval" block of DIR/ROBOT.sSEED.dSIZE.VARIANT.model.measured.json) at H = 10, 25, 100 of
the ensemble mean (the default figure), of one member drawn per step (the imagined env's
member_mode: random), of the same clipped to the data's box (what PPO trains on) and of the
linear model; then, over all rows, how often each beats the linear model. Defaults: the seven
robots, test seeds 0-4, |D| = 1000 and 10000, variants onestep and w1ms10 of
docs/runs/horizon_test. Only the standard library (the option parser of model_ci.py).
"""
import json
import os
import statistics as st
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model_ci import option  # noqa: E402


def main(argv):
    if len(argv) < 2 or argv[1].startswith("--"):
        sys.exit(__doc__)
    d = argv[1]
    robots = option(argv, "--robots", "hopper walker2d half_cheetah ant quadruped12 humanoid laikago".split())
    seeds = option(argv, "--seeds", "0 1 2 3 4".split())
    sizes = option(argv, "--sizes", ["1000", "10000"])
    variants = option(argv, "--variants", ["onestep", "w1ms10"])
    keys = [("mean", "model"), ("member", "model_random_member"), ("member clip", "model_random_member_clipped"),
            ("linear", "linear")]
    hs = (10, 25, 100)
    print("Mean over seeds %s; open-loop error after H steps on the evaluation collections, state-variance "
          "units: ensemble mean / one member drawn per step / the same clipped to the data's box / linear "
          "model. Bold: below the linear model." % " ".join(seeds))
    print()
    print("| robot | \\|D\\| | variant | " + " | ".join("H=%d" % h for h in hs) + " |")
    print("|---|---|---|" + "---|" * len(hs))
    wins = {name: [0] * len(hs) for name, _ in keys[:3]}
    ratios = [[] for _ in hs]
    rows = 0
    for r in robots:
        for n in sizes:
            for v in variants:
                ms = []
                for s in seeds:
                    try:
                        with open("%s/%s.s%s.d%s.%s.model.measured.json" % (d, r, s, n, v)) as f:
                            ms.append(json.load(f)["eval"])
                    except FileNotFoundError:
                        pass
                if not ms:
                    print("| %s | %s | %s | not run | | |" % (r, n, v))
                    continue
                rows += 1
                cells = []
                for hi, h in enumerate(hs):
                    i = ms[0]["horizons"].index(h)
                    val = {name: st.mean(m[key]["open_loop_mse"][i] for m in ms) for name, key in keys}
                    ratios[hi].append(val["member"] / val["mean"])
                    parts = []
                    for name, _ in keys:
                        text = "%.3g" % val[name]
                        if name != "linear" and val[name] < val["linear"]:
                            wins[name][hi] += 1
                            text = "**%s**" % text
                        parts.append(text)
                    cells.append(" / ".join(parts))
                print("| %s | %s | %s | %s |" % (r, n, v, " | ".join(cells)))
    print()
    for hi, h in enumerate(hs):
        print("* H = %d: below the linear model in %d (mean), %d (member), %d (member clip) of %d rows; member / mean "
              "error: median %.3f, range %.3f-%.3f" % (h, wins["mean"][hi], wins["member"][hi], wins["member clip"][hi],
                                                       rows, st.median(ratios[hi]), min(ratios[hi]), max(ratios[hi])))


if __name__ == "__main__":
    main(sys.argv)
