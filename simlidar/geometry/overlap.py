"""Overlap of bird's-eye-view rectangles ``[x, y, l, w, yaw]`` by the separating-axis theorem.

A BEV box is the footprint of a 3D box ``[x, y, z, l, w, h, yaw]`` (:func:`bev_boxes` drops z and
h): centre ``(x, y)``, length ``l`` along the heading ``yaw`` (counter-clockwise from +x), width
``w`` across it. Rectangles are closed sets: boxes that touch overlap.
"""

from __future__ import annotations

import numpy as np

from .boxes import BOX_DIM, box_corners

__all__ = ["BEV_DIM", "bev_box_corners", "bev_boxes", "bev_boxes_overlap", "bev_pairs_overlap"]

BEV_DIM = 5


def _check(boxes: np.ndarray, name: str) -> np.ndarray:
    boxes = np.asarray(boxes, dtype=np.float64)
    if boxes.ndim == 0 or boxes.shape[-1] != BEV_DIM:
        raise ValueError(f"{name} must have a last dimension of {BEV_DIM} [x, y, l, w, yaw], got shape {boxes.shape}")
    return boxes


def bev_boxes(boxes: np.ndarray) -> np.ndarray:
    """Footprints (..., 5) ``[x, y, l, w, yaw]`` of 3D boxes (..., 7) ``[x, y, z, l, w, h, yaw]``."""
    boxes = np.asarray(boxes, dtype=np.float64)
    if boxes.ndim == 0 or boxes.shape[-1] != BOX_DIM:
        raise ValueError(f"boxes must have a last dimension of {BOX_DIM}, got shape {boxes.shape}")
    return boxes[..., [0, 1, 3, 4, 6]]


def bev_box_corners(boxes: np.ndarray) -> np.ndarray:
    """Corners (..., 4, 2) of BEV boxes (..., 5), counter-clockwise from front-left: the footprint
    corners of :func:`~simlidar.geometry.box_corners`, which is the one definition of a box's corners."""
    b = _check(boxes, "boxes")
    flat = np.zeros((*b.shape[:-1], BOX_DIM))
    flat[..., [0, 1, 3, 4, 6]] = b
    return box_corners(flat)[..., :4, :2]


def bev_pairs_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether box ``a[i]`` overlaps box ``b[i]``: (..., 5) against (..., 5), broadcast like numpy,
    to a bool array of the broadcast leading shape.

    Two convex polygons are disjoint exactly when some edge normal of one of them separates their
    projections; a rectangle has two distinct normals, its own axes, so four axes decide.
    """
    a, b = _check(a, "a"), _check(b, "b")
    ca, sa = np.cos(a[..., 4]), np.sin(a[..., 4])
    cb, sb = np.cos(b[..., 4]), np.sin(b[..., 4])
    # The four candidate axes (..., 4, 2): a's length and width directions, then b's.
    axes = np.stack(
        np.broadcast_arrays(
            np.stack([ca, sa], axis=-1),
            np.stack([-sa, ca], axis=-1),
            np.stack([cb, sb], axis=-1),
            np.stack([-sb, cb], axis=-1),
        ),
        axis=-2,
    )

    def radius(box: np.ndarray, c: np.ndarray, s: np.ndarray) -> np.ndarray:
        # Half the extent of the box's projection onto each axis: (l/2)|u.n| + (w/2)|v.n|.
        u = np.stack([c, s], axis=-1)[..., None, :]
        v = np.stack([-s, c], axis=-1)[..., None, :]
        along, across = np.abs((u * axes).sum(-1)), np.abs((v * axes).sum(-1))
        return box[..., 2, None] / 2.0 * along + box[..., 3, None] / 2.0 * across

    gap = np.abs(((b[..., :2] - a[..., :2])[..., None, :] * axes).sum(-1))
    return np.all(gap <= radius(a, ca, sa) + radius(b, cb, sb), axis=-1)


def bev_boxes_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Every box of ``a`` against every box of ``b``: (A..., 5) and (B..., 5) give a bool array
    (A..., B...), e.g. (A, 5) and (B, 5) give (A, B); a single box (5,) contributes no axis."""
    a, b = _check(a, "a"), _check(b, "b")
    a = a.reshape(a.shape[:-1] + (1,) * (b.ndim - 1) + (BEV_DIM,))
    return bev_pairs_overlap(a, b)
