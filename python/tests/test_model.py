"""SelfModel predict (byte equality with C++), fit, datasets and imagined envs."""
import numpy as np
import pytest

import selfmodel
from conftest import TINY_MODEL, pyref, random_actions, rollout


def test_predict_equals_cpp_self_model_byte_for_byte(tmp_path, tiny_model):
    rng = np.random.default_rng(0)
    states = rng.normal(size=(37, tiny_model.state_dim))
    actions = rng.uniform(-1, 1, (37, tiny_model.action_dim))
    np.save(tmp_path / "s.npy", states)
    np.save(tmp_path / "a.npy", actions)
    pyref("predict", TINY_MODEL, tmp_path / "s.npy", tmp_path / "a.npy", tmp_path / "next.npy")
    cpp = np.load(tmp_path / "next.npy")
    py = tiny_model.predict(states, actions)
    assert py.shape == (37, tiny_model.state_dim) and py.dtype == np.float64
    assert py.tobytes() == cpp.tobytes()
    # One state at a time gives the same values as the batch; members differ from the mean.
    assert tiny_model.predict(states[3], actions[3]).tobytes() == py[3].tobytes()
    m0 = tiny_model.predict(states, actions, mode="member", member=0)
    assert not np.array_equal(m0, py)
    r1 = tiny_model.predict(states, actions, mode="random", seed=1)
    assert r1.tobytes() == tiny_model.predict(states, actions, mode="random", seed=1).tobytes()


def test_model_metadata_and_bytes_round_trip(tiny_model):
    assert tiny_model.robot == "hopper" and tiny_model.ensemble_size == 2
    assert len(tiny_model.state_names) == tiny_model.state_dim
    assert "fit" in tiny_model.info
    again = selfmodel.SelfModel.from_bytes(tiny_model.to_bytes())
    assert again.to_bytes() == tiny_model.to_bytes()


def test_dataset_views_save_load_and_numpy(tmp_path, hopper_data):
    d = hopper_data
    assert d.states.shape == (1000, len(d.state_names)) and d.num_episodes == 20
    assert d.episode_begin[0] == 0 and d.episode_begin[-1] == 1000
    d.save(str(tmp_path / "d.npz"))
    with pytest.raises(OSError, match="overwrite=True"):
        d.save(str(tmp_path / "d.npz"))
    back = selfmodel.load_dataset(tmp_path / "d.npz")
    assert back.states.tobytes() == d.states.tobytes()
    assert back.next_states.tobytes() == d.next_states.tobytes()
    raw = np.load(tmp_path / "d.npz")
    assert raw["actions"].tobytes() == d.actions.tobytes()


def test_dataset_from_env_arrays_fits_deterministically(tmp_path):
    env = selfmodel.make("hopper", num_envs=4, seed=2, task_options={"episode_steps": 25})
    obs, _ = env.reset()
    S, A, N = [], [], []
    rng = np.random.default_rng(0)
    for _ in range(100):
        a = rng.uniform(-1, 1, (4, 3))
        nxt, _, _, _, info = env.step(a)
        S.append(obs)
        A.append(a)
        N.append(np.where(info["_final_obs"][:, None], info["final_obs"], nxt))
        obs = nxt
    # Episode-major order: env i's transitions in time order, 25 per episode.
    S, A, N = (np.stack(x, axis=1).reshape(400, -1) for x in (S, A, N))
    data = selfmodel.Dataset(S, A, N, episode_begin=list(range(0, 401, 25)),
                             terminated=[0] * 400, seed=2, **env.dataset_metadata())
    opts = {"hidden": [16], "ensemble": 2, "max_epochs": 3, "batch_size": 64}
    m1, report = selfmodel.fit(data, seed=5, model=opts)
    m2, _ = selfmodel.fit(data, seed=5, model=opts)
    m3, _ = selfmodel.fit(data, seed=6, model=opts)
    m4, _ = selfmodel.fit(data, seed=5, model=opts, threads=2)
    # Same seed, same weights on 1 or 2 threads (the bytes differ only in the fit's timing in info).
    p1, p2, p3, p4 = (m.predict(S, A) for m in (m1, m2, m3, m4))
    assert p1.tobytes() == p2.tobytes() and p1.tobytes() != p3.tobytes()
    assert p4.tobytes() == p1.tobytes()
    assert report["fit"]["transitions"] == 400 and "holdout" in report
    assert m1.info["fit"]["transitions"] == 400
    m1.save(str(tmp_path / "m.smself"))
    assert selfmodel.load_model(tmp_path / "m.smself").to_bytes() == m1.to_bytes()


def test_imagined_env_has_the_real_interface(tiny_model, hopper_data):
    env = selfmodel.make_imagined(tiny_model, hopper_data, num_envs=3, seed=1,
                                  model_env_options={"member_mode": "mean"},
                                  task_options={"episode_steps": 30})
    assert env.kind == "imagined" and env.single_observation_space.shape == (tiny_model.state_dim,)
    actions = random_actions(70, 3, 3, seed=0)
    a = rollout(env, actions, seed=1)
    b = rollout(selfmodel.make_imagined(tiny_model, hopper_data, num_envs=3, seed=1,
                                        model_env_options={"member_mode": "mean"},
                                        task_options={"episode_steps": 30}), actions, seed=1)
    assert a[1]["obs"].tobytes() == b[1]["obs"].tobytes()
    assert np.array_equal(np.nonzero(a[1]["done"][:, 0])[0], [29, 59])
    # Without the clip box, an imagined step is exactly the model's mean prediction.
    raw = selfmodel.make_imagined(tiny_model, hopper_data, num_envs=3, seed=1,
                                  model_env_options={"member_mode": "mean", "clip_states": False})
    start, _ = raw.reset()
    nxt = raw.step(actions[0])[0]
    assert nxt.tobytes() == tiny_model.predict(start, actions[0]).tobytes()


def test_evaluate_reports_the_metrics_and_the_random_member_errors(tiny_model, hopper_data):
    evald = selfmodel.collect("hopper", steps=500, seed=4, episode_steps=50)
    plain = selfmodel.evaluate(tiny_model, hopper_data, evald, metrics={"horizons": [1, 10]})
    assert plain["horizons"] == [1, 10] and plain["transitions"] == 500
    for key in ("model", "linear", "no_change", "trusted_horizon", "uncertainty"):
        assert key in plain
    assert "model_random_member" not in plain
    both = selfmodel.evaluate(tiny_model, hopper_data, evald,
                              metrics={"horizons": [1, 10], "random_member_rollouts": True})
    assert both == selfmodel.evaluate(tiny_model, hopper_data, evald,
                                      metrics={"horizons": [1, 10], "random_member_rollouts": True})
    assert both["model"] == plain["model"] and both["linear"] == plain["linear"]
    member = both["model_random_member"]
    assert len(member["open_loop_mse"]) == 2 and member["open_loop_mse"] != plain["model"]["open_loop_mse"]
    with pytest.raises(ValueError, match="nope"):
        selfmodel.evaluate(tiny_model, hopper_data, evald, metrics={"nope": 1})
    with pytest.raises(ValueError, match="horizons"):
        selfmodel.evaluate(tiny_model, hopper_data, evald, metrics={"horizons": []})
    with pytest.raises(TypeError, match="metrics"):
        selfmodel.evaluate(tiny_model, hopper_data, evald, metrics="horizons")
    with pytest.raises(TypeError, match="Dataset"):
        selfmodel.evaluate(tiny_model, "hopper.npz", evald)
