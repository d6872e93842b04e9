"""Bad input raises ValueError or TypeError naming what was expected and what was found."""
import numpy as np
import pytest

import selfmodel


@pytest.fixture
def env():
    e = selfmodel.make("hopper", num_envs=2, seed=0)
    e.reset()
    return e


def test_wrong_action_shape(env):
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 3\), found \(2, 4\)"):
        env.step(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"found \(3,\)"):
        env.step(np.zeros(3))


def test_wrong_action_dtype(env):
    with pytest.raises(TypeError, match="expected a float array.*found dtype int64"):
        env.step(np.zeros((2, 3), dtype=np.int64))
    with pytest.raises(TypeError, match="found dtype"):
        env.step([["a", "b", "c"], ["d", "e", "f"]])
    with pytest.raises(TypeError, match="found dtype object"):
        env.step(object())


def test_nan_actions(env):
    a = np.zeros((2, 3))
    a[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"expected finite values, found nan at \[1, 2\]"):
        env.step(a)


def test_closed_env_and_step_before_reset():
    e = selfmodel.make("hopper", seed=0)
    with pytest.raises(ValueError, match="call reset"):
        e.step(np.zeros((1, 3)))
    e.reset()
    e.close()
    assert e.closed
    with pytest.raises(ValueError, match="closed"):
        e.step(np.zeros((1, 3)))
    with pytest.raises(ValueError, match="closed"):
        e.reset()


def test_bad_make_arguments():
    with pytest.raises(ValueError, match="no_such_robot"):
        selfmodel.make("no_such_robot")
    with pytest.raises(ValueError, match="walk.*jump.*pybullet|task"):
        selfmodel.make("hopper", task="swim")
    with pytest.raises(ValueError, match="threadz"):
        selfmodel.make("hopper", env_options={"threadz": 2})
    with pytest.raises(ValueError, match="episode_steps"):
        selfmodel.make("hopper", task_options={"episode_steps": 0})
    with pytest.raises(TypeError, match="num_envs: expected an int, found str"):
        selfmodel.make("hopper", num_envs="8")
    with pytest.raises(ValueError, match="num_envs: expected an int >= 1, found 0"):
        selfmodel.make("hopper", num_envs=0)
    with pytest.raises(TypeError, match="robot"):
        selfmodel.make(3)
    with pytest.raises(TypeError, match="seed"):
        selfmodel.make("hopper").reset(seed=-1)


def test_bad_predict_input(tiny_model):
    s, a = np.zeros((4, tiny_model.state_dim)), np.zeros((4, tiny_model.action_dim))
    with pytest.raises(ValueError, match=r"states: expected shape \(B, 11\).*found \(4, 10\)"):
        tiny_model.predict(np.zeros((4, 10)), a)
    with pytest.raises(ValueError, match=r"actions: expected shape \(4, 3\).*found \(5, 3\)"):
        tiny_model.predict(s, np.zeros((5, 3)))
    with pytest.raises(TypeError, match="found dtype int"):
        tiny_model.predict(s.astype(np.int32), a)
    bad = s.copy()
    bad[0, 0] = np.inf
    with pytest.raises(ValueError, match="finite"):
        tiny_model.predict(bad, a)
    with pytest.raises(ValueError, match="member must be in"):
        tiny_model.predict(s, a, mode="member", member=7)
    with pytest.raises(ValueError, match="mode must be"):
        tiny_model.predict(s, a, mode="median")


def test_model_for_another_robot(tiny_model):
    ant = selfmodel.collect("ant", steps=200, seed=0, episode_steps=50)
    with pytest.raises(ValueError, match="layout"):
        selfmodel.make_imagined(tiny_model, ant)
    with pytest.raises(ValueError, match="robot 'ant'"):
        selfmodel.make_imagined(tiny_model, ant, robot="ant")
    with pytest.raises(TypeError, match="expected a selfmodel.SelfModel"):
        selfmodel.make_imagined("model.smself", ant)


def test_bad_files_and_datasets(tmp_path, hopper_data):
    junk = tmp_path / "junk.smself"
    junk.write_bytes(b"not a model")
    with pytest.raises(ValueError, match="junk.smself"):
        selfmodel.load_model(junk)
    with pytest.raises(OSError):
        selfmodel.load_dataset(tmp_path / "missing.npz")
    d = hopper_data
    meta = dict(robot=d.robot, layout_signature=d.layout_signature, state_names=d.state_names,
                action_names=d.action_names, control_dt=d.control_dt)
    with pytest.raises(ValueError, match="episode"):
        selfmodel.Dataset(d.states, d.actions, d.next_states, episode_begin=[0, 5],
                          terminated=[0] * d.num_transitions, **meta)
    with pytest.raises(ValueError, match=r"next_states: expected shape"):
        selfmodel.Dataset(d.states, d.actions, d.next_states[:10], episode_begin=[0, 1000],
                          terminated=[0] * 1000, **meta)
    with pytest.raises(ValueError, match="hiden"):
        selfmodel.fit(d, model={"hiden": [8]})
    with pytest.raises(TypeError, match="expected a selfmodel.Dataset"):
        selfmodel.fit("data.npz")
    with pytest.raises(ValueError, match="threads: expected an int >= 1, found 0"):
        selfmodel.fit(d, threads=0)
