"""Rotated BEV IoU and NMS on hand-made overlaps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mvfusenet.boxes import box_iou_bev, nms_rotated, paired_iou_bev
from simlidar.geometry import bev_box_corners, bev_corners


def iou(a, b):
    return float(box_iou_bev(np.array([a], float), np.array([b], float))[0, 0])


def test_corners_agree_with_simlidar_geometry():
    b = np.array([[1.0, -2.0, 4.0, 1.5, 0.7], [0.0, 0.0, 2.0, 1.0, -2.0]])
    seven = np.stack([b[:, 0], b[:, 1], np.zeros(2), b[:, 2], b[:, 3], np.ones(2), b[:, 4]], axis=1)
    np.testing.assert_allclose(bev_box_corners(b), bev_corners(seven), atol=1e-12)


def test_identical_disjoint_and_touching():
    box = [0.0, 0.0, 4.0, 2.0, 0.3]
    assert iou(box, box) == pytest.approx(1.0, abs=1e-12)
    assert iou(box, [10.0, 0.0, 4.0, 2.0, 0.3]) == 0.0
    assert iou([0.0, 0.0, 2.0, 2.0, 0.0], [2.0, 0.0, 2.0, 2.0, 0.0]) == pytest.approx(0.0, abs=1e-12)


def test_shifted_by_half_a_length():
    # 4 x 2 boxes, shifted 2 m along their length: overlap 2 x 2 = 4, union 12.
    assert iou([0.0, 0.0, 4.0, 2.0, 0.0], [2.0, 0.0, 4.0, 2.0, 0.0]) == pytest.approx(1 / 3, abs=1e-12)
    # The same pair rotated together by 30 deg about the origin.
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    assert iou([0.0, 0.0, 4.0, 2.0, math.pi / 6], [2 * c, 2 * s, 4.0, 2.0, math.pi / 6]) == pytest.approx(1 / 3)


def test_square_and_its_45_degree_copy():
    # Intersection is a regular octagon of area 2 (sqrt 2 - 1) for unit squares.
    inter = 2 * (math.sqrt(2) - 1)
    assert iou([0, 0, 1, 1, 0], [0, 0, 1, 1, math.pi / 4]) == pytest.approx(inter / (2 - inter), abs=1e-12)


def test_containment_and_cross():
    # A 1 x 1 box inside a 4 x 4 box: IoU 1/16 whatever its yaw.
    assert iou([0, 0, 4, 4, 0], [0.5, -0.5, 1, 1, 0.7]) == pytest.approx(1 / 16, abs=1e-12)
    # A cross: 4 x 1 and 1 x 4 at the origin overlap in 1 x 1, union 7.
    assert iou([0, 0, 4, 1, 0], [0, 0, 4, 1, math.pi / 2]) == pytest.approx(1 / 7, abs=1e-12)


def test_matrix_matches_pairs_and_is_symmetric():
    rng = np.random.default_rng(0)
    a = np.column_stack([rng.uniform(-3, 3, (30, 2)), rng.uniform(0.5, 4, (30, 2)), rng.uniform(-3, 3, 30)])
    m = box_iou_bev(a, a)
    np.testing.assert_allclose(m, m.T, atol=1e-9)
    np.testing.assert_allclose(np.diag(m), 1.0, atol=1e-9)
    i, j = np.triu_indices(30, 1)
    np.testing.assert_allclose(m[i, j], paired_iou_bev(a[i], a[j]), atol=1e-12)
    assert ((m >= 0) & (m <= 1 + 1e-9)).all()


def test_iou_against_monte_carlo():
    rng = np.random.default_rng(1)
    a = np.array([0.3, -0.2, 3.0, 1.5, 0.4])
    b = np.array([1.0, 0.4, 2.0, 2.5, -0.9])
    pts = rng.uniform(-3, 3, size=(400_000, 2))

    def inside(box):
        d = pts - box[:2]
        c, s = math.cos(box[4]), math.sin(box[4])
        u, v = c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]
        return (np.abs(u) <= box[2] / 2) & (np.abs(v) <= box[3] / 2)

    ia, ib = inside(a), inside(b)
    assert iou(a, b) == pytest.approx((ia & ib).sum() / (ia | ib).sum(), abs=5e-3)


def test_nms_hand_made():
    boxes = np.array(
        [
            [0.0, 0.0, 4.0, 2.0, 0.0],  # best
            [0.5, 0.0, 4.0, 2.0, 0.0],  # IoU 0.78 with the best: suppressed
            [2.0, 0.0, 4.0, 2.0, 0.0],  # IoU 1/3 with the best: kept at 0.5, suppressed at 0.3
            [10.0, 0.0, 4.0, 2.0, 0.0],  # alone
            [10.0, 0.0, 4.0, 1.0, math.pi / 2],  # across the lone one: overlap 1 x 2, IoU 2 / 10
        ]
    )
    scores = np.array([0.9, 0.8, 0.7, 0.6, 0.65])
    assert nms_rotated(boxes, scores, 0.5).tolist() == [0, 2, 4, 3]
    assert nms_rotated(boxes, scores, 0.3).tolist() == [0, 4, 3]
    assert nms_rotated(boxes, scores, 0.1).tolist() == [0, 4]
    assert nms_rotated(np.zeros((0, 5)), np.zeros(0), 0.5).tolist() == []


def test_nms_suppression_is_by_kept_boxes_only():
    # b overlaps a (suppressed); c overlaps only b: c must survive, since b was not kept.
    boxes = np.array([[0.0, 0, 2, 2, 0], [1.2, 0, 2, 2, 0], [2.4, 0, 2, 2, 0]])
    assert nms_rotated(boxes, np.array([0.9, 0.8, 0.7]), 0.2).tolist() == [0, 2]


def _clip_area(a: np.ndarray, b: np.ndarray) -> float:
    """Area of the intersection of two convex CCW polygons by Sutherland-Hodgman clipping (plain Python)."""
    poly = [tuple(p) for p in a]
    for k in range(len(b)):
        (x1, y1), (x2, y2) = b[k], b[(k + 1) % len(b)]
        out = []
        for j in range(len(poly)):
            p, q = poly[j], poly[(j + 1) % len(poly)]
            sp = (x2 - x1) * (p[1] - y1) - (y2 - y1) * (p[0] - x1)
            sq = (x2 - x1) * (q[1] - y1) - (y2 - y1) * (q[0] - x1)
            if sp >= 0:
                out.append(p)
            if (sp >= 0) != (sq >= 0):
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        poly = out
        if not poly:
            return 0.0
    return 0.5 * abs(sum(poly[i][0] * poly[i - 1][1] - poly[i - 1][0] * poly[i][1] for i in range(len(poly))))


def test_iou_equals_polygon_clipping_reference():
    rng = np.random.default_rng(3)
    n = 400
    a = np.column_stack([rng.uniform(-2, 2, (n, 2)), rng.uniform(0.3, 5, (n, 2)), rng.uniform(-4, 4, n)])
    b = np.column_stack([rng.uniform(-2, 2, (n, 2)), rng.uniform(0.3, 5, (n, 2)), rng.uniform(-4, 4, n)])
    b[:50] = a[:50] + np.array([0.0, 0.0, 0.0, 0.0, 1e-3])  # nearly identical pairs
    b[50:80, 4] = a[50:80, 4]  # parallel pairs (collinear edges)
    ca, cb = bev_box_corners(a), bev_box_corners(b)
    ref = []
    for k in range(n):
        inter = _clip_area(ca[k], cb[k])
        ref.append(inter / (a[k, 2] * a[k, 3] + b[k, 2] * b[k, 3] - inter))
    np.testing.assert_allclose(paired_iou_bev(a, b), ref, atol=1e-9)
    assert np.mean(np.asarray(ref) > 0) > 0.5  # most pairs do overlap: the test is not all zeros
