#!/usr/bin/env python3
"""Distributions of random motion in a dataset: joint speed, torso height, forward speed.

Usage: python3 scripts/motion_stats.py DATA.npz [DATA.npz ...]
The data must be collected with `--set state.torso_height=true` for the height column, e.g.
  selfmodel-collect --robot quadruped12 --steps 5000 --seed 0 --set state.torso_height=true --out q12.npz
Prints one Markdown row per file: joint speed |qd| (p50 / p99 / max over every joint and sample),
the fraction of samples with a joint at Bullet's 100 rad/s clamp (|qd| >= 99), torso height
(p50 / p99 / max), forward torso velocity v/x (p50 / p99).
"""
import json
import sys

import numpy as np


def stats(path):
    d = np.load(path, allow_pickle=False)
    meta = json.loads(bytes(d["meta"]).decode()) if "meta" in d else {}
    names = meta.get("state_names") or [str(n) for n in d["state_names"]]
    s = d["next_states"]
    qd = s[:, [i for i, n in enumerate(names) if n.startswith("qd/")]]
    speed = np.abs(qd)
    fastest = speed.max(axis=1)
    row = [path, meta.get("robot", "?"),
           "%.2f / %.2f / %.2f" % (np.percentile(speed, 50), np.percentile(speed, 99), speed.max()),
           "%.3f" % np.mean(fastest >= 99.0)]
    if "torso_height" in names or "z" in names:
        z = s[:, names.index("torso_height" if "torso_height" in names else "z")]
        row.append("%.3f / %.3f / %.3f" % (np.percentile(z, 50), np.percentile(z, 99), z.max()))
    else:
        row.append("n/a")
    vx = s[:, names.index("v/x")]
    row.append("%.3f / %.3f" % (np.percentile(vx, 50), np.percentile(np.abs(vx), 99)))
    return row


print("| file | robot | joint speed p50 / p99 / max (rad/s) | samples at clamp | torso height p50 / p99 / max (m) | v/x p50 / p99 of abs (m/s) |")
print("|---|---|---|---|---|---|")
for p in sys.argv[1:]:
    print("| " + " | ".join(stats(p)) + " |")
