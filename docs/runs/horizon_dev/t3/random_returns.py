"""R_rand of round T3: mean return of 10 uniform-random-action episodes of 100 steps per robot
(walk task, seed 100). Run: PYTHONPATH=build/python /usr/bin/python3 docs/runs/horizon_dev/t3/random_returns.py"""
import json
import numpy as np
import selfmodel

out = {}
for robot in ["hopper", "walker2d", "half_cheetah", "ant", "quadruped12"]:
    env = selfmodel.make(robot, task="walk", num_envs=10, seed=100)
    env.reset()
    rng = np.random.default_rng(100)
    total = np.zeros(10)
    for _ in range(100):  # the walk task's time limit: the envs' first episodes end together
        a = rng.uniform(-1.0, 1.0, (10, env.single_action_space.shape[0]))
        _, r, term, trunc, _ = env.step(a)
        total += r
    out[robot] = float(total.mean())
print(json.dumps(out, indent=1))
