"""selfmodel from Python: Bullet robots and tasks as batched gymnasium-style vector envs,
self-models (load, predict, fit, imagined envs) and random-motion datasets (docs/python.md).

    import selfmodel, numpy as np
    env = selfmodel.make("hopper", task="walk", num_envs=8, seed=0)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(np.zeros((8, env.single_action_space.shape[0])))
"""

import json
import os

from . import _core
from ._core import ConfigError, Dataset, FormatError, IoError, RobotError, SelfModel
from ._env import VectorEnv

__version__ = _core.__version__
__all__ = ["make", "make_imagined", "fit", "evaluate", "collect", "load_model", "load_dataset",
           "shipped_robots", "VectorEnv", "SelfModel", "Dataset", "ConfigError", "RobotError",
           "FormatError", "IoError"]

SelfModel.info = property(lambda self: json.loads(self.info_json),
                          doc="the JSON metadata saved with the model (fit summary, provenance)")


def _int(name, value, minimum):
    if isinstance(value, bool) or not isinstance(value, int) and not hasattr(value, "__index__"):
        raise TypeError(f"{name}: expected an int, found {type(value).__name__} {value!r}")
    value = int(value.__index__()) if not isinstance(value, int) else value
    if value < minimum:
        raise ValueError(f"{name}: expected an int >= {minimum}, found {value}")
    return value


def _path(name, value):
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name}: expected a str or path, found {type(value).__name__}")
    return os.fspath(value)


def _options(name, value, **fixed):
    """Options dict -> JSON text for the C++ loader (the apps' YAML keys; JSON is YAML)."""
    if value is None:
        value = {}
    if not isinstance(value, dict):
        raise TypeError(f"{name}: expected a dict of options, found {type(value).__name__}")
    merged = dict(value, **fixed)
    return json.dumps(merged) if merged else ""


def shipped_robots():
    """Names of the shipped robots (any of them, or a robot YAML or URDF path, goes to make)."""
    return list(_core.shipped_robots())


def make(robot, task="walk", num_envs=1, seed=0, threads=1, env_options=None, task_options=None):
    """N simulated environments of `robot` (a shipped name, a robot YAML or a URDF path) on
    `task` ("walk", "jump" or "pybullet") as a VectorEnv. `seed` seeds the first reset;
    `threads` C++ worker threads step the worlds (results do not depend on it). env_options:
    the `env` keys of the apps' configs (reset_mode, state {kind, torso_height, foot_contacts},
    physics {...}); task_options: the task's keys (episode_steps, terminate_on_fall, ...)."""
    robot = _path("robot", robot)
    if not isinstance(task, str):
        raise TypeError(f"task: expected a str (walk, jump or pybullet), found {type(task).__name__}")
    num_envs = _int("num_envs", num_envs, 1)
    threads = _int("threads", threads, 1)
    seed = _int("seed", seed, 0)
    core = _core.make_bullet(robot, _options("env_options", env_options, num_envs=num_envs, threads=threads),
                             task, _options("task_options", task_options), seed)
    return VectorEnv(core, seed)


def make_imagined(model, data, task="walk", num_envs=1, seed=0, robot=None, model_env_options=None,
                  task_options=None, transitions=None):
    """N imagined environments: `model` (a SelfModel) predicts every step, episodes start from
    `data`'s episode start states (a Dataset of the model's robot), and `task` scores the
    predicted states. Same interface as make(). robot: the robot the model was trained on
    (default: model.robot). model_env_options: the `model_env` keys (member_mode, clip_states,
    rollout_length, halt_threshold, ...). transitions: use the first N transitions of data for
    start states and clip box (default: the model's |D| from its fit summary)."""
    if not isinstance(model, SelfModel):
        raise TypeError(f"model: expected a selfmodel.SelfModel, found {type(model).__name__}")
    if not isinstance(data, Dataset):
        raise TypeError(f"data: expected a selfmodel.Dataset, found {type(data).__name__}")
    num_envs = _int("num_envs", num_envs, 1)
    seed = _int("seed", seed, 0)
    transitions = -1 if transitions is None else _int("transitions", transitions, 0)
    core = _core.make_model_env(model, data, "" if robot is None else _path("robot", robot), task,
                                _options("task_options", task_options),
                                _options("model_env_options", model_env_options, num_envs=num_envs),
                                transitions, seed)
    return VectorEnv(core, seed)


def fit(data, seed=0, model=None, metrics=None, threads=1):
    """Fits a self-model on `data` as selfmodel-train-model does (same config: seed, the `model`
    section's keys such as hidden, ensemble, max_epochs, and the `metrics` section's). The
    ensemble members train on up to `threads` threads (one member per thread; the same model
    for any value, as --fit-threads). Returns (SelfModel, report) where report holds the fit
    summary and the hold-out metrics."""
    if not isinstance(data, Dataset):
        raise TypeError(f"data: expected a selfmodel.Dataset, found {type(data).__name__}")
    seed = _int("seed", seed, 0)
    threads = _int("threads", threads, 1)
    for name, value in (("model", model), ("metrics", metrics)):
        if value is not None and not isinstance(value, dict):
            raise TypeError(f"{name}: expected a dict of options, found {type(value).__name__}")
    config = {"seed": seed, "model": model or {}, "metrics": metrics or {}}
    fitted, report = _core.fit_json(data, json.dumps(config), threads)
    return fitted, json.loads(report)


def evaluate(model, train, eval, metrics=None):
    """Measures `model` on the episodes of the Dataset `eval` as selfmodel-train-model's metrics
    do (one-step and open-loop errors, the no-change and linear baselines, the linear one fitted
    on the Dataset `train`, uncertainty, h*). `metrics`: the `metrics` section's keys (horizons,
    start_stride, trusted_fraction, clipped_rollouts, clip_margin, random_member_rollouts).
    Returns the metrics as a dict, as in MODEL.metrics.json."""
    if metrics is not None and not isinstance(metrics, dict):
        raise TypeError(f"metrics: expected a dict of options, found {type(metrics).__name__}")
    return json.loads(_core.evaluate_json(model, train, eval, json.dumps(metrics or {})))


def collect(robot, steps=10000, seed=0, **options):
    """Random-motion transitions of `robot` as selfmodel-collect records them (options: the
    `collect` keys: episode_steps, threads, reset_mode, state, physics). Returns a Dataset."""
    steps = _int("steps", steps, 1)
    seed = _int("seed", seed, 0)
    return _core.collect_json(_path("robot", robot), _options("options", options, steps=steps), seed)


def load_model(path):
    """Reads a .smself self-model file (FormatError, a ValueError, if it is not one)."""
    return SelfModel.load(_path("path", path))


def load_dataset(path):
    """Reads a .npz dataset written by selfmodel-collect or Dataset.save."""
    return Dataset.load(_path("path", path))
