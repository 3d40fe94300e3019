"""Traffic states into sweeps and frames: the one scan step of datasets and closed-loop environments.

``simlidar generate`` and :mod:`simlidar.envs` both scan through a :class:`Scanner`, so a change to
the sensor (its effects, the rolling shutter, which actors get meshes, the random stream) reaches
datasets and closed-loop observations alike: a closed-loop episode whose ego SUMO drives gives, sweep
for sweep, the very bytes of the dataset of the same scenario and seed (tests/simlidar/test_scan.py).

Per 0.1 s state, in order: :meth:`Scanner.push` gives it track ids and reads out the actors' meshes
(only for actors in the LiDAR's reach, though every actor's walking or pedalling phase advances);
:meth:`Scanner.sweep` scans the rotation that ended at a pushed step, the sensor and every actor
interpolated between that step's state and the one before (the rolling shutter);
:meth:`Scanner.frame` adds the labels, as the dataset's frame arrays (once the step's future is in).

With the sensor's ``ego_body`` on ("drop" or "keep"), the ego's own mesh (the asset its vType and size
give, as any actor's) occludes the sweep: cast once per ego asset in the sensor frame, where it is
static (simlidar.sensor.body); a frame then carries its self-returns mask (``self_return``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .actor_meshes import ActorMeshes
from .geometry import interpolate, invert, make_pose
from .labels import StateWindow, TrackRegistry, frame_labels
from .lidar import ActorPoses, SpinningLidar, sweep_motion
from .mesh import LabelledMesh
from .scenario import FRAME_PERIOD, FUTURE_HORIZON, Scenario
from .schema import FUTURE_STEPS, PAST_STEPS, SWEEP_NAMES
from .sensor import Effects, LidarSpec, load_spec, mount_pose
from .sensor.body import EgoBody
from .sensor.weather import Weather
from .sweep import SECOND_RETURN_FIELDS, Sweep
from .traffic import EgoState, TrafficState

__all__ = ["REACH_MARGIN_M", "ScannedStep", "Scanner", "first_frame_step", "sensor_for"]

# Actors whose box centre is farther than max_range + this from the ego get no mesh: no part of any
# shipped actor (the longest is 18 m) can then be within range, and a walker far away needs no gait.
REACH_MARGIN_M = 20.0


def sensor_for(scenario: Scenario, sensor: str | Path | None = None) -> LidarSpec:
    """The scenario's sensor: its preset (or ``sensor``, a preset name or spec file in its place),
    with the scenario's mounting where it gives one (its position, its rotation or both; what it
    leaves out stays the preset's)."""
    spec = load_spec(scenario.sensor.preset if sensor is None else sensor)
    mount = scenario.sensor.mount
    if mount.xyz is not None or mount.rpy is not None:
        pose = spec.mount.copy()
        if mount.rpy is not None:
            pose[:3, :3] = mount_pose((0.0, 0.0, 0.0), mount.rpy)[:3, :3]
        if mount.xyz is not None:
            pose[:3, 3] = mount.xyz
        spec = spec.with_overrides(mount=pose)
    return spec


def first_frame_step(warmup: float) -> int:
    """The SUMO step (round(t / 0.1)) of a sequence's first frame: the first after the warm-up."""
    return round(warmup / FRAME_PERIOD) + 1


@dataclass(frozen=True, eq=False)
class ScannedStep:
    """What :meth:`Scanner.push` made of one state: its step number, track ids (N,) of its actors,
    and the actors' LiDAR asset (N,) (-1 out of reach), label box size (N, 3) and pose (N, 4, 4)."""

    step: int
    tracks: np.ndarray
    asset: np.ndarray
    size: np.ndarray
    pose: np.ndarray
    near: np.ndarray  # (N,) bool, in the LiDAR's reach


class Scanner:
    """A scenario world's LiDAR and actor meshes, and the window of states a frame needs.

    spec:    the sensor; static: the static world's mesh (world coordinates; its BVH is built here once).
    scenario: gives the actors' vTypes, the mesh variants' salt (its name) and the labels' ROI.
    ideal:   sensor effects off (exact geometry, simlidar.sensor.Effects.ideal).
    weather: fog, rain or snow (simlidar.sensor.weather); default: the scenario's.
    threads: threads per sweep (results never depend on it); cache_dir: where built assets are kept.

    Call :meth:`begin` before each sequence (or episode), then :meth:`push` every 0.1 s state from the
    simulation's start, in order: walking phases count the distance travelled from an actor's first state.
    """

    def __init__(
        self,
        spec: LidarSpec,
        static: LabelledMesh,
        scenario: Scenario,
        *,
        ideal: bool = False,
        threads: int = 1,
        cache_dir: str | Path | None = None,
        weather: Weather | None = None,
    ) -> None:
        self.spec = spec
        self.weather = scenario.weather if weather is None else weather
        self.roi = scenario.roi
        self.effects = Effects.ideal() if ideal else Effects()
        self.lidar = SpinningLidar(spec, static, threads=threads)
        self.meshes = ActorMeshes(self.lidar, scenario.all_vtypes, salt=scenario.name, cache_dir=cache_dir)
        self.fine_types = {m.vtype.name: fine for fine, members in scenario.fleet for m in members}
        self._bodies: dict[tuple, EgoBody] = {}  # (id of the ego's asset, its height, the mount) -> its hits
        self.begin(scenario.seed, scenario.warmup)

    def set_static(self, static: LabelledMesh) -> None:
        """Scan another static world (a new sequence's); assets and their BVHs stay."""
        self.lidar.set_static(static)

    def begin(self, seed: int, warmup: float, mount: np.ndarray | None = None) -> None:
        """Start a sequence: ``seed`` keys the sensor effects' random stream; frame 0 is the first step
        after ``warmup``; ``mount`` is this sequence's sensor -> vehicle pose (a mixture's drawn height;
        None: the spec's as made). Actors and tracks are forgotten; assets are kept."""
        self.spec = self.lidar.spec  # the LiDAR casts in the sensor frame: it never reads the mount
        if mount is not None:
            self.spec = self.spec.with_overrides(mount=np.asarray(mount, dtype=np.float64))
        self.seed = int(seed)
        self.first_step = first_frame_step(warmup)
        self.window = StateWindow(TrackRegistry(), period=FRAME_PERIOD)
        self.meshes.new_sequence()
        self._steps: dict[int, ScannedStep] = {}

    def in_reach(self, state: TrafficState) -> np.ndarray:
        """(N,) bool: the actors the LiDAR can reach (their meshes are needed); none without an ego."""
        if state.ego is None or not len(state):
            return np.zeros(len(state), bool)
        reach = self.spec.max_range + REACH_MARGIN_M
        return np.linalg.norm(state.center[:, :2] - state.ego.center[:2], axis=1) <= reach

    def push(self, state: TrafficState, meshes: bool = True) -> ScannedStep:
        """Take the next 0.1 s state (every one from the simulation's start, in order). ``meshes=False``
        keeps its tracks and no actor meshes: for a sensor that will not sweep it (an env without LiDAR)."""
        step = self.window.push(state)
        near = self.in_reach(state) if meshes else np.zeros(len(state), bool)
        asset, size, pose = self.meshes(state, near)
        scanned = ScannedStep(step, self.window.get(step).tracks, asset, size, pose, near)
        self._steps[step] = scanned
        self._steps.pop(step - PAST_STEPS - 1 - FUTURE_STEPS, None)  # what the window has let go
        return scanned

    def frame_index(self, step: int) -> int:
        """The frame number of a step within its sequence (0 at :func:`first_frame_step`)."""
        return step - self.first_step

    def ego_body(self, ego: EgoState) -> EgoBody | None:
        """The ego's body as the pixels' rays meet it (None where the sensor's ``ego_body`` is "off"):
        cast the first time this ego asset is seen (a new sequence's ego may differ), then kept."""
        if self.spec.ego_body == "off":
            return None
        asset = self.meshes.ego_asset(ego)
        key = (id(asset), float(ego.size[2]), self.spec.mount.tobytes())
        body = self._bodies.get(key)
        if body is None:
            if len(self._bodies) >= 16:  # a long-lived scanner that met many egos keeps the recent ones
                self._bodies.pop(next(iter(self._bodies)))
            # the asset's origin is its box centre, half its height above the vehicle frame's (EgoState.pose)
            to_sensor = invert(self.spec.mount) @ make_pose(np.eye(3), [0.0, 0.0, float(ego.size[2]) / 2.0])
            body = self._bodies[key] = self.lidar.ego_body(asset.mesh, to_sensor, keep=self.spec.ego_body == "keep")
        return body

    def sweep(self, step: int) -> tuple[Sweep, np.ndarray]:
        """The rotation that ended at pushed step ``step`` (from a step on or after the first frame's),
        and the sensor's motion over it (6,) (:func:`simlidar.lidar.sweep_motion`). The ego must be on
        the road at ``step``."""
        sweep, motion, _ = self.scan(step)
        return sweep, motion

    def scan(self, step: int) -> tuple[Sweep, np.ndarray, np.ndarray | None]:
        """:meth:`sweep`, and its self-returns (H, W) bool: the pixels the ego's body blocked (None where
        the sensor's ``ego_body`` is "off")."""
        k = self.frame_index(step)
        if k < 0:
            raise ValueError(f"step {step} comes before the sequence's first frame (step {self.first_step})")
        entry, before = self.window.get(step), self.window.get(step - 1)
        scanned = self._steps[step]
        ego = entry.state.ego
        if ego is None:
            raise ValueError(f"step {step}: the ego is not on the road, there is no sensor to sweep")
        # The sweep spans the last `period` seconds before the step: poses there by interpolation.
        back = 1.0 - self.spec.period / FRAME_PERIOD
        ego_start = ego.pose
        if before is not None and before.state.ego is not None and not ego.jumped:
            ego_start = interpolate(before.state.ego.pose, ego.pose, back)
        near = np.flatnonzero(scanned.near)
        end = scanned.pose[near]
        start = end.copy()
        if before is not None:
            rows = before.rows_of(scanned.tracks[near])
            seen = (rows >= 0) & ~entry.state.jumped[near]
            start[seen] = interpolate(self._steps[step - 1].pose[rows[seen]], end[seen], back)
        actors = ActorPoses(scanned.asset[near], scanned.tracks[near], start, end)
        s0, s1 = self.spec.sensor_pose(ego_start), self.spec.sensor_pose(ego.pose)
        rng = np.random.default_rng([self.seed, k])
        sweep, self_return = self.lidar.sweep_with_body(
            s0, s1, entry.state.time, actors, self.effects, rng, self.weather, body=self.ego_body(ego)
        )
        return sweep, sweep_motion(s0, s1), self_return

    def frame(self, step: int) -> dict[str, np.ndarray]:
        """The dataset arrays of the frame at pushed step ``step``: its sweep and its labels
        (the states up to ``FUTURE_HORIZON`` after it must have been pushed)."""
        if self.window.get(step + round(FUTURE_HORIZON / FRAME_PERIOD)) is None:
            raise ValueError(f"step {step}: its future is not pushed yet")
        sweep, motion, self_return = self.scan(step)
        # Boxes are labelled upright in the sensor's level frame (docs/conventions.md); the points stay as fired.
        label_pose = sweep.pose @ invert(self.spec.level) if self.spec.tilted else sweep.pose
        labels = frame_labels(
            self.window, step, label_pose, self.roi, self._steps[step].size, sweep.instance, self.fine_types
        )
        # the schema's frame arrays (simlidar.schema): the frame's own, the sweep's, the labels'
        arrays = {"timestamp": np.float64(sweep.timestamp), "ego_pose": sweep.pose, "sensor_motion": motion}
        arrays.update({name: getattr(sweep, name) for name in SWEEP_NAMES})
        if sweep.second is not None:  # a dual-return sensor's (simlidar.schema.SECOND_RETURN)
            arrays.update({f"{name}2": getattr(sweep.second, name) for name in SECOND_RETURN_FIELDS})
        if self_return is not None:  # the ego's body is in the scene (simlidar.schema.EGO_BODY)
            arrays["self_return"] = self_return
        arrays.update(labels.arrays())
        return arrays
