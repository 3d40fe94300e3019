"""Pure pursuit: the steering angle that takes the ego's rear axle through a point on its route."""

from __future__ import annotations

import math

import numpy as np

from ..envs.route import RoutePath

__all__ = ["lookahead_m", "pure_pursuit"]


def lookahead_m(speed: float) -> float:
    """Pure pursuit's look-ahead: ``3 + 0.5 · speed`` m, within 4..15 m."""
    return float(np.clip(3.0 + 0.5 * speed, 4.0, 15.0))


def pure_pursuit(
    route: RoutePath, x: float, y: float, yaw: float, speed: float, progress: float, wheelbase: float
) -> float:
    """Front-wheel angle (rad) towards the route point ``3 + 0.5 · speed`` m (clamped to 4..15) ahead
    of ``progress``, for an ego whose box centre is at (x, y) heading ``yaw``."""
    lookahead = lookahead_m(speed)
    rear = np.array([x - 0.5 * wheelbase * math.cos(yaw), y - 0.5 * wheelbase * math.sin(yaw)])
    target = route.point_at(progress + lookahead)
    d = target - rear
    alpha = math.atan2(d[1], d[0]) - yaw
    dist = max(float(np.hypot(*d)), 1e-3)
    return math.atan2(2.0 * wheelbase * math.sin(alpha), dist)
