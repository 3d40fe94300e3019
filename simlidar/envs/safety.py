"""The ego's time-to-collision against the traffic around it, per step."""

from __future__ import annotations

import math

import numpy as np

from ..episode import time_to_collision

__all__ = ["min_time_to_collision"]

HORIZON_S = 5.0  # TTC beyond this is reported as inf
_REACH_M = 60.0  # actors farther than this cannot meet the ego within the horizon at urban speeds


def min_time_to_collision(
    ego_box: np.ndarray, ego_velocity: np.ndarray, boxes: np.ndarray, velocities: np.ndarray
) -> float:
    """Constant-velocity TTC (s) of the ego box (5,) [x, y, l, w, yaw] moving at ``ego_velocity`` (2,)
    against actor boxes (N, 5) at ``velocities`` (N, 2); inf when none meets it within 5 s."""
    if not len(boxes):
        return math.inf
    near = np.linalg.norm(boxes[:, :2] - ego_box[:2], axis=1) <= _REACH_M
    if not near.any():
        return math.inf
    return float(time_to_collision(ego_box, ego_velocity, boxes[near], velocities[near], horizon_s=HORIZON_S))
