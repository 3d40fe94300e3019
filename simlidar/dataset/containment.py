"""How well a frame's boxes hold their actors' points: the measure behind the label tests and
``tools/box_containment.py``.

Each actor return (``sweep.instance``) was fired at its own time; it is carried with its actor to
the sweep's end (``velocities * (timestamp - time)``, ignoring the actor's turn during the sweep)
and measured in its box's frame.
"""

from __future__ import annotations

import numpy as np

from ..geometry import box_poses, invert, transform_points

__all__ = ["box_excess"]


def box_excess(frame, xyz: np.ndarray) -> np.ndarray:
    """(M,) m by which each actor return of ``frame`` (a :class:`~simlidar.dataset.Frame`; points
    ``xyz`` (H, W, 3) in the frame the boxes are in, ``frame.level_xyz``) lies outside its box,
    negative inside; actor by actor in the order of ``frame.track_ids``."""
    out = [np.zeros(0)]
    for j, track in enumerate(frame.track_ids):
        mine = frame.sweep.instance == track
        if mine.any():
            dt = frame.timestamp - frame.sweep.time[mine]
            points = xyz[mine].astype(np.float64) + dt[:, None] * frame.velocities[j]
            local = transform_points(invert(box_poses(frame.boxes[j])), points)
            out.append((np.abs(local) - frame.boxes[j, 3:6] / 2).max(axis=1))
    return np.concatenate(out)
