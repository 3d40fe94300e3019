"""The dataset format: one place that names every file and array (docs/dataset-format.md).

    DIR/manifest.json                     what the dataset is, and every file's sha256
    DIR/scenario.toml                     the scenario file as given
    DIR/seq-0000/sumo/...                 the exact SUMO inputs of sequence 0 (sumo -c replays them)
    DIR/seq-0000/map.npz                  its HD-map layers (simlidar.world.MapLayers arrays)
    DIR/seq-0000/events.json              its traffic event log (departures, teleports, ...)
    DIR/seq-0000/shard-0000.blosc         v2: frames 0..F-1 of sequence 0 (simlidar.dataset.shardfile)
    DIR/seq-0000/shard-0000.npz           v1: the same as a zip of .npy members "00003/range" etc.

``FRAME_ARRAYS`` are what a reader gives for every frame, whatever the version; ``STORED_ARRAYS``
what each version's shards hold (v2 derives ``valid`` and ``xyz``, see simlidar.dataset.points).
Shapes use H x W (the sensor's rows x columns) and N (the frame's labelled actors).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "DERIVED_FROM",
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "FRAME_ARRAYS",
    "FUTURE_STEPS",
    "MANIFEST",
    "PAST_STEPS",
    "READABLE_VERSIONS",
    "STORED_ARRAYS",
    "ArraySpec",
    "frame_member",
    "sequence_dir",
    "shard_name",
]

FORMAT_NAME = "simlidar-dataset"
FORMAT_VERSION = 2  # what `simlidar generate` writes
READABLE_VERSIONS = (1, 2)
MANIFEST = "manifest.json"
FUTURE_STEPS = 30  # 3 s at 10 Hz
PAST_STEPS = 5  # 0.5 s at 10 Hz


@dataclass(frozen=True)
class ArraySpec:
    """One array of a frame: its dtype kind/dtype and its shape in symbols (H, W, N or numbers)."""

    name: str
    dtype: str  # a numpy dtype string, or "U" for any unicode string width
    shape: tuple
    doc: str

    def expected_shape(self, h: int, w: int, n: int) -> tuple[int, ...]:
        sizes = {"H": h, "W": w, "N": n}
        return tuple(sizes.get(d, d) for d in self.shape)

    def check(self, array: np.ndarray, h: int, w: int, n: int) -> str | None:
        """None if the array fits, else what is wrong."""
        want = self.expected_shape(h, w, n)
        if array.shape != want:
            return f"shape {array.shape}, expected {want}"
        if self.dtype == "U":
            if array.dtype.kind != "U":
                return f"dtype {array.dtype}, expected a unicode string"
        elif array.dtype != np.dtype(self.dtype):
            return f"dtype {array.dtype}, expected {np.dtype(self.dtype)}"
        return None


FRAME_ARRAYS: tuple[ArraySpec, ...] = (
    ArraySpec("timestamp", "<f8", (), "sweep end time, s from the scenario's start"),
    ArraySpec("ego_pose", "<f8", (4, 4), "sensor -> world at the sweep's end"),
    ArraySpec("range", "<f4", ("H", "W"), "measured range, m (0: no return)"),
    ArraySpec("intensity", "<f4", ("H", "W"), "return intensity (0: no return)"),
    ArraySpec("xyz", "<f4", ("H", "W", 3), "point in the sensor frame at the sweep's end, m"),
    ArraySpec("valid", "|b1", ("H", "W"), "a return was measured"),
    ArraySpec("label", "|u1", ("H", "W"), "Semantic class of the surface hit"),
    ArraySpec("instance", "<i4", ("H", "W"), "track id of the actor hit (0: none)"),
    ArraySpec("velocity", "<f4", ("H", "W", 3), "velocity over ground of the surface hit, sensor axes, m/s"),
    ArraySpec("boxes", "<f8", ("N", 7), "[x, y, z, l, w, h, yaw] in the sensor frame"),
    ArraySpec("classes", "|u1", ("N",), "Semantic.VEHICLE / PEDESTRIAN / BICYCLE"),
    ArraySpec("types", "U", ("N",), "fine type: the SUMO vType (car, truck, bus, ...)"),
    ArraySpec("track_ids", "<i4", ("N",), "track id, unique within the sequence (> 0)"),
    ArraySpec("actor_ids", "U", ("N",), "SUMO id"),
    ArraySpec("velocities", "<f4", ("N", 3), "velocity over ground in the sensor frame's axes, m/s"),
    ArraySpec("num_points", "<i4", ("N",), "LiDAR returns on the actor"),
    ArraySpec("future", "<f4", ("N", FUTURE_STEPS, 2), "centre x, y at t + 0.1 ... 3.0 s, sensor frame at t"),
    ArraySpec("future_valid", "|b1", ("N", FUTURE_STEPS), "False once the actor has left or jumped"),
    ArraySpec("past", "<f4", ("N", PAST_STEPS, 2), "centre x, y at t - 0.5 ... 0.1 s, sensor frame at t"),
    ArraySpec("past_valid", "|b1", ("N", PAST_STEPS), "False before the actor appeared or jumped"),
)


STORED_ARRAYS: dict[int, tuple[ArraySpec, ...]] = {
    1: FRAME_ARRAYS,
    2: (
        *(spec for spec in FRAME_ARRAYS if spec.name not in ("xyz", "valid")),
        ArraySpec("points", "<u4", ("H", "W", 3), "xyz as zig-zagged float32 differences from its prediction"),
        ArraySpec("sensor_motion", "<f8", (6,), "sensor shift (m) and rotation vector (rad) over the sweep, end frame"),
    ),
}
# v2 stores no `valid` (it is range > 0) and the points as codes that need the range and the motion.
DERIVED_FROM: dict[str, tuple[str, ...]] = {"valid": ("range",), "xyz": ("range", "points", "sensor_motion")}


def sequence_dir(index: int) -> str:
    return f"seq-{index:04d}"


def shard_name(index: int, version: int = FORMAT_VERSION) -> str:
    return f"shard-{index:04d}.npz" if version == 1 else f"shard-{index:04d}.blosc"


def frame_member(frame: int, array: str) -> str:
    """Member name of a frame's array inside its shard (``frame``: index within the shard)."""
    return f"{frame:05d}/{array}"
