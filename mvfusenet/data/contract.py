"""The frame contract between the dataset reader (``simlidar.dataset``) and the model's data pipeline.

The reader's frames are used only through these protocols; ``SweepArrays``/``FrameArrays`` are plain
implementations of them (augmentation returns them, tests build them). A frame's labels are the dataset's
own record, ``simlidar.dataset.FrameLabels`` (its fields, shapes and dtypes come from the frame schema),
each also an attribute of the frame (``frame.boxes`` is ``frame.labels.boxes``).

Frames (docs/conventions.md): x forward, y left, z up; poses 4x4 float64 frame -> world; a sweep's
points are in the sensor frame at the sweep's end time (motion-compensated); boxes, trajectories and
velocities are in the label frame: the sensor's level frame, ``level`` (level <- sensor) times the
sensor frame, which is the sensor frame itself (``level`` the identity) unless the sensor is tilted.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from simlidar.dataset import FrameLabels, LabelAccess

__all__ = ["FrameArrays", "FrameLike", "MapLike", "SensorLike", "SweepArrays", "SweepLike"]


@runtime_checkable
class SweepLike(Protocol):
    """One LiDAR sweep as an H x W range image (H beams, W columns of the sensor): what the model reads.

    xyz (H, W, 3) float32 sensor frame at sweep end; valid (H, W) bool; intensity (H, W) float32.
    (The reader's sweeps carry more: range, firing time, per-point labels; the model does not read them.)
    """

    xyz: np.ndarray
    valid: np.ndarray
    intensity: np.ndarray


@runtime_checkable
class MapLike(Protocol):
    """HD-map layers rasterisable in BEV."""

    layers: tuple[str, ...]

    def rasterize(self, pose: np.ndarray, size_m: float, resolution_m: float) -> np.ndarray:
        """(C, n, n) float32 raster on the conventions.md BEV grid whose frame -> world pose is ``pose``."""
        ...


@runtime_checkable
class FrameLike(Protocol):
    """One labelled frame (every 0.1 s).

    sweep; ego_pose (4, 4) float64 sensor -> world at the sweep end; level (4, 4) float64 level <- sensor
    (the labels' frame; the identity for a level mount); timestamp float s; labels, a
    ``FrameLabels`` (boxes (N, 7) [x, y, z, l, w, h, yaw], classes, track_ids, future (N, 30, 2) centres at
    +0.1 .. +3.0 s, ...: its docstring lists them); map. The labels the model reads are attributes of the
    frame as well: those declared after ``map`` (names of the schema's labels, which a test checks).
    """

    sweep: SweepLike
    ego_pose: np.ndarray
    level: np.ndarray
    timestamp: float
    labels: FrameLabels
    map: MapLike
    boxes: np.ndarray
    classes: np.ndarray
    track_ids: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    past: np.ndarray
    velocities: np.ndarray
    num_points: np.ndarray


@runtime_checkable
class SensorLike(Protocol):
    """The dataset's sensor: ``elevation`` (H,) radians, strictly descending (row 0 the highest beam)."""

    elevation: np.ndarray


@dataclass(frozen=True)
class SweepArrays:
    """A concrete ``SweepLike``, with the reader's other per-pixel arrays where known (else None): range
    (H, W) float32, time (H, W) float64 firing time, label (H, W) uint8 Semantic, instance (H, W) int32."""

    xyz: np.ndarray
    valid: np.ndarray
    intensity: np.ndarray
    range: np.ndarray | None = None
    time: np.ndarray | None = None
    label: np.ndarray | None = None
    instance: np.ndarray | None = None


@dataclass(frozen=True)
class FrameArrays(LabelAccess):
    """A concrete ``FrameLike``: ``frame.boxes`` etc. read ``frame.labels`` (``FrameLabels.empty()`` for a
    frame without labels, as in the closed loop); ``level`` defaults to a level mount's identity."""

    sweep: SweepLike
    ego_pose: np.ndarray
    timestamp: float
    labels: FrameLabels
    map: MapLike
    level: np.ndarray = field(default_factory=lambda: np.eye(4))
