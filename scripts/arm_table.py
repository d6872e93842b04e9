#!/usr/bin/env python3
"""Per robot and arm of a finished sweep: real return, normalised score, imagined/real.

    /usr/bin/python3 scripts/arm_table.py RUN_DIR [--five ROBOT ...]

Reads RUN_DIR/summary.json (written by selfmodel-sweep run or merge) and RUN_DIR/sweep.yaml
(the resolved config: the order of robots and arms); a group's |D| is its "transitions" (older
summaries: "data_size"). For each |D| it prints a markdown table
whose cells are "real return mean ± 95 % t half-width over the seeds / mean normalised score
(R - R_rand) / (R_ref - R_rand) / imagined ÷ real" (the ratio of the seed means, n/a where the
real mean is not above 0; arms without an imagined return show none), then per arm the mean
normalised score over all robots and over the --five robots (default: every robot but humanoid,
the five of issue 24's targets). Only the standard library.
"""
import json
import os
import re
import sys


def flow_list(yaml_text, key):
    # The resolved sweep.yaml writes robots and arms as one-line flow lists of quoted names.
    m = re.search(r"^%s:\s*(\[.*\])\s*$" % re.escape(key), yaml_text, re.M)
    if not m:
        raise SystemExit("arm_table: no one-line list '%s:' in sweep.yaml" % key)
    return json.loads(m.group(1))


def fmt(x, digits=2):
    return "n/a" if x is None else "%.*f" % (digits, x)


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    run = argv[1]
    five = argv[argv.index("--five") + 1:] if "--five" in argv else None
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(run, "sweep.yaml")) as f:
        text = f.read()
    robots, arms = flow_list(text, "robots"), flow_list(text, "arms")
    if five is None:
        five = [r for r in robots if r != "humanoid"]
    seeds = summary.get("seeds")
    for g in summary["groups"]:
        rows = {(e["robot"], e["arm"]): e for e in g["arm_table"]}
        print()
        print("|D| = %d: real return (m, mean ± 95 %% t half-width over seeds 0-%d) / normalised score / "
              "imagined÷real (ratio of the seed means)" % (g.get("transitions", g.get("data_size")), seeds - 1))
        print()
        print("| robot | " + " | ".join(arms) + " |")
        print("|---|" + "---|" * len(arms))
        ratios = {a: [] for a in arms}
        for r in robots:
            cells = []
            for a in arms:
                e = rows.get((r, a))
                if e is None or e["real"]["mean"] is None:
                    cells.append("missing")
                    continue
                real, lo, hi = e["real"]["mean"], e["real"]["ci95"][0], e["real"]["ci95"][1]
                half = None if lo is None or hi is None else (hi - lo) / 2
                cell = "%s ± %s / %s" % (fmt(real), fmt(half), fmt(e["normalised"]["mean"]))
                imagined = (e.get("imagined") or {}).get("mean")
                if imagined is not None:
                    if real > 0:
                        ratios[a].append(imagined / real)
                        cell += " / ×%.1f" % (imagined / real)
                    else:
                        cell += " / n/a"
                cells.append(cell)
            print("| %s | %s |" % (r, " | ".join(cells)))
        for a in arms:
            norm = {r: rows[(r, a)]["normalised"]["mean"] for r in robots
                    if (r, a) in rows and rows[(r, a)]["normalised"]["mean"] is not None}
            mean_all = sum(norm.values()) / len(norm) if norm else None
            in_five = [norm[r] for r in five if r in norm]
            mean_five = sum(in_five) / len(in_five) if in_five else None
            line = "* %s: mean normalised over %d robots %s, over %s %s" % (
                a, len(norm), fmt(mean_all, 3), "/".join(five), fmt(mean_five, 3))
            if ratios[a]:
                line += "; imagined/real per robot %s (robots with real > 0: %d)" % (
                    " ".join("%.1f" % x for x in ratios[a]), len(ratios[a]))
            print(line)


if __name__ == "__main__":
    main(sys.argv)
