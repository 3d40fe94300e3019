"""How an action moves the ego: a kinematic bicycle with physical limits, or SUMO's own driver.

Continuous control integrates :class:`KinematicBicycle` every 0.1 s and places the ego in SUMO
where the model put it; meta-actions leave the ego to SUMO's car-following and lane-change models
and only change their targets. Both are pure state machines here; :mod:`simlidar.envs.drive`
does the libsumo calls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import IntEnum

import numpy as np

__all__ = ["BicycleLimits", "BicycleState", "KinematicBicycle", "MetaAction"]


@dataclass(frozen=True)
class BicycleLimits:
    """Physical limits of the ego (defaults: an ordinary passenger car).

    accel_mps2:     (braking, throttle) bounds of the commanded acceleration; also the action space.
    steer_rad:      the largest front-wheel angle either way; also the action space.
    steer_rate:     rad/s the wheel can turn at: a commanded angle is approached at this rate.
    max_speed_mps:  the speed is clamped to [0, max_speed] (no reversing).
    wheelbase_frac: the wheelbase as a fraction of the box length (0.6 for cars).
    """

    accel_mps2: tuple[float, float] = (-8.0, 3.0)
    steer_rad: float = 0.55
    steer_rate: float = 1.0
    max_speed_mps: float = 25.0
    wheelbase_frac: float = 0.6


@dataclass(frozen=True)
class BicycleState:
    """The ego's box centre (m, world frame), heading (rad), speed (m/s), front-wheel angle (rad)."""

    x: float
    y: float
    yaw: float
    speed: float
    steer: float = 0.0


@dataclass(frozen=True)
class KinematicBicycle:
    """The kinematic bicycle about the rear axle, which lies ``wheelbase / 2`` behind the box centre.

    The yaw rate is ``v · tan(δ) / L``; one step integrates the exact arc for the step's constant
    yaw rate and mean speed, so a constant command drives a true circle at any step length.
    """

    length: float
    limits: BicycleLimits = BicycleLimits()

    @property
    def wheelbase(self) -> float:
        return self.limits.wheelbase_frac * self.length

    def step(self, state: BicycleState, accel: float, steer: float, dt: float) -> BicycleState:
        """The state ``dt`` s later under commanded ``accel`` (m/s²) and ``steer`` (rad), clamped to the limits."""
        lim = self.limits
        accel = float(np.clip(accel, *lim.accel_mps2))
        target = float(np.clip(steer, -lim.steer_rad, lim.steer_rad))
        steer = state.steer + float(np.clip(target - state.steer, -lim.steer_rate * dt, lim.steer_rate * dt))
        v0 = state.speed
        v1 = float(np.clip(v0 + accel * dt, 0.0, lim.max_speed_mps))
        distance = 0.5 * (v0 + v1) * dt
        half = 0.5 * self.wheelbase
        # rear axle -> arc -> box centre
        rx, ry = state.x - half * math.cos(state.yaw), state.y - half * math.sin(state.yaw)
        turn = distance * math.tan(steer) / self.wheelbase  # heading change over the step
        if abs(turn) < 1e-9:
            rx += distance * math.cos(state.yaw)
            ry += distance * math.sin(state.yaw)
        else:
            radius = distance / turn
            rx += radius * (math.sin(state.yaw + turn) - math.sin(state.yaw))
            ry -= radius * (math.cos(state.yaw + turn) - math.cos(state.yaw))
        yaw = math.atan2(math.sin(state.yaw + turn), math.cos(state.yaw + turn))
        return replace(state, x=rx + half * math.cos(yaw), y=ry + half * math.sin(yaw), yaw=yaw, speed=v1, steer=steer)


class MetaAction(IntEnum):
    """Discrete actions for the SUMO-driven ego: SUMO's own lane changes and speed targets."""

    KEEP_LANE = 0
    CHANGE_LEFT = 1
    CHANGE_RIGHT = 2
    FASTER = 3
    SLOWER = 4
