"""Per-frame detections and ground truth as plain numpy records (no torch: metrics need no GPU), and the
one rule for which actors a frame is evaluated against.

Boxes here are BEV boxes ``[x, y, l, w, yaw]`` in the reference sensor frame of the frame (the model is
evaluated in BEV; Sec. 3.5 parameterises a box by centre, size and orientation). The vertical extent
(centre ``z`` and ``height``) rides beside it, so that a 3D box ``[x, y, z, l, w, h, yaw]`` can be written.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simlidar.classes import Semantic
from simlidar.schema import FUTURE_STEPS

__all__ = ["BEV_BOX_DIM", "DETECTION_SEMANTICS", "FrameDetections", "GroundTruth", "ground_truth_mask", "per_actor"]

BEV_BOX_DIM = 5
# The detection classes (mvfusenet.config.DETECTION_CLASSES, repeated here without importing the config).
DETECTION_SEMANTICS: tuple[Semantic, ...] = (Semantic.VEHICLE, Semantic.PEDESTRIAN, Semantic.BICYCLE)


def ground_truth_mask(boxes, classes, num_points, roi_m: float, min_points: int) -> np.ndarray:
    """Which labelled actors of a frame count (N,) bool: a detection class, at least ``min_points``
    LiDAR returns in the frame's sweep ("objects observed in the current sweep", Sec. 3.4), and the box
    centre inside the square ROI of side ``roi_m`` centred on the sensor. The same actors are the
    training targets and the evaluation ground truth."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 7)
    classes = np.asarray(classes).reshape(len(boxes))
    num_points = np.asarray(num_points).reshape(len(boxes))
    half = roi_m / 2
    # (-S/2, S/2] on both axes: the cells of the conventions.md BEV grid (row 0 holds x = S/2)
    x, y = boxes[:, 0], boxes[:, 1]
    inside = (x > -half) & (x <= half) & (y > -half) & (y <= half)
    return np.isin(classes, [int(c) for c in DETECTION_SEMANTICS]) & (num_points >= min_points) & inside


def _as(a, dtype, shape_tail: tuple[int, ...], name: str, n: int | None) -> np.ndarray:
    a = np.asarray(a, dtype=dtype)
    if a.ndim != 1 + len(shape_tail) or a.shape[1:] != shape_tail or (n is not None and a.shape[0] != n):
        want = ("N", *shape_tail) if n is None else (n, *shape_tail)
        raise ValueError(f"{name} must have shape {want}, got {a.shape}")
    return a


@dataclass(frozen=True)
class FrameDetections:
    """What the model outputs for one frame.

    boxes:           (N, 5) float64 [x, y, l, w, yaw], reference sensor frame.
    classes:         (N,) uint8 ``simlidar.classes.Semantic``.
    scores:          (N,) float32 centre probability.
    waypoints:       (N, T, 2) float64 future centres (x, y) at +dt .. +T dt, reference sensor frame.
    waypoint_scales: (N, T, 2) float32 Laplace scales (m) along the axes of the frame the waypoints were
                     predicted in, whose heading in the reference frame is ``scale_yaw``.
    scale_yaw:       (N,) float64 that heading: the box yaw for actors forecast in their own frame (the
                     rotated ROI; centre-cell heads with ``trajectory.actor_frame``), else 0 (sensor axes).
    z, height:       (N,) float64 box centre height and box height (m); NaN where not predicted.
    """

    boxes: np.ndarray
    classes: np.ndarray
    scores: np.ndarray
    waypoints: np.ndarray
    waypoint_scales: np.ndarray
    scale_yaw: np.ndarray
    z: np.ndarray | None = None
    height: np.ndarray | None = None

    def __post_init__(self) -> None:
        boxes = _as(self.boxes, np.float64, (BEV_BOX_DIM,), "boxes", None)
        n = boxes.shape[0]
        waypoints = np.asarray(self.waypoints, dtype=np.float64)
        if waypoints.ndim != 3 or waypoints.shape[0] != n or waypoints.shape[2] != 2:
            raise ValueError(f"waypoints must have shape ({n}, T, 2), got {waypoints.shape}")
        t = waypoints.shape[1]
        object.__setattr__(self, "boxes", boxes)
        object.__setattr__(self, "classes", _as(self.classes, np.uint8, (), "classes", n))
        object.__setattr__(self, "scores", _as(self.scores, np.float32, (), "scores", n))
        object.__setattr__(self, "waypoints", waypoints)
        object.__setattr__(self, "waypoint_scales", _as(self.waypoint_scales, np.float32, (t, 2), "scales", n))
        object.__setattr__(self, "scale_yaw", _as(self.scale_yaw, np.float64, (), "scale_yaw", n))
        _vertical(self, n)

    def __len__(self) -> int:
        return self.boxes.shape[0]

    @property
    def boxes_3d(self) -> np.ndarray:
        """(N, 7) [x, y, z, l, w, h, yaw]."""
        return _boxes_3d(self.boxes, self.z, self.height)

    @classmethod
    def empty(cls, horizon: int) -> FrameDetections:
        return cls(
            boxes=np.zeros((0, BEV_BOX_DIM)),
            classes=np.zeros(0, np.uint8),
            scores=np.zeros(0, np.float32),
            waypoints=np.zeros((0, horizon, 2)),
            waypoint_scales=np.zeros((0, horizon, 2), np.float32),
            scale_yaw=np.zeros(0),
        )


def per_actor(values, n: int, *tail: int, dtype=np.float64, steps: int = FUTURE_STEPS) -> np.ndarray:
    """Per-actor waypoint rows as (n, T, *tail): T read from the array. A frame without actors has
    nothing to infer T from (``reshape(0, -1)`` is an error): its own T if it is (0, T, *tail), else
    ``steps``."""
    a = np.asarray(values, dtype=dtype)
    if n == 0 and a.size == 0:
        return a.reshape(0, a.shape[1] if a.ndim == 2 + len(tail) else steps, *tail)
    return a.reshape(n, -1, *tail)


@dataclass(frozen=True)
class GroundTruth:
    """The actors a frame is evaluated against (those that are also training targets).

    boxes:        (N, 5) float64 [x, y, l, w, yaw], reference sensor frame.
    classes:      (N,) uint8 Semantic.
    future:       (N, T, 2) float64 future centres, same frame.
    future_valid: (N, T) bool.
    track_ids:    (N,) int64.
    velocity:     (N, 2) float64 velocity over ground (m/s), sensor axes; NaN where unknown.
    z, height:    (N,) float64 box centre height and box height (m); NaN where unknown.
    """

    boxes: np.ndarray
    classes: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    track_ids: np.ndarray
    velocity: np.ndarray | None = None
    z: np.ndarray | None = None
    height: np.ndarray | None = None

    def __post_init__(self) -> None:
        boxes = _as(self.boxes, np.float64, (BEV_BOX_DIM,), "boxes", None)
        n = boxes.shape[0]
        future = np.asarray(self.future, dtype=np.float64)
        if future.ndim != 3 or future.shape[0] != n or future.shape[2] != 2:
            raise ValueError(f"future must have shape ({n}, T, 2), got {future.shape}")
        t = future.shape[1]
        object.__setattr__(self, "boxes", boxes)
        object.__setattr__(self, "classes", _as(self.classes, np.uint8, (), "classes", n))
        object.__setattr__(self, "future", future)
        object.__setattr__(self, "future_valid", _as(self.future_valid, bool, (t,), "future_valid", n))
        object.__setattr__(self, "track_ids", _as(self.track_ids, np.int64, (), "track_ids", n))
        v = np.full((n, 2), np.nan) if self.velocity is None else self.velocity
        object.__setattr__(self, "velocity", _as(v, np.float64, (2,), "velocity", n))
        _vertical(self, n)

    def __len__(self) -> int:
        return self.boxes.shape[0]

    @property
    def boxes_3d(self) -> np.ndarray:
        """(N, 7) [x, y, z, l, w, h, yaw]."""
        return _boxes_3d(self.boxes, self.z, self.height)

    @classmethod
    def from_labels(
        cls, boxes, classes, num_points, future, future_valid, track_ids, velocities, roi_m: float, min_points: int
    ) -> GroundTruth:
        """The evaluation ground truth of a frame's labels (``ground_truth_mask``): boxes (N, 7), classes
        (N,), num_points (N,), future (N, T, 2), future_valid (N, T), track_ids (N,), velocities (N, 3).
        Non-finite waypoints count as invalid."""
        boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 7)
        n = len(boxes)
        keep = ground_truth_mask(boxes, classes, num_points, roi_m, min_points)
        future = per_actor(future, n, 2)
        valid = per_actor(future_valid, n, dtype=bool) & np.all(np.isfinite(future), axis=-1)
        return cls(
            boxes=boxes[keep][:, [0, 1, 3, 4, 6]],
            classes=np.asarray(classes).reshape(n)[keep].astype(np.uint8),
            future=np.where(valid[..., None], future, 0.0)[keep],
            future_valid=valid[keep],
            track_ids=np.asarray(track_ids).reshape(n)[keep].astype(np.int64),
            velocity=np.asarray(velocities, dtype=np.float64).reshape(n, 3)[keep, :2],
            z=boxes[keep, 2],
            height=boxes[keep, 5],
        )


def _vertical(record, n: int) -> None:
    for name in ("z", "height"):
        value = getattr(record, name)
        object.__setattr__(record, name, _as(np.full(n, np.nan) if value is None else value, np.float64, (), name, n))


def _boxes_3d(bev: np.ndarray, z: np.ndarray, height: np.ndarray) -> np.ndarray:
    return np.stack([bev[:, 0], bev[:, 1], z, bev[:, 2], bev[:, 3], height, bev[:, 4]], axis=1).reshape(-1, 7)
