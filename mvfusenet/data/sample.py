"""Typed training samples and batches, and the collate function.

Shapes: S sweeps (oldest first, the last is the reference), F = 7 point features (``POINT_FEATURES``),
H x W the model's RV grid, n_in / n_out the BEV input / output grids, K detection classes, M objects,
T waypoints, C_map map layers.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np
import torch

from ..detections import GroundTruth

__all__ = ["ActorQueries", "Batch", "ModelInputs", "ObjectTargets", "Sample", "SampleMeta", "Targets", "collate"]


def _to(obj, device, non_blocking: bool = False):
    values = {}
    for f in fields(obj):
        v = getattr(obj, f.name)
        values[f.name] = v.to(device, non_blocking=non_blocking) if isinstance(v, torch.Tensor) else v
    return type(obj)(**values)


@dataclass(frozen=True)
class ModelInputs:
    """What the network reads.

    rv_features:  (B, S, F, H, W) float32 per-point features of each sweep in its own capture view,
                  zero where the pixel has no point; channels 0:3 own-frame xyz, 3:6 reference xyz (in
                  the reference's label frame, where boxes and the BEV grid are: docs/conventions.md).
    rv_valid:     (B, S, H, W) bool, the pixel has a point.
    sweep_to_ref: (B, S, 4, 4) float32 sweep's sensor frame -> reference's sensor frame (identity for
                  the last sweep).
    map_raster:   (B, C_map, n_in, n_in) float32 map layers on the BEV input grid (then the signal
                  channel where ``config.signal_channel`` is on: C_map = ``config.map_inputs``).
    """

    rv_features: torch.Tensor
    rv_valid: torch.Tensor
    sweep_to_ref: torch.Tensor
    map_raster: torch.Tensor

    @property
    def batch_size(self) -> int:
        return self.rv_features.shape[0]

    @property
    def num_sweeps(self) -> int:
        return self.rv_features.shape[1]

    def to(self, device, non_blocking: bool = False) -> ModelInputs:
        return _to(self, device, non_blocking)


@dataclass(frozen=True)
class ActorQueries:
    """Actors to forecast: ground-truth objects in training, detections at inference.

    batch_index: (M,) int64; class_index: (M,) int64 into DETECTION_CLASSES; cell: (M, 2) int64 (row,
    column) on the BEV output grid; centre: (M, 2) float32 (x, y) reference frame; yaw: (M,) float32.
    """

    batch_index: torch.Tensor
    class_index: torch.Tensor
    cell: torch.Tensor
    centre: torch.Tensor
    yaw: torch.Tensor

    def __len__(self) -> int:
        return self.batch_index.shape[0]

    def select(self, mask: torch.Tensor) -> ActorQueries:
        return ActorQueries(*(getattr(self, f.name)[mask] for f in fields(self)))

    def to(self, device, non_blocking: bool = False) -> ActorQueries:
        return _to(self, device, non_blocking)


@dataclass(frozen=True)
class ObjectTargets:
    """Per-object targets (one object per class and output cell).

    batch_index:  (M,) int64 sample of each object (0 inside a ``Sample``).
    class_index:  (M,) int64 into DETECTION_CLASSES.
    cell:         (M, 2) int64 (row, column) of the centre cell on the BEV output grid.
    box:          (M, 8) float32 [dx / c, dy / c, log l, log w, cos yaw, sin yaw, z, log h]: the centre's
                  offset from the cell centre in cells, log size in metres, orientation, box centre
                  height (m, sensor frame) and log height.
    centre:       (M, 2) float32 (x, y), reference frame.
    yaw:          (M,) float32.
    size:         (M, 2) float32 (l, w) metres.
    future:       (M, T, 2) float32 future centres, reference frame.
    future_valid: (M, T) bool.
    track_id:     (M,) int64.
    """

    batch_index: torch.Tensor
    class_index: torch.Tensor
    cell: torch.Tensor
    box: torch.Tensor
    centre: torch.Tensor
    yaw: torch.Tensor
    size: torch.Tensor
    future: torch.Tensor
    future_valid: torch.Tensor
    track_id: torch.Tensor

    def __len__(self) -> int:
        return self.batch_index.shape[0]

    def queries(self) -> ActorQueries:
        return ActorQueries(self.batch_index, self.class_index, self.cell, self.centre, self.yaw)

    def to(self, device, non_blocking: bool = False) -> ObjectTargets:
        return _to(self, device, non_blocking)

    @staticmethod
    def cat(parts: Sequence[ObjectTargets], batch_offsets: Sequence[int]) -> ObjectTargets:
        values = {}
        for f in fields(ObjectTargets):
            tensors = [getattr(p, f.name) for p in parts]
            if f.name == "batch_index":
                tensors = [t + o for t, o in zip(tensors, batch_offsets, strict=True)]
            values[f.name] = torch.cat(tensors, dim=0)
        return ObjectTargets(**values)


@dataclass(frozen=True)
class Targets:
    """heatmap: (B, K, n_out, n_out) float32 1 at each object's centre cell, else 0; objects: M objects."""

    heatmap: torch.Tensor
    objects: ObjectTargets

    def to(self, device, non_blocking: bool = False) -> Targets:
        return Targets(self.heatmap.to(device, non_blocking=non_blocking), self.objects.to(device, non_blocking))


@dataclass(frozen=True)
class SampleMeta:
    """Bookkeeping kept beside a sample (numpy, host side).

    timestamp: reference frame time (s); ego_pose: (4, 4) float64 reference (augmented) sensor frame ->
    world; augmentation: (4, 4) float64 transform A applied to the reference frame (identity if none);
    ground_truth: the frame's evaluation ground truth, in the (augmented) reference frame.
    """

    timestamp: float
    ego_pose: np.ndarray
    augmentation: np.ndarray
    ground_truth: GroundTruth


@dataclass(frozen=True)
class Sample:
    """One training example from K + 1 consecutive frames (tensors without a batch dimension).

    rv_features (S, F, H, W); rv_valid (S, H, W); sweep_to_ref (S, 4, 4); map_raster (C_map, n_in, n_in);
    heatmap (K, n_out, n_out); objects: ObjectTargets with batch_index 0; meta: SampleMeta.
    """

    rv_features: torch.Tensor
    rv_valid: torch.Tensor
    sweep_to_ref: torch.Tensor
    map_raster: torch.Tensor
    heatmap: torch.Tensor
    objects: ObjectTargets
    meta: SampleMeta


@dataclass(frozen=True)
class Batch:
    """A collated batch: inputs, targets and per-sample meta (length B)."""

    inputs: ModelInputs
    targets: Targets
    meta: tuple[SampleMeta, ...]

    def to(self, device, non_blocking: bool = False) -> Batch:
        return Batch(self.inputs.to(device, non_blocking), self.targets.to(device, non_blocking), self.meta)


def collate(samples: Sequence[Sample]) -> Batch:
    """Stack samples into a ``Batch`` (usable as a DataLoader ``collate_fn``)."""
    if not samples:
        raise ValueError("cannot collate an empty list of samples")
    shapes = {(s.rv_features.shape, s.map_raster.shape, s.heatmap.shape) for s in samples}
    if len(shapes) != 1:
        raise ValueError(f"samples of different shapes cannot be collated: {sorted(map(str, shapes))}")
    inputs = ModelInputs(
        rv_features=torch.stack([s.rv_features for s in samples]),
        rv_valid=torch.stack([s.rv_valid for s in samples]),
        sweep_to_ref=torch.stack([s.sweep_to_ref for s in samples]),
        map_raster=torch.stack([s.map_raster for s in samples]),
    )
    objects = ObjectTargets.cat([s.objects for s in samples], list(range(len(samples))))
    targets = Targets(heatmap=torch.stack([s.heatmap for s in samples]), objects=objects)
    return Batch(inputs=inputs, targets=targets, meta=tuple(s.meta for s in samples))
