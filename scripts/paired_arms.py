#!/usr/bin/env python3
"""Paired differences between two arms of a sweep, per robot and |D|.

    /usr/bin/python3 scripts/paired_arms.py RESULTS_CSV ARM_A ARM_B [ARM_B2 ...]

Reads a sweep's results.csv (selfmodel-sweep merge) and prints, for each |D| and robot, the mean
over seeds of R_A - R_B (the cells of one seed share their evaluation start states) with its 95 %
Student-t interval, and how many robots have an interval above 0. The sweep's own report has the
differences against random, model_free and self_model; this adds any other pair (e.g. a new arm
against today's choice). Only the standard library: t quantiles by bisection on the Student-t CDF
(regularised incomplete beta by continued fraction), not a table.
"""
import csv
import math
import sys
from collections import defaultdict


def betacf(a, b, x):
    # Lentz's continued fraction for the incomplete beta function.
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        de = d * c
        h *= de
        if abs(de - 1.0) < 1e-15:
            break
    return h


def t_cdf(t, nu):
    x = nu / (nu + t * t)
    lbeta = math.lgamma(nu / 2) + math.lgamma(0.5) - math.lgamma(nu / 2 + 0.5)
    front = math.exp(math.log(x) * nu / 2 + math.log(1 - x) * 0.5 - lbeta)
    if x < (nu / 2 + 1) / (nu / 2 + 0.5 + 2):
        ib = front * betacf(nu / 2, 0.5, x) / (nu / 2)
    else:
        ib = 1 - front * betacf(0.5, nu / 2, 1 - x) / 0.5
    return 1 - 0.5 * ib if t > 0 else 0.5 * ib


def t_quantile(p, nu):
    lo, hi = 0.0, 1000.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_cdf(mid, nu) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def t_interval(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, float("nan"), float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    h = t_quantile(0.975, n - 1) * sd / math.sqrt(n)
    return m, m - h, m + h


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    path, arm_a, arms_b = argv[1], argv[2], argv[3:]
    ret = defaultdict(dict)  # (size, robot, arm) -> seed -> return
    dof = {}
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    size_key = "transitions" if "transitions" in rows[0] else "data_size"
    for key in (size_key, "robot", "arm", "seed", "mean_return", "dof"):
        if key not in rows[0]:
            sys.exit(f"{path}: expected a column '{key}', found {list(rows[0])}")
    for r in rows:
        ret[(int(r[size_key]), r["robot"], r["arm"])][int(r["seed"])] = float(r["mean_return"])
        dof[r["robot"]] = int(r["dof"])
    sizes = sorted({k[0] for k in ret})
    robots = sorted(dof, key=lambda r: (dof[r], r))
    for arm_b in arms_b:
        print(f"\n{arm_a} - {arm_b} (real return, m; mean over seeds, 95 % t-interval):\n")
        print("| \\|D\\| | robot | seeds | mean | 95 % CI | CI above 0 |")
        print("|---|---|---|---|---|---|")
        for size in sizes:
            above = counted = 0
            for robot in robots:
                a, b = ret.get((size, robot, arm_a)), ret.get((size, robot, arm_b))
                if not a or not b:
                    continue
                d = [a[s] - b[s] for s in sorted(a) if s in b]
                if not d:
                    continue
                m, lo, hi = t_interval(d)
                counted += 1
                above += lo > 0
                print(f"| {size} | {robot} | {len(d)} | {m:.3f} | [{lo:.3f}, {hi:.3f}] | {'yes' if lo > 0 else 'no'} |")
            if counted:
                print(f"| {size} | ({above} of {counted} above 0) | | | | |")


if __name__ == "__main__":
    main(sys.argv)
