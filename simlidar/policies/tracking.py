"""A path tracker that keeps the wheels off the kerbs: pure pursuit, its look-ahead and lateral offset
chosen each step by rolling the kinematic bicycle forward over the HD map.

Why plain pure pursuit is not enough: a right turn's internal junction lane on a one-lane street
bends at about 4 m radius, tighter than a car's 4.4 m (rear axle, wheelbase 2.7 m, wheel ±0.55 rad),
and pure pursuit aims at a point already round the corner, so it turns in early; together they put
the inner rear wheel over the rounded kerb of the corner. A driver swings a little wide and turns
in later. The tracker does the same: among a few look-ahead distances and lateral offsets of the
route, it drives each one forward over the next ~20 m with the ego's own steering limits and
keeps the candidate whose wheels stay on the carriageway with a margin and which stays closest to
the route; replanned every step, an offset lasts only while the corner needs it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..envs.route import RoutePath
from ..world import MapLayers
from ..world.areas import AreaBit
from .base import Mission
from .steering import lookahead_m

__all__ = ["KerbAwarePursuit", "route_headings", "route_points"]

_STEP_M = 1.0  # forward-simulation step along the path
_HORIZON_M = 20.0
_LOOKAHEAD_SCALE = np.array([1.0, 0.75, 0.5, 1.4])  # of pure pursuit's own look-ahead
_OFFSETS_M = np.array([0.0, 0.3, -0.3, 0.6, -0.6, 0.9, -0.9, 1.2, -1.2, 1.6, -1.6])  # left of the route
_MARGINS_M = (0.4, 0.2, 0.0)  # wheel clearance asked for, relaxed in turn when no candidate has it
_WHEEL_INSET_M = 0.15  # tyre centre inside the body's side, as the env's off-road check has it
_ROAD = AreaBit.DRIVABLE | AreaBit.CROSSING


def route_points(route: RoutePath, s: np.ndarray, offset: np.ndarray | float = 0.0) -> np.ndarray:
    """Points (..., 2) of ``route`` at arc lengths ``s`` (...,), clamped to it, moved ``offset`` m to
    the left: :meth:`RoutePath.point_at` for many at once."""
    s = np.clip(s, 0.0, route.length)
    xy = np.stack([np.interp(s, route.s, route.points[:, 0]), np.interp(s, route.s, route.points[:, 1])], axis=-1)
    if np.all(offset == 0.0):
        return xy
    heading = route_headings(route, s)
    return xy + np.asarray(offset)[..., None] * np.stack([-np.sin(heading), np.cos(heading)], axis=-1)


def route_headings(route: RoutePath, s: np.ndarray) -> np.ndarray:
    """Directions of travel (rad) at arc lengths ``s`` (...,): :meth:`RoutePath.heading_at` for many."""
    k = np.clip(np.searchsorted(route.s, s, side="right") - 1, 0, len(route.points) - 2)
    d = route.points[k + 1] - route.points[k]
    return np.arctan2(d[..., 1], d[..., 0])


def _pursuit(rx, ry, yaw, tx, ty, wheelbase: float) -> np.ndarray:
    """Front-wheel angles that take rear axles at (rx, ry) heading ``yaw`` through (tx, ty)."""
    dx, dy = tx - rx, ty - ry
    alpha = np.arctan2(dy, dx) - yaw
    return np.arctan2(2.0 * wheelbase * np.sin(alpha), np.maximum(np.hypot(dx, dy), 1e-3))


@dataclass
class KerbAwarePursuit:
    """Steering for one episode's :class:`~simlidar.policies.Mission`; :meth:`steer` every step.

    It mirrors the env's wheel (which starts straight and turns at the limits' rate towards each
    command), so its roll-outs start from the wheel angle the car really has.
    """

    route: RoutePath
    map: MapLayers
    wheelbase: float
    wheels: np.ndarray  # (4, 2) wheel centres in the box frame, m
    steer_max: float
    steer_rate: float
    wheel: float = 0.0  # the front-wheel angle now (rad)
    offset: float = 0.0  # the lateral offset chosen last step (m)

    @classmethod
    def for_mission(cls, mission: Mission) -> KerbAwarePursuit:
        lim = mission.limits
        wheelbase = lim.wheelbase_frac * mission.ego_length
        track = max(0.5 * mission.ego_width - _WHEEL_INSET_M, 0.0)
        ax = 0.5 * wheelbase
        wheels = np.array([[ax, track], [ax, -track], [-ax, -track], [-ax, track]])
        return cls(mission.route, mission.map, wheelbase, wheels, lim.steer_rad, lim.steer_rate)

    def steer(self, x: float, y: float, yaw: float, speed: float, progress: float, dt: float = 0.1) -> float:
        """The front-wheel command (rad) for an ego whose box centre is at (x, y) heading ``yaw``."""
        look = (lookahead_m(speed) * _LOOKAHEAD_SCALE[:, None] * np.ones(len(_OFFSETS_M))).ravel()
        offset = np.tile(_OFFSETS_M, len(_LOOKAHEAD_SCALE))
        best = self._choose(x, y, yaw, speed, progress, look, offset)
        self.offset = float(offset[best])
        rx, ry = x - 0.5 * self.wheelbase * math.cos(yaw), y - 0.5 * self.wheelbase * math.sin(yaw)
        tx, ty = route_points(self.route, progress + look[best], self.offset)
        command = float(np.clip(_pursuit(rx, ry, yaw, tx, ty, self.wheelbase), -self.steer_max, self.steer_max))
        self.wheel += float(np.clip(command - self.wheel, -self.steer_rate * dt, self.steer_rate * dt))
        return command

    def _choose(
        self, x: float, y: float, yaw: float, speed: float, progress: float, look: np.ndarray, offset: np.ndarray
    ) -> int:
        """The index of the candidate (look-ahead, offset) whose roll-out keeps the widest margin
        asked for and, within it, stays nearest the route (the nominal one on ties)."""
        n, steps = len(look), int(_HORIZON_M / _STEP_M)
        s = progress + _STEP_M * np.arange(1, steps + 1)  # (T,) where the centre is, about, after each step
        targets = route_points(self.route, s[:, None] + look, np.broadcast_to(offset, (steps, n)))  # (T, n, 2)
        tx, ty = targets[..., 0], targets[..., 1]
        wheel_step = self.steer_rate * _STEP_M / max(speed, 2.0)  # the wheel's travel per step at this speed
        lo, hi = -self.steer_max, self.steer_max
        rx = np.full(n, x - 0.5 * self.wheelbase * math.cos(yaw))
        ry = np.full(n, y - 0.5 * self.wheelbase * math.sin(yaw))
        heading, wheel = np.full(n, yaw), np.full(n, self.wheel)
        rears, headings = np.empty((steps, n, 2)), np.empty((steps, n))
        for i in range(steps):  # np.minimum/maximum: np.clip costs ten times more on arrays this small
            command = np.minimum(np.maximum(_pursuit(rx, ry, heading, tx[i], ty[i], self.wheelbase), lo), hi)
            wheel = wheel + np.minimum(np.maximum(command - wheel, -wheel_step), wheel_step)
            turn = _STEP_M * np.tan(wheel) / self.wheelbase
            mid = heading + 0.5 * turn  # along the chord of the step's arc
            chord = _STEP_M * np.sinc(turn / (2.0 * np.pi))
            rx, ry = rx + chord * np.cos(mid), ry + chord * np.sin(mid)
            heading = heading + turn
            rears[i, :, 0], rears[i, :, 1], headings[i] = rx, ry, heading
        c, sn = np.cos(headings), np.sin(headings)
        centre = rears + 0.5 * self.wheelbase * np.stack([c, sn], axis=-1)  # (T, n, 2)
        # every wheel pushed outward by each margin, in the world: (M, T, n, 4) each of x and y
        margins = np.array(_MARGINS_M)
        grown = self.wheels + margins[:, None, None] * np.sign(self.wheels)  # (M, 4, 2)
        along, across = grown[..., 0][:, None, None], grown[..., 1][:, None, None]  # (M, 1, 1, 4)
        wx = centre[..., 0, None] + along * c[..., None] - across * sn[..., None]
        wy = centre[..., 1, None] + along * sn[..., None] + across * c[..., None]
        on = (self.map.area_bits(np.stack([wx, wy], axis=-1)) & _ROAD) != 0
        clear = on.all(axis=(1, 3))  # (M, n)
        deviation = np.linalg.norm(centre - route_points(self.route, s)[:, None], axis=-1).sum(axis=0)
        # cost: the route deviation, plus a little for leaving the last offset (no dithering) and the nominal look-ahead
        cost = deviation * _STEP_M + 2.0 * np.abs(offset - self.offset) + 0.5 * np.abs(look - look[0])
        for ok in clear:
            if ok.any():
                return int(np.argmin(np.where(ok, cost, np.inf)))
        return 0
