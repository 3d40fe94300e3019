"""AP and L2 on hand-made cases; AP is exactly 100 when the predictions are the ground truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mvfusenet.detections import FrameDetections, GroundTruth
from mvfusenet.metrics import average_precision, evaluate, match_frame
from simlidar.classes import Semantic

V, P, B = int(Semantic.VEHICLE), int(Semantic.PEDESTRIAN), int(Semantic.BICYCLE)


def gt_frame(boxes, classes, horizon=30):
    boxes = np.asarray(boxes, float).reshape(-1, 5)
    future = boxes[:, None, :2] + np.arange(1, horizon + 1)[None, :, None] * np.array([0.5, 0.0])
    return GroundTruth(
        boxes=boxes, classes=np.asarray(classes, np.uint8), future=future,
        future_valid=np.ones((len(boxes), horizon), bool), track_ids=np.arange(len(boxes)),
    )  # fmt: skip


def as_detections(gt: GroundTruth, scores=None) -> FrameDetections:
    n = len(gt)
    return FrameDetections(
        boxes=gt.boxes, classes=gt.classes, scores=np.ones(n) if scores is None else scores,
        waypoints=gt.future, waypoint_scales=np.full((n, gt.future.shape[1], 2), 0.1), scale_yaw=np.zeros(n),
    )  # fmt: skip


def test_perfect_predictions_give_exactly_100():
    frames = [
        gt_frame(
            [[5, 0, 4.5, 1.9, 0.1], [-8, 3, 4.2, 1.8, 1.5], [2, -6, 0.6, 0.6, 0], [0, 9, 1.8, 0.6, 3]], [V, V, P, B]
        ),
        gt_frame([[1, 1, 4.5, 1.9, -2.0], [3, 3, 0.5, 0.5, 0.0], [3.6, 3, 0.5, 0.5, 0.0]], [V, P, P]),
        gt_frame(np.zeros((0, 5)), []),
    ]
    ev = evaluate([as_detections(g) for g in frames], frames)
    for m in ev.classes.values():
        assert all(ap == 100.0 for ap in m.ap.values()), m.ap
        assert all(l2 == 0.0 for l2 in m.l2.values()), m.l2


def test_ap_hand_computed():
    # 2 ground truths; ranked predictions TP (0.9), FP (0.8), TP (0.7):
    # precision 1, 1/2, 2/3 -> envelope 1, 2/3, 2/3 -> AP = (1 + 2/3) / 2.
    assert average_precision(np.array([0.9, 0.8, 0.7]), np.array([1, 0, 1], bool), 2) == pytest.approx(5 / 6)
    # One of three ground truths found, first: AP = 1/3.
    assert average_precision(np.array([0.9, 0.5]), np.array([1, 0], bool), 3) == pytest.approx(1 / 3)
    assert average_precision(np.array([0.9]), np.array([0], bool), 1) == 0.0
    assert math.isnan(average_precision(np.zeros(0), np.zeros(0, bool), 0))


def test_matching_is_greedy_by_score_and_one_to_one():
    gt = np.array([[0.0, 0, 4, 2, 0]])
    pred = np.array([[0.5, 0, 4, 2, 0], [0.0, 0, 4, 2, 0]])  # the better box has the lower score
    assert match_frame(pred, np.array([0.9, 0.8]), gt, 0.5).tolist() == [0, -1]


def test_iou_thresholds_per_class():
    # A vehicle 0.8 m off along its length: IoU (3.7 x 1.9) / (2 x 4.5 x 1.9 - 3.7 x 1.9) = 0.698.
    g = gt_frame([[0, 0, 4.5, 1.9, 0]], [V])
    d = as_detections(gt_frame([[0.8, 0, 4.5, 1.9, 0]], [V]))
    ev = evaluate([d], [g])
    assert ev.classes[Semantic.VEHICLE].ap == {0.5: 100.0, 0.7: 0.0}
    assert ev.classes[Semantic.VEHICLE].l2[0.0] == pytest.approx(0.8)
    # A pedestrian 0.3 m off: IoU (0.3 x 0.6) / (0.72 - 0.18) = 1/3: found at 0.1 and 0.3.
    g = gt_frame([[0, 0, 0.6, 0.6, 0]], [P])
    d = as_detections(gt_frame([[0.3, 0, 0.6, 0.6, 0]], [P]))
    assert evaluate([d], [g]).classes[Semantic.PEDESTRIAN].ap == {0.1: 100.0, 0.3: 100.0}
    d = as_detections(gt_frame([[0.4, 0, 0.6, 0.6, 0]], [P]))  # IoU 0.2
    assert evaluate([d], [g]).classes[Semantic.PEDESTRIAN].ap == {0.1: 100.0, 0.3: 0.0}


def test_l2_at_horizons_uses_valid_waypoints_of_true_positives():
    g = gt_frame([[0, 0, 4.5, 1.9, 0], [20, 0, 4.5, 1.9, 0]], [V, V])
    g = GroundTruth(g.boxes, g.classes, g.future, g.future_valid.copy(), g.track_ids)
    g.future_valid[0, 20:] = False  # the first leaves after 2 s
    d = as_detections(g)
    wp = d.waypoints.copy()
    wp[0, 9] += [0.3, 0.4]  # 0.5 m off at 1 s
    wp[1, 9] += [1.5, 0.0]  # 1.5 m off at 1 s
    wp[0, 29] += [9.0, 0.0]  # invalid ground truth at 3 s: not counted
    wp[1, 29] += [0.0, 2.0]
    d = FrameDetections(d.boxes, d.classes, d.scores, wp, d.waypoint_scales, d.scale_yaw)
    m = evaluate([d], [g]).classes[Semantic.VEHICLE]
    assert m.l2[0.0] == 0.0
    assert m.l2[1.0] == pytest.approx(1.0)
    assert m.l2[3.0] == pytest.approx(2.0)
    # A false positive adds no L2; no ground truth gives NaN AP.
    m = evaluate([d], [gt_frame(np.zeros((0, 5)), [])]).classes[Semantic.VEHICLE]
    assert math.isnan(m.ap[0.5]) and math.isnan(m.l2[1.0])


def _random_frames(rng, n_frames: int):
    """Ground truth of crowded frames, and noisy predictions of it with false positives and misses."""
    dets, gts = [], []
    for _ in range(n_frames):
        n = int(rng.integers(0, 12))
        cls = rng.choice([V, P, B], n)
        size = np.where(cls[:, None] == V, [4.5, 1.9], [0.7, 0.7]) * rng.uniform(0.8, 1.2, (n, 2))
        boxes = np.column_stack([rng.uniform(-8, 8, (n, 2)), size, rng.uniform(-3, 3, n)])
        g = gt_frame(boxes, cls)
        keep = rng.random(n) < 0.8
        noisy = boxes[keep] + rng.normal(0, [0.4, 0.4, 0.1, 0.05, 0.1], (keep.sum(), 5))
        noisy[:, 2:4] = np.abs(noisy[:, 2:4]) + 0.1
        m = int(rng.integers(0, 5))  # false positives, often near true objects
        extra = np.column_stack([rng.uniform(-8, 8, (m, 2)), rng.uniform(0.5, 4, (m, 2)), rng.uniform(-3, 3, m)])
        pb = np.vstack([noisy, extra])
        pc = np.concatenate([cls[keep], rng.choice([V, P, B], m)]).astype(np.uint8)
        scores = np.round(rng.random(len(pb)), 2)  # ties on purpose
        d = FrameDetections(pb, pc, scores, np.repeat(pb[:, None, :2], 30, axis=1),
                            np.full((len(pb), 30, 2), 0.1, np.float32), np.zeros(len(pb)))  # fmt: skip
        dets.append(d)
        gts.append(g)
    return dets, gts


def _reference(dets, gts, cls, thr):
    """The definition, frame by frame: match_frame, then AP of the pooled predictions."""
    scores, tps, num_gt = [], [], 0
    for d, g in zip(dets, gts, strict=True):
        pm, gm = d.classes == cls, g.classes == cls
        matched = match_frame(d.boxes[pm], d.scores[pm], g.boxes[gm], thr)
        scores.append(d.scores[pm])
        tps.append(matched >= 0)
        num_gt += int(gm.sum())
    return 100.0 * average_precision(np.concatenate(scores), np.concatenate(tps), num_gt)


def test_vectorised_evaluation_equals_the_per_frame_definition():
    rng = np.random.default_rng(11)
    dets, gts = _random_frames(rng, 300)
    ev = evaluate(dets, gts)
    for cls, m in ev.classes.items():
        for thr, ap in m.ap.items():
            assert ap == pytest.approx(_reference(dets, gts, int(cls), thr), abs=1e-9), (cls, thr)
        assert 0 < m.num_tp < m.num_pred


def test_constant_velocity_baseline_and_mean_ap():
    # One vehicle at 10 m/s along x: the true future is x + 10 t; a detection 0.5 m off laterally.
    g = gt_frame([[0, 0, 4.5, 1.9, 0]], [V])
    g = GroundTruth(g.boxes, g.classes, np.arange(1, 31)[None, :, None] * np.array([1.0, 0.0]),
                    g.future_valid, g.track_ids, velocity=np.array([[10.0, 0.0]]))  # fmt: skip
    d = as_detections(gt_frame([[0, 0.5, 4.5, 1.9, 0]], [V]))
    m = evaluate([d], [g]).classes[Semantic.VEHICLE]
    assert m.l2_constant_velocity == pytest.approx({0.0: 0.5, 1.0: 0.5, 3.0: 0.5})
    # IoU (1.4 x 4.5) / (2 x 8.55 - 6.3) = 0.58: AP 100 at 0.5 and 0 at 0.7; only vehicles have ground truth
    assert evaluate([d], [g]).mean_ap() == pytest.approx(50.0)


def test_tracked_constant_velocity_by_hand():
    from dataclasses import replace

    from mvfusenet.metrics import FlatDetections, FlatGroundTruth, constant_velocity_l2, evaluate_flat

    # Two vehicles moving along x at 10 m/s (true future x0 + 10 t), detected 0.5 m off laterally. The
    # first has a tracked velocity of (8, 1) m/s: at 1 s it is at (8, 1.5) against (10, 0), 2.5 m off; at
    # 3 s (24, 3.5) against (30, 0), sqrt(36 + 12.25) = 6.946 m. The second (x0 = 40) has no track and stays:
    # 10.012 m at 1 s, 30.004 m at 3 s. With the true velocity both are 0.5 m off at every horizon.
    g = gt_frame([[0, 0, 4.5, 1.9, 0], [40, 0, 4.5, 1.9, 0]], [V, V])
    future = g.boxes[:, None, :2] + np.arange(1, 31)[None, :, None] * np.array([1.0, 0.0])
    g = GroundTruth(g.boxes, g.classes, future, g.future_valid, g.track_ids, velocity=np.array([[10.0, 0.0]] * 2))
    d = as_detections(gt_frame([[0, 0.5, 4.5, 1.9, 0], [40, 0.5, 4.5, 1.9, 0]], [V, V]))
    dets = FlatDetections.from_frames([d])
    assert dets.velocity is None
    plain = evaluate_flat(dets, FlatGroundTruth.from_frames([g]), 1).classes[Semantic.VEHICLE]
    assert all(math.isnan(v) for v in plain.l2_cv_tracked.values()) and math.isnan(plain.tracked_fraction)
    tracked = replace(dets, velocity=np.array([[8.0, 1.0], [np.nan, np.nan]]))
    m = evaluate_flat(tracked, FlatGroundTruth.from_frames([g]), 1).classes[Semantic.VEHICLE]
    one, three = (2.5 + math.hypot(10, 0.5)) / 2, (math.hypot(6, 3.5) + math.hypot(30, 0.5)) / 2
    assert m.l2_cv_tracked == pytest.approx({0.0: 0.5, 1.0: one, 3.0: three})
    assert m.l2_constant_velocity == pytest.approx({0.0: 0.5, 1.0: 0.5, 3.0: 0.5})  # unchanged by tracking
    assert m.l2 == plain.l2 and m.tracked_fraction == 0.5
    assert constant_velocity_l2(np.array([[0.0, 0.5]]), np.array([[8.0, 1.0]]), np.array([[10.0, 0.0]]), 1.0) == (
        pytest.approx([2.5])
    )
    with pytest.raises(ValueError, match="velocity must have shape"):
        evaluate_flat(replace(dets, velocity=np.zeros((3, 2))), FlatGroundTruth.from_frames([g]), 1)


def test_heading_error_of_true_positives_by_hand():
    from mvfusenet.metrics import yaw_errors_deg

    assert yaw_errors_deg(np.radians([10.0, 350.0, 180.0, -170.0]), np.radians([0.0, 10.0, 0.0, 170.0])) == (
        pytest.approx([10.0, 20.0, 180.0, 20.0])
    )
    # Four vehicles detected 0, 2, 4 and 30 degrees off (all still true positives at IoU 0.5): median 3, p90 22.2
    offsets = [0.0, 2.0, 4.0, 30.0]
    g = gt_frame([[20.0 * k, 0, 4.5, 1.9, 0.3] for k in range(4)], [V] * 4)
    d = as_detections(gt_frame([[20.0 * k, 0, 4.5, 1.9, 0.3 + np.radians(o)] for k, o in enumerate(offsets)], [V] * 4))
    m = evaluate([d], [g]).classes[Semantic.VEHICLE]
    assert m.num_tp == 4
    assert m.yaw_error_deg["median"] == pytest.approx(3.0)
    assert m.yaw_error_deg["p90"] == pytest.approx(np.percentile(offsets, 90))  # 22.2
    none = evaluate([as_detections(gt_frame([], []))], [g]).classes[Semantic.VEHICLE]
    assert np.isnan(none.yaw_error_deg["median"])
