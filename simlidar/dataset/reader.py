"""The one way into a dataset: ``simlidar.dataset.open(path)`` (docs/dataset-format.md).

Nothing is unpickled: arrays are read with ``allow_pickle=False`` and the manifest is JSON.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..npzfile import NpzReader
from ..schema import (
    EGO_BODY,
    LABEL_NAMES,
    LABELS,
    READER_ARRAYS,
    SECOND_RETURN_READ,
    SWEEP_NAMES,
    FrameArray,
    FrameLabels,
    LabelAccess,
    frame_size,
    signal_count,
    spec,
)
from ..sensor import LidarSpec, lifted_mount
from ..sensor.weather import Weather
from ..sweep import SECOND_RETURN_FIELDS, SecondReturn, Sweep, firing_fractions
from .format import FORMAT_NAME, MANIFEST, READABLE_VERSIONS, frame_member, sequence_dir, shard_name
from .level import label_pose, level_points
from .points import beam_geometry, decode_points
from .shardfile import ShardReader

__all__ = ["DERIVATIONS", "Dataset", "DatasetError", "Frame", "frame_arrays", "stored_names"]

Beams = tuple[np.ndarray, np.ndarray]  # points.beam_geometry(sensor): (H, W, 3) directions, (H, W) firing fractions

# How each array some version derives is computed from what it stores (the schema says which version
# derives which array from which): v2 stores no valid (range > 0) and the points as codes.
DERIVATIONS: dict[str, Callable[[dict[str, np.ndarray], Beams], np.ndarray]] = {
    "xyz": lambda a, beams: decode_points(a["points"], a["range"], *beams, a["sensor_motion"]),
    "valid": lambda a, beams: a["range"] > 0,
    "xyz2": lambda a, beams: decode_points(a["points2"], a["range2"], *beams, a["sensor_motion"]),
    "valid2": lambda a, beams: a["range2"] > 0,
}
_READ_NAMES = tuple(a.name for a in READER_ARRAYS)
_SECOND_NAMES = tuple(a.name for a in SECOND_RETURN_READ)  # a dual-return dataset's frames have these too
_BODY_NAMES = tuple(a.name for a in EGO_BODY)  # and those of a sensor with the ego's body on, these
_LABELS_READ = ("timestamp", "ego_pose", *LABEL_NAMES)  # what Dataset.labels reads: no per-pixel array


def stored_names(specs: Sequence[FrameArray], version: int) -> list[str]:
    """The arrays a format-``version`` shard must give for frame arrays ``specs``, sorted.

    A stored array is read as it is, a derived one from its sources; an absent one is zeros, which
    needs N (S) when it has an N (S) axis: the first per-actor (per-link) label the version stores
    gives it. A version that stores no per-link label has S = 0: its frames read with no signals.
    """
    out: set[str] = set()
    for s in specs:
        rule = s.storage_in(version)
        if rule.kind == "stored":
            out.add(s.name)
        elif rule.kind == "derived":
            out.update(rule.sources)
        else:
            for symbol in {"N", "S"} & set(s.shape):
                sizing = [a.name for a in LABELS if a.shape[0] == symbol and a.storage_in(version).kind == "stored"]
                out.update(sizing[:1])
    return sorted(out)


def frame_arrays(stored: dict[str, np.ndarray], specs: Sequence[FrameArray], version: int, beams: Beams) -> dict:
    """Frame arrays ``specs`` (by name, in that order) from a format-``version`` shard's ``stored`` arrays
    (``stored_names(specs, version)`` of them): derived ones computed (``DERIVATIONS``), absent ones zeros.

    beams: ``points.beam_geometry(sensor)``, for decoding the points and for H x W.
    """
    h, w = beams[1].shape
    out = {}
    for s in specs:
        rule = s.storage_in(version)
        if rule.kind == "stored":
            out[s.name] = stored[s.name]
        elif rule.kind == "derived":
            out[s.name] = DERIVATIONS[s.name](stored, beams)
        else:
            out[s.name] = s.zeros(h, w, frame_size(stored), signal_count(stored) or 0)
    return out


class DatasetError(InputError):
    """A dataset that cannot be read; the message names the file."""


@dataclass(frozen=True, eq=False)
class Frame(LabelAccess):
    """One labelled frame at the sweep's end. The sweep is in the sensor frame (``ego_pose``); the labels
    are in the label frame (``label_pose``): the sensor's level frame, which is the sensor frame itself
    unless the sensor is mounted off level (docs/conventions.md). ``level_xyz`` gives the points there.

    sweep:        the range image and its per-point ground truth (a simlidar.sweep.Sweep, as the
                  engine made it; ``sweep.time`` is recomputed from the timestamp). None in the
                  frames ``Dataset.labels`` gives.
    ego_pose:     (4, 4) float64 sensor -> world; timestamp: s from the scenario's start.
    labels:       the frame's per-actor labels (a FrameLabels, whose docstring lists them: boxes,
                  classes, track_ids, future, ...), each also an attribute of the frame:
                  ``frame.boxes`` is ``frame.labels.boxes``; ``len(frame)`` is N.
    map:          the sequence's HD-map layers: ``map.rasterize(pose, size_m, resolution_m)``
                  (pose: grid centre -> world, e.g. ``ego_pose``) and ``map.layers``.
    sequence:     index of the frame's sequence; index_in_sequence: its place there.
    self_return:  (H, W) bool, the pixels the ego's own body blocked (docs/lidar.md), where the sensor's
                  ``ego_body`` was on; None otherwise (and in the frames ``Dataset.labels`` gives).
    level:        (4, 4) float64 level <- sensor, the mount's roll and pitch (``LidarSpec.level``; the
                  identity for a level mount, and for every dataset from before tilted mounts).
    """

    sweep: Sweep | None
    ego_pose: np.ndarray
    timestamp: float
    labels: FrameLabels
    map: object
    sequence: int
    index_in_sequence: int
    self_return: np.ndarray | None = None
    level: np.ndarray = field(default_factory=lambda: np.eye(4))

    @property
    def label_pose(self) -> np.ndarray:
        """(4, 4) float64 label frame -> world: where boxes, trajectories and velocities are
        (``ego_pose`` itself for a level mount)."""
        return label_pose(self.ego_pose, self.level)

    @property
    def level_xyz(self) -> np.ndarray:
        """(H, W, 3) float32 the sweep's points in the label frame, where they fall inside their boxes
        (``sweep.xyz`` itself for a level mount)."""
        if self.sweep is None:
            raise ValueError("a frame from Dataset.labels has no sweep")
        return level_points(self.sweep.xyz, self.level)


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
        # level <- sensor, the labels' frame (docs/conventions.md): the identity for a level mount; a tilted
        # dataset from before label_frame was labelled upright in its sensor frame, and reads as written
        self.level = self.sensor.level if self.manifest.get("label_frame") == "level" else np.eye(4)
        self.level.setflags(write=False)
        # datasets from before weather (issue 17) were all clear
        self.weather = Weather(**self.manifest.get("weather", {"kind": "clear"}))
        # a dual-return sensor's frames hold a second return (docs/returns.md); no other's do
        self.has_second_return = self.sensor.returns == "dual"
        # a sensor with the ego's body on, its self-returns (docs/lidar.md); datasets from before it: off
        self.has_self_return = self.sensor.ego_body != "off"
        self.array_names = (
            _READ_NAMES
            + (_SECOND_NAMES if self.has_second_return else ())
            + (_BODY_NAMES if self.has_self_return else ())
        )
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

    def mount(self, sequence: int) -> np.ndarray:
        """(4, 4) sensor -> vehicle of ``sequence``: the sensor's mount, raised by the height a mixture's
        sequence drew (its record's ``mixture.mount_dz_m``, docs/dataset-format.md); the same array for
        every sequence of a dataset without that draw."""
        return self._mounts.get(sequence, self.sensor.mount)

    @cached_property
    def _mounts(self) -> dict[int, np.ndarray]:
        out = {}
        for seq in self.manifest["sequences"]:
            dz = seq.get("mixture", {}).get("mount_dz_m")
            if dz is not None:
                out[int(seq["index"])] = lifted_mount(self.sensor.mount, dz)
        return out

    @property
    def mounts_vary(self) -> bool:
        """Whether the sequences were swept from mounts of their own (a mixture drawing the height)."""
        return bool(self._mounts)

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
        specs = [spec(name) for name in names]
        want = stored_names(specs, self.version)
        try:
            if self.version == 1:
                stored = {name: data[frame_member(loc.slot, name)] for name in want}
            else:
                stored = data.read(loc.slot, want)
            return frame_arrays(stored, specs, self.version, self.beams)
        except KeyError as exc:
            raise DatasetError(f"{self._shard_path(loc.sequence, loc.shard)}: missing {exc}") from None
        except Exception as exc:  # zlib, CRC, Blosc2 or header errors of a damaged member
            raise DatasetError(
                f"{self._shard_path(loc.sequence, loc.shard)}: damaged ({exc}); run `simlidar validate`"
            ) from None

    def read(self, index: int, names) -> dict[str, np.ndarray]:
        """Some arrays of one frame by their format names (``FRAME_ARRAYS``, and a dual-return dataset's
        ``schema.SECOND_RETURN_READ``: ``self.array_names``), decompressing only those."""
        unknown = [name for name in names if name not in self.array_names]
        if unknown:
            raise ValueError(f"unknown frame arrays {unknown}; known: {sorted(self.array_names)}")
        return self._read(self._location(index), names)

    def labels(self, index: int) -> Frame:
        """One frame without its sweep (``sweep`` None; no per-pixel array is read): a fraction of the
        cost of ``ds[index]``."""
        loc = self._location(index)
        return self._frame(loc, self._read(loc, _LABELS_READ), None)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        loc = self._location(index)
        a = self._read(loc, self.array_names)
        second = None
        if self.has_second_return:
            second = SecondReturn(**{name: a[f"{name}2"] for name in SECOND_RETURN_FIELDS})
        sweep = Sweep(
            **{name: a[name] for name in SWEEP_NAMES},
            elevation=self.sensor.elevation,
            azimuth=self.sensor.azimuth,
            pose=a["ego_pose"],
            timestamp=float(a["timestamp"]),
            time_offset=self._time_offset,
            second=second,
        )
        return self._frame(loc, a, sweep)

    def _frame(self, loc: _Location, a: dict[str, np.ndarray], sweep: Sweep | None) -> Frame:
        return Frame(
            self_return=a.get("self_return"),
            sweep=sweep,
            ego_pose=a["ego_pose"],
            timestamp=float(a["timestamp"]),
            labels=FrameLabels.from_arrays(a),
            map=self.map(loc.sequence),
            sequence=loc.sequence,
            index_in_sequence=loc.index_in_sequence,
            level=self.level,
        )

    def __iter__(self) -> Iterator[Frame]:
        for i in range(len(self)):
            yield self[i]
