"""The label frame of a frame: where its boxes are, when the sensor is mounted off level.

Points and range images are in the sensor frame as fired; boxes, trajectories, velocities and stop
lines are upright in the sensor's *level frame* (its origin and heading, z along the vehicle's up;
``LidarSpec.level`` is level <- sensor, a rotation by the mount's roll and pitch). For a level mount
the two frames are one and these functions hand their input back unchanged (docs/conventions.md).
"""

from __future__ import annotations

import numpy as np

__all__ = ["is_identity", "label_pose", "level_points"]


def is_identity(level: np.ndarray) -> bool:
    """Whether a level <- sensor rotation (4, 4) is exactly the identity (a level mount)."""
    return bool(np.array_equal(level, np.eye(4)))


def label_pose(ego_pose: np.ndarray, level: np.ndarray) -> np.ndarray:
    """(4, 4) label frame -> world from the sensor -> world ``ego_pose`` and level <- sensor ``level``."""
    if is_identity(level):
        return ego_pose
    back = np.eye(4)
    back[:3, :3] = np.asarray(level, np.float64)[:3, :3].T  # a rotation's inverse
    return np.asarray(ego_pose, np.float64) @ back


def level_points(xyz: np.ndarray, level: np.ndarray) -> np.ndarray:
    """Sensor-frame points (..., 3) in the label frame, in their own dtype (invalid pixels' zeros stay zero)."""
    if is_identity(level):
        return xyz
    xyz = np.asarray(xyz)
    out = xyz.astype(np.float64) @ np.asarray(level, np.float64)[:3, :3].T
    return out.astype(xyz.dtype)
