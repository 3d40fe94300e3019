"""A hand-made episode trace whose arrays a test replaces as it needs."""

import numpy as np
import pytest

from simlidar.episode import EpisodeTrace


def _make_trace(steps: int = 5, dt: float = 0.1, **overrides) -> EpisodeTrace:
    """A straight drive at 10 m/s along +x, no threats, on the road; ``overrides`` replace arrays."""
    time = np.arange(steps) * dt
    arrays = {
        "time": time,
        "ego_xy": np.stack([10.0 * time, np.zeros(steps)], axis=-1),
        "ego_yaw": np.zeros(steps),
        "speed": np.full(steps, 10.0),
        "accel": np.zeros(steps),
        "yaw_rate": np.zeros(steps),
        "progress_m": 10.0 * time,
        "min_ttc_s": np.full(steps, np.inf),
        "collided": np.zeros(steps, dtype=bool),
        "on_road": np.ones(steps, dtype=bool),
    }
    return EpisodeTrace(**{**arrays, **overrides})


@pytest.fixture
def make_trace():
    """``make_trace(steps=5, dt=0.1, **arrays)``: a straight drive at 10 m/s, arrays replaced."""
    return _make_trace
