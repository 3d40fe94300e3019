"""Playing a scenario's scripted events in SUMO: actors that follow a scripted path.

Every event becomes one or two *scripted actors*: a SUMO vehicle or person, added when the event
fires, then placed each step on its path (``moveToXY`` with ``keepRoute=2``: on the nearest lane
where there is one, else freely) at its scripted speed. SUMO's own road users see them as ordinary
traffic and react; nothing about them depends on SUMO's routing, so an event plays out the same on
any network and for any ego route. Paths are laid out from the ego's route (``at_m`` along it) when
the event fires:

- cut-in: starts ``gap_m + 5`` m ahead of the ego in the lane beside it (3.2 m to ``side``) at
  ``speed_mps`` and merges into the ego's lane over 12 m, then keeps to the route.
- pedestrian-crossing: from ``offset_m`` to ``side`` of the route at ``at_m`` across to the other
  side at ``speed_mps``; with ``occluder`` a parked car stands at the kerb 7 m before it from the
  episode's start.
- stopped-vehicle: stands still in the ego's lane at ``at_m``.
- red-light-runner: crosses the route at ``at_m`` at right angles at ``speed_mps``, started so that
  it reaches the crossing point when the ego would at its speed when the event fired.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo
import numpy as np

from ..closedloop import CutIn, PedestrianCrossing, RedLightRunner, ScriptedEvent, StoppedVehicle
from ..geometry import center_to_sumo
from .route import RoutePath

__all__ = ["EventPlayer", "ScriptedActor"]

_LANE_WIDTH = 3.2
_MERGE_M = 12.0
_CROSS_M = 40.0  # a red-light runner's approach
_PERSON_TYPE = "DEFAULT_PEDTYPE"


@dataclass
class ScriptedActor:
    """A SUMO actor on a scripted polyline ``path`` at ``speed`` m/s from ``start_s`` (s into the episode).
    A vehicle's SUMO position is its front: ``front`` m ahead of the box centre along its heading."""

    sumo_id: str
    person: bool
    vtype: str
    path: RoutePath
    speed: float
    start_s: float
    front: float
    added: bool = False
    done: bool = False

    def place(self, t: float) -> None:
        """Add (once) and move the actor to where its script has it at ``t``; removed at the path's end."""
        travelled = self.speed * (t - self.start_s)
        if travelled > self.path.length:
            self._remove()
            return
        xy = self.path.point_at(travelled)
        yaw = self.path.heading_at(travelled)
        if not self.added:
            self._add()
        if self.person:
            angle = math.degrees(math.pi / 2 - yaw) % 360.0
            libsumo.person.moveToXY(self.sumo_id, "", float(xy[0]), float(xy[1]), angle, keepRoute=2)
        else:
            x, y, angle = center_to_sumo(xy[0], xy[1], yaw, self.front)
            libsumo.vehicle.moveToXY(self.sumo_id, "", -1, float(x), float(y), float(angle), keepRoute=2)
            libsumo.vehicle.setSpeed(self.sumo_id, self.speed)

    def _add(self) -> None:
        edge = _first_edge()
        if self.person:
            libsumo.person.add(self.sumo_id, edge, 0.0, depart=-3, typeID=self.vtype)
            libsumo.person.appendWaitingStage(self.sumo_id, 1e6)
        else:
            route = f"{self.sumo_id}-route"
            libsumo.route.add(route, [edge])
            libsumo.vehicle.add(self.sumo_id, route, typeID=self.vtype, depart="now", departLane="best")
            libsumo.vehicle.setSpeedMode(self.sumo_id, 0)  # it keeps its script, whatever is in front
            libsumo.vehicle.setLaneChangeMode(self.sumo_id, 0)
        self.added = True

    def _remove(self) -> None:
        if self.added and not self.done:
            if self.person:
                libsumo.person.remove(self.sumo_id)
            else:
                libsumo.vehicle.remove(self.sumo_id)
        self.done = True



def _first_edge() -> str:
    """A non-internal edge to insert scripted actors on before they are moved to their place."""
    return next(e for e in libsumo.edge.getIDList() if not e.startswith(":"))


def _offset(route: RoutePath, s: float, lateral: float) -> np.ndarray:
    """The point ``lateral`` m to the left (negative: right) of the route at arc length ``s``."""
    yaw = route.heading_at(s)
    return route.point_at(s) + lateral * np.array([-math.sin(yaw), math.cos(yaw)])


def _static(points: np.ndarray, yaw: float) -> RoutePath:
    """A path that stands still at ``points[0]`` facing ``yaw`` (a 1 cm stub gives the heading)."""
    p = np.asarray(points, dtype=np.float64)
    return RoutePath.from_points(np.array([p, p + 0.01 * np.array([math.cos(yaw), math.sin(yaw)])]))


class EventPlayer:
    """Fires a scenario's events when their triggers are met and moves their actors every step."""

    def __init__(self, events: tuple[ScriptedEvent, ...], route: RoutePath, vtype_length: dict[str, float]) -> None:
        self.events = events
        self.route = route
        self.length = vtype_length
        self.fired = [False] * len(events)
        self.actors: list[ScriptedActor] = []
        for i, event in enumerate(events):  # occluders stand from the start
            p = event.params
            if isinstance(p, PedestrianCrossing) and p.occluder:
                sign = -1.0 if p.side == "right" else 1.0
                s = max(event.at_m - 7.0, 0.0)
                spot = _offset(route, s, sign * (0.5 * _LANE_WIDTH + 1.0))
                self.actors.append(self._vehicle(f"event-{i}-occluder", "car", _static(spot, route.heading_at(s)), 0.0, 0.0))

    def _vehicle(self, sid: str, vtype: str, path: RoutePath, speed: float, t: float) -> ScriptedActor:
        return ScriptedActor(sid, False, vtype, path, speed, t, 0.5 * self.length.get(vtype, 4.5))

    def step(self, t: float, progress_m: float, ego_speed: float) -> None:
        """Fire what is due at ``t`` (s into the episode) for an ego at ``progress_m``, then place every actor."""
        for i, event in enumerate(self.events):
            if self.fired[i]:
                continue
            trig = event.trigger
            due = t >= trig.value if trig.kind == "time" else progress_m >= (event.at_m or 0.0) - trig.value
            if due:
                self.fired[i] = True
                self.actors.append(self._fire(i, event, t, progress_m, ego_speed))
        for actor in self.actors:
            if not actor.done:
                actor.place(t)

    def _fire(self, i: int, event: ScriptedEvent, t: float, progress: float, ego_speed: float) -> ScriptedActor:
        p, route, sid = event.params, self.route, f"event-{i}"
        sign = 1.0 if getattr(p, "side", "left") == "left" else -1.0
        if isinstance(p, CutIn):
            s0 = progress + p.gap_m + 5.0
            pts = [_offset(route, s0, sign * _LANE_WIDTH), _offset(route, s0 + _MERGE_M, 0.0)]
            pts += [route.point_at(s) for s in np.arange(s0 + _MERGE_M + 2.0, route.length, 2.0)]
            return self._vehicle(sid, p.vtype, RoutePath.from_points(np.array(pts)), p.speed_mps, t)
        if isinstance(p, StoppedVehicle):
            return self._vehicle(sid, p.vtype, _static(route.point_at(event.at_m), route.heading_at(event.at_m)), 0.0, t)
        if isinstance(p, PedestrianCrossing):
            pts = np.array([_offset(route, event.at_m, -sign * p.offset_m), _offset(route, event.at_m, sign * (p.offset_m + 3.0))])
            return ScriptedActor(sid, True, _PERSON_TYPE, RoutePath.from_points(pts), p.speed_mps, t, 0.0)
        if isinstance(p, RedLightRunner):
            eta = max(event.at_m - progress, 0.0) / max(ego_speed, 1.0)
            reach = max(p.speed_mps * eta, 5.0)
            pts = np.array([_offset(route, event.at_m, sign * reach), _offset(route, event.at_m, -sign * _CROSS_M)])
            return self._vehicle(sid, p.vtype, RoutePath.from_points(pts), p.speed_mps, t)
        raise ValueError(f"unknown event kind {event.kind!r}")
