"""The environment's ``rgb_array`` frame: a BEV picture around the ego, drawn straight into an array.

The colours and layers follow ``simlidar render``'s picture (map, LiDAR returns, boxes by class,
the route ahead), without matplotlib, so rendering every step of an episode costs milliseconds.
"""

from __future__ import annotations

import functools

import numpy as np

from ..classes import Semantic
from ..geometry import points_in_boxes, pose_from_xyz_yaw, transform_points

__all__ = ["CLASS_RGB", "render_bev"]

SIZE_M = 80.0
RESOLUTION_M = 0.25
CLASS_RGB = {
    int(Semantic.VEHICLE): (230, 60, 50),
    int(Semantic.PEDESTRIAN): (250, 160, 30),
    int(Semantic.BICYCLE): (160, 80, 220),
}
_EGO_RGB = (60, 140, 255)
_ROUTE_RGB = (60, 200, 90)


def _cells(local_xy: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ego-frame xy (N, 2) -> (row, col, inside) on the conventions.md grid (row 0 forward, col 0 left)."""
    half = SIZE_M / 2.0
    row = np.floor((half - local_xy[:, 0]) / RESOLUTION_M).astype(np.int64)
    col = np.floor((half - local_xy[:, 1]) / RESOLUTION_M).astype(np.int64)
    inside = (row >= 0) & (row < n) & (col >= 0) & (col < n)
    return row, col, inside


@functools.cache
def _cell_centres(n: int) -> np.ndarray:
    """(n², 3) centres of the picture's cells in the ego frame, row-major (x from the row, y from the column)."""
    centres = SIZE_M / 2.0 - (np.arange(n) + 0.5) * RESOLUTION_M
    xy = np.stack(np.meshgrid(centres, centres, indexing="ij"), axis=-1).reshape(-1, 2)
    return np.column_stack([xy, np.zeros(len(xy))])


def render_bev(snap, world, readout) -> np.ndarray:
    """(n, n, 3) uint8 picture of ``snap`` (a :class:`~simlidar.envs.world.Snapshot`) around the ego."""
    state = snap.state
    ego = state.ego
    n = round(SIZE_M / RESOLUTION_M)
    frame = pose_from_xyz_yaw(readout.x, readout.y, 0.0, readout.yaw)
    layers = world.map.rasterize(frame, SIZE_M, RESOLUTION_M)
    img = np.full((n, n, 3), 18, np.uint8)
    img[layers[4] > 0] = (45, 45, 55)  # sidewalks
    img[layers[0] > 0] = (62, 62, 72)  # drivable
    img[layers[3] > 0] = (85, 85, 95)  # crossings
    img[layers[2] > 0] = (120, 120, 130)  # lane boundaries
    to_local = np.linalg.inv(frame)
    if world.route is not None:
        s = np.arange(readout.progress_m, min(readout.progress_m + SIZE_M, world.route.length), 0.2)
        pts = np.array([world.route.point_at(v) for v in s]) if len(s) else np.zeros((0, 2))
        local = transform_points(to_local, np.column_stack([pts, np.zeros(len(pts))]))[:, :2]
        r, c, ok = _cells(local, n)
        img[r[ok], c[ok]] = _ROUTE_RGB
    if snap.sweep is not None:
        sweep = snap.sweep
        xyz = sweep.xyz[sweep.valid]
        local = transform_points(to_local @ sweep.pose, xyz.astype(np.float64))[:, :2]
        r, c, ok = _cells(local, n)
        img[r[ok], c[ok]] = (235, 235, 235)
    # boxes: fill every cell whose centre lies inside (ego last, on top)
    half = SIZE_M / 2.0
    boxes, colours = [], []
    if len(state):
        local = transform_points(to_local, state.center)
        yaw = state.yaw - readout.yaw
        near = np.all(np.abs(local[:, :2]) < half + 10.0, axis=1)
        for i in np.flatnonzero(near):
            boxes.append([*local[i, :2], 0.0, *state.size[i, :2], 1.0, yaw[i]])
            colours.append(CLASS_RGB.get(int(state.semantic[i]), (200, 200, 200)))
    if ego is not None:
        boxes.append([0.0, 0.0, 0.0, ego.size[0], ego.size[1], 1.0, 0.0])
        colours.append(_EGO_RGB)
    if boxes:
        inside = points_in_boxes(_cell_centres(n), np.asarray(boxes))
        flat = img.reshape(-1, 3)
        for k, colour in enumerate(colours):
            flat[inside[:, k]] = colour
    return img
