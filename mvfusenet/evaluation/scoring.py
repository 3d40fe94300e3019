"""Scoring a predictions file against a dataset's labels: the ground truth of the listed frames (by the
rule of ``detections.ground_truth_mask`` with the file's ROI and point count), then ``metrics``.

Reads only the label arrays of each frame (never a range image), so 10,000 frames score in seconds.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence

import numpy as np

from ..detections import GroundTruth
from ..metrics import Evaluation, FlatDetections, FlatGroundTruth, evaluate_flat
from .predictions import Predictions, PredictionsError

__all__ = ["GROUND_TRUTH_ARRAYS", "dataset_ground_truth", "manifest_sha256", "score_predictions"]

GROUND_TRUTH_ARRAYS = ("boxes", "classes", "num_points", "future", "future_valid", "track_ids", "velocities")


def manifest_sha256(dataset) -> str:
    """sha256 of a dataset's manifest.json: which dataset predictions belong to."""
    return hashlib.sha256((dataset.path / "manifest.json").read_bytes()).hexdigest()


def dataset_ground_truth(dataset, frames: Sequence[int], roi_m: float, min_points: int) -> list[GroundTruth]:
    """The evaluation ground truth of dataset frames ``frames`` (a ``simlidar.dataset.Dataset``)."""
    out = []
    for i in frames:
        a = dataset.read(int(i), GROUND_TRUTH_ARRAYS)
        out.append(
            GroundTruth.from_labels(
                a["boxes"], a["classes"], a["num_points"], a["future"], a["future_valid"], a["track_ids"],
                a["velocities"], roi_m, min_points,
            )
        )  # fmt: skip
    return out


def score_predictions(dataset, predictions: Predictions, where: str = "predictions") -> Evaluation:
    """Metrics of ``predictions`` against ``dataset``; a ``PredictionsError`` when they do not belong
    together (another dataset, frames it does not have, another horizon or frame period)."""
    h = predictions.header
    if h.dataset_sha256 != manifest_sha256(dataset):
        raise PredictionsError(
            f"{where}: made on another dataset ({h.dataset}, manifest sha256 {h.dataset_sha256[:12]}...) than "
            f"{dataset.path}"
        )
    frames = np.asarray(h.frames, dtype=np.int64)
    if len(frames) and frames[-1] >= len(dataset):
        raise PredictionsError(f"{where}: frame {frames[-1]} is beyond the dataset's {len(dataset)} frames")
    period = float(dataset.manifest["frame_period"])
    if abs(h.dt - period) > 1e-9:
        raise PredictionsError(f"{where}: waypoints every {h.dt} s, the dataset's frames every {period} s")
    gts = dataset_ground_truth(dataset, frames, h.roi_m, h.min_points)
    if gts and gts[0].future.shape[1] < h.horizon:
        raise PredictionsError(f"{where}: {h.horizon} waypoints, the dataset labels {gts[0].future.shape[1]}")
    gt = FlatGroundTruth.from_frames(gts)
    if gt.future.shape[1] > h.horizon:
        gt = FlatGroundTruth(
            gt.frame, gt.boxes, gt.classes, gt.future[:, : h.horizon], gt.future_valid[:, : h.horizon], gt.velocity
        )
    dets = FlatDetections(
        frame=np.searchsorted(frames, predictions.frame),
        boxes=predictions.boxes[:, [0, 1, 3, 4, 6]],
        classes=predictions.classes,
        scores=predictions.scores.astype(np.float64),
        waypoints=predictions.waypoints,
    )
    # Predictions outside the ROI are dropped like the ground truth there (a box centre decides).
    half = h.roi_m / 2
    x, y = dets.boxes[:, 0], dets.boxes[:, 1]
    inside = (x > -half) & (x <= half) & (y > -half) & (y <= half)
    if not inside.all():
        dets = FlatDetections(*(getattr(dets, f)[inside] for f in ("frame", "boxes", "classes", "scores", "waypoints")))
    return evaluate_flat(dets, gt, len(frames), dt=h.dt)
