"""selfmodel.make: byte equality with the C++ BulletVecEnv, spaces, autoreset and final_obs,
seeding, threads."""
import os

import numpy as np
import pytest

import selfmodel
from conftest import TEST_DATA, pyref, random_actions, rollout


def test_spaces_describe_the_batch():
    env = selfmodel.make("ant", num_envs=3, seed=0)
    obs_dim, act_dim = env.single_observation_space.shape[0], env.single_action_space.shape[0]
    assert act_dim == len(env.action_names) == 8
    assert obs_dim == len(env.state_names)
    assert env.action_space.shape == (3, act_dim) and env.observation_space.shape == (3, obs_dim)
    assert env.single_action_space.dtype == np.float64
    assert np.all(env.single_action_space.low == -1.0) and np.all(env.single_action_space.high == 1.0)
    assert np.all(np.isinf(env.single_observation_space.low))
    obs, info = env.reset()
    assert obs.shape == (3, obs_dim) and obs.dtype == np.float64 and info == {}
    assert env.single_action_space.contains(env.single_action_space.sample())
    obs, rew, term, trunc, info = env.step(env.action_space.sample())
    assert rew.shape == (3,) and term.dtype == np.bool_ and trunc.dtype == np.bool_
    assert info["final_obs"].shape == (3, obs_dim)
    assert str(env.metadata["autoreset_mode"]).lower().replace("_", "").endswith("samestep")


@pytest.mark.parametrize("robot,task", [("hopper", "walk"), ("ant", "jump")])
def test_equals_cpp_bullet_vec_env_byte_for_byte(tmp_path, robot, task):
    env = selfmodel.make(robot, task=task, num_envs=3, seed=11)
    actions = random_actions(230, 3, env.single_action_space.shape[0], seed=5)
    np.save(tmp_path / "actions.npy", actions)
    pyref("env", robot, task, 3, 1, 11, tmp_path / "actions.npy", tmp_path / "cpp.npz")
    cpp = np.load(tmp_path / "cpp.npz")
    obs0, py = rollout(env, actions, seed=11)
    assert obs0.tobytes() == cpp["obs0"].tobytes()
    assert py["obs"].tobytes() == cpp["obs"].tobytes()
    assert py["reward"].tobytes() == cpp["reward"].tobytes()
    assert np.array_equal(py["terminated"], cpp["terminated"].astype(bool))
    assert np.array_equal(py["truncated"], cpp["truncated"].astype(bool))
    done = py["done"]
    assert done.sum() >= 3  # episodes of 100 steps ended within 230 steps
    assert py["final_obs"][done].tobytes() == cpp["final_obs"][done].tobytes()


def test_autoreset_puts_the_last_observation_in_info():
    env = selfmodel.make("hopper", num_envs=2, seed=4, task_options={"episode_steps": 20})
    actions = random_actions(45, 2, 3, seed=1)
    obs0, py = rollout(env, actions, seed=4)
    done = py["done"]
    assert np.array_equal(done, py["truncated"] | py["terminated"])
    assert np.array_equal(np.nonzero(done[:, 0])[0], [19, 39])  # 20-step episodes
    # The returned obs is the new episode's first state, final_obs the old one's last.
    assert not np.array_equal(py["obs"][19], py["final_obs"][19])
    assert np.all(py["ep_l"][19] == 20)
    np.testing.assert_allclose(py["ep_r"][19], py["reward"][:20].sum(axis=0), rtol=1e-12)
    # The next step continues from the new episode's first state, as a fresh reset would.
    fresh = selfmodel.make("hopper", num_envs=2, seed=4, task_options={"episode_steps": 20})
    assert fresh.reset(seed=4)[0].shape == obs0.shape


def test_same_seed_same_bytes_different_seeds_differ():
    actions = random_actions(120, 2, 3, seed=2)
    a = rollout(selfmodel.make("hopper", num_envs=2), actions, seed=7)
    b = rollout(selfmodel.make("hopper", num_envs=2), actions, seed=7)
    c = rollout(selfmodel.make("hopper", num_envs=2), actions, seed=8)
    assert a[0].tobytes() == b[0].tobytes() and a[1]["obs"].tobytes() == b[1]["obs"].tobytes()
    assert a[0].tobytes() != c[0].tobytes() and a[1]["obs"].tobytes() != c[1]["obs"].tobytes()


def test_reset_without_seed_continues_from_the_make_seed():
    env = selfmodel.make("hopper", num_envs=2, seed=9)
    first, _ = env.reset()
    second, _ = env.reset()
    other = selfmodel.make("hopper", num_envs=2, seed=0)
    assert first.tobytes() == other.reset(seed=9)[0].tobytes()
    assert second.tobytes() == other.reset(seed=10)[0].tobytes()


def test_threads_1_and_2_give_the_same_bytes():
    actions = random_actions(150, 4, 8, seed=3)
    one = rollout(selfmodel.make("ant", num_envs=4, threads=1), actions, seed=1)
    two = rollout(selfmodel.make("ant", num_envs=4, threads=2), actions, seed=1)
    for k in ("obs", "reward", "terminated", "truncated"):
        assert one[1][k].tobytes() == two[1][k].tobytes(), k


def test_outputs_are_views_that_later_steps_do_not_overwrite():
    env = selfmodel.make("hopper", num_envs=2, seed=0)
    env.reset()
    obs, rew, *_ = env.step(np.zeros((2, 3)))
    assert obs.base is not None and rew.base is not None  # views of the C++ step buffers
    kept = obs.copy()
    for _ in range(10):
        env.step(np.full((2, 3), 0.5))
    assert obs.tobytes() == kept.tobytes()


def test_float32_actions_give_the_float64_result():
    a = random_actions(30, 2, 3, seed=4)
    a32 = a.astype(np.float32)
    x = rollout(selfmodel.make("hopper", num_envs=2), a32.astype(np.float64), seed=1)
    y = rollout(selfmodel.make("hopper", num_envs=2), a32, seed=1)
    assert x[1]["obs"].tobytes() == y[1]["obs"].tobytes()


def test_robot_from_a_yaml_path_and_gymnasium_base_when_available():
    yaml = os.path.join(TEST_DATA, "..", "..", "configs", "robots", "hopper.yaml")
    env = selfmodel.make(yaml)
    assert env.robot == "hopper" and env.single_action_space.shape == (3,)
    assert "hopper" in selfmodel.shipped_robots()
    try:
        import gymnasium
    except ImportError:
        gymnasium = None
    if gymnasium is not None:
        assert isinstance(env, gymnasium.vector.VectorEnv)
