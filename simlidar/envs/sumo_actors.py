"""Scripted vehicles as SUMO road users, so that SUMO's drivers brake for them and queue behind them.

A scripted vehicle (:class:`~simlidar.envs.scripted.ScriptedActor`, not a pedestrian) gets a SUMO
*counterpart* for the stretch of its path that lies on lanes it may use, in their direction: its
own route along those lanes' edges, its event's vType, added when the script reaches the stretch
and removed when it leaves it. Every step it is placed where the script puts it with
``vehicle.moveToXY(..., keepRoute=3)`` (bit 0: mapped onto its own route only, so SUMO never
replaces the route with the one edge it stands on and never lets it *arrive* at that edge's end,
the way the earlier attempt lost its vehicles, docs/closed-loop.md; bit 1: at the exact position,
lateral offset included) and given the script's speed (``setSpeed``), with speed mode and lane
change mode 0 (SUMO neither brakes it nor steers it). Followers on its lanes then see it as their
leader; its route runs on past junctions, as SUMO needs to show it to drivers crossing its way there.

The labels, the LiDAR and the checks still read the script: :meth:`SumoActors.hide` takes the
counterparts out of SUMO's state before the scripted actors are added to it, so each actor is listed
once, under its one id, exactly where its script says. Paths off the lanes (a car parked at the kerb,
a car pulling out of a driveway before it reaches the lane, one crossing a block at right angles)
stay script-only there: SUMO has no lane to put them on, and a vehicle moved off the lanes
(``keepRoute=2``) has no lane, so no follower sees it anyway.
"""

from __future__ import annotations

import math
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


@dataclass
class _Counterpart:
    run: LaneRun | None
    added: bool = False
    done: bool = False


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

    def _remove(self, vid: str, c: _Counterpart) -> None:
        # SUMO never lets a counterpart arrive on its own: placed every step, it does not move itself, and
        # keepRoute=3 holds it on its route's last lane even with its front past the end (a test shows it)
        c.done = True
        if vid in self.present:
            self.present.discard(vid)
            self.sim.remove_vehicle(vid)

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
