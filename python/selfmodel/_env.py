"""VectorEnv: gymnasium's vector-env conventions over selfmodel._core.VecEnv (a BulletVecEnv or
a self-model's ModelVecEnv). Subclasses gymnasium.vector.VectorEnv when gymnasium is importable."""

import numpy as np

from . import _core
from ._spaces import _gym, box

_Base = _gym.vector.VectorEnv if _gym is not None else object
if _gym is not None and hasattr(_gym.vector, "AutoresetMode"):
    _SAME_STEP = _gym.vector.AutoresetMode.SAME_STEP
else:
    _SAME_STEP = "SameStep"


class VectorEnv(_Base):
    """N environments of one robot and task, stepped together in C++.

    Autoreset is gymnasium's same-step mode: where an episode ends, step() returns the first
    observation of the next episode and info["final_obs"][i] holds the last one of the ended
    episode (valid where info["_final_obs"][i]); info["episode"] holds its return "r" and
    length "l" (valid where info["_episode"]).
    """

    metadata = {"autoreset_mode": _SAME_STEP, "render_modes": []}
    render_mode = None

    def __init__(self, core, seed):
        self._core = core
        self.num_envs = core.num_envs
        self.single_observation_space = box(-np.inf, np.inf, (core.obs_dim,), np.float64, seed)
        self.single_action_space = box(-1.0, 1.0, (core.action_dim,), np.float64, seed)
        self.observation_space = box(-np.inf, np.inf, (core.num_envs, core.obs_dim), np.float64, seed)
        self.action_space = box(-1.0, 1.0, (core.num_envs, core.action_dim), np.float64, seed)
        self.spec = None

    def reset(self, *, seed=None, options=None):
        """Resets every environment. seed=None: the make() seed at the first reset, then the
        previous seed + 1. Returns (obs (N, obs_dim) float64, info {})."""
        if options:
            raise ValueError(f"reset: options are not supported, found {sorted(options)}")
        if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
            raise TypeError(f"reset: seed must be a non-negative int or None, found {seed!r}")
        return self._core.reset(None if seed is None else int(seed)), {}

    def step(self, actions):
        """actions (N, action_dim) floats in [-1, 1] (values outside are clipped) ->
        (obs, reward, terminated, truncated, info), numpy arrays of N rows."""
        return self._core.step(actions)

    def close(self, **kwargs):
        """Releases the env; any later reset() or step() raises ValueError."""
        self._core.close()

    @property
    def closed(self):
        return self._core.closed

    @property
    def unwrapped(self):
        return self

    # What the C++ env knows about itself.
    robot = property(lambda self: self._core.robot, doc="the robot's name")
    task = property(lambda self: self._core.task, doc="the task's name (walk, jump, pybullet)")
    kind = property(lambda self: self._core.kind, doc="'bullet' (simulated) or 'imagined' (self-model)")
    control_dt = property(lambda self: self._core.control_dt, doc="seconds per step")
    max_episode_steps = property(lambda self: self._core.max_episode_steps)
    state_names = property(lambda self: self._core.state_names, doc="one name per observation value")
    action_names = property(lambda self: self._core.action_names, doc="the motors, in action order")
    layout_signature = property(lambda self: self._core.layout_signature)
    total_steps = property(lambda self: self._core.total_steps, doc="steps since make(), all envs")

    def dataset_metadata(self):
        """The keyword arguments that Dataset(...) needs besides the arrays."""
        return {"robot": self.robot, "layout_signature": self.layout_signature,
                "state_names": list(self.state_names), "action_names": list(self.action_names),
                "control_dt": self.control_dt}

    def __repr__(self):
        return (f"<selfmodel.VectorEnv {self.kind} {self.robot}/{self.task} num_envs={self.num_envs}"
                f" obs_dim={self._core.obs_dim} action_dim={self._core.action_dim}>")

    def __del__(self):
        pass  # gymnasium's VectorEnv.__del__ calls close(); the C++ env is freed with _core
