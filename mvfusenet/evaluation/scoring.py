"""Scoring a predictions file against a dataset's labels: the ground truth of the listed frames (by the
rule of ``detections.ground_truth_mask`` with the file's ROI and point count), the detections' own
tracked velocities (``tracking``: from the listed frames' detections, poses and timestamps), then
``metrics``. ``evaluate_detections`` is the same for a model's predictions in memory (``eval``,
``report``, ``ablate``), so both score alike.

Reads only the label arrays of each frame (never a range image), so 10,000 frames score in seconds.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from simlidar.dataset import label_pose

from ..detections import FrameDetections, GroundTruth
from ..metrics import Evaluation, FlatDetections, FlatGroundTruth, evaluate_flat
from ..tracking import FrameMotion, tracked_velocities
from .predictions import Predictions, PredictionsError

__all__ = [
    "GROUND_TRUTH_ARRAYS",
    "dataset_ground_truth",
    "evaluate_detections",
    "frame_motion",
    "manifest_sha256",
    "score_predictions",
]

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


def frame_motion(dataset, frames: Sequence[int]) -> FrameMotion:
    """The sequence, timestamp and label pose (the frame detections are in: ``Frame.label_pose``) of
    dataset frames ``frames`` (ascending), reading only those."""
    index = np.asarray(frames, dtype=np.int64).reshape(-1)
    # the reader's own order: sequence by sequence, the manifest's frames_written of each
    ids = [int(s["index"]) for s in dataset.manifest["sequences"]]
    sequence_of = np.repeat(np.asarray(ids, dtype=np.int64), dataset.manifest["frames_written"])
    stamps, poses = np.empty(len(index)), np.empty((len(index), 4, 4))
    for k, i in enumerate(index):
        a = dataset.read(int(i), ("timestamp", "ego_pose"))
        stamps[k], poses[k] = float(a["timestamp"]), label_pose(a["ego_pose"], dataset.level)
    return FrameMotion(index=index, sequence=sequence_of[index], timestamp=stamps, ego_pose=poses)


def _with_tracking(dets: FlatDetections, z: np.ndarray, motion: FrameMotion) -> FlatDetections:
    centres = np.column_stack([dets.boxes[:, :2], np.nan_to_num(z, nan=0.0)])
    return replace(dets, velocity=tracked_velocities(dets.frame, dets.classes, centres, motion))


def evaluate_detections(
    dataset, frames: Sequence[int], detections: Sequence[FrameDetections], ground_truth: Sequence[GroundTruth],
    dt: float,
) -> Evaluation:  # fmt: skip
    """``metrics.evaluate`` of a model's detections of dataset frames ``frames`` (ascending), with the
    tracked constant-velocity baseline from those detections themselves."""
    if not (len(frames) == len(detections) == len(ground_truth)):
        raise ValueError(f"{len(frames)} frames, {len(detections)} of detections, {len(ground_truth)} of ground truth")
    dets = FlatDetections.from_frames(detections)
    z = np.concatenate([d.z for d in detections]) if detections else np.zeros(0)
    dets = _with_tracking(dets, z, frame_motion(dataset, frames))
    return evaluate_flat(dets, FlatGroundTruth.from_frames(ground_truth), len(frames), dt=dt)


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
    # Tracked over every detection, as eval does (the tracker is part of the detector), then predictions
    # outside the ROI are dropped like the ground truth there (a box centre decides).
    dets = _with_tracking(dets, predictions.boxes[:, 2], frame_motion(dataset, frames))
    half = h.roi_m / 2
    x, y = dets.boxes[:, 0], dets.boxes[:, 1]
    inside = (x > -half) & (x <= half) & (y > -half) & (y <= half)
    if not inside.all():
        fields = ("frame", "boxes", "classes", "scores", "waypoints", "velocity")
        dets = FlatDetections(*(getattr(dets, f)[inside] for f in fields))
    return evaluate_flat(dets, gt, len(frames), dt=h.dt)
