"""How much of each box the LiDAR could see: the fraction of its rays not blocked in front of it.

Neither exported format has a LiDAR visibility (nuScenes bins camera visibility, KITTI flags
occlusion in the image), so both get this estimate: take the range-image window that the box's
corners span, and count the rays there that returned from something *in front of* the box (a
return nearer than the box's nearest point, from anything but the box's own track). Rays that
hit the box, pass it, or return nothing are unblocked. The window is the box's bounding rectangle
in azimuth and elevation, a little larger than its silhouette, so the figure is an estimate.
"""

from __future__ import annotations

import numpy as np

from ..geometry import box_corners, wrap_angle
from ..sensor import elevation_to_row

__all__ = ["lidar_visibility"]

# A return this much nearer than the box's nearest point blocks it (range noise is ~2 cm).
_MARGIN_M = 0.25


def _nearest_distance(boxes: np.ndarray) -> np.ndarray:
    """(N,) distance from the sensor's origin to the nearest point of each box."""
    c, s = np.cos(boxes[:, 6]), np.sin(boxes[:, 6])
    # The origin in each box's frame, then its offset from the box (0 along axes it lies within).
    lx = -(c * boxes[:, 0] + s * boxes[:, 1])
    ly = -(-s * boxes[:, 0] + c * boxes[:, 1])
    local = np.stack([lx, ly, -boxes[:, 2]], axis=1)
    outside = np.maximum(np.abs(local) - boxes[:, 3:6] / 2.0, 0.0)
    return np.linalg.norm(outside, axis=1)


def lidar_visibility(
    boxes: np.ndarray,
    track_ids: np.ndarray,
    num_points: np.ndarray,
    xyz: np.ndarray,
    valid: np.ndarray,
    instance: np.ndarray,
    elevation: np.ndarray,
    level: np.ndarray | None = None,
) -> np.ndarray:
    """(N,) float64 in [0, 1]: the unblocked fraction of each box's window; 0 for a box with no points.

    boxes (N, 7) in the label frame; xyz (H, W, 3), valid (H, W), instance (H, W): the sweep, in the
    sensor frame; elevation (H,): the beam table (row 0 highest); level (4, 4): level <- sensor
    (``Dataset.level``; None: a level mount, the label frame is the sensor frame).
    """
    n = len(boxes)
    out = np.zeros(n)
    if n == 0:
        return out
    width = valid.shape[1]
    rng = np.sqrt(np.einsum("hwc,hwc->hw", xyz, xyz))
    corners, centres = box_corners(boxes), boxes[:, :3]
    # The window is in the range image: a tilted sensor's corners and centres into the sensor frame.
    if level is not None and not np.array_equal(level, np.eye(4)):
        rotation = np.asarray(level, np.float64)[:3, :3]  # p_sensor = R^T p_level, so rows times R
        corners, centres = corners @ rotation, centres @ rotation
    centre_az = np.arctan2(centres[:, 1], centres[:, 0])
    # Corner azimuths relative to the centre's, so a box straddling +-pi (behind) spans no wrap.
    rel = wrap_angle(np.arctan2(corners[..., 1], corners[..., 0]) - centre_az[:, None])
    scale = width / (2.0 * np.pi)
    col_lo = np.floor((np.pi - centre_az - rel.max(axis=1)) * scale).astype(np.int64)
    col_hi = np.floor((np.pi - centre_az - rel.min(axis=1)) * scale).astype(np.int64)
    el = np.arctan2(corners[..., 2], np.hypot(corners[..., 0], corners[..., 1]))
    row_lo = elevation_to_row(el.max(axis=1), elevation)
    row_hi = elevation_to_row(el.min(axis=1), elevation)
    limit = _nearest_distance(boxes) - _MARGIN_M  # the frames share their origin: the same distance
    # A loop over boxes (tens per frame), each a small vectorised window.
    for j in np.flatnonzero(num_points > 0):
        rows = slice(row_lo[j], row_hi[j] + 1)
        cols = np.arange(col_lo[j], col_hi[j] + 1) % width
        blocked = valid[rows][:, cols] & (instance[rows][:, cols] != track_ids[j]) & (rng[rows][:, cols] < limit[j])
        out[j] = 1.0 - float(blocked.mean())
    return out
