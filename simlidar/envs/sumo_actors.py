"""Scripted vehicles as SUMO road users, so that SUMO's drivers brake for them and queue behind them.

A scripted vehicle (:class:`~simlidar.envs.scripted.ScriptedActor`) gets a SUMO
*counterpart* for the stretch of its path that lies on lanes it may use, in their direction: its
own route along those lanes' edges, its event's vType, added when the script reaches the stretch
and removed when it leaves it. Every step it is placed where the script puts it with
``vehicle.moveToXY(..., keepRoute=3)`` (bit 0: mapped onto its own route only, so SUMO never
replaces the route with the one edge it stands on and never lets it *arrive* at that edge's end,
the way the earlier attempt lost its vehicles, docs/closed-loop.md; bit 1: at the exact position,
lateral offset included) and given the script's speed (``setSpeed``), with speed mode and lane
change mode 0 (SUMO neither brakes it nor steers it). Followers on its lanes then see it as their
leader; its route runs on past junctions, as SUMO needs to show it to drivers crossing its way there.

A scripted pedestrian is a SUMO *person* for the whole of its script, placed every step with
``person.moveToXY(..., keepRoute=2)``: SUMO maps it onto the nearest pedestrian lane, so on a
junction's crossing it stands on the crossing and drivers approaching it stop before the crossing
until it has left (measured on a suite grid: a car at 14 m/s stopped at the line, waited, went on),
whether or not the crossing has priority. Off the crossings (a pedestrian stepping into the road
mid-block) SUMO files it under the nearest pavement, where no driver looks: there it is still
seen by the LiDAR and the checks only.

The labels, the LiDAR and the checks still read the script: :meth:`SumoActors.hide` takes the
counterparts out of SUMO's state before the scripted actors are added to it, so each actor is listed
once, under its one id, exactly where its script says. Paths off the lanes (a car parked at the kerb,
a car pulling out of a driveway before it reaches the lane, one crossing a block at right angles)
stay script-only there: SUMO has no lane to put them on, and a vehicle moved off the lanes
(``keepRoute=2``) has no lane, so no follower sees it anyway.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass

import libsumo
import numpy as np

from ..geometry import center_to_sumo, wrap_angle
from ..traffic import TrafficSim, TrafficState
from .scripted import ScriptedActor

__all__ = ["LaneRun", "SumoActors", "lane_run"]

_SAMPLE_M = 1.0  # path sampling step when looking for its lanes
# A lane goes the path's way within this: wide, since a path laid through a turn cuts the corner at the
# junction's mouth (82° off the lane on a suite grid), yet short of a crossing at right angles.
_ALIGN_RAD = math.radians(85.0)
_MIN_RUN_M = 5.0  # shorter: a path across the lanes (a 3.2 m lane crossed at right angles), no stretch along them
_KEEP_ROUTE = 3  # moveToXY: on its own route (bit 0), at the exact position (bit 1)
_PLACE_FREELY = 2  # person.moveToXY: at the exact position, on whichever pedestrian lane is nearest
_DEPART_NOW = -3.0  # person.add: depart in the coming step (libsumo's DEPARTFLAG_NOW)
_CROSSING = re.compile(r"^:.+_c\d+$")  # SUMO's id of a junction's crossing (walking areas are :J_wK)


@dataclass(frozen=True)
class LaneRun:
    """The stretch of a scripted path on lanes: from ``s_from`` to ``s_to`` m along the path, on the
    connected ``edges`` (SUMO edge ids, junctions' internal edges left out, as routes have them)."""

    s_from: float
    s_to: float
    edges: tuple[str, ...]


def lane_run(actor: ScriptedActor) -> LaneRun | None:
    """The first stretch of ``actor``'s path (sampled every metre) whose every point lies within half a
    lane's width of a lane its vClass may use, running its way (or inside a junction), and whose edges
    follow one another through junctions; None if there is none or it is under 5 m (a path across the
    lanes). Reads the running SUMO's network."""
    path, vclass = actor.path, actor.vtype.vclass
    taken: list[float] = []  # arc lengths of the run's samples
    edges: list[str] = []
    for s in np.append(np.arange(0.0, path.length, _SAMPLE_M), path.length):
        xy, yaw = path.point_at(s), path.heading_at(s)
        edge = _lane_at(float(xy[0]), float(xy[1]), yaw, vclass)
        if edge is None:
            if taken:
                break
            continue
        if not edge.startswith(":") and (not edges or edges[-1] != edge):
            # the next edge must join the last through a junction: a path that leaves SUMO's graph ends the run
            if edges and len(libsumo.simulation.findRoute(edges[-1], edge, vType=actor.vtype.name).edges) != 2:
                break
            edges.append(edge)
        taken.append(float(s))
    if not taken or taken[-1] - taken[0] < _MIN_RUN_M or not edges:
        return None
    return LaneRun(taken[0], taken[-1], tuple(edges))


def _lane_at(x: float, y: float, yaw: float, vclass: str) -> str | None:
    """The edge of the lane at (x, y) (m) that ``vclass`` may use and that runs along ``yaw`` (rad), or None;
    inside a junction its internal edge, whichever."""
    try:
        edge, pos, index = libsumo.simulation.convertRoad(x, y, False, vclass)
    except libsumo.TraCIException:  # no lane for this vClass near the point
        return None
    if edge.startswith(":"):  # a junction: its internal lanes overlap, any of them may be the nearest
        return edge
    lane = f"{edge}_{index}"
    px, py = libsumo.simulation.convert2D(edge, pos, index)
    if math.hypot(px - x, py - y) > 0.5 * libsumo.lane.getWidth(lane):
        return None
    heading = math.radians(90.0 - libsumo.lane.getAngle(lane, pos))  # SUMO: degrees clockwise from north
    return edge if abs(float(wrap_angle(heading - yaw))) <= _ALIGN_RAD else None


def _pavement(actor: ScriptedActor) -> tuple[str, float] | None:
    """(edge, position along it) of the first pavement on ``actor``'s path (sampled every metre) that
    is an edge's, not a junction's (a walking stage on a crossing crashes libsumo 1.28 when the person
    is moved off it). None if the path meets none."""
    for s in np.append(np.arange(0.0, actor.path.length, _SAMPLE_M), actor.path.length):
        x, y = actor.path.point_at(s)
        place = _pedestrian_lane(float(x), float(y))
        if place is not None and not place[0].startswith(":"):
            return place
    return None


def _pedestrian_lane(x: float, y: float) -> tuple[str, float] | None:
    """(edge, position along it) of the pedestrian lane SUMO maps (x, y) onto (inside a junction its
    ``:J_cK`` crossing or ``:J_wK`` walking area), or None where there is none near."""
    try:
        edge, pos, _ = libsumo.simulation.convertRoad(x, y, False, "pedestrian")
    except libsumo.TraCIException:
        return None
    return edge, float(pos)


def _before_crossing(x: float, y: float, yaw: float) -> tuple[float, float]:
    """(x, y) itself unless SUMO maps it onto a crossing (``:J_cK``); then a metre past the first
    point behind it (back along ``yaw``, every half metre, up to 12 m) that SUMO maps elsewhere: where
    a walker on the crossing came from (SUMO still puts a person within its margin on the crossing)."""
    if (place := _pedestrian_lane(x, y)) is None or not _CROSSING.match(place[0]):
        return x, y
    for back in np.arange(0.5, 12.5, 0.5):
        bx, by = x - back * math.cos(yaw), y - back * math.sin(yaw)
        place = _pedestrian_lane(float(bx), float(by))
        if place is not None and not _CROSSING.match(place[0]):
            return float(bx - math.cos(yaw)), float(by - math.sin(yaw))
    return x, y


@dataclass
class _Counterpart:
    run: LaneRun | None
    added: bool = False
    done: bool = False
    moved: bool = False  # a person: placed by moveToXY at least once


class SumoActors:
    """The SUMO counterparts of an episode's scripted vehicles, in its simulation ``sim``."""

    def __init__(self, sim: TrafficSim) -> None:
        self.sim = sim
        self._actors: dict[str, _Counterpart] = {}
        self.present: set[str] = set()  # ids of the counterparts in SUMO now

    def drive(self, actors: Iterable[ScriptedActor], t: float) -> None:
        """Place each counterpart where its actor's script is at ``t`` (s into the episode), adding and
        removing counterparts as scripts reach and leave their lanes. Call before SUMO's step to ``t``."""
        for actor in actors:
            if actor.vtype.vclass == "pedestrian":
                self._walk(actor, t)
                continue
            c = self._actors.get(actor.actor_id)
            if c is None:
                c = self._actors[actor.actor_id] = _Counterpart(lane_run(actor))
            if c.run is None or c.done:
                continue
            s, pose = actor.travelled(t), actor.at(t)
            if pose is None or s > c.run.s_to + 1e-9:
                self._remove(actor.actor_id, c)
                continue
            if s < c.run.s_from - 1e-9:
                continue
            (x, y), yaw = pose
            vid, speed = actor.actor_id, actor.speed_at(t)
            speed = 0.0 if speed <= 1e-2 else speed  # a standing actor creeps at 1 mm/s only to keep its heading
            if not c.added:
                route = f"{vid}-route"
                libsumo.route.add(route, list(c.run.edges))
                libsumo.vehicle.add(vid, route, typeID=actor.vtype.name, depart="now", departSpeed=f"{speed:.6f}")
                libsumo.vehicle.setSpeedMode(vid, 0)  # the script, not SUMO, decides its speed
                libsumo.vehicle.setLaneChangeMode(vid, 0)
                c.added = True
                self.present.add(vid)
            fx, fy, angle = center_to_sumo(x, y, yaw, actor.vtype.length / 2.0)  # SUMO places the front
            # moveToXY also inserts a vehicle whose departure SUMO has not managed yet (its place taken)
            libsumo.vehicle.moveToXY(vid, "", -1, float(fx), float(fy), float(angle), keepRoute=_KEEP_ROUTE)
            libsumo.vehicle.setSpeed(vid, speed)  # what its followers see as its speed

    def _walk(self, actor: ScriptedActor, t: float) -> None:
        """A scripted pedestrian as a SUMO person for the whole of its script: added on the first
        pavement its path meets (a walking stage on that edge, which never ends on its own: the person
        is placed every step), where it stands for its first step, then placed where the script is
        with ``person.moveToXY(keepRoute=2)`` (the first time off any crossing, behind it);
        on a junction's crossing, SUMO maps it onto the crossing and drivers wait for it."""
        pid = actor.actor_id
        c = self._actors.setdefault(pid, _Counterpart(None))
        if c.done:
            return
        pose = actor.at(t)
        if pose is None:
            if c.added:  # its script is over
                self._remove(pid, c, person=True)
            return
        (x, y), yaw = pose
        if not c.added:
            start = _pavement(actor)
            if start is None:  # no pavement anywhere along its path: script-only
                c.done = True
                return
            edge, pos = start
            # it departs there in this step; moved before it departs, SUMO would never list it as departed
            libsumo.person.add(pid, edge, pos, depart=_DEPART_NOW, typeID=actor.vtype.name)
            libsumo.person.appendWalkingStage(pid, [edge], pos)
            c.added = True
            self.present.add(pid)
            return
        if not c.moved:
            # a person moved straight from an edge onto a crossing crashes libsumo 1.28 in the step that
            # takes it off the crossing again: its first move is to a point off the crossing, behind it
            x, y = _before_crossing(x, y, yaw)
            c.moved = True
        px, py, angle = center_to_sumo(x, y, yaw, actor.vtype.length / 2.0)  # SUMO reports a person's front too
        # no person.setSpeed: libsumo 1.28 crashes on it for a person not yet departed; placed every step,
        # SUMO's own walking speed moves it nowhere
        libsumo.person.moveToXY(pid, "", float(px), float(py), float(angle), keepRoute=_PLACE_FREELY)

    def _remove(self, vid: str, c: _Counterpart, person: bool = False) -> None:
        # SUMO never lets a counterpart arrive on its own: placed every step, it does not move itself, and
        # keepRoute=3 holds it on its route's last lane even with its front past the end (a test shows it)
        c.done = True
        if vid in self.present:
            self.present.discard(vid)
            (self.sim.remove_person if person else self.sim.remove_vehicle)(vid)

    def hide(self, state: TrafficState) -> TrafficState:
        """``state`` without the counterparts (the scripted actors stand for them, where the script says)."""
        if not self.present or not len(state):
            return state
        keep = ~np.isin(state.ids, list(self.present))
        if keep.all():
            return state
        arrays = {
            name: getattr(state, name)[keep]
            for name in ("ids", "semantic", "vtype", "vclass", "center", "yaw", "size", "velocity", "segment", "jumped")
        }
        return TrafficState(
            time=state.time,
            ego=state.ego,
            signals=state.signals,
            signal_state=state.signal_state,
            **arrays,
        )
