"""A rule-based planner: pure pursuit along the route, IDM towards whatever blocks it.

It plans on an :class:`Obstacles` list (road users in the ego frame, now and predicted): the
oracle's from ground truth (``obs["objects"]`` with constant velocity), or a perception model's
detections and forecasts (``mvfusenet.policy``), so that the same planner measures perception.

Longitudinal control is the Intelligent Driver Model towards the nearest *blocker*: a road user
inside the ego's corridor (its route, widened by both half-widths and a margin) now, one predicted
to enter the corridor within 3 s at a place the ego reaches around then, a road user the ego would
meet within 1.2 s if both drove straight on (the constant-velocity time to collision the suite's
criteria measure: in a turn it flags a car waiting beside the exit lane, which the route corridor
does not), or a red or yellow signal it can still stop for.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..episode import times_to_collision
from ..geometry import wrap_angle
from .base import Mission
from .steering import pure_pursuit
from .tracking import KerbAwarePursuit, route_headings, route_points

__all__ = ["Obstacles", "RulePlanner", "oracle_obstacles"]

_AHEAD_M = 70.0
_MARGIN_M = 0.7  # lateral clearance added to the corridor
_FUTURE_T = np.arange(1, 7) * 0.5  # s: predictions at 0.5 .. 3 s
# IDM (Treiber et al. 2000) with city parameters
_IDM_A, _IDM_B, _IDM_S0, _IDM_T = 2.0, 3.0, 3.0, 1.4
_LAT_ACCEL = 1.5  # m/s² in bends
_CURVE_DECEL = 2.0  # m/s² braking before a bend
_STOP_DECEL = 5.0  # a signal closer than v²/(2·this) is passed rather than braked for
_JERK = 12.0  # m/s³, the most the planner's command changes by
_STOP_JERK = 6.0  # m/s³: braking eases off as sqrt(2 · this · v); the last step to rest jolts by about twice this
_GUARD_TTC_S = 1.2  # a road user met sooner than this on straight lines is a blocker


@dataclass(frozen=True)
class Obstacles:
    """Road users in the ego frame: centres ``xy`` (N, 2) m, ``length``/``width`` (N,) m,
    predicted centres ``future`` (N, T, 2) at ``times`` (T,) s from now, and headings ``yaw`` (N,)
    rad where known (else taken from the predicted motion)."""

    xy: np.ndarray
    length: np.ndarray
    width: np.ndarray
    future: np.ndarray
    times: np.ndarray
    yaw: np.ndarray | None = None


def oracle_obstacles(obs: dict[str, np.ndarray], info) -> Obstacles:
    """Ground truth from ``obs["objects"]`` (the env made with ``oracle_objects=True``), predicted at
    constant velocity."""
    rows = obs["objects"]
    rows = rows[rows[:, 0] > 0.5]
    xy, v = rows[:, 2:4].astype(np.float64), rows[:, 7:9].astype(np.float64)
    future = xy[:, None, :] + v[:, None, :] * _FUTURE_T[None, :, None]
    yaw = rows[:, 4].astype(np.float64)
    return Obstacles(xy, rows[:, 5].astype(np.float64), rows[:, 6].astype(np.float64), future, _FUTURE_T, yaw)


def _path_coords(path: np.ndarray, s_path: np.ndarray, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(arc length along ``path``, distance from it) of points (..., 2), both (...,)."""
    d = np.linalg.norm(pts[..., None, :] - path, axis=-1)
    k = np.argmin(d, axis=-1)
    return s_path[k], np.take_along_axis(d, k[..., None], axis=-1)[..., 0]


def _heading_change(route, progress: float, s: np.ndarray, span: float = 5.0) -> np.ndarray:
    """|heading change| (rad) of the route over ``span`` m from each of ``progress + s``."""
    return np.abs(wrap_angle(route_headings(route, progress + s + span) - route_headings(route, progress + s)))


class RulePlanner:
    """Pure pursuit plus IDM on the obstacles ``perceive(obs, info)`` returns (default: the oracle's)."""

    def __init__(self, perceive: Callable[..., Obstacles] = oracle_obstacles, name: str = "planner") -> None:
        self.perceive = perceive
        self.name = name

    @property
    def env_options(self) -> dict[str, bool]:
        """The oracle reads ground truth alone: its env makes no sweep (about twice as fast a step)."""
        return {"lidar": False} if self.perceive is oracle_obstacles else {}

    def reset(self, mission: Mission) -> None:
        self.mission = mission
        self._last_accel = 0.0
        # with the HD map, a tracker that keeps the wheels off the kerbs; without it, plain pure pursuit
        self._tracker = KerbAwarePursuit.for_mission(mission) if mission.map is not None else None

    def act(self, obs, info) -> np.ndarray:
        m, e = self.mission, info["ego"]
        wheelbase = m.limits.wheelbase_frac * m.ego_length
        if self._tracker is not None:
            steer = self._tracker.steer(e.x, e.y, e.yaw, e.speed, e.progress_m)
        else:
            steer = pure_pursuit(m.route, e.x, e.y, e.yaw, e.speed, e.progress_m, wheelbase)
        gap, lead_speed = self._blocker(self.perceive(obs, info), info)
        accel = self._idm(e.speed, self._curve_speed(e.progress_m), gap, lead_speed)
        if accel < 0.0:  # ease off the brake as the car comes to rest: no jolt when the speed reaches 0
            accel = max(accel, -math.sqrt(2.0 * _STOP_JERK * e.speed))
        accel = float(np.clip(accel, *m.limits.accel_mps2))
        # comfort: the command changes by at most _JERK · dt per step (full braking within 0.7 s)
        accel = float(np.clip(accel, self._last_accel - _JERK * 0.1, self._last_accel + _JERK * 0.1))
        self._last_accel = accel
        return np.array([accel, steer], np.float32)

    def _blocker(self, obstacles: Obstacles, info) -> tuple[float, float]:
        """(gap m, speed m/s along the route) of the nearest blocker ahead; (inf, 0) if none."""
        m, e = self.mission, info["ego"]
        s_path = np.arange(0.0, _AHEAD_M, 1.0)
        world = route_points(m.route, e.progress_m + s_path)
        c, s = math.cos(e.yaw), math.sin(e.yaw)
        path = (world - [e.x, e.y]) @ np.array([[c, -s], [s, c]])  # world -> ego frame
        best_gap, best_speed = math.inf, 0.0
        half_ego = 0.5 * m.ego_length
        if len(obstacles.xy):
            reach = 0.5 * (m.ego_width + obstacles.width) + _MARGIN_M
            s_now, d_now = _path_coords(path, s_path, obstacles.xy)
            s_fut, d_fut = _path_coords(path, s_path, obstacles.future)
            ahead = obstacles.xy[:, 0] > -half_ego
            gaps = s_now - 0.5 * obstacles.length - half_ego
            inside_now = ahead & (d_now < reach) & (s_now > 0.0)
            for i in np.flatnonzero(inside_now):
                speed = (s_fut[i, 0] - s_now[i]) / obstacles.times[0] if d_fut[i, 0] < reach[i] else 0.0
                if gaps[i] < best_gap:
                    best_gap, best_speed = float(gaps[i]), max(float(speed), 0.0)
            # predicted to enter the corridor where the ego will be about then
            arrive = s_fut / max(e.speed, 1.0)
            conflict = (d_fut < reach[:, None]) & (s_fut > 0.0) & (np.abs(arrive - obstacles.times) < 2.0)
            conflict &= ~inside_now[:, None]
            for i, j in zip(*np.nonzero(conflict), strict=True):
                g = float(s_fut[i, j] - 0.5 * obstacles.length[i] - half_ego)
                if g < best_gap:
                    best_gap, best_speed = g, 0.0
        guard = self._guard_gap(obstacles, e.speed)
        if guard < best_gap:
            best_gap, best_speed = guard, 0.0
        signal = info.get("next_signal")
        if signal is not None:
            distance, state = signal
            if state in "rRyYu" and distance > e.speed**2 / (2 * _STOP_DECEL) and distance < best_gap:
                best_gap, best_speed = float(distance) - 1.0, 0.0
        return best_gap, best_speed

    def _guard_gap(self, obstacles: Obstacles, speed: float) -> float:
        """Metres the ego drives before it meets a road user ahead, both going straight on at
        constant velocity, if that is within 1.2 s; inf otherwise."""
        ahead = obstacles.xy[:, 0] > 0.0
        if speed < 0.5 or not ahead.any():
            return math.inf
        velocity = (obstacles.future[ahead, 0] - obstacles.xy[ahead]) / obstacles.times[0]
        if obstacles.yaw is not None:
            yaw = obstacles.yaw[ahead]
        else:
            yaw = np.where(np.hypot(*velocity.T) > 0.5, np.arctan2(velocity[:, 1], velocity[:, 0]), 0.0)
        boxes = np.column_stack([obstacles.xy[ahead], obstacles.length[ahead], obstacles.width[ahead], yaw])
        ego = np.array([0.0, 0.0, self.mission.ego_length, self.mission.ego_width, 0.0])
        ttc = times_to_collision(ego, np.array([speed, 0.0]), boxes, velocity, horizon_s=_GUARD_TTC_S, dt=0.1)
        return float(speed * ttc.min())

    def _curve_speed(self, progress: float) -> float:
        """The speed to drive now so that every bend in the next 40 m is taken at ≤ 1.5 m/s² lateral
        acceleration, braking at ≤ 2 m/s² towards it."""
        m = self.mission
        s = np.arange(0.0, 40.0, 2.0)
        curvature = _heading_change(m.route, progress, s) / 5.0
        v_curve = np.sqrt(_LAT_ACCEL / np.maximum(curvature, 1e-6))
        reachable = np.sqrt(v_curve**2 + 2.0 * _CURVE_DECEL * s)
        return float(min(m.speed_limit, reachable.min()))

    @staticmethod
    def _idm(v: float, v0: float, gap: float, lead: float) -> float:
        free = 1.0 - (v / max(v0, 0.1)) ** 4
        if not math.isfinite(gap):
            return _IDM_A * free
        desired = _IDM_S0 + v * _IDM_T + v * (v - lead) / (2.0 * math.sqrt(_IDM_A * _IDM_B))
        return _IDM_A * (free - (max(desired, 0.0) / max(gap, 0.1)) ** 2)
