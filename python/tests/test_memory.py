"""No leak: resident memory stays flat over 10^5 env steps and 10^4 predict calls."""
import numpy as np

import selfmodel


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS in /proc/self/status")


def test_rss_is_stable_over_1e5_steps(tiny_model):
    env = selfmodel.make("hopper", num_envs=1, seed=0)
    env.reset()
    actions = np.random.default_rng(0).uniform(-1, 1, (1000, 1, 3))
    s, a = np.zeros((8, tiny_model.state_dim)), np.zeros((8, tiny_model.action_dim))
    for t in range(20000):  # warm-up: pools, allocator arenas
        obs, rew, term, trunc, info = env.step(actions[t % 1000])
    before = rss_kib()
    for t in range(80000):
        obs, rew, term, trunc, info = env.step(actions[t % 1000])
        if t % 8 == 0:
            tiny_model.predict(s, a)
    grown = rss_kib() - before
    assert env.total_steps == 100000
    # 80k steps: a leak of 50 bytes per step would add 4 MB.
    assert grown < 2048, f"RSS grew by {grown} KiB over 8e4 steps"
