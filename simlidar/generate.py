"""`simlidar generate`: a scenario into a labelled LiDAR dataset on disk (docs/dataset-format.md).

A dataset is split into sequences, each one SUMO run (libsumo: one per process) with its own
seed; sequences are split into shards of consecutive frames. Sequences run in parallel worker
processes. Every file is written whole or not at all, so a run killed at any moment is resumed
by running the same command again: finished shards are kept (SUMO is re-run from the start,
which is cheap, and the LiDAR skips their frames), and the result is byte for byte what an
uninterrupted run writes.
"""

from __future__ import annotations

import hashlib
import json
import math
import multiprocessing as mp
import os
from collections.abc import Callable
from dataclasses import dataclass, replace
from importlib import metadata
from pathlib import Path

import numpy as np

from . import __version__
from .dataset.format import (
    FORMAT_NAME,
    FORMAT_VERSION,
    MANIFEST,
    PAST_STEPS,
    sequence_dir,
    shard_name,
)
from .dataset.npzfile import NpzWriter
from .dataset.writer import FrameShardWriter
from .io import atomic_write, sha256_file
from .scenario import FRAME_PERIOD, FUTURE_HORIZON, Scenario
from .sensor import Effects, LidarSpec, load_spec, mount_pose

__all__ = [
    "GenerationError",
    "GenerationPlan",
    "SequencePlan",
    "finish_dataset",
    "generate",
    "make_plan",
    "manifest_for",
    "prepare_output",
    "run_sequence",
    "scenario_spec",
]

DEFAULT_FRAMES_PER_SHARD = 50
SEQUENCE_DONE = "sequence.json"


class GenerationError(ValueError):
    """A generation request that cannot be carried out; nothing has been written."""


@dataclass(frozen=True)
class SequencePlan:
    index: int
    seed: int  # the scenario seed of this sequence's SUMO run, world and sensor effects
    frames: int

    @property
    def directory(self) -> str:
        return sequence_dir(self.index)

    def shards(self, per_shard: int) -> list[tuple[int, int]]:
        """Frame ranges [a, b) of the sequence's shards."""
        return [(a, min(a + per_shard, self.frames)) for a in range(0, self.frames, per_shard)]


@dataclass(frozen=True)
class GenerationPlan:
    """Everything that determines a dataset's bytes."""

    scenario: Scenario
    scenario_text: str
    seed: int
    frames: int
    frames_per_sequence: int
    frames_per_shard: int
    sequences: tuple[SequencePlan, ...]
    ideal: bool = False  # sensor effects off: exact geometry (simlidar.sensor.Effects.ideal)
    sensor: LidarSpec | None = None  # `generate --sensor`: replaces the scenario's sensor (None: the scenario's)

    @property
    def spec(self) -> LidarSpec:
        """The sensor every sequence is swept with."""
        return self.sensor if self.sensor is not None else scenario_spec(self.scenario)

    def as_dict(self) -> dict:
        """The plan as the manifest records it (also how a resumed run checks it is the same run)."""
        spec = self.spec
        return {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "scenario": {
                "name": self.scenario.name,
                "file": "scenario.toml",
                "sha256": hashlib.sha256(self.scenario_text.encode()).hexdigest(),
            },
            "seed": self.seed,
            "frames": self.frames,
            "frames_per_sequence": self.frames_per_sequence,
            "frames_per_shard": self.frames_per_shard,
            "effects": "ideal" if self.ideal else "sensor",
            "frame_period": FRAME_PERIOD,
            "roi": self.scenario.roi,
            "sensor": spec_to_dict(spec),
            "sensor_from": "scenario" if self.sensor is None else "--sensor",
            "sequences": [{"index": s.index, "seed": s.seed, "frames": s.frames} for s in self.sequences],
            "software": software_versions(),
        }


def software_versions() -> dict[str, str]:
    """Versions of what shapes the bytes (no host names or times: files stay reproducible)."""
    out = {"simlidar": __version__}
    for dist in ("numpy", "embreex", "trimesh", "numba", "blosc2", "eclipse-sumo", "libsumo"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "absent"
    return out


def scenario_spec(scenario: Scenario, sensor: str | Path | None = None) -> LidarSpec:
    """The scenario's sensor: its preset (or ``sensor``, a preset name or spec file in its place),
    with the scenario's mounting where it gives one."""
    spec = load_spec(scenario.sensor.preset if sensor is None else sensor)
    mount = scenario.sensor.mount
    if mount.xyz is not None or mount.rpy is not None:
        xyz = mount.xyz if mount.xyz is not None else tuple(spec.mount[:3, 3])
        rpy = mount.rpy if mount.rpy is not None else (0.0, 0.0, 0.0)
        spec = spec.with_overrides(mount=mount_pose(xyz, rpy))
    return spec


def spec_to_dict(spec: LidarSpec) -> dict:
    """A spec as plain JSON values (radians, metres); LidarSpec(**d) rebuilds it exactly."""
    return {
        "name": spec.name,
        "description": spec.description,
        "elevation": spec.elevation.tolist(),
        "azimuth_offset": spec.azimuth_offset.tolist(),
        "columns": spec.columns,
        "rotation_hz": spec.rotation_hz,
        "min_range": spec.min_range,
        "max_range": spec.max_range,
        "range_noise_std": spec.range_noise_std,
        "drop_probability": spec.drop_probability,
        "range_at_10pct": spec.range_at_10pct,
        "attenuation": spec.attenuation,
        "mount": spec.mount.tolist(),
    }


def make_plan(
    scenario: Scenario,
    scenario_text: str,
    frames: int | None = None,
    seed: int | None = None,
    frames_per_sequence: int | None = None,
    frames_per_shard: int = DEFAULT_FRAMES_PER_SHARD,
    ideal: bool = False,
    sensor: str | Path | None = None,
) -> GenerationPlan:
    """Split a request into sequences: each as long as the scenario's duration (or ``frames_per_sequence``).

    Sequence seeds come from one ``numpy.random.SeedSequence(seed)``, so they never depend on
    the number of workers. ``sensor`` (a preset name or spec file) replaces the scenario's sensor;
    the spec itself goes into the plan, so workers never need the file.
    """
    per_scenario = round(scenario.duration / FRAME_PERIOD)
    per_seq = frames_per_sequence or per_scenario
    total = frames if frames is not None else per_scenario
    base = scenario.seed if seed is None else seed
    for name, value in (
        ("--frames", total),
        ("--frames-per-sequence", per_seq),
        ("--frames-per-shard", frames_per_shard),
    ):
        if not isinstance(value, int) or value < 1:
            raise GenerationError(f"{name} must be a positive integer, got {value!r}")
    if not isinstance(base, int) or not 0 <= base < 2**31:
        raise GenerationError(f"--seed must be an integer in [0, 2**31), got {base!r}")
    count = math.ceil(total / per_seq)
    children = np.random.SeedSequence(base).spawn(count)
    sequences = tuple(
        SequencePlan(i, int(child.generate_state(1)[0] % 2**31), min(per_seq, total - i * per_seq))
        for i, child in enumerate(children)
    )
    spec = None if sensor is None else scenario_spec(scenario, sensor)
    return GenerationPlan(scenario, scenario_text, base, total, per_seq, frames_per_shard, sequences, ideal, spec)


# -- one sequence, in a worker process ---------------------------------------------------------------------


def _write_json(path: Path, data) -> None:
    with atomic_write(path) as f:
        f.write((json.dumps(data, indent=2, sort_keys=True) + "\n").encode())


class _SequenceRun:
    """One sequence: its SUMO run, world, LiDAR and assets, frame by frame."""

    def __init__(self, out: Path, plan: GenerationPlan, index: int, threads: int, cache_dir: Path | None):
        from .actor_meshes import ActorMeshes
        from .labels import StateWindow, TrackRegistry
        from .lidar import SpinningLidar
        from .traffic import SumoInputs, build_inputs
        from .world import load_map_layers, load_static_world

        self.plan = plan
        self.seq = seq = plan.sequences[index]
        self.dir = out / seq.directory
        self.dir.mkdir(parents=True, exist_ok=True)
        self.scenario = replace(plan.scenario.with_seed(seq.seed), duration=seq.frames * FRAME_PERIOD)
        self.spec = plan.spec
        sumo_dir = self.dir / "sumo"
        if (sumo_dir / "inputs.json").is_file():
            self.inputs = SumoInputs.read(sumo_dir)
        else:
            self.inputs = build_inputs(self.scenario, sumo_dir)
        world = load_static_world(self.inputs.network, seed=seq.seed, cache_dir=cache_dir)
        map_path = self.dir / "map.npz"
        if not map_path.is_file():
            layers = load_map_layers(self.inputs.network, cache_dir=cache_dir)
            with atomic_write(map_path) as f, NpzWriter(f) as npz:
                for key, value in sorted(layers.to_arrays().items()):
                    npz.add(key, value)
        self.lidar = SpinningLidar(self.spec, world.mesh, threads=threads)
        self.actors_of = ActorMeshes(self.lidar, self.scenario.vtypes, salt=self.scenario.name, cache_dir=cache_dir)
        self.window = StateWindow(TrackRegistry())
        self.per_state: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def _near(self, state) -> np.ndarray:
        """(N,) bool: the actors the LiDAR can reach (their meshes are needed), none without an ego."""
        if state.ego is None:
            return np.zeros(len(state), bool)
        return np.linalg.norm(state.center[:, :2] - state.ego.center[:2], axis=1) <= self.spec.max_range + 20.0

    def frame(self, step: int, k: int) -> dict[str, np.ndarray]:
        """The arrays of frame ``k`` (SUMO step ``step``); the ego must be on the road then."""
        from .geometry import interpolate
        from .labels import frame_labels
        from .lidar import ActorPoses, sweep_motion

        spec = self.spec
        entry = self.window.get(step)
        before = self.window.get(step - 1)
        state = entry.state
        ego = state.ego
        # The sweep spans the last `period` seconds before the frame: poses there by interpolation.
        back = 1.0 - spec.period / FRAME_PERIOD
        ego_start = ego.pose
        if before is not None and before.state.ego is not None and not ego.jumped:
            ego_start = interpolate(before.state.ego.pose, ego.pose, back)
        index, sizes, poses = self.per_state[step]
        start = poses.copy()
        if before is not None:
            rows = before.rows_of(entry.tracks)
            seen = (rows >= 0) & ~state.jumped
            start[seen] = interpolate(self.per_state[step - 1][2][rows[seen]], poses[seen], back)
        near = np.flatnonzero(self._near(state))
        actors = ActorPoses(index[near], entry.tracks[near], start[near], poses[near])
        s0, s1 = spec.sensor_pose(ego_start), spec.sensor_pose(ego.pose)
        rng = np.random.default_rng([self.seq.seed, k])
        effects = Effects.ideal() if self.plan.ideal else Effects()
        sweep = self.lidar.sweep(s0, s1, state.time, actors, effects=effects, rng=rng)
        labels = frame_labels(self.window, step, s1, self.scenario.roi, sizes, sweep.instance)
        arrays = {
            "timestamp": np.float64(state.time),
            "ego_pose": s1,
            "range": sweep.range,
            "intensity": sweep.intensity,
            "xyz": sweep.xyz,
            "valid": sweep.valid,
            "label": sweep.label,
            "instance": sweep.instance,
            "velocity": sweep.velocity,
            "sensor_motion": sweep_motion(s0, s1),
        }
        arrays.update(labels.arrays())
        return arrays

    def run(self, report: Callable[[int], None]) -> None:
        from .traffic import TrafficSim, events_to_json

        seq, per_shard = self.seq, self.plan.frames_per_shard
        shards = seq.shards(per_shard)
        for stale in self.dir.glob(".*.tmp"):  # what a killed run was writing
            stale.unlink()
        todo = {i for i in range(len(shards)) if not (self.dir / shard_name(i)).is_file()}
        report(sum(b - a for i, (a, b) in enumerate(shards) if i not in todo))
        first_step = round(self.scenario.warmup / FRAME_PERIOD) + 1  # frames at warmup + 0.1 ... end_time
        ahead = round(FUTURE_HORIZON / FRAME_PERIOD)
        writer = None
        frames = 0
        try:
            with TrafficSim(self.inputs) as sim:
                for state in sim.states(until=self.scenario.end_time + FUTURE_HORIZON):
                    step = self.window.push(state)
                    # Every state is read out, also for shards already on disk: walking poses accumulate.
                    self.per_state[step] = self.actors_of(state, self._near(state))
                    self.per_state.pop(step - PAST_STEPS - 1 - ahead, None)
                    k = step - ahead - first_step  # the frame whose future is now complete
                    if not 0 <= k < seq.frames:
                        continue
                    if self.window.get(step - ahead).state.ego is None:
                        break  # the ego is not on the road: the sequence ends here
                    frames += 1
                    shard, slot = divmod(k, per_shard)
                    if shard not in todo:
                        continue  # on disk already
                    if writer is None:
                        writer = FrameShardWriter(self.dir / shard_name(shard), self.spec)
                    writer.add(self.frame(step - ahead, k))
                    report(1)
                    if slot == shards[shard][1] - shards[shard][0] - 1:
                        writer.commit()
                        writer = None
                events = sim.events
            if writer is not None:  # the ego left mid-shard: the shard ends where the sequence does
                writer.commit()
                writer = None
        finally:
            if writer is not None:
                writer.abort()
        with atomic_write(self.dir / "events.json") as f:
            f.write(events_to_json(events).encode())
        _write_json(self.dir / SEQUENCE_DONE, {"index": seq.index, "frames": frames})


def run_sequence(
    out: Path, plan: GenerationPlan, index: int, threads: int, cache_dir: Path | None, report: Callable[[int], None]
) -> None:
    """Generate (or finish) one sequence's files; ``report(n)`` is told of frames done."""
    seq = plan.sequences[index]
    if (out / seq.directory / SEQUENCE_DONE).is_file():
        report(seq.frames)
        return
    _SequenceRun(out, plan, index, threads, cache_dir).run(report)


# -- the whole dataset -------------------------------------------------------------------------------------


def _worker(args) -> int:
    out, plan, index, threads, cache_dir, queue = args
    run_sequence(Path(out), plan, index, threads, cache_dir, lambda n: queue.put(n))
    return index


def prepare_output(out: Path, plan: GenerationPlan) -> dict | None:
    """Make ``out`` ready for ``plan``'s sequences: the finished manifest if it is done already, else None.

    An empty or missing ``out`` gets ``plan.json`` and ``scenario.toml``; one that holds this same
    run unfinished is resumed; one that holds anything else is refused (GenerationError).
    """
    out = Path(out)
    manifest_path = out / MANIFEST
    wanted = plan.as_dict()
    if out.exists() and any(out.iterdir()):
        done = _read_json(manifest_path) if manifest_path.is_file() else _read_json(out / "plan.json")
        if done is None:
            raise GenerationError(f"{out} is not empty and holds no simlidar dataset: choose another --out")
        if done.get("format") == FORMAT_NAME and done.get("version") != FORMAT_VERSION:
            raise GenerationError(
                f"{out} holds a format-v{done.get('version')} dataset of an earlier simlidar: it reads as it is "
                f"(simlidar.dataset.open), but this release writes v{FORMAT_VERSION} and cannot resume or extend it; "
                "use another --out"
            )
        mine = {k: v for k, v in done.items() if k not in _WRITTEN_KEYS}
        if mine != wanted:
            diff = sorted(k for k in set(mine) | set(wanted) if mine.get(k) != wanted.get(k))
            raise GenerationError(
                f"{out} holds a different dataset (differs in: {', '.join(diff)}): use another --out, or remove it"
            )
        if done.get("complete"):
            return done
    out.mkdir(parents=True, exist_ok=True)
    _write_json(out / "plan.json", wanted)
    scenario_file = out / "scenario.toml"
    if not scenario_file.is_file():
        with atomic_write(scenario_file) as f:
            f.write(plan.scenario_text.encode())
    return None


def generate(
    out: Path,
    plan: GenerationPlan,
    workers: int = 1,
    cache_dir: Path | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict:
    """Write (or finish) the dataset of ``plan`` in ``out``; returns the manifest.

    ``progress(n)`` is called as frames get done (including ones found done on disk).
    """
    out = Path(out)
    report = progress or (lambda n: None)
    done = prepare_output(out, plan)
    if done is not None:
        report(plan.frames)
        return done
    workers = max(1, min(workers, len(plan.sequences)))
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    threads = max(1, cpus // workers)
    if workers == 1:
        for seq in plan.sequences:
            run_sequence(out, plan, seq.index, threads, cache_dir, report)
    else:
        ctx = mp.get_context("spawn")  # libsumo and thread pools do not survive fork
        with ctx.Manager() as manager:
            queue = manager.Queue()
            with ctx.Pool(workers, maxtasksperchild=1) as pool:
                jobs = [(str(out), plan, s.index, threads, cache_dir, queue) for s in plan.sequences]
                pending = pool.map_async(_worker, jobs)
                while not pending.ready() or not queue.empty():
                    try:
                        report(queue.get(timeout=0.2))
                    except Exception:  # queue.Empty from the manager's proxy
                        pass
                pending.get()
    return finish_dataset(out, plan)


_WRITTEN_KEYS = ("files", "complete", "frames_written")  # what the manifest adds to the plan


def manifest_for(plan: GenerationPlan, frames_written: list[int], files: dict[str, str]) -> dict:
    """The finished dataset's manifest: the plan, the frames each sequence has, every file's sha256."""
    manifest = dict(plan.as_dict())
    manifest["frames_written"] = list(frames_written)  # per sequence: fewer than planned where the ego left
    manifest["files"] = dict(sorted(files.items()))
    manifest["complete"] = True
    return manifest


def finish_dataset(out: Path, plan: GenerationPlan) -> dict:
    """Write the manifest once every sequence of ``plan`` is done in ``out``; returns it."""
    files = {}
    frames = []
    for seq in plan.sequences:
        seq_dir = out / seq.directory
        frames.append(_read_json(seq_dir / SEQUENCE_DONE)["frames"])
        for path in sorted(p for p in seq_dir.rglob("*") if p.is_file() and p.name != SEQUENCE_DONE):
            files[path.relative_to(out).as_posix()] = sha256_file(path)
    files["scenario.toml"] = sha256_file(out / "scenario.toml")
    manifest = manifest_for(plan, frames, files)
    _write_json(out / MANIFEST, manifest)
    (out / "plan.json").unlink(missing_ok=True)
    for seq in plan.sequences:
        (out / seq.directory / SEQUENCE_DONE).unlink(missing_ok=True)
    return manifest


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None
