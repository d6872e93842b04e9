"""Python overhead of the selfmodel module, measured as ratios in one run: env steps/s from
Python (selfmodel.make(...).step in a loop) against the C++ API (BulletVecEnv::step in a loop,
python/tests/cpp_reference.cpp), and SelfModel.predict samples/s against SelfModel::predict.
Rounds alternate Python and C++ so that both see the same machine load; the table gives medians.

    PYTHONPATH=build/python python3 bench/python_vs_cpp.py --pyref build/python/selfmodel_pyref
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import selfmodel


def py_env_rate(robot, n, threads, steps):
    env = selfmodel.make(robot, num_envs=n, seed=0, threads=threads)
    env.reset()
    acts = np.random.default_rng(1).uniform(-1, 1, (steps, n, env.single_action_space.shape[0]))
    t0 = time.perf_counter()
    for t in range(steps):
        env.step(acts[t])
    return steps * n / (time.perf_counter() - t0)


def py_predict_rate(model, batch, reps):
    rng = np.random.default_rng(1)
    s = rng.uniform(-1, 1, (batch, model.state_dim))
    a = rng.uniform(-1, 1, (batch, model.action_dim))
    model.predict(s, a)
    t0 = time.perf_counter()
    for _ in range(reps):
        model.predict(s, a)
    return reps * batch / (time.perf_counter() - t0)


def cpp_rate(pyref, *args):
    return float(subprocess.run([pyref, *map(str, args)], check=True, capture_output=True,
                                text=True).stdout)


def measure(rounds, py, cpp):
    pys, cpps = [], []
    for _ in range(rounds):
        pys.append(py())
        cpps.append(cpp())
    ratios = [p / c for p, c in zip(pys, cpps)]
    return statistics.median(pys), statistics.median(cpps), statistics.median(ratios)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pyref", required=True, help="build/python/selfmodel_pyref")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--seconds", type=float, default=1.0, help="rough length of one measurement")
    a = p.parse_args()
    print("| what | N | threads | Python /s | C++ /s | Python / C++ |")
    print("|---|---|---|---|---|---|")
    for robot in ("hopper", "ant", "humanoid"):
        for n, threads in ((1, 1), (8, 1), (8, 2)):
            steps = max(200, int(py_env_rate(robot, n, threads, 100) * a.seconds / n))
            py, cpp, r = measure(a.rounds, lambda: py_env_rate(robot, n, threads, steps),
                                 lambda: cpp_rate(a.pyref, "bench-env", robot, n, threads, steps))
            print(f"| {robot} step | {n} | {threads} | {py:,.0f} | {cpp:,.0f} | {r:.3f} |", flush=True)
    # predict: the default architecture (256x256 SiLU, K = 5) on hopper; the weights of a
    # one-epoch fit (speed does not depend on them).
    data = selfmodel.collect("hopper", steps=2000, seed=0)
    model, _ = selfmodel.fit(data, seed=0, model={"max_epochs": 1})
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "hopper.smself")
        model.save(path)
        for batch in (1, 256):
            reps = max(20, int(py_predict_rate(model, batch, 20) * a.seconds / batch))
            py, cpp, r = measure(a.rounds, lambda: py_predict_rate(model, batch, reps),
                                 lambda: cpp_rate(a.pyref, "bench-predict", path, batch, reps))
            print(f"| hopper predict (K=5, 256x256), batch {batch} | - | 1 | {py:,.0f} | {cpp:,.0f} | {r:.3f} |",
                  flush=True)


if __name__ == "__main__":
    main()
