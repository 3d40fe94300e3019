"""Inference: heatmap peaks -> boxes -> rotated NMS -> trajectories -> ``FrameDetections`` per frame.

1. Centre probabilities sigmoid(logits); a candidate is a 3x3 local maximum of its class's map with a
   probability of at least ``decode.score_threshold``; at most ``pre_nms_top_k`` per class and frame.
2. Its box: centre = cell centre + (dx, dy) * cell, size = exp(log l, log w), yaw = atan2(sin, cos);
   its vertical extent: centre height z, height exp(log h).
3. Rotated-IoU NMS per class (``decode.nms_iou``), then the ``max_detections`` best of the frame.
4. The trajectory heads forecast every kept detection from its own box (rotated ROI for vehicles,
   centre cell otherwise).

A frame whose reference sweep holds no point has no detections: the model detects objects observed in
the current sweep (Sec. 3.4), and with none observed there is nothing to detect.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from .boxes import nms_rotated
from .config import DETECTION_CLASSES, MVFuseNetConfig
from .data.sample import ActorQueries, ModelInputs
from .detections import FrameDetections
from .model.heads import DenseDetections
from .model.mvfusenet import MVFuseNet

__all__ = ["Candidates", "decode_boxes", "decode_vertical", "detect", "find_candidates"]

LOG_SIZE_MAX = 5.0  # exp(5) = 148 m: no actor is larger; keeps an untrained head from overflowing


@dataclass(frozen=True)
class Candidates:
    """Detections of one frame before trajectories (numpy): boxes (N, 5) [x, y, l, w, yaw] float64,
    scores (N,) float32, class_index (N,) int64 into DETECTION_CLASSES, cell (N, 2) int64 output cell,
    vertical (N, 2) float64 [z, h]."""

    boxes: np.ndarray
    scores: np.ndarray
    class_index: np.ndarray
    cell: np.ndarray
    vertical: np.ndarray

    def __len__(self) -> int:
        return len(self.scores)

    @classmethod
    def empty(cls) -> Candidates:
        return cls(
            np.zeros((0, 5)),
            np.zeros(0, np.float32),
            np.zeros(0, np.int64),
            np.zeros((0, 2), np.int64),
            np.zeros((0, 2)),
        )


def decode_boxes(box: torch.Tensor, cell: torch.Tensor, size_m: float, cell_m: float) -> torch.Tensor:
    """Boxes (N, 5) [x, y, l, w, yaw] from box parameters (N, 6) at output cells (N, 2) (row, column)."""
    cx = size_m / 2 - (cell[:, 0].to(box.dtype) + 0.5) * cell_m
    cy = size_m / 2 - (cell[:, 1].to(box.dtype) + 0.5) * cell_m
    size = torch.exp(box[:, 2:4].clamp(max=LOG_SIZE_MAX))
    yaw = torch.atan2(box[:, 5], box[:, 4])
    return torch.stack([cx + box[:, 0] * cell_m, cy + box[:, 1] * cell_m, size[:, 0], size[:, 1], yaw], dim=1)


def decode_vertical(box: torch.Tensor) -> torch.Tensor:
    """Vertical extents (N, 2) [z, h] from box parameters (N, 8)."""
    return torch.stack([box[:, 6], torch.exp(box[:, 7].clamp(max=LOG_SIZE_MAX))], dim=1)


def find_candidates(dense: DenseDetections, config: MVFuseNetConfig) -> list[Candidates]:
    """Peaks, boxes and NMS of each frame of a batch of dense outputs."""
    spec = config.decode
    scores = torch.sigmoid(dense.cls_logits.float())
    peaks = (scores == F.max_pool2d(scores, 3, stride=1, padding=1)) & (scores >= spec.score_threshold)
    b, k, n, _ = scores.shape
    out = []
    for bi in range(b):
        boxes_l, scores_l, class_l, cell_l, vert_l = [], [], [], [], []
        for ki in range(k):
            s_flat = scores[bi, ki].flatten()
            flat = torch.where(peaks[bi, ki].flatten(), s_flat, torch.full_like(s_flat, -1.0))
            top = torch.topk(flat, min(spec.pre_nms_top_k, flat.numel()))
            sel = top.indices[top.values >= spec.score_threshold]
            if sel.numel() == 0:
                continue
            cell = torch.stack([sel // n, sel % n], dim=1)
            params = dense.box[bi, ki, :, cell[:, 0], cell[:, 1]].T.float()
            boxes = decode_boxes(params, cell, config.bev.roi_m, config.bev.out_cell_m).cpu().numpy().astype(np.float64)
            vertical = decode_vertical(params).cpu().numpy().astype(np.float64)
            sc = s_flat[sel].cpu().numpy()
            keep = nms_rotated(boxes, sc, spec.nms_iou[ki])
            boxes_l.append(boxes[keep])
            vert_l.append(vertical[keep])
            scores_l.append(sc[keep])
            class_l.append(np.full(len(keep), ki, dtype=np.int64))
            cell_l.append(cell.cpu().numpy()[keep])
        if boxes_l:
            boxes, sc = np.concatenate(boxes_l), np.concatenate(scores_l)
            cls, cell, vert = np.concatenate(class_l), np.concatenate(cell_l), np.concatenate(vert_l)
            order = np.argsort(-sc, kind="stable")[: spec.max_detections]
            out.append(Candidates(boxes[order], sc[order], cls[order], cell[order], vert[order]))
        else:
            out.append(Candidates.empty())
    return out


@torch.no_grad()
def detect(model: MVFuseNet, inputs: ModelInputs) -> list[FrameDetections]:
    """Detections with forecasts for every frame of ``inputs`` (run the model in eval mode)."""
    config = model.config
    horizon = config.trajectory.horizon
    features = model.encode(inputs)
    candidates = find_candidates(model.detect_dense(features), config)
    observed = inputs.rv_valid[:, -1].flatten(1).any(dim=1).tolist()
    candidates = [c if seen else Candidates.empty() for c, seen in zip(candidates, observed, strict=True)]
    device = features.device
    counts = [len(c) for c in candidates]
    if sum(counts) == 0:
        return [FrameDetections.empty(horizon) for _ in candidates]
    boxes = np.concatenate([c.boxes for c in candidates])
    queries = ActorQueries(
        batch_index=torch.repeat_interleave(torch.arange(len(candidates)), torch.tensor(counts)).to(device),
        class_index=torch.from_numpy(np.concatenate([c.class_index for c in candidates])).to(device),
        cell=torch.from_numpy(np.concatenate([c.cell for c in candidates])).to(device),
        centre=torch.from_numpy(boxes[:, :2]).float().to(device),
        yaw=torch.from_numpy(boxes[:, 4]).float().to(device),
    )
    traj = model.forecast(features, queries)
    # .float(): under autocast the heads may have run in bfloat16, which numpy has no type for
    waypoints = traj.waypoints().float().cpu().numpy().astype(np.float64)
    scales = traj.scale().float().cpu().numpy()
    frame_yaw = traj.frame_yaw.float().cpu().numpy().astype(np.float64)
    semantic = np.array([int(c) for c in DETECTION_CLASSES], dtype=np.uint8)
    out, start = [], 0
    for c in candidates:
        end = start + len(c)
        out.append(
            FrameDetections(
                boxes=c.boxes,
                classes=semantic[c.class_index],
                scores=c.scores,
                waypoints=waypoints[start:end],
                waypoint_scales=scales[start:end],
                scale_yaw=frame_yaw[start:end],
                z=c.vertical[:, 0],
                height=c.vertical[:, 1],
            )
        )
        start = end
    return out
