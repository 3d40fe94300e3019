"""Detection and forecasting metrics as pure numpy functions (Sec. 4.1): no torch, no GPU.

- AP per class at BEV rotated-IoU thresholds (vehicles 0.5 / 0.7, pedestrians and bikes 0.1 / 0.3).
  Matching is greedy by score, frame by frame: each prediction, best score first, takes the unmatched
  ground truth it overlaps most (the first listed on a tie), if that IoU reaches the threshold. AP is
  the all-point interpolated area under the precision-recall curve: the sum over true positives of the
  best precision at that recall or beyond, divided by the number of ground truths; it is exactly 100
  when the predictions equal the ground truth.
- L2 (m) between true positives (at the class's lower IoU threshold) and their ground truth: the box
  centres at 0 s, the forecast waypoints at 1 s and 3 s where the ground truth is valid.
- Beside it, two constant-velocity forecasts from each true positive's detected centre: with the
  matched actor's *true* current velocity (an oracle: no detector knows it), and with the velocity
  *tracked* from the detector's own detections of the past sweeps (``FlatDetections.velocity``, from
  ``mvfusenet.tracking``; a detection without one stays where it is): the fair baseline a learned
  forecast must beat.

``evaluate`` takes per-frame records; ``evaluate_flat`` takes every frame's detections and ground truth
concatenated (``FlatDetections``, ``FlatGroundTruth``) and does all frames at once: candidate pairs by
frame, one vectorised IoU, then greedy matching in rounds (the r-th best prediction of every frame at
once), so 10,000 frames score in seconds. ``match_frame`` is the plain per-frame definition the
vectorised matching is tested against.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from simlidar.classes import Semantic

from .boxes import box_iou_bev, paired_iou_bev
from .detections import FrameDetections, GroundTruth

__all__ = [
    "AP_IOU_THRESHOLDS",
    "L2_HORIZONS_S",
    "ClassMetrics",
    "Evaluation",
    "FlatDetections",
    "FlatGroundTruth",
    "average_precision",
    "constant_velocity_l2",
    "evaluate",
    "evaluate_flat",
    "match_flat",
    "match_frame",
    "yaw_errors_deg",
]

AP_IOU_THRESHOLDS: dict[Semantic, tuple[float, ...]] = {
    Semantic.VEHICLE: (0.5, 0.7),
    Semantic.PEDESTRIAN: (0.1, 0.3),
    Semantic.BICYCLE: (0.1, 0.3),
}
L2_HORIZONS_S: tuple[float, ...] = (0.0, 1.0, 3.0)

_PAIR_CHUNK = 65536  # candidate pairs per IoU call: bounds the (pairs, 24, 2) temporaries


def match_frame(
    pred_boxes: np.ndarray, pred_scores: np.ndarray, gt_boxes: np.ndarray, iou_threshold: float
) -> np.ndarray:
    """Index of the ground truth each prediction matches (P,) int64, -1 for a false positive."""
    pred_scores = np.asarray(pred_scores, dtype=np.float64).reshape(-1)
    matched = np.full(len(pred_scores), -1, dtype=np.int64)
    iou = box_iou_bev(pred_boxes, gt_boxes)
    if iou.shape[1] == 0:
        return matched
    taken = np.zeros(iou.shape[1], dtype=bool)
    for p in np.argsort(-pred_scores, kind="stable"):
        cand = np.where(taken, -1.0, iou[p])
        g = int(np.argmax(cand))
        if cand[g] >= iou_threshold:
            matched[p] = g
            taken[g] = True
    return matched


def average_precision(scores: np.ndarray, true_positive: np.ndarray, num_gt: int) -> float:
    """All-point interpolated AP in [0, 1] of predictions pooled over frames; NaN when num_gt is 0."""
    if num_gt == 0:
        return float("nan")
    scores = np.asarray(scores, dtype=np.float64).reshape(-1)
    tp = np.asarray(true_positive, dtype=bool).reshape(-1)[np.argsort(-scores, kind="stable")]
    if not tp.any():
        return 0.0
    precision = np.cumsum(tp) / np.arange(1, len(tp) + 1)
    envelope = np.maximum.accumulate(precision[::-1])[::-1]
    # Each true positive adds 1 / num_gt of recall; summing the envelope there keeps a perfect
    # detector at exactly 1 (no floating-point telescoping of recall differences).
    return float(np.sum(envelope[tp]) / num_gt)


@dataclass(frozen=True)
class FlatDetections:
    """Every frame's detections concatenated: frame (P,) int64 position of the frame in the evaluation;
    boxes (P, 5) [x, y, l, w, yaw]; classes (P,) uint8 Semantic; scores (P,) float64; waypoints (P, T, 2);
    velocity (P, 2) float64 m/s the detector's own velocity estimate (``tracking.tracked_velocities``),
    NaN where it has none, or None when none was estimated (the tracked baseline is then NaN)."""

    frame: np.ndarray
    boxes: np.ndarray
    classes: np.ndarray
    scores: np.ndarray
    waypoints: np.ndarray
    velocity: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.frame)

    @classmethod
    def from_frames(cls, detections: Sequence[FrameDetections]) -> FlatDetections:
        counts = np.array([len(d) for d in detections], dtype=np.int64)
        horizon = detections[0].waypoints.shape[1] if detections else 0
        if any(d.waypoints.shape[1] != horizon for d in detections):
            raise ValueError("detections of different forecast horizons cannot be evaluated together")

        def cat(name: str, tail: tuple[int, ...], dtype) -> np.ndarray:
            parts = [getattr(d, name) for d in detections]
            return np.concatenate(parts).astype(dtype, copy=False) if parts else np.zeros((0, *tail), dtype)

        return cls(
            frame=np.repeat(np.arange(len(detections), dtype=np.int64), counts),
            boxes=cat("boxes", (5,), np.float64),
            classes=cat("classes", (), np.uint8),
            scores=cat("scores", (), np.float64),
            waypoints=cat("waypoints", (horizon, 2), np.float64),
        )


@dataclass(frozen=True)
class FlatGroundTruth:
    """Every frame's ground truth concatenated: frame (G,); boxes (G, 5); classes (G,); future (G, T, 2);
    future_valid (G, T); velocity (G, 2) m/s (NaN where unknown)."""

    frame: np.ndarray
    boxes: np.ndarray
    classes: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    velocity: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)

    @classmethod
    def from_frames(cls, ground_truth: Sequence[GroundTruth]) -> FlatGroundTruth:
        counts = np.array([len(g) for g in ground_truth], dtype=np.int64)
        horizon = ground_truth[0].future.shape[1] if ground_truth else 0
        if any(g.future.shape[1] != horizon for g in ground_truth):
            raise ValueError("ground truth of different forecast horizons cannot be evaluated together")
        parts = list(ground_truth)
        return cls(
            frame=np.repeat(np.arange(len(parts), dtype=np.int64), counts),
            boxes=np.concatenate([g.boxes for g in parts]) if parts else np.zeros((0, 5)),
            classes=np.concatenate([g.classes for g in parts]) if parts else np.zeros(0, np.uint8),
            future=np.concatenate([g.future for g in parts]) if parts else np.zeros((0, 0, 2)),
            future_valid=np.concatenate([g.future_valid for g in parts]) if parts else np.zeros((0, 0), bool),
            velocity=np.concatenate([g.velocity for g in parts]) if parts else np.zeros((0, 2)),
        )


@dataclass(frozen=True)
class ClassMetrics:
    """ap: IoU threshold -> AP in percent (NaN without ground truth); l2: horizon (s) -> mean L2 (m) of
    the true positives (NaN with none); l2_constant_velocity: the same for the constant-velocity forecast
    from each true positive's centre with its actor's true velocity; counts of ground truths,
    predictions, and true positives at the lower threshold; yaw_error_deg: the true positives' heading
    error |yaw - true yaw| wrapped to [0, 180] degrees, its "median" and "p90" (NaN with none);
    l2_cv_tracked: the constant-velocity L2 with each true positive's tracked velocity (zero where it
    has none; NaN everywhere when the detections carry no velocities); tracked_fraction: the share of
    true positives that had a tracked velocity (NaN likewise)."""

    ap: dict[float, float]
    l2: dict[float, float]
    num_gt: int
    num_pred: int
    num_tp: int
    l2_constant_velocity: dict[float, float]
    yaw_error_deg: dict[str, float] = field(default_factory=lambda: {"median": math.nan, "p90": math.nan})
    l2_cv_tracked: dict[float, float] = field(default_factory=lambda: {h: math.nan for h in L2_HORIZONS_S})
    tracked_fraction: float = math.nan


@dataclass(frozen=True)
class Evaluation:
    """Metrics per class (keyed by Semantic) over ``frames`` frames."""

    classes: dict[Semantic, ClassMetrics]
    frames: int = 0

    def rows(self) -> list[dict]:
        """Flat rows (one per class) for printing or JSON."""
        out = []
        for c, m in self.classes.items():
            row = {"class": c.name.lower(), "num_gt": m.num_gt, "num_pred": m.num_pred, "num_tp": m.num_tp}
            row |= {f"ap@{t:g}": m.ap[t] for t in m.ap}
            row |= {f"l2@{h:g}s": m.l2[h] for h in m.l2}
            out.append(row)
        return out

    def mean_ap(self) -> float:
        """Mean of every class's APs at both thresholds, over the classes with ground truth (NaN if none):
        the one number a training run keeps its best checkpoint by."""
        values = [ap for m in self.classes.values() for ap in m.ap.values() if not np.isnan(ap)]
        return float(np.mean(values)) if values else float("nan")


def _frame_groups(frame: np.ndarray, num_frames: int) -> tuple[np.ndarray, np.ndarray]:
    """(start, count) per frame of rows sorted by frame."""
    count = np.bincount(frame, minlength=num_frames).astype(np.int64)
    start = np.concatenate([[0], np.cumsum(count)[:-1]]).astype(np.int64)
    return start, count


def _candidate_pairs(
    pred_frame: np.ndarray, pred_boxes: np.ndarray, gt_frame: np.ndarray, gt_boxes: np.ndarray, num_frames: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every (prediction, ground truth) pair of one frame whose boxes overlap, sorted by prediction then
    ground truth, with its IoU. ``gt_frame`` must be sorted."""
    gt_start, gt_count = _frame_groups(gt_frame, num_frames)
    per_pred = gt_count[pred_frame]
    total = int(per_pred.sum())
    if total == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    pi = np.repeat(np.arange(len(pred_frame), dtype=np.int64), per_pred)
    first = np.cumsum(per_pred) - per_pred
    gi = gt_start[pred_frame][pi] + (np.arange(total, dtype=np.int64) - np.repeat(first, per_pred))
    # Circumscribed circles first: most pairs of a frame are far apart.
    ra = 0.5 * np.hypot(pred_boxes[pi, 2], pred_boxes[pi, 3])
    rb = 0.5 * np.hypot(gt_boxes[gi, 2], gt_boxes[gi, 3])
    d = np.hypot(pred_boxes[pi, 0] - gt_boxes[gi, 0], pred_boxes[pi, 1] - gt_boxes[gi, 1])
    near = d <= ra + rb + 1e-9
    pi, gi = pi[near], gi[near]
    iou = np.empty(len(pi))
    for s in range(0, len(pi), _PAIR_CHUNK):
        iou[s : s + _PAIR_CHUNK] = paired_iou_bev(
            pred_boxes[pi[s : s + _PAIR_CHUNK]], gt_boxes[gi[s : s + _PAIR_CHUNK]]
        )
    keep = iou > 0
    return pi[keep], gi[keep], iou[keep]


def match_flat(
    pred_frame: np.ndarray,
    pred_scores: np.ndarray,
    pair_pred: np.ndarray,
    pair_gt: np.ndarray,
    pair_iou: np.ndarray,
    num_gt: int,
    iou_threshold: float,
) -> np.ndarray:
    """``match_frame`` for every frame at once: the ground truth each prediction matches (P,), -1 for a
    false positive. Pairs (sorted by prediction, then ground truth) hold every overlapping pair of a
    frame (``_candidate_pairs``); frames are independent, so round r matches the r-th best prediction of
    every frame together."""
    p = len(pred_frame)
    matched = np.full(p, -1, dtype=np.int64)
    ok = pair_iou >= iou_threshold  # a pair below the threshold never matches
    pair_pred, pair_gt, pair_iou = pair_pred[ok], pair_gt[ok], pair_iou[ok]
    if p == 0 or len(pair_pred) == 0:
        return matched
    order = np.lexsort((np.arange(p), -np.asarray(pred_scores, dtype=np.float64), pred_frame))
    rank = np.empty(p, dtype=np.int64)
    frame_sorted = pred_frame[order]
    first_of_frame = np.r_[0, np.nonzero(np.diff(frame_sorted))[0] + 1]
    starts = np.repeat(first_of_frame, np.diff(np.r_[first_of_frame, p]))
    rank[order] = np.arange(p) - starts
    taken = np.zeros(num_gt, dtype=bool)
    pair_rank = rank[pair_pred]
    by_rank = np.argsort(pair_rank, kind="stable")  # pairs stay sorted by prediction, then gt, per rank
    rank_start = np.searchsorted(pair_rank[by_rank], np.arange(rank.max() + 2))
    for r in range(rank.max() + 1):
        sel = by_rank[rank_start[r] : rank_start[r + 1]]
        if not len(sel):
            continue
        value = np.where(taken[pair_gt[sel]], -1.0, pair_iou[sel])
        owner = pair_pred[sel]
        seg = np.r_[0, np.nonzero(np.diff(owner))[0] + 1]
        best = np.maximum.reduceat(value, seg)
        hit = best >= iou_threshold
        # the first pair that reaches the segment's best: the lowest gt index, as np.argmax
        position = np.where(value == np.repeat(best, np.diff(np.r_[seg, len(sel)])), np.arange(len(sel)), len(sel))
        first = np.minimum.reduceat(position, seg)
        winners = sel[first[hit]]
        matched[pair_pred[winners]] = pair_gt[winners]
        taken[pair_gt[winners]] = True
    return matched


def constant_velocity_l2(centre: np.ndarray, velocity: np.ndarray, target: np.ndarray, t: float) -> np.ndarray:
    """(N,) L2 (m) at ``t`` seconds of constant-velocity forecasts from centres (N, 2) m with velocities
    (N, 2) m/s to targets (N, 2) m."""
    c, v = np.asarray(centre, np.float64), np.asarray(velocity, np.float64)
    return np.linalg.norm(c + v * t - np.asarray(target, np.float64), axis=1)


def _mean(d: np.ndarray, ok: np.ndarray) -> float:
    return float(d[ok].mean()) if ok.any() else float("nan")


def _l2(
    dets: FlatDetections, di: np.ndarray, gt: FlatGroundTruth, gi: np.ndarray, horizons, dt: float
) -> tuple[dict[float, float], dict[float, float], dict[float, float]]:
    """Mean L2 of matched pairs (di[k], gi[k]) at each horizon: the model's, constant velocity's with the
    true velocity, and with the tracked one (NaN without ``dets.velocity``)."""
    l2, cv, tracked = {}, {}, {}
    centre, gt_centre = dets.boxes[di, :2], gt.boxes[gi, :2]
    for h in horizons:
        step = round(h / dt)
        if step == 0:  # every forecast starts at the detected centre
            d = np.linalg.norm(centre - gt_centre, axis=1)
            l2[h] = cv[h] = _mean(d, np.ones(len(d), dtype=bool))
            tracked[h] = l2[h] if dets.velocity is not None else float("nan")
            continue
        if step > gt.future.shape[1] or step > dets.waypoints.shape[1]:
            raise ValueError(f"horizon {h} s is beyond the {gt.future.shape[1]} waypoints")
        target = gt.future[gi, step - 1]
        ok = gt.future_valid[gi, step - 1]
        l2[h] = _mean(np.linalg.norm(dets.waypoints[di, step - 1] - target, axis=1), ok)
        cv[h] = _mean(constant_velocity_l2(centre, gt.velocity[gi], target, step * dt), ok)
        if dets.velocity is None:
            tracked[h] = float("nan")
        else:  # a detection without a track forecasts no motion
            v = np.nan_to_num(dets.velocity[di], nan=0.0)
            tracked[h] = _mean(constant_velocity_l2(centre, v, target, step * dt), ok)
    return l2, cv, tracked


def yaw_errors_deg(yaw: np.ndarray, true_yaw: np.ndarray) -> np.ndarray:
    """|yaw - true_yaw| wrapped to [0, 180] degrees, elementwise: a box turned round is 180 off."""
    d = np.mod(np.asarray(yaw, np.float64) - np.asarray(true_yaw, np.float64), 2.0 * np.pi)
    return np.degrees(np.minimum(d, 2.0 * np.pi - d))


def _yaw_summary(errors: np.ndarray) -> dict[str, float]:
    if len(errors) == 0:
        return {"median": math.nan, "p90": math.nan}
    return {"median": float(np.median(errors)), "p90": float(np.percentile(errors, 90))}


def evaluate_flat(
    dets: FlatDetections,
    gt: FlatGroundTruth,
    num_frames: int,
    dt: float = 0.1,
    thresholds: dict[Semantic, tuple[float, ...]] | None = None,
    horizons: tuple[float, ...] = L2_HORIZONS_S,
) -> Evaluation:
    """AP and L2 per class over ``num_frames`` frames of concatenated detections and ground truth."""
    thresholds = thresholds if thresholds is not None else AP_IOU_THRESHOLDS
    if dets.velocity is not None and np.shape(dets.velocity) != (len(dets), 2):
        raise ValueError(f"detections' velocity must have shape ({len(dets)}, 2), got {np.shape(dets.velocity)}")
    for name, frame in (("detections", dets.frame), ("ground truth", gt.frame)):
        if len(frame) and (frame.min() < 0 or frame.max() >= num_frames):
            raise ValueError(f"{name} name a frame outside the {num_frames} evaluated")
    result = {}
    for cls, thrs in thresholds.items():
        pm = np.nonzero(dets.classes == cls)[0]
        gm = np.nonzero(gt.classes == cls)[0]
        gm = gm[np.argsort(gt.frame[gm], kind="stable")]  # per frame, in their listed order
        pf, gf = dets.frame[pm], gt.frame[gm]
        pair_p, pair_g, pair_iou = _candidate_pairs(pf, dets.boxes[pm], gf, gt.boxes[gm], num_frames)
        ap, lower_match = {}, None
        for thr in thrs:
            matched = match_flat(pf, dets.scores[pm], pair_p, pair_g, pair_iou, len(gm), thr)
            ap[thr] = 100.0 * average_precision(dets.scores[pm], matched >= 0, len(gm))
            if lower_match is None:
                lower_match = matched
        tp = np.nonzero(lower_match >= 0)[0] if lower_match is not None else np.zeros(0, np.int64)
        di, gi = pm[tp], gm[lower_match[tp]] if lower_match is not None else np.zeros(0, np.int64)
        l2, cv, tracked = _l2(dets, di, gt, gi, horizons, dt)
        yaw = _yaw_summary(yaw_errors_deg(dets.boxes[di, 4], gt.boxes[gi, 4]))
        share = float("nan")
        if dets.velocity is not None and len(di):
            share = float(np.isfinite(dets.velocity[di]).all(axis=1).mean())
        result[cls] = ClassMetrics(
            ap=ap, l2=l2, num_gt=len(gm), num_pred=len(pm), num_tp=len(tp), l2_constant_velocity=cv,
            yaw_error_deg=yaw, l2_cv_tracked=tracked, tracked_fraction=share,
        )  # fmt: skip
    return Evaluation(classes=result, frames=num_frames)


def evaluate(
    detections: Sequence[FrameDetections],
    ground_truth: Sequence[GroundTruth],
    dt: float = 0.1,
    thresholds: dict[Semantic, tuple[float, ...]] | None = None,
    horizons: tuple[float, ...] = L2_HORIZONS_S,
) -> Evaluation:
    """AP and L2 per class over frames (detections[i] and ground_truth[i] are the same frame)."""
    if len(detections) != len(ground_truth):
        raise ValueError(f"{len(detections)} frames of detections but {len(ground_truth)} of ground truth")
    return evaluate_flat(
        FlatDetections.from_frames(detections),
        FlatGroundTruth.from_frames(ground_truth),
        len(detections),
        dt,
        thresholds,
        horizons,
    )
