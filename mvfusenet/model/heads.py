"""Output heads (Sec. 3.4): dense detection, and per-actor trajectories (rotated ROI or centre cell).

Detection: per class, whether a BEV output cell holds an object's centre (logit), and that object's box
[dx / c, dy / c, log l, log w, cos yaw, sin yaw, z, log h] relative to the cell (``BOX_PARAMS``).

Trajectory: T waypoints per actor, each a 2D Laplace (position, scale) with independent axes. Vehicles
(with ``variant.rroi``) are forecast from a 60 x 60 m rotated ROI of the backbone features centred on the
actor and aligned with its heading, so their waypoints are predicted in the actor's frame; pedestrians
and bikes (and vehicles without RROI) from the feature vector of their centre cell, in the sensor's axes
(or the actor's frame, with ``TrajectorySpec.actor_frame``). Either way, waypoints are offsets from the
actor's current centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from simlidar.classes import Semantic

from ..config import BOX_PARAMS, DETECTION_CLASSES, HeadSpec, MVFuseNetConfig, TrajectorySpec
from ..data.sample import ActorQueries
from .layers import ConvBNReLU, conv_stack

__all__ = [
    "CellTrajectoryHead",
    "DenseDetections",
    "DetectionHead",
    "RROITrajectoryHead",
    "TrajectoryHeads",
    "TrajectoryOutput",
    "rroi_grid",
]

LOG_SCALE_MIN, LOG_SCALE_MAX = -6.0, 6.0


@dataclass(frozen=True)
class DenseDetections:
    """cls_logits: (B, K, n_out, n_out) centre logits; box: (B, K, 8, n_out, n_out) box parameters."""

    cls_logits: torch.Tensor
    box: torch.Tensor


@dataclass(frozen=True)
class TrajectoryOutput:
    """Per-actor forecasts, in the order of the queries.

    offset:    (M, T, 2) waypoint means relative to the actor's centre, in the prediction frame.
    log_scale: (M, T, 2) log Laplace scales (m) along that frame's axes.
    frame_yaw: (M,) heading of the prediction frame in the reference frame (the actor's yaw, or 0: sensor axes).
    origin:    (M, 2) the actor centres the offsets start from.
    """

    offset: torch.Tensor
    log_scale: torch.Tensor
    frame_yaw: torch.Tensor
    origin: torch.Tensor

    def scale(self) -> torch.Tensor:
        """Laplace scales (M, T, 2), bounded to keep the KL finite."""
        return torch.exp(self.log_scale.clamp(LOG_SCALE_MIN, LOG_SCALE_MAX))

    def waypoints(self) -> torch.Tensor:
        """Waypoint means (M, T, 2) in the reference frame."""
        c, s = torch.cos(self.frame_yaw)[:, None], torch.sin(self.frame_yaw)[:, None]
        x = c * self.offset[..., 0] - s * self.offset[..., 1]
        y = s * self.offset[..., 0] + c * self.offset[..., 1]
        return torch.stack([x, y], dim=-1) + self.origin[:, None, :]


class DetectionHead(nn.Module):
    """``forward(features (B, C, n, n)) -> DenseDetections``: Conv 3x3 stack, then 1x1 class and box convs."""

    def __init__(self, in_channels: int, spec: HeadSpec, num_classes: int) -> None:
        super().__init__()
        self.num_classes = num_classes
        self.trunk = conv_stack(in_channels, spec.channels, spec.convs) if spec.convs else nn.Identity()
        width = spec.channels if spec.convs else in_channels
        self.cls = nn.Conv2d(width, num_classes, 1)
        self.box = nn.Conv2d(width, num_classes * BOX_PARAMS, 1)
        # Start every cell at the prior centre probability so the focal loss does not begin by pushing
        # tens of thousands of background cells at once (RetinaNet's initialisation).
        nn.init.constant_(self.cls.bias, -math.log((1 - spec.prior) / spec.prior))
        nn.init.normal_(self.cls.weight, std=0.01)

    def forward(self, features: torch.Tensor) -> DenseDetections:
        x = self.trunk(features)
        b, _, n, m = x.shape
        return DenseDetections(self.cls(x), self.box(x).view(b, self.num_classes, BOX_PARAMS, n, m))


def _mlp(in_features: int, hidden: int, horizon: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(in_features, hidden), nn.ReLU(inplace=True), nn.Linear(hidden, horizon * 4))


class CellTrajectoryHead(nn.Module):
    """Centre-cell forecasts: features (B, C, n, n), queries (M) -> raw (M, T, 4) [dx, dy, log bx, log by]."""

    def __init__(self, in_channels: int, spec: TrajectorySpec) -> None:
        super().__init__()
        self.horizon = spec.horizon
        self.mlp = _mlp(in_channels, spec.hidden, spec.horizon)

    def forward(self, features: torch.Tensor, queries: ActorQueries) -> torch.Tensor:
        f = features[queries.batch_index, :, queries.cell[:, 0], queries.cell[:, 1]]
        return self.mlp(f).view(-1, self.horizon, 4)


def rroi_grid(centre: torch.Tensor, yaw: torch.Tensor, roi_m: float, cells: int, grid_m: float) -> torch.Tensor:
    """``grid_sample`` coordinates (M, cells, cells, 2) of rotated ROIs on a BEV grid of side ``grid_m``.

    ROI sample (p, q) sits at a = R/2 - (p + 0.5) R / m ahead of the centre and b = R/2 - (q + 0.5) R / m
    to its left (the BEV convention again: row 0 forward, column 0 left, in the actor's frame). A point
    (x, y) of the BEV grid is at grid_sample's (u, v) = (-y, -x) / (S / 2) (align_corners=False).
    """
    k = (torch.arange(cells, device=centre.device, dtype=centre.dtype) + 0.5) * (roi_m / cells)
    a = (roi_m / 2 - k)[:, None].expand(cells, cells)
    b = (roi_m / 2 - k)[None, :].expand(cells, cells)
    c, s = torch.cos(yaw)[:, None, None], torch.sin(yaw)[:, None, None]
    x = centre[:, 0, None, None] + c * a - s * b
    y = centre[:, 1, None, None] + s * a + c * b
    return torch.stack([-y, -x], dim=-1) / (grid_m / 2)


class RROITrajectoryHead(nn.Module):
    """Actor-centric forecasts from a rotated ROI: 1x1 reduction of the features, bilinear sampling of the
    ROI (after an average filter as wide as the sampling step, so the sampling does not alias), stride-2
    Conv 3x3 layers, flatten, MLP -> raw (M, T, 4) in the actor's frame."""

    def __init__(self, in_channels: int, spec: TrajectorySpec, grid_m: float, cell_m: float) -> None:
        super().__init__()
        self.horizon = spec.horizon
        self.roi_m, self.cells, self.grid_m = spec.rroi_m, spec.rroi_cells, grid_m
        step = spec.rroi_m / spec.rroi_cells / cell_m
        self.smooth = 2 * int(step // 2) + 1
        self.reduce = ConvBNReLU(in_channels, spec.rroi_channels, kernel=1)
        self.convs = nn.Sequential(
            *(ConvBNReLU(spec.rroi_channels, spec.rroi_channels, stride=2) for _ in range(spec.rroi_convs))
        )
        side = spec.rroi_cells
        for _ in range(spec.rroi_convs):
            side = (side + 1) // 2
        self.mlp = _mlp(spec.rroi_channels * side * side, spec.hidden, spec.horizon)

    def forward(self, features: torch.Tensor, queries: ActorQueries) -> torch.Tensor:
        x = self.reduce(features)
        if self.smooth > 1:
            x = F.avg_pool2d(x, self.smooth, stride=1, padding=self.smooth // 2, count_include_pad=False)
        m, c, r = len(queries), x.shape[1], self.cells
        rois = x.new_zeros((m, c, r, r))
        grid = rroi_grid(queries.centre.to(x.dtype), queries.yaw.to(x.dtype), self.roi_m, r, self.grid_m)
        # One grid_sample per image over all its actors' ROIs (stacked along the grid's height), rather
        # than copying the feature map once per actor.
        for b in torch.unique(queries.batch_index).tolist():
            idx = torch.nonzero(queries.batch_index == b).squeeze(1)
            g = grid[idx].reshape(1, idx.numel() * r, r, 2)
            s = F.grid_sample(x[b : b + 1], g, mode="bilinear", padding_mode="zeros", align_corners=False)
            rois = rois.index_copy(0, idx, s.view(c, idx.numel(), r, r).transpose(0, 1))
        y = self.convs(rois)
        return self.mlp(y.flatten(1)).view(-1, self.horizon, 4)


class TrajectoryHeads(nn.Module):
    """One head per detection class (no sharing). ``forward(features, queries) -> TrajectoryOutput``."""

    def __init__(self, config: MVFuseNetConfig, in_channels: int) -> None:
        super().__init__()
        spec = config.trajectory
        self.horizon = spec.horizon
        # Sec. 3.4: a rotated ROI for vehicles; the centre cell for pedestrians and bikes.
        self.rroi_class = tuple(c == Semantic.VEHICLE and config.variant.rroi for c in DETECTION_CLASSES)
        # The rotated ROI is aligned with the actor; a centre-cell head by ``actor_frame``.
        self.in_actor_frame = tuple(r or a for r, a in zip(self.rroi_class, spec.actor_frame, strict=True))
        # (C, T) metres per unit of output at each horizon (TrajectorySpec.speed_scale_mps; 1 where raw metres)
        ahead = torch.arange(1, spec.horizon + 1, dtype=torch.float32) * config.sweep_period_s
        speed = torch.tensor(spec.speed_scale_mps, dtype=torch.float32)[:, None]
        self.register_buffer("waypoint_unit", torch.where(speed > 0, speed * ahead, 1.0), persistent=False)
        self.heads = nn.ModuleList(
            RROITrajectoryHead(in_channels, spec, config.bev.roi_m, config.bev.out_cell_m)
            if rroi
            else CellTrajectoryHead(in_channels, spec)
            for rroi in self.rroi_class
        )

    def forward(self, features: torch.Tensor, queries: ActorQueries) -> TrajectoryOutput:
        m, t = len(queries), self.horizon
        raw = features.new_zeros((m, t, 4))
        frame_yaw = torch.zeros(m, dtype=features.dtype, device=features.device)
        for k, head in enumerate(self.heads):
            idx = torch.nonzero(queries.class_index == k).squeeze(1)
            if idx.numel() == 0:
                continue
            raw = raw.index_copy(0, idx, head(features, queries.select(idx)))
            if self.in_actor_frame[k]:
                frame_yaw = frame_yaw.index_copy(0, idx, queries.yaw[idx].to(features.dtype))
        unit = self.waypoint_unit.to(raw.dtype)[queries.class_index][..., None]  # (M, T, 1)
        return TrajectoryOutput(
            offset=raw[..., :2] * unit,
            log_scale=raw[..., 2:],
            frame_yaw=frame_yaw,
            origin=queries.centre.to(features.dtype),
        )
