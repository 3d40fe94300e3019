"""The frames an export needs, read through the reader API only (``simlidar.dataset``).

One ``Dataset.read`` per frame decompresses the pose, every label array (a few hundred bytes) and
just the sweep arrays used (not the range, velocity or labels images), which is most of an export's
time.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from ..dataset import LABEL_NAMES, Dataset, FrameLabels, LabelAccess, label_pose
from ..errors import InputError
from ._visibility import lidar_visibility

__all__ = ["ExportFrame", "dataset_identity", "frame_locations", "map_types", "read_frames"]

# The pose, every label, and the sweep arrays the points and the visibility come from.
_ARRAYS = ("timestamp", "ego_pose", *LABEL_NAMES, "xyz", "valid", "intensity", "instance")


@dataclass(frozen=True, eq=False)
class ExportFrame(LabelAccess):
    """One frame, reduced to what the writers use, at the sweep's end: points in the sensor frame
    (``ego_pose``: sensor -> world), labels in the label frame (``label_pose``; docs/conventions.md).

    labels: the frame's FrameLabels as the reader gives them, also as attributes (``frame.boxes``, ...).
    points (M, 3) float32, intensity (M,) float32 (as stored, ~0..1), ring (M,) int64: the valid returns
    in range-image order (row by row); ring is the row (0 = highest beam). A dual-return dataset's
    second returns follow the first ones, in the same order (docs/export.md): the first
    ``first_returns`` rows are the first returns.
    visibility (N,): lidar_visibility of each box.
    level (4, 4): level <- sensor, the dataset's (``Dataset.level``; the identity for a level mount).
    """

    index: int
    sequence: int
    index_in_sequence: int
    timestamp: float
    ego_pose: np.ndarray
    labels: FrameLabels
    points: np.ndarray
    intensity: np.ndarray
    ring: np.ndarray
    visibility: np.ndarray
    first_returns: int
    level: np.ndarray

    @property
    def label_pose(self) -> np.ndarray:
        """(4, 4) label frame -> world: where the boxes are (``ego_pose`` for a level mount)."""
        return label_pose(self.ego_pose, self.level)


def dataset_identity(manifest: dict) -> str:
    """Hex digest of what makes a dataset itself (scenario, seeds, sensor, frame counts), not where it lies.

    Tokens derive from it, so exporting the same dataset twice, from anywhere, gives the same bytes.
    """
    keys = ("format", "scenario", "seed", "effects", "sensor", "sequences", "frames_per_sequence", "frames_written")
    text = json.dumps({k: manifest.get(k) for k in keys}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def frame_locations(dataset: Dataset, frames: Sequence[int] | None = None) -> list[tuple[int, int, int]]:
    """(index, sequence, index_in_sequence) of the frames to export (default: all), in dataset order."""
    where: dict[int, tuple[int, int]] = {}
    for seq in range(dataset.num_sequences):
        span = dataset.sequence_frames(seq)
        for k, i in enumerate(span):
            where[i] = (seq, k)
    chosen = range(len(dataset)) if frames is None else sorted(set(int(i) for i in frames))
    missing = [i for i in chosen if i not in where]
    if missing:
        raise InputError(f"frame {missing[0]} out of range: the dataset has {len(dataset)} frames")
    return [(i, *where[i]) for i in chosen]


def read_frames(dataset: Dataset, locations: Sequence[tuple[int, int, int]]) -> Iterator[ExportFrame]:
    elevation = dataset.sensor.elevation
    second = dataset.has_second_return
    names = (*_ARRAYS, "xyz2", "valid2", "intensity2") if second else _ARRAYS
    for index, sequence, k in locations:
        a = dataset.read(index, names)
        valid = a["valid"]
        labels = FrameLabels.from_arrays(a)  # the schema's dtypes: boxes (N, 7) float64, types str, ...
        points, intensity, ring = a["xyz"][valid], a["intensity"][valid], np.nonzero(valid)[0]
        first = len(points)
        if second:  # the second returns after the first, in the same columns
            valid2 = a["valid2"]
            points = np.concatenate([points, a["xyz2"][valid2]])
            intensity = np.concatenate([intensity, a["intensity2"][valid2]])
            ring = np.concatenate([ring, np.nonzero(valid2)[0]])
        yield ExportFrame(
            index=index,
            sequence=sequence,
            index_in_sequence=k,
            timestamp=float(a["timestamp"]),
            ego_pose=a["ego_pose"],
            labels=labels,
            points=points,
            intensity=intensity,
            ring=ring,
            visibility=lidar_visibility(
                labels.boxes,
                labels.track_ids,
                labels.num_points,
                a["xyz"],
                valid,
                a["instance"],
                elevation,
                dataset.level,
            ),
            first_returns=first,
            level=dataset.level,
        )


def map_types(
    types: np.ndarray, classes: np.ndarray, by_type: dict[str, str], by_class: dict[int, str], fallback: str
) -> np.ndarray:
    """(N,) target names: a type's own entry if it has one, else its class's (SUMO vTypes are user-named),
    else ``fallback``."""
    out = np.array([by_class.get(int(c), fallback) for c in classes], dtype=object)
    for t, name in by_type.items():
        out[types == t] = name
    return out.astype(str)
