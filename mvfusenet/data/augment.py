"""Training augmentation (Sec. 4.2): a random rigid transform A of the reference frame, applied to points,
poses, map and labels together (boxes, trajectories, velocities and the signals' stop lines).

A (4x4, rotation about z by up to +-45 deg, translation up to +-1 m in x and y and +-0.2 m in z) acts as
a virtual change of the sensor's mounting: every sweep of the window is re-expressed in the frame
``A`` maps it to, so each own-frame point p becomes A p, each pose P becomes P A^-1 (the world is
unchanged: P A^-1 A p = P p), boxes, trajectories and velocities are transformed by A, and the map is
rasterised around the new pose (``ego_pose @ inv(A)``). Relative sweep motion is conjugated,
inv(P'_0) P'_k = A inv(P_0) P_k A^-1, so the whole window stays physically consistent.

A is a move of the label frame (where boxes are upright and the BEV grid lies). A tilted sensor's
points are in its sensor frame, level <- sensor = L away: they move by the same motion seen from
there, L^-1 A L, and the poses by its inverse; L itself is unchanged (for a level mount L = I).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from simlidar.geometry import invert, pose_from_xyz_yaw, transform_boxes, transform_points

from ..config import AugmentSpec
from .contract import FrameArrays, FrameLike, SweepArrays

__all__ = ["augment_frames", "random_transform"]


def random_transform(rng: np.random.Generator, spec: AugmentSpec) -> np.ndarray:
    """A uniformly drawn augmentation transform (4, 4) float64."""
    tx, ty = rng.uniform(-spec.xy_m, spec.xy_m, size=2)
    tz = rng.uniform(-spec.z_m, spec.z_m)
    yaw = rng.uniform(-spec.yaw_rad, spec.yaw_rad)
    return pose_from_xyz_yaw(tx, ty, tz, yaw)


def _check_transform(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise ValueError(f"augmentation must be a finite (4, 4) transform, got shape {a.shape}")
    # Trajectories are 2D: only rotations about z keep them exact.
    if np.abs(a[2, :2]).max() > 1e-9 or np.abs(a[:2, 2]).max() > 1e-9 or abs(a[2, 2] - 1.0) > 1e-9:
        raise ValueError("augmentation must rotate about z only")
    return a


def _xy(a: np.ndarray, xy: np.ndarray) -> np.ndarray:
    xy = np.asarray(xy, dtype=np.float64)
    return xy @ a[:2, :2].T + a[:2, 3]


def augment_frames(frames: Sequence[FrameLike], transform: np.ndarray) -> list[FrameArrays]:
    """The frames as seen from the augmented sensor frame (see the module docstring)."""
    a = _check_transform(transform)
    a_inv = invert(a)
    out = []
    for f in frames:
        s = f.sweep
        level = np.asarray(f.level, dtype=np.float64)
        if np.array_equal(level, np.eye(4)):
            a_sensor, a_sensor_inv = a, a_inv
        else:  # the same move of the points, seen from the tilted sensor
            a_sensor = invert(level) @ a @ level
            a_sensor_inv = invert(a_sensor)
        valid = np.asarray(s.valid, dtype=bool)
        xyz = np.where(valid[..., None], transform_points(a_sensor, np.asarray(s.xyz, dtype=np.float64)), 0.0)
        sweep = SweepArrays(
            xyz=xyz.astype(np.float32),
            valid=valid,
            intensity=s.intensity,
            range=np.where(valid, np.linalg.norm(xyz, axis=-1), 0.0).astype(np.float32),
            time=getattr(s, "time", None),
            label=getattr(s, "label", None),
            instance=getattr(s, "instance", None),
        )
        boxes = np.asarray(f.boxes, dtype=np.float64).reshape(-1, 7)
        # The geometric labels move with the frame; every other label (classes, ids, validity, signal
        # states) is kept. A stop line turns with the frame as a box does: its point and its heading.
        stops = np.asarray(f.labels.signal_xyz, dtype=np.float64).reshape(-1, 3)
        labels = dataclasses.replace(
            f.labels,
            boxes=transform_boxes(a, boxes) if len(boxes) else boxes.copy(),
            future=_xy(a, f.future),
            past=_xy(a, f.past),
            velocities=np.asarray(f.velocities, dtype=np.float64) @ a[:3, :3].T,
            signal_xyz=transform_points(a, stops),
            signal_yaw=np.asarray(f.labels.signal_yaw, dtype=np.float64) + np.arctan2(a[1, 0], a[0, 0]),
        )
        out.append(
            FrameArrays(
                sweep=sweep,
                ego_pose=np.asarray(f.ego_pose, dtype=np.float64) @ a_sensor_inv,
                timestamp=f.timestamp,
                labels=labels,
                map=f.map,
                level=level,
            )
        )
    return out
