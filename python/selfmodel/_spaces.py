"""Observation and action spaces: gymnasium.spaces.Box when gymnasium is importable, else a
small Box of our own with the same attributes (shape, dtype, low, high, sample, contains)."""

import numpy as np

try:  # gymnasium is optional (it is not a Debian package)
    import gymnasium as _gym
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _GymBox = None


class _Box:
    """A box [low, high] of float arrays of one shape (gymnasium.spaces.Box's interface)."""

    def __init__(self, low, high, shape, dtype=np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample(); returns [seed] as gymnasium does."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample where both bounds are finite, else a standard normal value."""
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        out = self.np_random.standard_normal(self.shape)
        lo, hi = np.where(finite, self.low, 0.0), np.where(finite, self.high, 1.0)
        out = np.where(finite, self.np_random.uniform(lo, hi), out)
        return out.astype(self.dtype)

    def contains(self, x):
        """True if x has this shape and every value is within the bounds."""
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, _Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


def box(low, high, shape, dtype=np.float64, seed=None):
    """gymnasium.spaces.Box(low, high, shape, dtype, seed) if available, else our _Box."""
    if _GymBox is not None:
        return _GymBox(low=low, high=high, shape=tuple(shape), dtype=dtype, seed=seed)
    return _Box(low, high, shape, dtype, seed)
