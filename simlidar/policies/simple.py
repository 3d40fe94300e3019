"""Careless policies, the baselines a scenario test must fail: they ignore every other road user."""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from .base import Mission
from .steering import pure_pursuit

__all__ = ["ConstantSpeed", "Idle"]


class Idle:
    """No throttle, no brake, wheel straight: the ego rolls on at its initial speed."""

    name = "idle"
    env_options: ClassVar[dict[str, bool]] = {"lidar": False}  # it reads nothing: no sweep to make

    def reset(self, mission: Mission) -> None:
        pass

    def act(self, obs, info) -> np.ndarray:
        return np.zeros(2, np.float32)


class ConstantSpeed:
    """Follows the route (pure pursuit) at the speed limit, blind to traffic, signals and people."""

    name = "constant-speed"
    env_options: ClassVar[dict[str, bool]] = {"lidar": False}  # it reads only its own state

    def reset(self, mission: Mission) -> None:
        self.mission = mission

    def act(self, obs, info) -> np.ndarray:
        m, e = self.mission, info["ego"]
        accel = np.clip(1.5 * (m.speed_limit - e.speed), *m.limits.accel_mps2)
        steer = pure_pursuit(m.route, e.x, e.y, e.yaw, e.speed, e.progress_m, m.limits.wheelbase_frac * m.ego_length)
        return np.array([accel, steer], np.float32)
