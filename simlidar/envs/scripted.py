"""Playing a scenario's scripted events: actors that follow a scripted path.

Every event becomes one or two *scripted actors* that the environment replays itself: each step
they are added to the traffic state the LiDAR scans, the labels and the checks read (so they are
seen, counted for collisions and time-to-collision, and listed among the ground-truth objects),
at exactly the place and speed their script gives, on any network and for any ego route. SUMO's
drivers see the scripted *vehicles* where their paths run along lanes: :mod:`simlidar.envs.sumo_actors`
moves a SUMO counterpart of each along its script there, and SUMO's drivers brake for it and queue
behind it; the labels still read the script. Pedestrians stay script-only (docs/closed-loop.md says
why). Paths are laid out from the ego's route (``at_m`` along it) when the event fires:

- cut-in: starts ``gap_m + 5`` m ahead of the ego in the lane beside it (3.2 m to ``side``) at
  ``speed_mps`` and merges into the ego's lane over 12 m, then keeps to the route.
- pedestrian-crossing: from ``offset_m`` to ``side`` of the route at ``at_m`` across to the other
  side at ``speed_mps``; with ``occluder`` a parked car stands at the kerb 7 m before it from the
  episode's start.
- stopped-vehicle: stands still in the ego's lane at ``at_m``.
- red-light-runner: crosses the route at ``at_m`` at right angles at ``speed_mps``, started so that
  it reaches the crossing point when the ego would at its speed when the event fired.
- braking-lead: starts ``gap_m + 5`` m ahead of the ego (centre to centre: about ``gap_m`` between
  the two cars) in its lane at the ego's speed, keeps to the route and, ``brake_after_s`` s later,
  brakes at ``decel_mps2`` to a stop, where it stays.
- oncoming-vehicle: drives in the lane one lane width to the left of the route at ``at_m``, along
  the reverse of the route's heading there, timed like a red-light runner (plus ``delay_s``) to
  pass ``at_m`` when the ego would; it drives on 40 m past.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..episode import (
    BrakingLead,
    CutIn,
    OncomingVehicle,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    StoppedVehicle,
)
from ..scenario import VType
from ..traffic import TrafficState
from ..traffic.classify import semantic_of_vclasses
from .route import RoutePath

__all__ = ["EventPlayer", "ScriptedActor"]

_LANE_WIDTH = 3.2
_MERGE_M = 12.0
_CROSS_M = 40.0  # how far past the route a red-light runner drives on
_OCCLUDER_BACK_M = 7.0


@dataclass(frozen=True)
class ScriptedActor:
    """An actor on polyline ``path`` at ``speed`` m/s from ``start_s`` s into the episode; gone at the path's end.
    With ``decel`` > 0 it brakes at ``decel`` m/s² from ``brake_s`` s after its start until it is at rest,
    and stands there."""

    actor_id: str
    vtype: VType
    path: RoutePath
    speed: float
    start_s: float
    brake_s: float = math.inf
    decel: float = 0.0

    def travelled(self, t: float) -> float:
        """Metres along ``path`` at ``t`` (s into the episode; negative before the start)."""
        dt = t - self.start_s
        if dt <= self.brake_s or self.decel <= 0.0:
            return self.speed * dt
        braking = min(dt - self.brake_s, self.speed / self.decel)
        return self.speed * self.brake_s + self.speed * braking - 0.5 * self.decel * braking**2

    def speed_at(self, t: float) -> float:
        """m/s at ``t``."""
        dt = t - self.start_s
        if dt <= self.brake_s or self.decel <= 0.0:
            return self.speed
        return max(self.speed - self.decel * (dt - self.brake_s), 0.0)

    def at(self, t: float) -> tuple[np.ndarray, float] | None:
        """(centre xy (2,), heading) at ``t``, or None before its start or after its path's end."""
        travelled = self.travelled(t)
        if travelled < -1e-9 or travelled > self.path.length + 1e-9:
            return None
        return self.path.point_at(travelled), self.path.heading_at(travelled)


def _offset(route: RoutePath, s: float, lateral: float) -> np.ndarray:
    """The point ``lateral`` m to the left (negative: right) of the route at arc length ``s``."""
    yaw = route.heading_at(s)
    return route.point_at(s) + lateral * np.array([-math.sin(yaw), math.cos(yaw)])


def _standing(point: np.ndarray, yaw: float, duration: float = 1e4) -> tuple[RoutePath, float]:
    """A path and speed that keep an actor at ``point`` facing ``yaw`` for ``duration`` s."""
    length = 1e-3 * duration  # 1 mm/s: still, and the path's direction gives the heading
    end = point + length * np.array([math.cos(yaw), math.sin(yaw)])
    return RoutePath.from_points(np.array([point, end])), 1e-3


class EventPlayer:
    """Fires a scenario's events when their triggers are met; :meth:`merge` adds their actors to a state."""

    def __init__(self, events: tuple[ScriptedEvent, ...], route: RoutePath, vtypes: tuple[VType, ...]) -> None:
        self.events = events
        self.route = route
        self.vtypes = {v.name: v for v in vtypes}
        self.fired = [False] * len(events)
        self.actors: list[ScriptedActor] = []
        for i, event in enumerate(events):  # occluders stand from the start
            p = event.params
            if isinstance(p, PedestrianCrossing) and p.occluder:
                sign = -1.0 if p.side == "right" else 1.0
                s = max(event.at_m - _OCCLUDER_BACK_M, 0.0)
                path, speed = _standing(_offset(route, s, sign * (0.5 * _LANE_WIDTH + 1.0)), route.heading_at(s))
                self.actors.append(ScriptedActor(f"event-{i}-occluder", self.vtypes["car"], path, speed, 0.0))

    def step(self, t: float, progress_m: float, ego_speed: float) -> None:
        """Fire what is due at ``t`` (s into the episode) for an ego at ``progress_m`` going ``ego_speed``."""
        for i, event in enumerate(self.events):
            if self.fired[i]:
                continue
            trig = event.trigger
            due = t >= trig.value if trig.kind == "time" else progress_m >= (event.at_m or 0.0) - trig.value
            if due:
                self.fired[i] = True
                self.actors.append(self._fire(i, event, t, progress_m, ego_speed))

    def merge(self, state: TrafficState, t: float) -> TrafficState:
        """``state`` with the scripted actors present at ``t`` (s into the episode) appended."""
        rows = [(a, a.at(t)) for a in self.actors]
        rows = [(a, p) for a, p in rows if p is not None]
        if not rows:
            return state
        n = len(rows)
        xy = np.array([p[0] for _, p in rows])
        yaw = np.array([p[1] for _, p in rows])
        size = np.array([[a.vtype.length, a.vtype.width, a.vtype.height] for a, _ in rows])
        speed = np.array([a.speed_at(t) for a, _ in rows])
        speed[speed <= 1e-2] = 0.0  # a standing actor creeps at 1 mm/s only to keep its heading
        vclass = np.array([a.vtype.vclass for a, _ in rows], dtype=str)
        return TrafficState(
            time=state.time,
            ids=np.concatenate([state.ids, [a.actor_id for a, _ in rows]]),
            semantic=np.concatenate([state.semantic, semantic_of_vclasses(vclass)]),
            vtype=np.concatenate([state.vtype, [a.vtype.name for a, _ in rows]]),
            vclass=np.concatenate([state.vclass, vclass]),
            center=np.concatenate([state.center, np.column_stack([xy, size[:, 2] / 2.0])]),
            yaw=np.concatenate([state.yaw, yaw]),
            size=np.concatenate([state.size, size]),
            velocity=np.concatenate([state.velocity, np.column_stack([speed * np.cos(yaw), speed * np.sin(yaw),
                                                                      np.zeros(n)])]),
            segment=np.concatenate([state.segment, np.zeros(n, np.int32)]),
            jumped=np.concatenate([state.jumped, np.zeros(n, bool)]),
            ego=state.ego,
            signals=state.signals,
            signal_state=state.signal_state,
        )  # fmt: skip

    def _fire(self, i: int, event: ScriptedEvent, t: float, progress: float, ego_speed: float) -> ScriptedActor:
        p, route, aid = event.params, self.route, f"event-{i}"
        sign = 1.0 if getattr(p, "side", "left") == "left" else -1.0
        if isinstance(p, CutIn):
            s0 = progress + p.gap_m + 5.0
            pts = [_offset(route, s0, sign * _LANE_WIDTH), _offset(route, s0 + _MERGE_M, 0.0)]
            pts += [route.point_at(s) for s in np.arange(s0 + _MERGE_M + 2.0, route.length, 2.0)]
            return ScriptedActor(aid, self.vtypes[p.vtype], RoutePath.from_points(np.array(pts)), p.speed_mps, t)
        if isinstance(p, StoppedVehicle):
            path, speed = _standing(route.point_at(event.at_m), route.heading_at(event.at_m))
            return ScriptedActor(aid, self.vtypes[p.vtype], path, speed, t)
        if isinstance(p, PedestrianCrossing):
            ends = [
                _offset(route, event.at_m, -sign * p.offset_m),
                _offset(route, event.at_m, sign * (p.offset_m + 3.0)),
            ]
            return ScriptedActor(aid, self.vtypes["pedestrian"], RoutePath.from_points(np.array(ends)), p.speed_mps, t)
        if isinstance(p, RedLightRunner):
            eta = max(event.at_m - progress, 0.0) / max(ego_speed, 1.0)
            reach = max(p.speed_mps * eta, 5.0)
            ends = [_offset(route, event.at_m, sign * reach), _offset(route, event.at_m, -sign * _CROSS_M)]
            return ScriptedActor(aid, self.vtypes[p.vtype], RoutePath.from_points(np.array(ends)), p.speed_mps, t)
        if isinstance(p, BrakingLead):
            s0 = progress + p.gap_m + 5.0
            pts = [route.point_at(s) for s in np.arange(s0, route.length, 2.0)] + [route.point_at(route.length)]
            if len(pts) < 2:  # the route ends within the gap: it stands at the route's end
                path, speed = _standing(route.point_at(route.length), route.heading_at(route.length))
                return ScriptedActor(aid, self.vtypes[p.vtype], path, speed, t)
            path = RoutePath.from_points(np.array(pts))
            return ScriptedActor(aid, self.vtypes[p.vtype], path, max(ego_speed, 1.0), t, p.brake_after_s, p.decel_mps2)
        if isinstance(p, OncomingVehicle):
            eta = max(event.at_m - progress, 0.0) / max(ego_speed, 1.0) + p.delay_s
            reach = max(p.speed_mps * eta, 5.0)
            yaw = route.heading_at(event.at_m)
            along = np.array([math.cos(yaw), math.sin(yaw)])
            mid = _offset(route, event.at_m, _LANE_WIDTH)
            ends = [mid + reach * along, mid - _CROSS_M * along]
            return ScriptedActor(aid, self.vtypes[p.vtype], RoutePath.from_points(np.array(ends)), p.speed_mps, t)
        raise ValueError(f"unknown event kind {event.kind!r}")
