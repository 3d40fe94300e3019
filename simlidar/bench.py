"""`simlidar bench`: the engine's sweeps per second against raw Embree on the same rays.

A synthetic city (ground and blocks of buildings, a few thousand triangles) with moving actors
(about 1,000 triangles each) driving along its streets, seen from an ego that drives and turns.
End to end means everything `SpinningLidar.sweep` does (rays at firing times, static and actor
casts, merge, effects, outputs). The raw figure casts the very same rays, with the same number
of threads, against one BVH that merges the city and the actors at their sweep-end poses, built
beforehand and not timed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .assets import make_asset
from .geometry import invert, make_pose, pose_from_xyz_yaw
from .lidar import ActorPoses, SpinningLidar
from .mesh import LabelledMesh
from .raycast import RayCaster, default_threads
from .scenes import BLOCK, EXTENT, synthetic_city
from .sensor import Effects, LidarSpec
from .sensor.body import EgoBody
from .sensor.weather import Weather

__all__ = [
    "RETURN_VARIANTS",
    "BenchResult",
    "run_bench",
    "run_ego_body_bench",
    "run_returns_bench",
    "run_weather_bench",
]


@dataclass(frozen=True)
class BenchResult:
    sensor: str
    rays: int
    actors: int
    sweeps_per_s: float
    raw_sweeps_per_s: float
    threads: int

    @property
    def ratio(self) -> float:
        return self.sweeps_per_s / self.raw_sweeps_per_s

    def as_dict(self) -> dict:
        return {
            "sensor": self.sensor,
            "rays": self.rays,
            "actors": self.actors,
            "sweeps_per_s": round(self.sweeps_per_s, 2),
            "raw_sweeps_per_s": round(self.raw_sweeps_per_s, 2),
            "ratio": round(self.ratio, 3),
            "threads": self.threads,
        }


def _actor_asset() -> LabelledMesh:
    """A car-sized body of about 1,000 triangles."""
    return make_asset("car", 4.6, 1.9, 1.5).mesh


def _street_traffic(rng: np.random.Generator, count: int, around: np.ndarray):
    """Actors on street centre lines near ``around``: start poses, headings, speeds, yaw rates."""
    centres = np.arange(-EXTENT, EXTENT + 1, BLOCK)  # street centre lines lie on the block edges
    along_x = rng.random(count) < 0.5
    line = rng.choice(centres[np.abs(centres) < 100], count)
    pos = rng.uniform(-90, 90, count)
    lane = rng.choice([-2.0, 2.0], count)
    x = np.where(along_x, around[0] + pos, line + lane)
    y = np.where(along_x, line + lane, around[1] + pos)
    heading = np.where(along_x, 0.0, np.pi / 2) + np.where(lane > 0, np.pi, 0.0)
    speed = rng.uniform(0, 15, count)
    yaw_rate = np.where(rng.random(count) < 0.2, rng.uniform(-0.5, 0.5, count), 0.0)
    return x, y, heading, speed, yaw_rate


def _bench_scene(spec: LidarSpec, sweeps: int, actors: int, threads: int, seed: int):
    """The city, its actor asset, the LiDAR and ``sweeps`` frames (sensor start, end, time, actors)."""
    rng = np.random.default_rng(seed)
    city = synthetic_city(seed)
    asset = _actor_asset()
    lidar = SpinningLidar(spec, city, [asset], threads=threads)
    x, y, heading, speed, yaw_rate = _street_traffic(rng, actors, np.zeros(2))
    z = -asset.bounds()[0, 2]  # wheels on the ground

    def actor_poses(t: float) -> np.ndarray:
        yaw = heading + yaw_rate * t
        return pose_from_xyz_yaw(x + speed * np.cos(yaw) * t, y + speed * np.sin(yaw) * t, np.full(actors, z), yaw)

    def ego_pose(t: float) -> np.ndarray:
        return spec.sensor_pose(pose_from_xyz_yaw(-6.0 + 10.0 * t, -2.0, 0.0, 0.1 * t))

    period = spec.period
    times = 1.0 + period * np.arange(sweeps)
    ids = np.arange(1, actors + 1)
    frames = [
        (
            ego_pose(t - period),
            ego_pose(t),
            t,
            ActorPoses(np.zeros(actors), ids, actor_poses(t - period), actor_poses(t)),
        )
        for t in times
    ]
    return city, asset, lidar, frames


def run_bench(spec: LidarSpec, sweeps: int = 20, actors: int = 100, threads: int | None = None, seed: int = 0):
    """Time ``sweeps`` sweeps end to end and their rays raw; returns a :class:`BenchResult`."""
    threads = threads or default_threads()
    city, asset, lidar, frames = _bench_scene(spec, sweeps, actors, threads, seed)
    # Raw: the same rays against one merged BVH per sweep (city + actors at their end poses), built now.
    raw_casters = [
        RayCaster(
            LabelledMesh.concatenate([city] + [asset.transformed(p) for p in act.pose_end]),
            lidar.static.origin,
            threads,
        )
        for _, _, _, act in frames
    ]
    effects = Effects()
    lidar.sweep(*frames[0], effects=effects, rng=0)  # warm-up: compiled kernels, thread pool
    # Engine and raw alternate sweep by sweep, so that whatever else the machine does hits both alike.
    engine_s, raw_s = [], []
    for i, ((s0, s1, t, act), caster) in enumerate(zip(frames, raw_casters, strict=True)):
        start = time.perf_counter()
        lidar.sweep(s0, s1, t, act, effects=effects, rng=i)
        engine_s.append(time.perf_counter() - start)
        origins, dirs = lidar.rays(s0, s1)
        start = time.perf_counter()
        caster.cast(origins, dirs, lidar._cast_range)
        raw_s.append(time.perf_counter() - start)
    return BenchResult(
        sensor=spec.name,
        rays=spec.rows * spec.columns,
        actors=actors,
        sweeps_per_s=1.0 / float(np.median(engine_s)),
        raw_sweeps_per_s=1.0 / float(np.median(raw_s)),
        threads=threads,
    )


def run_weather_bench(
    spec: LidarSpec,
    weathers: list[Weather],
    sweeps: int = 20,
    actors: int = 100,
    threads: int | None = None,
    seed: int = 0,
) -> list[dict]:
    """Each weather's median seconds per sweep and its ratio to clear, in one run on the bench's scene.

    Clear and every weather sweep the same frames in turn, frame by frame (one LiDAR; each weather's
    tables are built in the warm-up, once), so whatever else the machine does hits them alike.
    """
    threads = threads or default_threads()
    _, _, lidar, frames = _bench_scene(spec, sweeps, actors, threads, seed)
    kinds = [Weather(), *weathers]
    medians = _interleaved_medians([(lidar, weather, None) for weather in kinds], frames)
    return [
        _cost_row(spec, actors, threads, "weather", str(weather), median, medians[0], "ratio_to_clear")
        for weather, median in zip(kinds, medians, strict=True)
    ]


def _interleaved_medians(sweepers: list[tuple[SpinningLidar, Weather | None, EgoBody | None]], frames) -> list[float]:
    """Each (LiDAR, weather, ego body)'s median seconds per sweep over ``frames``: one warm-up sweep each
    (compiled kernels, thread pool, the weather's tables), then all of them in turn frame by frame, so
    whatever else the machine does hits them alike."""
    for lidar, weather, body in sweepers:
        lidar.sweep_with_body(*frames[0], rng=0, weather=weather, body=body)
    seconds: list[list[float]] = [[] for _ in sweepers]
    for i, (s0, s1, t, act) in enumerate(frames):
        for k, (lidar, weather, body) in enumerate(sweepers):
            start = time.perf_counter()
            lidar.sweep_with_body(s0, s1, t, act, rng=i, weather=weather, body=body)
            seconds[k].append(time.perf_counter() - start)
    return [float(np.median(x)) for x in seconds]


def _cost_row(spec: LidarSpec, actors: int, threads: int, key: str, label: str, median: float, base: float,
              ratio_key: str) -> dict:  # fmt: skip
    """One row of the ``--weather`` / ``--returns`` benches: a variant's ms per sweep and its ratio to ``base``."""
    return {
        "sensor": spec.name,
        key: label,
        "rays": spec.rows * spec.columns,
        "actors": actors,
        "ms_per_sweep": round(1e3 * median, 2),
        ratio_key: round(median / base, 3),
        "threads": threads,
    }


RETURN_VARIANTS = (
    ("today", {}, None),
    ("footprint adaptive", {"footprint": "adaptive"}, None),
    ("dual", {"returns": "dual"}, None),
    ("dual + footprint", {"returns": "dual", "footprint": "adaptive"}, None),
    ("dual + footprint + fog:50", {"returns": "dual", "footprint": "adaptive"}, Weather("fog", visibility_m=50.0)),
)


def run_returns_bench(
    spec: LidarSpec, sweeps: int = 20, actors: int = 100, threads: int | None = None, seed: int = 0
) -> list[dict]:
    """Each return mode / footprint (``RETURN_VARIANTS``) against today's sweep, in one run on the bench's
    scene: one LiDAR per variant over the same city and actors, sweeping the same frames in turn."""
    threads = threads or default_threads()
    city, asset, base, frames = _bench_scene(spec, sweeps, actors, threads, seed)
    lidars = [base] + [
        SpinningLidar(spec.with_overrides(**kw), city, [asset], threads=threads) for _, kw, _ in RETURN_VARIANTS[1:]
    ]
    medians = _interleaved_medians(
        [(lidar, w, None) for lidar, (_, _, w) in zip(lidars, RETURN_VARIANTS, strict=True)], frames
    )
    return [
        _cost_row(spec, actors, threads, "variant", name, median, medians[0], "ratio_to_today")
        for (name, _, _), median in zip(RETURN_VARIANTS, medians, strict=True)
    ]


def run_ego_body_bench(
    spec: LidarSpec, sweeps: int = 20, actors: int = 100, threads: int | None = None, seed: int = 0
) -> list[dict]:
    """The ego's body (the bench's car asset on the ego, simlidar.sensor.body) dropped and kept against
    today's sweep without it, in one run on the bench's scene; each row's ``masked``: the fraction of the
    sweep's pixels the body blocks; ``body_cast_ms``: its one cast (per ego asset, not per sweep), warm."""
    threads = threads or default_threads()
    _, asset, lidar, frames = _bench_scene(spec, sweeps, actors, threads, seed)
    to_sensor = invert(spec.mount) @ make_pose(np.eye(3), [0.0, 0.0, -asset.bounds()[0, 2]])
    lidar.ego_body(asset, to_sensor)  # warm-up: a process's first cast compiles the cast loop
    start = time.perf_counter()
    drop = lidar.ego_body(asset, to_sensor)
    cast_ms = round(1e3 * (time.perf_counter() - start), 2)
    keep = EgoBody(drop.dist, drop.reflect, drop.cos_inc, drop.point, keep=True)
    variants = (("off", None), ("drop", drop), ("keep", keep))
    medians = _interleaved_medians([(lidar, None, body) for _, body in variants], frames)
    masked = round(float(drop.blocks.mean()), 4)
    return [
        {
            **_cost_row(spec, actors, threads, "ego_body", name, median, medians[0], "ratio_to_today"),
            "masked": 0.0 if body is None else masked,
            "body_cast_ms": 0.0 if body is None else cast_ms,
        }
        for (name, body), median in zip(variants, medians, strict=True)
    ]
