"""What `simlidar view` shows, as plain numpy arrays in the world frame.

No rerun here: these are the testable half of the viewer, and ``stream.py`` only wraps them in
rerun archetypes. Everything is vectorised over points, boxes and trajectory steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..classes import Semantic
from ..dataset.reader import Frame
from ..geometry import make_pose, transform_boxes, transform_points
from ..render import _MAP_TINT, CLASS_COLOURS

__all__ = [
    "AREA_LAYERS",
    "LINE_LAYERS",
    "MapQuad",
    "box_labels",
    "class_annotations",
    "ground_height",
    "layer_rgb",
    "map_lines",
    "map_quad",
    "rgb8",
    "trajectory_strips",
    "world_boxes",
    "world_points",
]

# The map's area layers, drawn in this order into one texture (a crossing lies on the drivable area).
AREA_LAYERS: tuple[str, ...] = ("drivable_area", "sidewalks", "crossings")
# The map's line layers: MapLayers attribute -> the layer name whose colour they take.
LINE_LAYERS: dict[str, str] = {"centerlines": "lane_centerlines", "boundaries": "lane_boundaries"}
_MAP_BACKGROUND = 0.08  # as render.py: the ground off the network
_MAX_TEXTURE = 2048  # texture side in pixels at most (GPU limits; a 4-8 MiB image at most)


def rgb8(colour: tuple[float, float, float]) -> tuple[int, int, int]:
    r, g, b = (round(255 * c) for c in colour)
    return r, g, b


def layer_rgb(name: str) -> tuple[int, int, int]:
    """RGB 0-255 of a map layer, as render.py tints it."""
    return rgb8(_MAP_TINT[name])


def class_annotations() -> list[tuple[int, str, tuple[int, int, int]]]:
    """(class id, name, RGB 0-255) of every ``Semantic`` class, in render.py's palette."""
    return [(int(c), c.name.lower(), rgb8(CLASS_COLOURS[c])) for c in Semantic]


def world_points(frame: Frame) -> tuple[np.ndarray, np.ndarray]:
    """The frame's returns in the world frame: (M, 3) float32 positions and (M,) uint8 class ids."""
    valid = frame.sweep.valid
    xyz = transform_points(frame.ego_pose, frame.sweep.xyz[valid].astype(np.float64))
    return xyz.astype(np.float32), frame.sweep.label[valid]


def world_second_points(frame: Frame) -> tuple[np.ndarray, np.ndarray]:
    """A dual-return frame's second returns as :func:`world_points` gives the first (none for any other)."""
    second = frame.sweep.second
    if second is None:
        return np.zeros((0, 3), np.float32), np.zeros(0, np.uint8)
    xyz = transform_points(frame.ego_pose, second.xyz[second.valid].astype(np.float64))
    return xyz.astype(np.float32), second.label[second.valid]


def world_boxes(frame: Frame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centres (N, 3), half sizes (N, 3) and rotations as xyzw quaternions about z (N, 4), world frame
    (through the label frame, where boxes are upright: ``Frame.label_pose``)."""
    boxes = transform_boxes(frame.label_pose, np.asarray(frame.boxes, np.float64).reshape(-1, 7))
    half = boxes[:, 3:6] / 2.0  # [l, w, h] lie along the box's own x, y, z
    yaw = boxes[:, 6]
    quat = np.zeros((len(boxes), 4))
    quat[:, 2], quat[:, 3] = np.sin(yaw / 2.0), np.cos(yaw / 2.0)
    return boxes[:, :3], half, quat


def box_labels(frame: Frame) -> list[str]:
    """``"<type> <track id>"`` per box, e.g. ``"car 12"``."""
    return [f"{t} {int(i)}" for t, i in zip(frame.types.tolist(), frame.track_ids.tolist(), strict=True)]


def trajectory_strips(frame: Frame, which: str) -> tuple[list[np.ndarray], np.ndarray]:
    """Past or future centre tracks as world-frame line strips through the box centre.

    which: ``"past"`` (oldest step first, ending at the centre) or ``"future"`` (from the centre on).
    Only valid steps are kept; a box with none gives no strip. Returns the strips ((K_i, 3) each)
    and the index of the box each belongs to (for its class). Steps are drawn at the box centre's
    height: the trajectories are 2D.
    """
    if which not in ("past", "future"):
        raise ValueError(f"which must be 'past' or 'future', got '{which}'")
    boxes = np.asarray(frame.boxes, np.float64).reshape(-1, 7)
    xy = np.asarray(getattr(frame, which), np.float64)
    valid = np.asarray(getattr(frame, f"{which}_valid"), bool)
    centre, here = boxes[:, None, :2], np.ones((len(boxes), 1), bool)
    if which == "past":
        xy, valid = np.concatenate([xy, centre], axis=1), np.concatenate([valid, here], axis=1)
    else:
        xy, valid = np.concatenate([centre, xy], axis=1), np.concatenate([here, valid], axis=1)
    z = np.broadcast_to(boxes[:, None, 2:3], (*xy.shape[:2], 1))
    world = transform_points(frame.label_pose, np.concatenate([xy, z], axis=-1))
    owner = np.flatnonzero(valid.sum(axis=1) >= 2)  # the centre alone is no line
    counts = valid[owner].sum(axis=1)
    strips = np.split(world[owner][valid[owner]].astype(np.float32), np.cumsum(counts)[:-1])
    return (strips if len(owner) else []), owner


def ground_height(frame: Frame) -> float:
    """The road's height in the world under the ego: the median road return (0 without any)."""
    road = frame.sweep.valid & (frame.sweep.label == Semantic.ROAD)
    if not road.any():
        return 0.0
    return float(np.median(transform_points(frame.ego_pose, frame.sweep.xyz[road].astype(np.float64))[:, 2]))


@dataclass(frozen=True)
class MapQuad:
    """The map's area layers as one textured square on the ground.

    texture:   (n, n, 3) uint8, row 0 at the square's +x edge and column 0 at its +y edge (the BEV
               grid convention of docs/conventions.md, for a grid aligned with the world axes).
    vertices:  (4, 3) the centres of the corner cells; texcoords (4, 2) rerun UVs (origin top-left)
               of those cell centres; triangles (2, 3).
    """

    texture: np.ndarray
    vertices: np.ndarray
    texcoords: np.ndarray
    triangles: np.ndarray


def _map_bounds(layers, fallback_xy: np.ndarray, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """World (lo, hi) xy of the map: its raster if it has one, else the given points +- margin."""
    grid = getattr(layers, "grid", None)
    if grid is not None:
        lo = np.asarray(grid.origin, np.float64)
        return lo, lo + np.asarray(grid.shape[::-1], np.float64) * float(grid.resolution)
    fallback_xy = np.asarray(fallback_xy, np.float64).reshape(-1, 2)
    return fallback_xy.min(axis=0) - margin, fallback_xy.max(axis=0) + margin


def map_quad(layers, z: float, fallback_xy: np.ndarray, margin: float = 50.0, resolution: float = 0.25) -> MapQuad:
    """The area layers of ``layers`` (a MapLayers) over the whole map, as a texture on a square at height z.

    The square covers the map's raster, or ``fallback_xy`` (e.g. the ego's path) +- ``margin`` for
    a map without one; cells are ``resolution`` m, coarser where the texture would pass 2048 pixels.
    """
    lo, hi = _map_bounds(layers, fallback_xy, margin)
    side = float(np.max(hi - lo))
    res = max(resolution, side / _MAX_TEXTURE)
    n = max(int(np.ceil(side / res)), 1)
    size = n * res  # a whole number of cells, as rasterize wants
    centre = (lo + hi) / 2.0
    raster = layers.rasterize(make_pose(np.eye(3), [centre[0], centre[1], 0.0]), size, res)
    texture = np.full((n, n, 3), _MAP_BACKGROUND)
    names = list(layers.layers)
    for name in AREA_LAYERS:
        if name in names:
            texture[raster[names.index(name)] > 0.5] = _MAP_TINT[name]
    # Cell (i, j) is at x = cx + S/2 - (i + 0.5) c, y = cy + S/2 - (j + 0.5) c: corners in UV order
    # top-left (row 0, col 0), top-right (row 0, col n-1), bottom-right, bottom-left.
    h = size / 2.0 - res / 2.0
    cx, cy = centre
    vertices = np.array([[cx + h, cy + h, z], [cx + h, cy - h, z], [cx - h, cy - h, z], [cx - h, cy + h, z]])
    u0, u1 = 0.5 / n, 1.0 - 0.5 / n  # cell centres: filtering then never bleeds across the edge
    texcoords = np.array([[u0, u0], [u1, u0], [u1, u1], [u0, u1]])
    triangles = np.array([[0, 1, 2], [0, 2, 3]], np.uint32)
    return MapQuad((texture * 255.0).round().astype(np.uint8), vertices, texcoords, triangles)


def map_lines(layers, z: float) -> dict[str, np.ndarray]:
    """The map's line layers as (S, 2, 3) world segments at height z, by layer name; empty ones left out."""
    out = {}
    for attr, name in LINE_LAYERS.items():
        seg = np.asarray(getattr(layers, attr, np.zeros((0, 2, 2))), np.float64).reshape(-1, 2, 2)
        if len(seg):
            out[name] = np.concatenate([seg, np.full((*seg.shape[:2], 1), z)], axis=-1).astype(np.float32)
    return out
