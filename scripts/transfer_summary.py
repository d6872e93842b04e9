#!/usr/bin/env python3
"""Summary of scripts/transfer_bench.sh: per robot, |D| and arm, the real return over seeds
(mean and 95 % t-interval), the normalised score (R - R_rand) / (R_ref - R_rand), the
imagined/real return ratio, and paired differences against random actions and model-free PPO.
Usage: transfer_summary.py OUT_DIR configs/reference_returns.yaml"""
import glob
import json
import math
import os
import re
import sys

T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 19: 2.093, 29: 2.045}


def t975(df):
    if df in T975:
        return T975[df]
    keys = sorted(k for k in T975 if k <= df)
    return T975[keys[-1]] if keys else float("nan")


def ci(xs):
    n = len(xs)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(xs) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, t975(n - 1) * sd / math.sqrt(n)


def fmt(m, h):
    if math.isnan(m):
        return "–"
    return f"{m:.3f}" if math.isnan(h) else f"{m:.3f} ± {h:.3f}"


def reference(path):
    ref = {}
    in_block = False
    for line in open(path):
        if line.startswith("reference:"):
            in_block = True
            continue
        if in_block:
            m = re.match(r"\s+(\w+):\s*([-\d.eE]+|null)", line)
            if not m:
                break
            ref[m.group(1)] = None if m.group(2) == "null" else float(m.group(2))
    return ref


def main():
    out, ref_path = sys.argv[1], sys.argv[2]
    ref = reference(ref_path)
    runs = {}  # (robot, size, arm) -> {seed: (real, imagined)}
    for path in glob.glob(os.path.join(out, "*.s*.d*.*")):
        name = os.path.basename(path)
        m = re.match(r"(\w+?)\.s(\d+)\.d(\d+)\.(\w+?)(\.json)?$", name)
        if not m or name.endswith((".log", ".tmp", ".smself")):
            continue
        robot, seed, size, arm, is_json = m.group(1), int(m.group(2)), int(m.group(3)), m.group(4), m.group(5)
        if arm in ("model", "jump"):  # jump: the figures' jump policy, not an arm
            continue
        real = imagined = float("nan")
        if is_json:
            real = json.load(open(path))["mean_return"]
        elif os.path.isfile(os.path.join(path, "summary.json")):
            s = json.load(open(os.path.join(path, "summary.json")))
            real = s["real_eval"]["mean_return"]
            imagined = s["imagined_eval"]["mean_return"]
        else:
            continue
        runs.setdefault((robot, size, arm), {})[seed] = (real, imagined)
    # random baseline per robot (does not depend on |D|): any size's random run of that seed
    rows, js = [], []
    for (robot, size, arm) in sorted(runs):
        r = runs[(robot, size, arm)]
        seeds = sorted(r)
        real = [r[s][0] for s in seeds]
        m, h = ci(real)
        rnd = runs.get((robot, size, "random"), {})
        mf = runs.get((robot, size, "modelfree"), {})
        pl = runs.get((robot, size, "plain"), {})
        r_rand = ci([rnd[s][0] for s in rnd])[0] if rnd else float("nan")
        r_ref = ref.get(robot)
        norm = [(r[s][0] - r_rand) / (r_ref - r_rand) for s in seeds] if r_ref is not None and rnd else []
        nm, nh = ci(norm)
        d_rand = ci([r[s][0] - rnd[s][0] for s in seeds if s in rnd])
        d_mf = ci([r[s][0] - mf[s][0] for s in seeds if s in mf])
        d_pl = ci([r[s][0] - pl[s][0] for s in seeds if s in pl])
        ratio = [r[s][1] / r[s][0] for s in seeds if not math.isnan(r[s][1]) and r[s][0] > 0]
        rm, rh = ci(ratio) if len(ratio) == len(seeds) and ratio else (float("nan"), float("nan"))
        rows.append(f"| {robot} | {size} | {arm} | {len(seeds)} | {fmt(m, h)} | {fmt(nm, nh)} | "
                    f"{fmt(*d_rand) if arm != 'random' else '–'} | "
                    f"{fmt(*d_mf) if arm not in ('modelfree', 'random') else '–'} | "
                    f"{fmt(*d_pl) if arm not in ('plain', 'modelfree', 'random') else '–'} | {fmt(rm, rh)} |")
        js.append({"robot": robot, "size": size, "arm": arm, "seeds": seeds, "real": real,
                   "imagined": [r[s][1] for s in seeds], "real_mean": m, "real_ci95_half": h,
                   "normalised": nm, "normalised_ci95_half": nh, "minus_random": d_rand,
                   "minus_modelfree": d_mf, "minus_plain": d_pl, "imagined_over_real": rm})
    head = ("| robot | \\|D\\| | arm | seeds | real return (m / 100 steps) | normalised score | "
            "− random (paired) | − model-free (paired) | − plain Dyna (paired) | imagined / real |\n"
            "|---|---|---|---|---|---|---|---|---|---|")
    text = head + "\n" + "\n".join(rows) + "\n"
    # Per |D| and arm: the mean over robots of each robot's mean normalised score (the
    # development round's decision rule, docs/dyna.md), with the robots it averages.
    by = {}
    for j in js:
        if not math.isnan(j["normalised"]):
            by.setdefault((j["size"], j["arm"]), []).append((j["robot"], j["normalised"]))
    if by:
        text += ("\n| \\|D\\| | arm | mean normalised score over robots | robots |\n|---|---|---|---|\n")
        for (size, arm) in sorted(by, key=lambda k: (k[0], -sum(v for _, v in by[k]) / len(by[k]))):
            v = by[(size, arm)]
            text += f"| {size} | {arm} | {sum(x for _, x in v) / len(v):.3f} | {', '.join(r for r, _ in v)} |\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(js, f, indent=1)
    print(text)


if __name__ == "__main__":
    main()
