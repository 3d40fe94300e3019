"""The spinning LiDAR: one sweep of a static world plus moving actors, with rolling shutter.

Per sweep, every pixel (beam h, column w) fires at its own time; the sensor's pose and every
actor's pose are interpolated to that time (translation linear, rotation slerp, between the
poses given at the sweep's start and end). Rays hit the static world in its BVH (built once)
and the actors by "instancing by ray transform": only the pixels inside an actor's angular
window are transformed into that actor's frame, at their firing times, and cast against its
asset (also built once), cut at what they hit before; the nearest hit wins. No BVH is rebuilt
per sweep.

A sweep is two passes over the range image, each split by rows among the threads (row r goes to
thread r mod T: sky rows are cheap and ground rows are not, so interleaving balances them):
making the rays and casting them at the static world, while the actors' windows and the random
draws are prepared; then the actors' casts and the effects. Each pass is one compiled call per
thread that makes, casts (calling Embree directly) and writes every pixel it owns.

All per-ray work happens in the sensor frame at the sweep's end ("end frame"), where
coordinates are small; only the static cast needs world coordinates (minus the static BVH's
origin).
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import embree, kernels
from ._memory import keep_freed_memory
from .geometry import invert, rotation_log
from .mesh import LabelledMesh
from .raycast import RayCaster, _pool
from .schema import SWEEP
from .sensor.body import EgoBody, apply_ego_body, self_returns
from .sensor.effects import NEAR_FIELD_RANGE, Effects, detection_threshold
from .sensor.returns import (
    EDGE_THRESHOLD,
    FOOTPRINT_CODES,
    RETURN_CODES,
    edge_floor,
    footprint_subrays,
    pulse_length,
    uses_third_pass,
)
from .sensor.spec import LidarSpec
from .sensor.weather import Weather, WeatherModel, weather_model
from .sweep import SecondReturn, Sweep, beam_directions, firing_fractions

__all__ = ["ActorPoses", "SpinningLidar", "Sweep", "firing_fractions"]


@dataclass(frozen=True, eq=False)
class ActorPoses:
    """The actors present during one sweep (N of them).

    asset:      (N,) int, index into the simulator's asset list.
    instance:   (N,) int32, the id written into ``Sweep.instance`` (must be > 0).
    pose_start: (N, 4, 4) actor -> world at the sweep's start.
    pose_end:   (N, 4, 4) actor -> world at the sweep's end.
    """

    asset: np.ndarray
    instance: np.ndarray
    pose_start: np.ndarray
    pose_end: np.ndarray

    def __post_init__(self) -> None:
        asset = np.asarray(self.asset, dtype=np.int64).reshape(-1)
        n = asset.size
        instance = np.asarray(self.instance, dtype=np.int32).reshape(-1)
        start = np.asarray(self.pose_start, dtype=np.float64).reshape(n, 4, 4)
        end = np.asarray(self.pose_end, dtype=np.float64).reshape(n, 4, 4)
        if instance.shape != (n,):
            raise ValueError(f"ActorPoses: {instance.size} instance ids for {n} actors")
        if n and instance.min() <= 0:
            raise ValueError("ActorPoses: instance ids must be > 0 (0 means 'no actor')")
        for name, poses in (("pose_start", start), ("pose_end", end)):
            bad = ~np.all(np.isfinite(poses), axis=(1, 2))
            if bad.any():
                raise ValueError(f"ActorPoses: {name} of actor with instance id {instance[bad][0]} holds NaN or inf")
        for key, value in (("asset", asset), ("instance", instance), ("pose_start", start), ("pose_end", end)):
            object.__setattr__(self, key, value)

    def __len__(self) -> int:
        return int(self.asset.size)

    @classmethod
    def empty(cls) -> ActorPoses:
        return cls(np.zeros(0, np.int64), np.zeros(0, np.int32), np.zeros((0, 4, 4)), np.zeros((0, 4, 4)))


def sweep_motion(sensor_start: np.ndarray, sensor_end: np.ndarray) -> np.ndarray:
    """(6,) the sensor's motion over a sweep in its end frame: the shift from start to end position
    (m) and the rotation vector w of R0^T R1 (rad), so that at u in [-1, 0] rotations it is at
    R1 Exp(u w), t1 + u R1 shift (world)."""
    r1 = sensor_end[:3, :3]
    return np.concatenate(
        [r1.T @ (sensor_end[:3, 3] - sensor_start[:3, 3]), -rotation_log(r1.T @ sensor_start[:3, :3])]
    )


def _check_pose(name: str, pose: np.ndarray) -> np.ndarray:
    pose = np.asarray(pose, dtype=np.float64)
    if pose.shape != (4, 4):
        raise ValueError(f"{name} must be a 4x4 pose, got shape {pose.shape}")
    if not np.all(np.isfinite(pose)):
        raise ValueError(f"{name} holds NaN or inf")
    return pose


class _Rows:
    """An array grown by appending rows, its capacity doubling; :attr:`array` is the rows so far."""

    def __init__(self, dtype, row_shape: tuple[int, ...] = ()) -> None:
        self._data = np.zeros((0, *row_shape), dtype)
        self._n = 0

    def __len__(self) -> int:
        return self._n

    def extend(self, rows) -> None:
        rows = np.asarray(rows, dtype=self._data.dtype).reshape(-1, *self._data.shape[1:])
        end = self._n + len(rows)
        if end > len(self._data):
            grown = np.zeros((max(end, 2 * len(self._data), 16), *self._data.shape[1:]), self._data.dtype)
            grown[: self._n] = self._data[: self._n]
            self._data = grown
        self._data[self._n : end] = rows
        self._n = end

    @property
    def array(self) -> np.ndarray:
        return self._data[: self._n]


class SpinningLidar:
    """A LiDAR of a given spec over a fixed static world and a growing set of actor assets.

    static:  the world's meshes, in world coordinates (built into one BVH here, once).
    assets:  actor meshes, each in its own frame (actor -> world poses come per sweep);
             more can be added with :meth:`add_asset`.
    threads: threads for casting and per-pixel work (default: the CPUs available). Results
             never depend on it. One instance runs one sweep at a time (it reuses buffers).
    """

    def __init__(
        self,
        spec: LidarSpec,
        static: LabelledMesh,
        assets: Sequence[LabelledMesh] = (),
        threads: int | None = None,
    ):
        keep_freed_memory()
        self.spec = spec
        self.static = RayCaster(static, threads=threads)
        self.threads = self.static.threads
        n = spec.rows * spec.columns
        self._dirs = beam_directions(spec).reshape(-1, 3)  # (N, 3) sensor frame
        frac = firing_fractions(spec).reshape(-1)
        self._u = np.ascontiguousarray(frac - 1.0)  # (N,) firing time relative to the end, in rotations
        self._time_offset = ((frac - 1.0) * spec.period).reshape(spec.shape)  # seconds relative to the end
        self._time_offset.setflags(write=False)
        self._cast_range = np.float32(spec.max_range + 6.0 * spec.range_noise_std + 1.0)
        self._threshold = detection_threshold(spec)
        self._buf = _Buffers.allocate(n)
        self._rayhits = [embree.new_rayhit() for _ in range(self.threads)]  # one per thread: Embree's scratch
        self._assets: list[RayCaster] = []  # one BVH per asset, in its own frame
        # What the actor kernels index by asset or by (offset) face, grown as assets arrive: a
        # process meets hundreds of assets (a varied fleet), so each add is amortised O(its size).
        self._asset_scenes = _Rows(np.uint64)
        self._asset_boxes = _Rows(np.float64, (2, 3))
        self._face_offset = _Rows(np.int64)
        self._asset_semantic = _Rows(np.uint8)
        self._asset_reflect = _Rows(np.float32)
        self._asset_normals = _Rows(np.float32, (3,))
        self._weathers: dict[Weather, WeatherModel] = {}  # each weather's tables, built on first use
        # A return mode or a footprint adds a third pass (kernels.return_rows); today's sensor has none.
        self._third_pass = uses_third_pass(spec)
        self._subray_offset, self._subray_weight = footprint_subrays(spec)
        for asset in assets:
            self.add_asset(asset)

    @property
    def num_assets(self) -> int:
        return len(self._assets)

    @property
    def assets(self) -> list[LabelledMesh]:
        """The actor assets, in their own frames, by index."""
        return [a.mesh for a in self._assets]

    def add_asset(self, mesh: LabelledMesh) -> int:
        """Register an actor asset (in its own frame); returns its index for :class:`ActorPoses`."""
        if mesh.num_faces == 0:
            raise ValueError(f"asset {self.num_assets} has no triangles")
        caster = RayCaster(mesh, origin=np.zeros(3), threads=self.threads)
        self._face_offset.extend([len(self._asset_semantic)])
        self._assets.append(caster)
        self._asset_scenes.extend([caster.scene.handle])
        self._asset_boxes.extend([mesh.bounds()])
        self._asset_semantic.extend(mesh.semantic)
        self._asset_reflect.extend(mesh.reflectivity)
        self._asset_normals.extend(caster.normals)
        return self.num_assets - 1

    def ego_body(self, mesh: LabelledMesh, body_to_sensor: np.ndarray, keep: bool = False) -> EgoBody:
        """The ego's body (``mesh`` in its own frame, at ``body_to_sensor`` (4, 4)) as each pixel's ray meets
        it: cast once in the sensor frame, where the body is static (simlidar.sensor.body)."""
        caster = RayCaster(mesh.transformed(_check_pose("body_to_sensor", body_to_sensor)), np.zeros(3), self.threads)
        dirs = np.ascontiguousarray(self._dirs, dtype=np.float32)
        dist, face = caster.cast(np.zeros_like(dirs), dirs)
        hit = face >= 0
        f = face[hit]
        reflect, cos_inc, point = np.zeros_like(dist), np.zeros_like(dist), np.zeros((len(dist), 3))
        reflect[hit] = mesh.reflectivity[f]
        cos_inc[hit] = np.abs(np.einsum("ij,ij->i", caster.normals[f], dirs[hit]))
        point[hit] = dist[hit, None].astype(np.float64) * dirs[hit]
        return EgoBody(dist, reflect, cos_inc, point, keep=keep)

    def set_static(self, static: LabelledMesh) -> None:
        """Scan another static world from now on (its BVH built here); the actor assets stay registered.
        Setting the mesh already scanned does nothing."""
        if static is not self.static.mesh:
            self.static = RayCaster(static, threads=self.threads)

    # -- rays ------------------------------------------------------------------------------------------------

    def _track(self, s0: np.ndarray, s1: np.ndarray) -> _Track:
        """The sensor's motion over the sweep: R(u) = R1 Exp(u w), t(u) = t1 + u (t1 - t0), u in [-1, 0]."""
        r1 = s1[:3, :3]
        motion = sweep_motion(s0, s1)
        w_s = motion[3:]
        angle = float(np.linalg.norm(w_s))
        return _Track(
            w_s=w_s,
            shift=motion[:3],
            angle=angle,
            axis=w_s / angle if angle > 0 else np.array([0.0, 0.0, 1.0]),
            r1=r1.copy(),
            delta_w=s1[:3, 3] - s0[:3, 3],
            offset=s1[:3, 3] - self.static.origin,
        )

    def _rays(self, buf: _Buffers, track: _Track, a: int, b: int) -> None:
        kernels.sensor_rays(
            self._dirs, self._u, track.axis, track.angle, track.r1, track.delta_w, track.offset,
            buf.dirs_w, buf.origin_w, a, b,
        )  # fmt: skip

    def rays(self, sensor_start: np.ndarray, sensor_end: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every pixel's ray at its firing time: origins and unit directions (N, 3) float32.

        In the static BVH's local coordinates (world minus ``self.static.origin``), pixels in
        row-major order. The sensor moves linearly and turns by slerp from ``sensor_start``
        to ``sensor_end`` over the rotation.
        """
        track = self._track(_check_pose("sensor_start", sensor_start), _check_pose("sensor_end", sensor_end))
        buf = _Buffers.allocate(len(self._u))
        self._rays(buf, track, 0, len(self._u))
        return buf.origin_w, buf.dirs_w

    # -- the sweep -------------------------------------------------------------------------------------------

    def sweep(
        self,
        sensor_start: np.ndarray,
        sensor_end: np.ndarray,
        t_end: float,
        actors: ActorPoses | None = None,
        effects: Effects | None = None,
        rng: np.random.Generator | int | None = None,
        weather: Weather | None = None,
    ) -> Sweep:
        """Scan one rotation ending at ``t_end``.

        sensor_start, sensor_end: (4, 4) sensor -> world at the rotation's start and end
        (``spec.sensor_pose(vehicle_pose)`` gives them from vehicle poses). ``rng`` seeds the
        effects (an int or a Generator). ``weather`` (default clear) adds fog, rain or snow
        (simlidar.sensor.weather); clear weather gives the very bytes of a sweep without it.
        """
        return self.sweep_with_body(sensor_start, sensor_end, t_end, actors, effects, rng, weather)[0]

    def sweep_with_body(
        self,
        sensor_start: np.ndarray,
        sensor_end: np.ndarray,
        t_end: float,
        actors: ActorPoses | None = None,
        effects: Effects | None = None,
        rng: np.random.Generator | int | None = None,
        weather: Weather | None = None,
        body: EgoBody | None = None,
    ) -> tuple[Sweep, np.ndarray | None]:
        """:meth:`sweep` with the ego's ``body`` (:meth:`ego_body`) in the scene, and its self-returns (H, W) bool
        (None without a body): removed, or kept as Semantic.EGO (simlidar.sensor.body)."""
        spec = self.spec
        effects = Effects() if effects is None else effects
        s0 = _check_pose("sensor_start", sensor_start)
        s1 = _check_pose("sensor_end", sensor_end)
        if not np.isfinite(t_end):
            raise ValueError(f"t_end must be finite, got {t_end}")
        actors = ActorPoses.empty() if actors is None else actors
        if len(actors) and (actors.asset.max() >= self.num_assets or actors.asset.min() < 0):
            raise ValueError(f"ActorPoses refers to an asset index outside [0, {self.num_assets})")
        rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        h, w = spec.shape
        n = h * w
        buf = self._buf
        track = self._track(s0, s1)
        far = self._cast_range if effects.range_cut else np.float32(1e30)
        out = _Outputs.allocate(n)
        static = self.static
        scene = static.scene.handle if static.scene is not None else 0
        threads = self.threads
        key = np.uint64(rng.bit_generator.random_raw())  # the pixels' random words (sensor.effects.pixel_words)
        model = self._weather_model(weather)
        # the weather's own stream: a second word, drawn only in weather, so clear keeps its stream
        wkey = np.uint64(0) if model.clear else np.uint64(rng.bit_generator.random_raw())
        # the second returns' words: a third word, drawn only where the third pass runs
        third = self._third_pass
        key2 = np.uint64(rng.bit_generator.random_raw()) if third else np.uint64(0)
        dual = spec.returns == "dual"
        out2 = _SecondOutputs.allocate(n if third else 0)  # "last" writes it too, and hands none out

        # One job per thread. Each takes rows from a shared counter for the rays and the static cast,
        # then (once the actors' windows are ready) takes rows again for the actors' casts and the
        # effects; a row's second pass waits for its first only if another thread is still on it.
        counters = np.zeros(3, np.int64)
        done = np.zeros(h, np.int64)
        done2 = np.zeros(h, np.int64)  # rows whose actors are cast (the third pass's edge tests need them)
        started = [threading.Event() for _ in range(threads)]
        prepared = threading.Event()
        ready: dict = {}

        def job(first: int) -> None:
            rayhit = self._rayhits[first]
            started[first].set()
            kernels.trace_static_rows(
                embree.INTERSECT, scene, rayhit, counters, done, w, self._dirs, self._u, track.axis, track.angle,
                track.r1, track.delta_w, track.offset, far, static.mesh.semantic, static.mesh.reflectivity,
                static.normals, buf.dirs_w, buf.origin_w, buf.dist, out.label, buf.reflect, buf.cos_inc,
                out.instance, out.velocity,
            )  # fmt: skip
            prepared.wait()
            if not ready:  # preparing failed: the sweep raises
                return
            plan = ready["plan"]
            kernels.finish_rows(
                embree.INTERSECT, self._asset_scenes.array, rayhit, counters, done, w, plan.order, *plan.window,
                plan.near, plan.e, plan.b, plan.rt, plan.axis, plan.angle, plan.box_lo, plan.box_hi, self._u,
                buf.dirs_w, plan.asset, self._face_offset.array, self._asset_semantic.array, self._asset_reflect.array,
                self._asset_normals.array, plan.instance, plan.rot0, plan.rot1, plan.pos0, plan.pos1, spec.period,
                buf.dist, out.label, buf.reflect, buf.cos_inc, out.instance, out.velocity,
                key, spec.range_noise_std, effects.noise, effects.intensity, effects.drop, effects.range_cut,
                spec.attenuation, NEAR_FIELD_RANGE, self._threshold, 1.0 - spec.drop_probability, spec.min_range,
                spec.max_range, track.shift, track.r1, out.range, out.intensity, out.xyz, out.valid, model.code,
                wkey, model.params, model.table, not third, done2,
            )  # fmt: skip
            if third:
                kernels.return_rows(
                    embree.INTERSECT, scene, self._asset_scenes.array, rayhit, counters, done2, w, far,
                    static.mesh.semantic, static.mesh.reflectivity, static.normals, plan.order, *plan.window,
                    plan.near, plan.e, plan.b, plan.rt, plan.axis, plan.angle, plan.box_lo, plan.box_hi, self._u,
                    buf.origin_w, buf.dirs_w, plan.asset, self._face_offset.array, self._asset_semantic.array,
                    self._asset_reflect.array, self._asset_normals.array, plan.instance, plan.rot0, plan.rot1,
                    plan.pos0, plan.pos1, spec.period, buf.dist, out.label, buf.reflect, buf.cos_inc, out.instance,
                    out.velocity, key, key2, spec.range_noise_std, effects.noise, effects.intensity, effects.drop,
                    effects.range_cut, spec.attenuation, NEAR_FIELD_RANGE, self._threshold,
                    1.0 - spec.drop_probability, spec.min_range, spec.max_range, track.shift, track.r1, out.range,
                    out.intensity, out.xyz, out.valid, *out2.flat(), model.code, wkey, model.params, model.table,
                    RETURN_CODES[spec.returns], FOOTPRINT_CODES[spec.footprint], self._subray_offset,
                    self._subray_weight, EDGE_THRESHOLD, edge_floor(spec), pulse_length(spec),
                )  # fmt: skip

        pool = _pool(threads)
        jobs = [pool.submit(job, first) for first in range(threads)]
        # Let every job through its kernel's start (which holds the GIL) before this thread takes the
        # GIL for its own part; else the jobs could wait for it for a whole switch interval.
        for event in started:
            event.wait()
        try:
            # The actors' windows and motions: all that needs no static hit.
            ready["plan"] = self._plan_actors(actors, s1, track)
        except BaseException:
            ready.clear()
            raise
        finally:
            prepared.set()
            for future in jobs:
                future.result()
        mask = None if body is None else self_returns(body, buf.dist)
        if body is not None:  # after every pass: the body only takes pixels (simlidar.sensor.body)
            second = out2.flat() if third else None
            moved = invert(s1) @ s0  # the body's start pose in the end frame, as the sensor's
            apply_ego_body(
                body, mask, out, second, spec, effects, key, self._u, buf.dirs_w, track.shift, track.r1, moved
            )
        sweep = Sweep(
            range=out.range.reshape(h, w),
            intensity=out.intensity.reshape(h, w),
            xyz=out.xyz.reshape(h, w, 3),
            valid=out.valid.reshape(h, w),
            label=out.label.reshape(h, w),
            instance=out.instance.reshape(h, w),
            velocity=out.velocity.reshape(h, w, 3),
            elevation=spec.elevation.copy(),
            azimuth=spec.azimuth,
            pose=s1.copy(),
            timestamp=float(t_end),
            time_offset=self._time_offset,
            second=out2.second(h, w) if dual else None,
        )
        return sweep, None if mask is None else mask.reshape(h, w)

    def _weather_model(self, weather: Weather | None) -> WeatherModel:
        """The kernel's tables for ``weather`` (built once per weather; a sequence has one)."""
        weather = Weather() if weather is None else weather
        model = self._weathers.get(weather)
        if model is None:
            if len(self._weathers) >= 8:  # a long-lived LiDAR that saw many weathers keeps the recent ones
                self._weathers.pop(next(iter(self._weathers)))
            model = self._weathers[weather] = weather_model(weather, self.spec, float(self._cast_range))
        return model

    # -- actors ----------------------------------------------------------------------------------------------

    def _plan_actors(self, actors: ActorPoses, s1: np.ndarray, track: _Track) -> _ActorPlan:
        """Each actor's window and motion in the end frame: all that needs no static hit, so it
        can run while the static rays are cast."""
        if len(actors) == 0:
            return _NO_ACTORS
        to_end = invert(s1)
        q0 = to_end @ actors.pose_start  # actor -> end frame at the start and the end of the sweep
        q1 = to_end @ actors.pose_end
        # Actor at firing time u: R(u) = R1 Exp(u w), t(u) = t1 + u (t1 - t0); the sensor is at u * shift.
        # In the actor's frame a ray is o = Exp(-u w) R1^T (u * shift - t(u)), d = Exp(-u w) R1^T d_e, and
        # R1^T (u * shift - t(u)) = u * e - b with e = R1^T (shift - (t1 - t0)), b = R1^T t1 per actor.
        rot1 = np.ascontiguousarray(q1[:, :3, :3])
        rt = np.ascontiguousarray(np.swapaxes(rot1, 1, 2))
        t0 = np.ascontiguousarray(q0[:, :3, 3])
        t1 = np.ascontiguousarray(q1[:, :3, 3])
        w_a = -rotation_log(rt @ q0[:, :3, :3])  # log(R0^T R1): the actor's turn, in its own frame
        angle = np.linalg.norm(w_a, axis=1)
        axis = w_a / np.where(angle > 0, angle, 1.0)[:, None]
        boxes = self._asset_boxes.array[actors.asset]
        box_lo, box_hi = np.ascontiguousarray(boxes[:, 0]), np.ascontiguousarray(boxes[:, 1])
        count = len(actors)
        r_first, nrow, j_first, ncol = (np.empty(count, np.int64) for _ in range(4))
        near = np.empty(count, np.float32)
        reach = np.empty(count, bool)
        motion = np.linalg.norm(t1 - t0, axis=1) + np.linalg.norm(track.shift)
        kernels.actor_windows(
            rot1, t0, t1, axis, angle, track.axis, track.angle, track.shift, _WINDOW_SAMPLES, box_lo, box_hi,
            self.spec.elevation, self.spec.columns, float(self._cast_range), motion,
            r_first, nrow, j_first, ncol, near, reach,
        )  # fmt: skip
        if self.spec.footprint != "off":
            # a sub-ray leaves its pixel by up to half the divergence: one row more each side (columns'
            # windows already have a column's margin); the central rays' box test keeps their result
            bottom = np.minimum(r_first + nrow + 1, self.spec.rows)
            r_first = np.maximum(r_first - 1, 0)
            nrow = np.where(nrow > 0, bottom - r_first, 0)
        return _ActorPlan(
            asset=actors.asset,
            instance=actors.instance,
            order=np.flatnonzero(reach & (nrow > 0) & (ncol > 0)),
            window=(r_first, nrow, j_first, ncol),
            near=near,
            e=np.einsum("aij,aj->ai", rt, track.shift - (t1 - t0)),
            b=np.einsum("aij,aj->ai", rt, t1),
            rt=np.ascontiguousarray(rt @ track.r1.T),  # world axes -> the actor's frame at the end
            axis=axis,
            angle=angle,
            box_lo=box_lo,
            box_hi=box_hi,
            rot0=np.ascontiguousarray(q0[:, :3, :3]),
            rot1=rot1,
            pos0=t0,
            pos1=t1,
        )


@dataclass(frozen=True, eq=False)
class _ActorPlan:
    """What one sweep's actor casting needs, per actor (A,) in the end frame; see _plan_actors."""

    asset: np.ndarray  # (A,) int64 asset index
    instance: np.ndarray  # (A,) int32 instance id
    order: np.ndarray  # the actors that can be seen, in the order their casts break ties
    window: tuple  # first row, row count, first column, column count
    near: np.ndarray  # nearest distance a ray can meet the actor at
    e: np.ndarray  # ray origin in the actor's frame is Exp(-u w) (u e - b)
    b: np.ndarray
    rt: np.ndarray  # R1^T R_sensor^T: takes world-axis ray directions into the actor's end frame
    axis: np.ndarray  # unit axis and angle of the actor's turn over the sweep
    angle: np.ndarray
    box_lo: np.ndarray  # asset bounds
    box_hi: np.ndarray
    rot0: np.ndarray  # actor -> end frame at the sweep's start and end
    rot1: np.ndarray
    pos0: np.ndarray
    pos1: np.ndarray


@dataclass(frozen=True, eq=False)
class _Track:
    """The sensor's motion over one sweep: R(u) = R1 Exp(u w_s), t(u) = t1 + u (t1 - t0)."""

    w_s: np.ndarray  # rotation vector log(R0^T R1)
    shift: np.ndarray  # R1^T (t1 - t0): the translation over the sweep in the end frame
    angle: float  # |w_s|
    axis: np.ndarray  # w_s / |w_s| (any unit vector when not turning)
    r1: np.ndarray  # end orientation, sensor -> world
    delta_w: np.ndarray  # t1 - t0 in world axes
    offset: np.ndarray  # t1 minus the static BVH's origin


_WINDOW_SAMPLES = np.linspace(-1.0, 0.0, 5)  # times (rotations before the end) at which windows are bounded


def _no_actors() -> _ActorPlan:
    """The plan of a sweep without actors (typed, empty arrays: the kernels' signatures stay the same)."""
    ints, vec, mat = np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3, 3))
    return _ActorPlan(
        asset=ints, instance=np.zeros(0, np.int32), order=ints, window=(ints, ints, ints, ints),
        near=np.zeros(0, np.float32), e=vec, b=vec, rt=mat, axis=vec, angle=np.zeros(0), box_lo=vec, box_hi=vec,
        rot0=mat, rot1=mat, pos0=vec, pos1=vec,
    )  # fmt: skip


_NO_ACTORS = _no_actors()


@dataclass(frozen=True, eq=False)
class _Buffers:
    """Per-pixel working arrays (N = H * W), reused from sweep to sweep."""

    dirs_w: np.ndarray  # (N, 3) float32 ray directions in world axes
    origin_w: np.ndarray  # (N, 3) float32 firing positions in the static BVH's coordinates
    dist: np.ndarray  # (N,) float32 nearest hit so far (inf: none)
    reflect: np.ndarray  # (N,) float32 reflectivity of what was hit
    cos_inc: np.ndarray  # (N,) float32 |cos| of the incidence angle

    @classmethod
    def allocate(cls, n: int) -> _Buffers:
        vec = lambda: np.empty((n, 3), np.float32)  # noqa: E731
        return cls(vec(), vec(), np.empty(n, np.float32), np.empty(n, np.float32), np.empty(n, np.float32))


@dataclass(frozen=True, eq=False)
class _SecondOutputs:
    """The third pass's second-return arrays (n pixels flat; n = 0 where there is no third pass)."""

    range: np.ndarray
    intensity: np.ndarray
    xyz: np.ndarray
    label: np.ndarray
    instance: np.ndarray

    @classmethod
    def allocate(cls, n: int) -> _SecondOutputs:
        return cls(
            np.empty(n, np.float32), np.empty(n, np.float32), np.empty((n, 3), np.float32), np.empty(n, np.uint8),
            np.empty(n, np.int32),
        )  # fmt: skip

    def flat(self) -> tuple[np.ndarray, ...]:
        return self.range, self.intensity, self.xyz, self.label, self.instance

    def second(self, h: int, w: int) -> SecondReturn:
        return SecondReturn(
            range=self.range.reshape(h, w),
            intensity=self.intensity.reshape(h, w),
            xyz=self.xyz.reshape(h, w, 3),
            valid=self.range.reshape(h, w) > 0,
            label=self.label.reshape(h, w),
            instance=self.instance.reshape(h, w),
        )


@dataclass(frozen=True, eq=False)
class _Outputs:
    """The arrays a sweep hands out (fresh each sweep): the schema's sweep arrays, n = H x W pixels flat."""

    range: np.ndarray
    intensity: np.ndarray
    xyz: np.ndarray
    valid: np.ndarray
    label: np.ndarray
    instance: np.ndarray
    velocity: np.ndarray

    @classmethod
    def allocate(cls, n: int) -> _Outputs:
        # dtypes and trailing axes from simlidar.schema; a sweep array added there fails here until the
        # engine makes it (a TypeError naming it)
        return cls(**{a.name: np.empty((n, *a.shape[2:]), a.dtype) for a in SWEEP})
