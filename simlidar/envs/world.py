"""One scenario's world, run closed loop: built once, its SUMO traffic restarted every episode.

The road network, static world mesh and map layers are made once per process and scenario network;
the LiDAR (its Embree BVH) and actor meshes when the world is created, and reused by every episode.
An episode only writes fresh SUMO inputs for its seed (a fraction of a second; the process keeps
those of its last 8 episodes, as an episode's inputs never change) and runs them: it keeps the scenario's network and
static world (the scenario's own seed makes them) and varies the rest with the episode seed: traffic,
the ego's random route, sensor effects.

libsumo holds one simulation per process, so one episode runs per process at a time: worlds may
coexist, and starting an episode in one ends the episode another was running; that one's next
:meth:`ClosedLoopWorld.advance` raises ``RuntimeError`` saying so. Parallel worlds run in
subprocesses (:func:`simlidar.envs.make_vector_env`).
"""

from __future__ import annotations

import atexit
import functools
import itertools
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import libsumo
import numpy as np

from ..mesh import LabelledMesh
from ..scan import Scanner, first_frame_step, sensor_for
from ..scenario import FRAME_PERIOD, Network, NetworkFile, Scenario, ScenarioError, WorldStyle, generate_network
from ..sweep import Sweep
from ..traffic import SumoInputs, TrafficSim, TrafficState, build_inputs
from ..traffic.signals import RouteLink, route_links
from ..world import MapLayers, WorldParams, load_map_layers, load_static_world
from .route import RoutePath
from .route_lanes import RouteLanes

__all__ = ["ClosedLoopWorld", "Snapshot"]

_running: ClosedLoopWorld | None = None  # the world whose episode holds this process's SUMO

# An ego SUMO has not inserted by then (its departure lane blocked) ends the reset with an error.
_EGO_WAIT_S = 10.0
# SUMO inputs kept per process, by episode: an episode's inputs are a pure function of its scenario and
# seed (SUMO writes nothing into them), and checkers and tests reset to the same few seeds again and
# again, from the envs of one scenario (its continuous and meta-action ids).
_KEPT_INPUTS = 8
_inputs: dict[Scenario, SumoInputs] = {}  # the most recently used last


@dataclass(frozen=True, eq=False)
class Snapshot:
    """The world at one 0.1 s step: the traffic (ego excluded from its arrays), track ids (N,), and
    the sweep that ended at this instant (None when not scanned)."""

    state: TrafficState
    tracks: np.ndarray
    sweep: Sweep | None


_PARTS_DIR: Path | None = None  # networks and SUMO inputs kept by this process, removed when it exits
_names = itertools.count()  # of the files and directories in it


def _parts_dir() -> Path:
    global _PARTS_DIR
    if _PARTS_DIR is None:
        _PARTS_DIR = Path(tempfile.mkdtemp(prefix="simlidar-env-parts-"))
        atexit.register(shutil.rmtree, _PARTS_DIR, ignore_errors=True)
    return _PARTS_DIR


@functools.lru_cache(maxsize=8)
def _static_parts(
    network: Network, seed: int, style: WorldStyle, cache_dir: str | Path | None
) -> tuple[Path, LabelledMesh, MapLayers]:
    """(network file, static world mesh, map layers) of a scenario's network, made once per process:
    every env of the same scenario (its continuous and meta-action ids, a test's many envs) shares them."""
    if isinstance(network, NetworkFile):
        path = network.path
    else:
        path = _parts_dir() / f"network-{next(_names)}.net.xml"
        generate_network(network, seed, path)
    world = load_static_world(path, seed=seed, params=WorldParams.styled(**style.as_dict()), cache_dir=cache_dir)
    return path, world.mesh, load_map_layers(path, cache_dir=cache_dir)


class ClosedLoopWorld:
    """Network, static world, map and LiDAR of ``scenario``; :meth:`begin` starts an episode. With
    ``lidar=False`` nothing is swept (snapshots carry no sweep, actors get no meshes): the traffic,
    tracks and map are the same."""

    def __init__(
        self,
        scenario: Scenario,
        *,
        threads: int = 1,
        ideal: bool = False,
        cache_dir: str | Path | None = None,
        replay: bool = False,
        lidar: bool = True,
    ) -> None:
        if scenario.mixture is not None:  # its seeds draw other networks: an env keeps one world
            families = ", ".join(f.scenario.name for f in scenario.mixture.families)
            raise ScenarioError(
                f"{scenario.source or scenario.name}: a mixture makes datasets; an environment runs one world: "
                f"use one of its families ({families})"
            )
        self.scenario = scenario
        self.ideal = ideal
        self.replay = replay
        self.lidar = lidar
        self.network, mesh, self.map = _static_parts(scenario.network, scenario.seed, scenario.world, cache_dir)
        self.spec = sensor_for(scenario)
        self.scanner = Scanner(self.spec, mesh, scenario, ideal=ideal, threads=threads, cache_dir=cache_dir)
        self.sim: TrafficSim | None = None
        self.preempted = False
        self.inputs: SumoInputs | None = None
        self.route: RoutePath | None = None
        # the route's lanes, and its junction links with their stop lines (m along ``route``), per episode
        self.route_lanes: RouteLanes | None = None
        self.links: tuple[RouteLink, ...] = ()
        self.stop_line_m = np.zeros(0)

    # -- episodes ------------------------------------------------------------------------------

    def begin(self, seed: int) -> Snapshot:
        """Start an episode of ``seed``: SUMO warmed up, the ego inserted; its first snapshot."""
        global _running
        self.end()
        other = _running
        if other is not None and other is not self:
            other.end()
            other.preempted = True
        self.inputs = self._inputs_for(seed)
        self.sim = TrafficSim(self.inputs)
        _running, self.preempted = self, False
        self.scanner.begin(seed, self.inputs.warmup)
        # With replay, every state from the start, as a dataset's sequence reads them (track ids number
        # actors in order of appearance, walking phases count from an actor's first state); else SUMO
        # runs through the warm-up unread. Then states up to the first frame's step with the ego on the road.
        first = first_frame_step(self.inputs.warmup)
        if not self.replay:
            self.sim.advance_to(self.inputs.warmup)
            self.scanner.push(self.sim.state(), meshes=self.lidar)
        while True:
            state = self.sim.step()
            scanned = self.scanner.push(state, meshes=self.lidar)
            if scanned.step >= first and state.ego is not None:
                break
            if state.time >= self.inputs.warmup + _EGO_WAIT_S:
                self.end()
                raise ScenarioError(
                    f"scenario {self.scenario.name}, seed {seed}: SUMO did not insert the ego within {_EGO_WAIT_S:g} s "
                    "of the warm-up (its departure lane stays blocked)"
                )
        self.route = self._route_path(self.inputs.ego_route, state)
        self.route_lanes = RouteLanes.from_sumo(self.inputs.ego_route, state.ego.vclass)
        self.links, self.stop_line_m = self._stop_lines(self.inputs.ego_route, state.ego.vclass)
        return self._snapshot(state, scanned.tracks)

    def advance(self, merge: Callable[[TrafficState], TrafficState] | None = None) -> Snapshot:
        """SUMO's next 0.1 s (the caller has moved the ego), with the sweep over it. ``merge`` adds
        actors SUMO does not drive (scripted ones) to the state before it is scanned."""
        self.check_running()
        state = self.sim.step()
        state = merge(state) if merge is not None else state
        return self._snapshot(state, self.scanner.push(state, meshes=self.lidar).tracks)

    def check_running(self) -> None:
        """Raise ``RuntimeError`` unless this world's episode holds SUMO (call before any libsumo command)."""
        if self.sim is None:
            if self.preempted:
                raise RuntimeError(
                    "another simlidar env in this process started an episode, which ended this one (libsumo runs "
                    "one simulation per process): reset this env, or run envs in parallel with make_vector_env"
                )
            raise RuntimeError("no episode running: call begin() first")

    def end(self) -> None:
        """Stop the running episode, if any (SUMO closed; its inputs stay among the kept ones)."""
        global _running
        if self.sim is not None:
            self.sim.close()
            self.sim = None
        if _running is self:
            _running = None
        self.inputs = None

    def close(self) -> None:
        self.end()

    @property
    def ego_id(self) -> str:
        return self.scenario.ego.id

    # -- internals -----------------------------------------------------------------------------

    def _inputs_for(self, seed: int) -> SumoInputs:
        """The SUMO inputs of an episode of ``seed``: kept ones, or written now (the oldest kept go)."""
        # SUMO's own collision handling would take the parties out of the simulation: here the env
        # detects collisions itself (boxes), and SUMO only warns
        sumo = replace(self.scenario.sumo, collision_action="warn")
        episode = replace(self.scenario.with_seed(seed), network=NetworkFile(self.network), sumo=sumo)
        inputs = _inputs.pop(episode, None)
        if inputs is None or not inputs.config.is_file():
            inputs = build_inputs(episode, _parts_dir() / f"inputs-{next(_names)}")
            while len(_inputs) >= _KEPT_INPUTS:
                shutil.rmtree(_inputs.pop(next(iter(_inputs))).directory, ignore_errors=True)
        _inputs[episode] = inputs
        return inputs

    def _snapshot(self, state: TrafficState, tracks: np.ndarray) -> Snapshot:
        """The pushed ``state`` with the sweep that ended at it (the scanner's, as a dataset's frame has it)."""
        scan = self.lidar and state.ego is not None
        sweep = self.scanner.sweep(round(state.time / FRAME_PERIOD))[0] if scan else None
        return Snapshot(state, tracks, sweep)

    def _stop_lines(self, edges: tuple[str, ...], vclass: str) -> tuple[tuple[RouteLink, ...], np.ndarray]:
        """The route's junction links ahead of the ego, with where their stop lines lie along ``route``
        (found in route order, each after the last, so a route that passes a junction twice keeps both)."""
        links, at = [], []
        last = 0.0
        for link in route_links(edges, vclass, self.route.points):
            s, _ = self.route.project(np.array(link.stop_xy), last, behind=0.0, ahead=self.route.length)
            if s > last:  # (a stop line behind the ego's start is no longer on its route)
                links.append(link)
                at.append(s)
                last = s
        return tuple(links), np.array(at, np.float64)

    def _route_path(self, edges: tuple[str, ...], state: TrafficState) -> RoutePath:
        """The ego route's centre line: on each edge a lane the ego may use, joined through the junctions
        by SUMO's internal lanes (so the line turns where the lanes do, not across the corner)."""
        vclass = state.ego.vclass

        def usable(edge: str) -> list[str]:
            lanes = [f"{edge}_{i}" for i in range(libsumo.edge.getLaneNumber(edge))]
            ok = [
                lane for lane in lanes if not libsumo.lane.getAllowed(lane) or vclass in libsumo.lane.getAllowed(lane)
            ]
            return ok or lanes

        lane = usable(edges[0])[0]
        points = list(np.asarray(libsumo.lane.getShape(lane))[:, :2])
        for nxt in edges[1:]:
            # the link from this edge's usable lanes into the next edge, with the internal lanes it crosses
            link = None
            for candidate in [lane, *usable(lane.rsplit("_", 1)[0])]:
                found = [k for k in libsumo.lane.getLinks(candidate) if k[0].rsplit("_", 1)[0] == nxt]
                if found:
                    link = found[0]
                    break
            internal = link[4] if link is not None else ""
            while internal and internal.startswith(":"):
                points.extend(np.asarray(libsumo.lane.getShape(internal))[:, :2])
                follow = libsumo.lane.getLinks(internal)
                internal = follow[0][0] if follow and follow[0][0].startswith(":") else ""
            lane = link[0] if link is not None else usable(nxt)[0]
            points.extend(np.asarray(libsumo.lane.getShape(lane))[:, :2])
        path = RoutePath.from_points(np.asarray(points))
        # start the route at the ego: drop what lies behind its position on the first edge
        s0, _ = path.project(state.ego.center[:2], 0.0, behind=0.0, ahead=path.length)
        return RoutePath.from_points(np.vstack([path.point_at(s0), path.points[path.s > s0]]))
