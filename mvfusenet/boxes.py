"""Rotated BEV boxes [x, y, l, w, yaw] (numpy): corners, exact rotated IoU, rotated NMS.

The intersection of two convex quadrilaterals is the convex polygon spanned by the corners of each that
lie inside the other and the crossing points of their edges; ordered by angle about their centroid, its
area is the shoelace formula. All pairs are done at once (vectorised), after a cheap circumscribed-circle
test discards the pairs that cannot overlap.
"""

from __future__ import annotations

import numpy as np

from simlidar.geometry import bev_box_corners

__all__ = ["box_iou_bev", "nms_rotated", "paired_iou_bev"]

_EPS = 1e-9


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _inside(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """points (P, k, 2) inside (or on) convex CCW polygons poly (P, 4, 2): (P, k) bool."""
    edge = np.roll(poly, -1, axis=1) - poly  # (P, 4, 2)
    rel = points[:, :, None, :] - poly[:, None, :, :]  # (P, k, 4, 2)
    scale = np.linalg.norm(edge, axis=-1)[:, None, :]
    return np.all(_cross(edge[:, None], rel) >= -_EPS * np.maximum(scale, 1.0), axis=-1)


def _intersection_area(pa: np.ndarray, pb: np.ndarray) -> np.ndarray:
    """Areas (P,) of the intersections of convex CCW quads pa, pb (P, 4, 2)."""
    p = pa.shape[0]
    if p == 0:
        return np.zeros(0)
    ra = np.roll(pa, -1, axis=1) - pa  # edge vectors (P, 4, 2)
    rb = np.roll(pb, -1, axis=1) - pb
    # Edge i of A against edge j of B: a_i + t ra_i = b_j + u rb_j.
    denom = _cross(ra[:, :, None], rb[:, None, :])  # (P, 4, 4)
    diff = pb[:, None, :, :] - pa[:, :, None, :]  # b_j - a_i
    safe = np.where(np.abs(denom) > _EPS, denom, 1.0)
    t = _cross(diff, rb[:, None, :, :]) / safe
    u = _cross(diff, ra[:, :, None, :]) / safe
    hit = (np.abs(denom) > _EPS) & (t >= -_EPS) & (t <= 1 + _EPS) & (u >= -_EPS) & (u <= 1 + _EPS)
    crossings = pa[:, :, None, :] + t[..., None] * ra[:, :, None, :]
    pts = np.concatenate([pa, pb, crossings.reshape(p, 16, 2)], axis=1)  # (P, 24, 2)
    mask = np.concatenate([_inside(pa, pb), _inside(pb, pa), hit.reshape(p, 16)], axis=1)
    count = mask.sum(axis=1)
    centroid = (pts * mask[..., None]).sum(axis=1) / np.maximum(count, 1)[:, None]
    rel = pts - centroid[:, None, :]
    angle = np.where(mask, np.arctan2(rel[..., 1], rel[..., 0]), np.inf)
    order = np.argsort(angle, axis=1, kind="stable")
    pts = np.take_along_axis(pts, order[..., None], axis=1)
    mask = np.take_along_axis(mask, order, axis=1)
    # Unused slots repeat the first point: their shoelace terms vanish and the polygon still closes.
    pts = np.where(mask[..., None], pts, pts[:, :1, :])
    nxt = np.roll(pts, -1, axis=1)
    area = 0.5 * np.abs(np.sum(_cross(pts, nxt), axis=1))
    return np.where(count >= 3, area, 0.0)


def paired_iou_bev(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU (P,) of box pairs a[k], b[k] (P, 5)."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 5)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 5)
    inter = _intersection_area(bev_box_corners(a), bev_box_corners(b))
    union = a[:, 2] * a[:, 3] + b[:, 2] * b[:, 3] - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1.0), 0.0)


def box_iou_bev(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotated BEV IoU matrix (N, M) of boxes a (N, 5) and b (M, 5)."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 5)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 5)
    out = np.zeros((len(a), len(b)))
    if not len(a) or not len(b):
        return out
    ra = 0.5 * np.hypot(a[:, 2], a[:, 3])
    rb = 0.5 * np.hypot(b[:, 2], b[:, 3])
    dist = np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1])
    ia, ib = np.nonzero(dist <= ra[:, None] + rb[None, :] + _EPS)
    out[ia, ib] = paired_iou_bev(a[ia], b[ib])
    return out


def nms_rotated(boxes: np.ndarray, scores: np.ndarray, iou_threshold: float) -> np.ndarray:
    """Greedy NMS: indices of the kept boxes, by descending score (ties: the earlier box first). A box is
    suppressed by a kept, higher-ranked box it overlaps with IoU > ``iou_threshold``."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    scores = np.asarray(scores, dtype=np.float64).reshape(-1)
    order = np.argsort(-scores, kind="stable")
    iou = box_iou_bev(boxes[order], boxes[order])
    suppressed = np.zeros(len(order), dtype=bool)
    keep = []
    for r in range(len(order)):
        if suppressed[r]:
            continue
        keep.append(order[r])
        suppressed |= iou[r] > iou_threshold
    return np.asarray(keep, dtype=np.int64)
