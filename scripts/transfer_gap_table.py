#!/usr/bin/env python3
"""Where a self-model fails its policy: a table from sweep cells run with
`selfmodel-train-policy --sweep FILE --cell KEY --out DIR` and diagnosed with
`selfmodel-eval --policy DIR/policy.smpol --model DIR/model.smself --data DIR/real_data.npz
--out DIR/eval`.

    PYTHONPATH=build/python /usr/bin/python3 scripts/transfer_gap_table.py DIR [DIR ...]

Per DIR: the cell's real and imagined return (the cell's summary.json), the model's one-step
error along the policy's real trajectories at steps 1-10 and 91-100 (means of
DIR/eval/diagnostics.csv, the error over the model's Δs normaliser std, RMS over the state),
the same model's one-step error on all of its real data (the square root of one_step_mse of
selfmodel.evaluate(model, data, data), in the same units), their ratio, the first step at
which the mean open-loop error along the real trajectories exceeds 1 state std, and on how many
steps it does (a spike at a contact, where the error falls again, and a drift differ there).
"""
import csv
import json
import math
import os
import sys

import selfmodel


def mean(xs):
    return sum(xs) / len(xs)


def row(d):
    cell = json.load(open(os.path.join(d, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(d, "eval", "diagnostics.csv"))))
    one = {int(r["step"]): float(r["one_step_error"]) for r in rows}
    open_loop = [(int(r["step"]), float(r["open_loop_error"])) for r in rows]
    first = next((s for s, e in open_loop if not e <= 1.0), None)  # NaN counts as past 1
    above = sum(1 for _, e in open_loop if not e <= 1.0)
    model = selfmodel.load_model(os.path.join(d, "model.smself"))
    data = selfmodel.load_dataset(os.path.join(d, "real_data.npz"))
    ref = math.sqrt(selfmodel.evaluate(model, data, data)["model"]["one_step_mse"])
    early = mean([one[s] for s in range(1, 11)])
    late = mean([one[s] for s in range(91, 101) if s in one])
    real = cell["real_eval"]["mean_return"]
    imagined = cell["imagined_eval"]["mean_return"]
    return [cell["cell"], "%.3f" % real, "%.3f" % imagined,
            ("%.1f" % (imagined / real)) if real > 0 else "n/a",
            "%.3f" % ref, "%.3f" % early, "%.3f" % late,
            "%.1f / %.1f" % (early / ref, late / ref), str(first) if first else "> %d" % len(rows), "%d of %d" % (above, len(rows))]


def main(dirs):
    head = ["cell", "real return (m)", "imagined return (m)", "imagined / real",
            "one-step error on its data", "along the policy, steps 1-10", "steps 91-100",
            "policy / data", "open loop > 1 std at step", "open loop > 1 std on"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for d in dirs:
        print("| " + " | ".join(row(d)) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
