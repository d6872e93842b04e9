"""Shared fixtures of the Python tests (run by ctest with label `python`; see python/CMakeLists.txt
for the environment: PYTHONPATH, SELFMODEL_PYREF, SELFMODEL_TEST_DATA_DIR)."""
import os
import subprocess

import numpy as np
import pytest

import selfmodel

TEST_DATA = os.environ.get("SELFMODEL_TEST_DATA_DIR",
                           os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data"))
TINY_MODEL = os.path.join(TEST_DATA, "self_model_v1_hopper_tiny.smself")


def pyref(*args):
    """Runs the C++ reference program (python/tests/cpp_reference.cpp); returns its stdout."""
    exe = os.environ["SELFMODEL_PYREF"]
    return subprocess.run([exe, *map(str, args)], check=True, capture_output=True, text=True).stdout


def random_actions(steps, num_envs, action_dim, seed):
    """(steps, num_envs, action_dim) uniform actions in [-1, 1], float64."""
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (steps, num_envs, action_dim))


def rollout(env, actions, seed):
    """reset(seed) then one step per slice of actions; returns obs0 and the stacked outputs."""
    obs0, _ = env.reset(seed=seed)
    out = {k: [] for k in ("obs", "reward", "terminated", "truncated", "final_obs", "done", "ep_r", "ep_l")}
    for a in actions:
        obs, rew, term, trunc, info = env.step(a)
        for k, v in (("obs", obs), ("reward", rew), ("terminated", term), ("truncated", trunc),
                     ("final_obs", info["final_obs"]), ("done", info["_final_obs"]),
                     ("ep_r", info["episode"]["r"]), ("ep_l", info["episode"]["l"])):
            out[k].append(np.array(v))
    return obs0.copy(), {k: np.stack(v) for k, v in out.items()}


@pytest.fixture(scope="package")
def tiny_model():
    return selfmodel.load_model(TINY_MODEL)


@pytest.fixture(scope="package")
def hopper_data():
    """A small random-motion dataset of the hopper (20 episodes of 50 steps)."""
    return selfmodel.collect("hopper", steps=1000, seed=3, episode_steps=50)
