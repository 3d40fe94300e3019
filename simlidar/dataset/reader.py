"""The one way into a dataset: ``simlidar.dataset.open(path)`` (docs/dataset-format.md).

Nothing is unpickled: arrays are read with ``allow_pickle=False`` and the manifest is JSON.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from ..sensor import LidarSpec
from ..sweep import Sweep, firing_fractions
from .format import (
    DERIVED_FROM,
    FORMAT_NAME,
    FRAME_ARRAYS,
    MANIFEST,
    READABLE_VERSIONS,
    frame_member,
    sequence_dir,
    shard_name,
)
from .npzfile import NpzReader
from .points import beam_geometry, decode_points
from .shardfile import ShardReader

__all__ = ["LABEL_ARRAYS", "Dataset", "DatasetError", "Frame", "FrameLabels", "open_dataset", "v2_frame_arrays"]

# What ``Dataset.labels`` reads: everything of a frame but its range image.
LABEL_ARRAYS: tuple[str, ...] = (
    "timestamp", "ego_pose", "boxes", "classes", "track_ids", "velocities", "num_points",
    "future", "future_valid", "past", "past_valid",
)  # fmt: skip


def _v2_stored_names(names) -> list[str]:
    """The arrays a v2 shard must give for frame arrays ``names`` (``valid`` and ``xyz`` are derived)."""
    return sorted({n for name in names for n in DERIVED_FROM.get(name, (name,))})


def v2_frame_arrays(stored: dict[str, np.ndarray], names, beams: tuple[np.ndarray, np.ndarray]) -> dict:
    """Frame arrays ``names`` from a v2 shard's ``stored`` arrays (``_v2_stored_names(names)`` of them).

    beams: ``points.beam_geometry(sensor)``, for decoding the points.
    """
    a = dict(stored)
    if "xyz" in names:
        a["xyz"] = decode_points(a["points"], a["range"], *beams, a["sensor_motion"])
    if "valid" in names:
        a["valid"] = a["range"] > 0
    return {name: a[name] for name in names}


class DatasetError(ValueError):
    """A dataset that cannot be read; the message names the file."""


@dataclass(frozen=True, eq=False)
class Frame:
    """One labelled frame. Everything is in the sensor frame at the sweep's end (``ego_pose``).

    sweep:        the range image and its per-point ground truth (a simlidar.sweep.Sweep, as the
                  engine made it; ``sweep.time`` is recomputed from the timestamp).
    ego_pose:     (4, 4) sensor -> world; timestamp: s from the scenario's start.
    boxes:        (N, 7) [x, y, z, l, w, h, yaw]; classes (N,) Semantic ids; types (N,) fine
                  types; track_ids (N,); actor_ids (N,) SUMO ids; velocities (N, 3) m/s;
                  num_points (N,) LiDAR returns on each actor.
    future:       (N, 30, 2) centre x, y at +0.1 ... +3.0 s; future_valid (N, 30).
    past:         (N, 5, 2) centre x, y at -0.5 ... -0.1 s; past_valid (N, 5).
    map:          the sequence's HD-map layers: ``map.rasterize(pose, size_m, resolution_m)``
                  (pose: grid centre -> world, e.g. ``ego_pose``) and ``map.layers``.
    sequence:     index of the frame's sequence; index_in_sequence: its place there.
    """

    sweep: Sweep
    ego_pose: np.ndarray
    timestamp: float
    boxes: np.ndarray
    classes: np.ndarray
    types: np.ndarray
    track_ids: np.ndarray
    actor_ids: np.ndarray
    velocities: np.ndarray
    num_points: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    past: np.ndarray
    past_valid: np.ndarray
    map: object
    sequence: int
    index_in_sequence: int

    def __len__(self) -> int:
        return len(self.boxes)


@dataclass(frozen=True, eq=False)
class FrameLabels:
    """A frame's labels without its sweep (``Dataset.labels``): the fields of ``Frame`` of the same names."""

    timestamp: float
    ego_pose: np.ndarray
    boxes: np.ndarray
    classes: np.ndarray
    track_ids: np.ndarray
    velocities: np.ndarray
    num_points: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    past: np.ndarray
    past_valid: np.ndarray
    sequence: int
    index_in_sequence: int

    def __len__(self) -> int:
        return len(self.boxes)


@dataclass(frozen=True)
class _Location:
    sequence: int
    shard: int
    slot: int
    index_in_sequence: int


class Dataset(Sequence[Frame]):
    """The frames of a dataset directory, in order: sequence by sequence, frame by frame."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        manifest_path = self.path / MANIFEST
        if not self.path.is_dir():
            raise DatasetError(f"{self.path}: no such dataset directory")
        if not manifest_path.is_file():
            raise DatasetError(f"{manifest_path}: missing: not a (finished) simlidar dataset")
        try:
            self.manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise DatasetError(f"{manifest_path}: unreadable: {exc}") from None
        if self.manifest.get("format") != FORMAT_NAME:
            raise DatasetError(f"{manifest_path}: not a {FORMAT_NAME} manifest")
        self.version = self.manifest.get("version")
        if self.version not in READABLE_VERSIONS:
            known = " and ".join(f"v{v}" for v in READABLE_VERSIONS)
            raise DatasetError(f"{manifest_path}: format version {self.version!r}; this simlidar reads {known}")
        self.sensor = LidarSpec(**self.manifest["sensor"])
        per_shard = int(self.manifest["frames_per_shard"])
        self._locations: list[_Location] = []
        for seq, frames in zip(self.manifest["sequences"], self.manifest["frames_written"], strict=True):
            for k in range(frames):
                shard, slot = divmod(k, per_shard)
                self._locations.append(_Location(seq["index"], shard, slot, k))
        self._open_shards = lru_cache(maxsize=4)(self._open_shard)
        self._pid = os.getpid()
        self._maps: dict[int, object] = {}

    # -- structure ---------------------------------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self._locations)

    @property
    def num_sequences(self) -> int:
        return len(self.manifest["sequences"])

    def sequence_frames(self, sequence: int) -> range:
        """Indices (into this dataset) of one sequence's frames."""
        ids = [i for i, loc in enumerate(self._locations) if loc.sequence == sequence]
        return range(ids[0], ids[-1] + 1) if ids else range(0)

    @cached_property
    def roi(self) -> float:
        return float(self.manifest["roi"])

    def timestamps(self) -> np.ndarray:
        """(len,) float64 every frame's timestamp, reading nothing else (cheap even for many frames)."""
        out = np.empty(len(self))
        for i, loc in enumerate(self._locations):
            out[i] = float(self._read(loc, ("timestamp",))["timestamp"])
        return out

    def _shard(self, sequence: int, shard: int):
        # A forked process (a DataLoader worker) must not read through its parent's open files: the two
        # would share one file offset. It opens its own.
        if os.getpid() != self._pid:
            self._open_shards = lru_cache(maxsize=4)(self._open_shard)
            self._pid = os.getpid()
        return self._open_shards(sequence, shard)

    def files(self) -> dict[str, str]:
        """Every data file (relative path) with its sha256, as the manifest lists them."""
        return dict(self.manifest["files"])

    # -- frames ------------------------------------------------------------------------------------------------

    def _shard_path(self, sequence: int, shard: int) -> Path:
        return self.path / sequence_dir(sequence) / shard_name(shard, self.version)

    def _open_shard(self, sequence: int, shard: int):
        path = self._shard_path(sequence, shard)
        try:
            return NpzReader(path) if self.version == 1 else ShardReader(path)
        except FileNotFoundError:
            raise DatasetError(f"{path}: missing") from None
        except Exception as exc:  # a damaged zip raises several kinds
            raise DatasetError(f"{path}: unreadable ({exc}); run `simlidar validate`") from None

    def map(self, sequence: int):
        """The HD-map layers of a sequence (simlidar.world.MapLayers)."""
        if sequence not in self._maps:
            from ..world import MapLayers

            path = self.path / sequence_dir(sequence) / "map.npz"
            try:
                with np.load(path, allow_pickle=False) as data:
                    self._maps[sequence] = MapLayers.from_arrays({k: data[k] for k in data.files})
            except (OSError, ValueError, KeyError) as exc:
                raise DatasetError(f"{path}: unreadable ({exc})") from None
        return self._maps[sequence]

    def events(self, sequence: int) -> list:
        """The traffic event log of a sequence (simlidar.traffic.TrafficEvent)."""
        from ..traffic import events_from_json

        return events_from_json((self.path / sequence_dir(sequence) / "events.json").read_text(encoding="utf-8"))

    @cached_property
    def _time_offset(self) -> np.ndarray:
        """Each pixel's firing time relative to the sweep's end, as the engine computes it."""
        offset = (firing_fractions(self.sensor) - 1.0) * self.sensor.period
        offset.setflags(write=False)
        return offset

    def _location(self, index) -> _Location:
        n = len(self)
        if not isinstance(index, int | np.integer) or not -n <= index < n:
            raise IndexError(f"frame index {index} out of range for a dataset of {n} frames")
        return self._locations[int(index) % n]

    @cached_property
    def beams(self) -> tuple[np.ndarray, np.ndarray]:
        """The sensor's ``points.beam_geometry``: what v2's points codes are decoded with."""
        return beam_geometry(self.sensor)

    def _read(self, loc: _Location, names) -> dict[str, np.ndarray]:
        data = self._shard(loc.sequence, loc.shard)
        try:
            if self.version == 1:
                return {name: data[frame_member(loc.slot, name)] for name in names}
            return v2_frame_arrays(data.read(loc.slot, _v2_stored_names(names)), names, self.beams)
        except KeyError as exc:
            raise DatasetError(f"{self._shard_path(loc.sequence, loc.shard)}: missing {exc}") from None
        except Exception as exc:  # zlib, CRC, Blosc2 or header errors of a damaged member
            raise DatasetError(
                f"{self._shard_path(loc.sequence, loc.shard)}: damaged ({exc}); run `simlidar validate`"
            ) from None

    def read(self, index: int, names) -> dict[str, np.ndarray]:
        """Some arrays of one frame by their format names (``FRAME_ARRAYS``), decompressing only those."""
        known = {spec.name for spec in FRAME_ARRAYS}
        unknown = [name for name in names if name not in known]
        if unknown:
            raise ValueError(f"unknown frame arrays {unknown}; known: {sorted(known)}")
        return self._read(self._location(index), names)

    def labels(self, index: int) -> FrameLabels:
        """One frame's labels and pose without its sweep: a fraction of the cost of ``ds[index]``."""
        loc = self._location(index)
        a = self._read(loc, LABEL_ARRAYS)
        return FrameLabels(
            timestamp=float(a.pop("timestamp")), sequence=loc.sequence, index_in_sequence=loc.index_in_sequence, **a
        )

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        loc = self._location(index)
        a = self._read(loc, [spec.name for spec in FRAME_ARRAYS])
        timestamp = float(a["timestamp"])
        sweep = Sweep(
            range=a["range"],
            intensity=a["intensity"],
            xyz=a["xyz"],
            valid=a["valid"],
            label=a["label"],
            instance=a["instance"],
            velocity=a["velocity"],
            elevation=self.sensor.elevation,
            azimuth=self.sensor.azimuth,
            pose=a["ego_pose"],
            timestamp=timestamp,
            time_offset=self._time_offset,
        )
        return Frame(
            sweep=sweep,
            ego_pose=a["ego_pose"],
            timestamp=timestamp,
            boxes=a["boxes"],
            classes=a["classes"],
            types=a["types"],
            track_ids=a["track_ids"],
            actor_ids=a["actor_ids"],
            velocities=a["velocities"],
            num_points=a["num_points"],
            future=a["future"],
            future_valid=a["future_valid"],
            past=a["past"],
            past_valid=a["past_valid"],
            map=self.map(loc.sequence),
            sequence=loc.sequence,
            index_in_sequence=loc.index_in_sequence,
        )

    def __iter__(self) -> Iterator[Frame]:
        for i in range(len(self)):
            yield self[i]


def open_dataset(path: str | Path) -> Dataset:
    """Open a dataset directory written by ``simlidar generate``."""
    return Dataset(path)
