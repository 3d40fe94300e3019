"""From K + 1 consecutive frames to a training ``Sample``: RV inputs, map raster and targets.

Inputs (Sec. 3.1): each sweep is re-binned into the model's RV grid in its own capture pose (rows = the
sensor's beams, columns = the conventions.md azimuth mapping with the config's width; a collision keeps
the closest point), with per-point features [x, y, z] (own sensor frame), [x, y, z] (reference = the
latest frame's label frame, through the poses: where the boxes are, and what the BEV grid is laid on)
and intensity. A tilted sensor's range view stays as fired; only the reference coordinates are levelled.

Targets (Sec. 3.4-3.5) on the BEV output grid, for the actors of the detection classes with at least
``min_points`` points in the reference sweep and their centre inside the ROI:

- heatmap: per class, 1 in the cell that contains the actor's centre (the paper's centre-cell
  classification), else 0; with ``loss.centre_target = "gaussian"`` the other cells hold a Gaussian
  of the actor's size around its centre cell (max over actors), which the loss uses only to lower
  their weight as negatives (see ``gaussian_radius``);
- box: [dx / c, dy / c, log l, log w, cos yaw, sin yaw, z, log h] relative to that cell;
- trajectory: the 30 future centres with their valid mask.

Two actors of one class whose centres share a cell: the one closest to the cell centre is the target
(ties: the first listed); the other stays in the evaluation ground truth.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

from simlidar.dataset import label_pose, stop_level, stop_line_segments
from simlidar.errors import InputError
from simlidar.geometry import invert, transform_points

from ..config import BOX_PARAMS, DETECTION_CLASSES, MVFuseNetConfig
from ..detections import GroundTruth, ground_truth_mask, per_actor
from ..grids import bev_cell_centres, bev_cells
from ..projection import points_to_rv
from .augment import augment_frames
from .contract import FrameLike
from .sample import ModelInputs, ObjectTargets, Sample, SampleMeta

__all__ = ["build_sample", "check_elevation", "gaussian_radius", "make_targets", "rv_inputs", "signal_raster"]


def gaussian_radius(length: np.ndarray, width: np.ndarray, overlap: float) -> np.ndarray:
    """The shift d (same unit as the sizes) of a box along both of its axes at which it still overlaps
    its unshifted self with IoU ``overlap``: (l - d)(w - d) = 2 o l w / (1 + o), the smaller root.

    CornerNet/CenterNet's rule for how far from the true centre a detection is still nearly right.
    """
    l, w = np.asarray(length, dtype=np.float64), np.asarray(width, dtype=np.float64)
    k = 2.0 * overlap * l * w / (1.0 + overlap)
    s = l + w
    return 0.5 * (s - np.sqrt(np.maximum(s * s - 4.0 * (l * w - k), 0.0)))


def _splat_gaussians(heatmap: np.ndarray, cls: np.ndarray, i: np.ndarray, j: np.ndarray, radius: np.ndarray) -> None:
    """Max-combine exp(-(di^2 + dj^2) / 2 sigma^2), sigma = (2r + 1) / 6, over |di|, |dj| <= r around
    each (class, cell) into ``heatmap`` (K, n, n) in place; the centre cell gets exactly 1."""
    n = heatmap.shape[1]
    for c, ci, cj, r in zip(cls.tolist(), i.tolist(), j.tolist(), radius.tolist(), strict=True):
        d = np.arange(-r, r + 1)
        sigma = (2 * r + 1) / 6.0
        g = np.exp(-(d[:, None] ** 2 + d[None, :] ** 2) / (2.0 * sigma * sigma))
        i0, i1 = max(ci - r, 0), min(ci + r + 1, n)
        j0, j1 = max(cj - r, 0), min(cj + r + 1, n)
        patch = g[i0 - (ci - r) : i1 - (ci - r), j0 - (cj - r) : j1 - (cj - r)]
        np.maximum(heatmap[c, i0:i1, j0:j1], patch, out=heatmap[c, i0:i1, j0:j1])


def check_elevation(elevation, height: int) -> np.ndarray:
    """The beam elevation table (H,) as float64, or a ValueError if it cannot be the model's RV rows."""
    e = np.array(elevation, dtype=np.float64)  # a writable copy (presets hand out read-only arrays)
    if e.ndim != 1 or e.shape[0] != height:
        raise InputError(f"beam elevation table must have {height} entries (the config's rv.height), got {e.shape}")
    if not np.all(np.isfinite(e)) or np.any(np.abs(e) >= np.pi / 2):
        raise InputError("beam elevations must be finite radians in (-pi/2, pi/2)")
    if height > 1 and not np.all(np.diff(e) < 0):
        raise InputError("beam elevations must be strictly descending (row 0 is the highest beam)")
    return e


def rv_inputs(
    frames: Sequence[FrameLike], elevation: np.ndarray, width: int
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """RV input images of a window of frames (the last is the reference).

    Returns rv_features (S, 7, H, W) float32, rv_valid (S, H, W) bool and sweep_to_ref (S, 4, 4) float32
    (sensor frame -> the reference's sensor frame: what warps one range view into another).
    """
    ref_inv = invert(np.asarray(frames[-1].ego_pose, dtype=np.float64))
    level = np.asarray(frames[-1].level, dtype=np.float64)
    tilted = not np.array_equal(level, np.eye(4))  # (a level mount's features keep their bytes)
    feats, owns, batch, poses = [], [], [], []
    for k, f in enumerate(frames):
        pose = np.asarray(f.ego_pose, dtype=np.float64)
        if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
            raise InputError(f"frame {k}: ego_pose must be a finite (4, 4) matrix")
        valid = np.asarray(f.sweep.valid, dtype=bool)
        xyz = np.asarray(f.sweep.xyz)[valid].astype(np.float64)
        intensity = np.asarray(f.sweep.intensity)[valid].astype(np.float64)
        if not (np.all(np.isfinite(xyz)) and np.all(np.isfinite(intensity))):
            raise InputError(f"frame {k} (t={f.timestamp}): NaN or inf in the valid points' xyz or intensity")
        to_ref = ref_inv @ pose
        ref = transform_points(level @ to_ref if tilted else to_ref, xyz)  # in the label frame
        feats.append(np.concatenate([xyz, ref, intensity[:, None]], axis=1))
        owns.append(xyz)
        batch.append(np.full(len(xyz), k, dtype=np.int64))
        poses.append(to_ref)
    values = torch.from_numpy(np.concatenate(feats).astype(np.float32))
    # Bin in float64 so that the pixel of each point does not depend on the float32 rounding of xyz.
    out = points_to_rv(
        values,
        torch.from_numpy(np.concatenate(owns)),
        torch.from_numpy(np.concatenate(batch)),
        len(frames),
        torch.from_numpy(elevation),
        width,
    )
    return out.image, out.valid, torch.from_numpy(np.stack(poses).astype(np.float32))


def make_targets(frame: FrameLike, config: MVFuseNetConfig) -> tuple[torch.Tensor, ObjectTargets, GroundTruth]:
    """Heatmap (K, n_out, n_out), per-object targets and the evaluation ground truth of the reference frame."""
    roi, cell = config.bev.roi_m, config.bev.out_cell_m
    n = config.bev.n_out
    horizon = config.trajectory.horizon
    boxes = np.asarray(frame.boxes, dtype=np.float64).reshape(-1, 7)
    count = len(boxes)
    classes = np.asarray(frame.classes).reshape(count)
    future = per_actor(frame.future, count, 2, steps=horizon)
    future_valid = per_actor(frame.future_valid, count, dtype=bool, steps=horizon)
    if future.shape[1] != horizon or future_valid.shape[1] != horizon:
        raise InputError(f"frames carry {future.shape[1]} future waypoints, the config forecasts {horizon}")
    if not np.all(np.isfinite(boxes)):
        raise InputError(f"frame t={frame.timestamp}: NaN or inf in boxes")
    num_points = np.asarray(frame.num_points).reshape(count)
    track_ids = np.asarray(frame.track_ids, dtype=np.int64).reshape(count)

    class_index = np.full(count, -1, dtype=np.int64)
    for k, c in enumerate(DETECTION_CLASSES):
        class_index[classes == c] = k
    i, j, inside = bev_cells(boxes[:, 0], boxes[:, 1], roi, cell)
    counted = ground_truth_mask(boxes, classes, num_points, roi, config.min_points)
    keep = np.nonzero(counted & inside)[0]
    gt = GroundTruth.from_labels(
        boxes, classes, num_points, future, future_valid, track_ids, frame.velocities, roi, config.min_points
    )
    future_valid = future_valid & np.all(np.isfinite(future), axis=-1)
    future = np.where(future_valid[..., None], future, 0.0)

    # One target per (class, cell): the object closest to the cell centre.
    cx, cy = bev_cell_centres(i, j, roi, cell)
    dist = np.hypot(boxes[:, 0] - cx, boxes[:, 1] - cy)
    order = keep[np.lexsort((np.arange(len(keep)), dist[keep]))]
    seen: set[tuple[int, int, int]] = set()
    chosen = []
    for o in order:
        key = (int(class_index[o]), int(i[o]), int(j[o]))
        if key not in seen:
            seen.add(key)
            chosen.append(o)
    sel = np.sort(np.asarray(chosen, dtype=np.int64))

    heatmap = np.zeros((config.num_classes, n, n), dtype=np.float32)
    if config.loss.centre_target == "gaussian" and len(keep):
        r = gaussian_radius(boxes[keep, 3] / cell, boxes[keep, 4] / cell, config.loss.gaussian_overlap)
        r = np.maximum(r.astype(np.int64), config.loss.gaussian_min_radius)
        _splat_gaussians(heatmap, class_index[keep], i[keep], j[keep], r)
    heatmap[class_index[sel], i[sel], j[sel]] = 1.0
    b = boxes[sel]
    box = np.stack(
        [
            (b[:, 0] - cx[sel]) / cell,
            (b[:, 1] - cy[sel]) / cell,
            np.log(b[:, 3]),
            np.log(b[:, 4]),
            np.cos(b[:, 6]),
            np.sin(b[:, 6]),
            b[:, 2],
            np.log(b[:, 5]),
        ],
        axis=1,
    )
    if len(sel) and not np.all(np.isfinite(box)):
        raise InputError(f"frame t={frame.timestamp}: a target box has a non-positive length, width or height")
    m = len(sel)
    objects = ObjectTargets(
        batch_index=torch.zeros(m, dtype=torch.long),
        class_index=torch.from_numpy(class_index[sel]),
        cell=torch.from_numpy(np.stack([i[sel], j[sel]], axis=1).reshape(m, 2)),
        box=torch.from_numpy(box.astype(np.float32).reshape(m, BOX_PARAMS)),
        centre=torch.from_numpy(b[:, :2].astype(np.float32)),
        yaw=torch.from_numpy(b[:, 6].astype(np.float32)),
        size=torch.from_numpy(b[:, 3:5].astype(np.float32)),
        future=torch.from_numpy(future[sel].astype(np.float32).reshape(m, horizon, 2)),
        future_valid=torch.from_numpy(future_valid[sel].reshape(m, horizon)),
        track_id=torch.from_numpy(track_ids[sel]),
    )
    return torch.from_numpy(heatmap), objects, gt


def signal_raster(ref: FrameLike, config: MVFuseNetConfig) -> np.ndarray:
    """The reference frame's traffic signals on the BEV input grid, (n_in, n_in) float32.

    Each signalised link's piece of its stop line (``simlidar.dataset.stop_line_segments``: across
    the lane at its end, a lane's links side by side) is drawn with its stop level (``stop_level``:
    1 red and red-amber, 0.5 amber and the green-stop arrow, 0 every state that lets traffic go);
    a cell two lines touch keeps the higher. One channel, not one per colour: what the signal says
    to a driver is how much it asks them to stop, and green and "no signal" alike ask nothing.
    Closed-loop frames carry no labels, so no signals: the channel is zero there.
    """
    n, roi, cell = config.bev.n_in, config.bev.roi_m, config.bev.in_cell_m
    out = np.zeros((n, n), np.float32)
    level = stop_level(ref.labels.signal_state)
    drawn = np.flatnonzero(level > 0)
    if not len(drawn):
        return out
    ends = stop_line_segments(ref.labels.signal_xyz, ref.labels.signal_yaw, ref.labels.signal_lane)[drawn]
    # Sample each piece every quarter cell (a 3.2 m line on 0.25 m cells: 52 samples): every cell it crosses.
    steps = int(np.ceil(np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1).max(initial=0.0) / (cell / 4))) + 1
    t = np.linspace(0.0, 1.0, steps)
    xy = ends[:, None, 0] + t[None, :, None] * (ends[:, None, 1] - ends[:, None, 0])  # (D, steps, 2)
    i, j, inside = bev_cells(xy[..., 0].ravel(), xy[..., 1].ravel(), roi, cell)
    values = np.repeat(level[drawn], steps)
    np.maximum.at(out, (i[inside], j[inside]), values[inside])
    return out


def map_raster(ref: FrameLike, config: MVFuseNetConfig) -> np.ndarray:
    """The reference frame's map on the BEV input grid, (C_map, n_in, n_in) float32: the map layers, then
    the signal channel where ``config.signal_channel`` is on (``signal_raster``)."""
    n_in = config.bev.n_in
    pose = label_pose(ref.ego_pose, ref.level)  # the BEV grid is the label frame's
    raster = np.asarray(ref.map.rasterize(pose, config.bev.roi_m, config.bev.in_cell_m), dtype=np.float32)
    if raster.shape != (config.map_channels, n_in, n_in):
        raise InputError(
            f"map raster has shape {raster.shape}, expected ({config.map_channels}, {n_in}, {n_in}) "
            f"(config.map_channels, BEV input grid); map layers: {tuple(ref.map.layers)}"
        )
    if not np.all(np.isfinite(raster)):
        raise InputError("map raster holds NaN or inf")
    if config.signal_channel:
        raster = np.concatenate([raster, signal_raster(ref, config)[None]])
    return raster


def _window(frames: Sequence[FrameLike], config: MVFuseNetConfig, what: str) -> list[FrameLike]:
    """``frames`` as a list, checked to be ``config.num_sweeps`` of them with increasing timestamps."""
    frames = list(frames)
    if len(frames) != config.num_sweeps:
        raise ValueError(f"{what} needs {config.num_sweeps} frames, got {len(frames)}")
    times = np.array([f.timestamp for f in frames], dtype=np.float64)
    if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
        raise ValueError(f"frame timestamps must be finite and strictly increasing, got {times.tolist()}")
    return frames


def window_inputs(frames: Sequence[FrameLike], elevation, config: MVFuseNetConfig) -> ModelInputs:
    """The model's inputs (a batch of one) from ``config.num_sweeps`` frames, oldest first, for inference:
    only their sweeps, poses, timestamps and map are read (no labels)."""
    frames = _window(frames, config, "a window")
    features, valid, to_ref = rv_inputs(frames, check_elevation(elevation, config.rv.height), config.rv.width)
    raster = torch.from_numpy(map_raster(frames[-1], config))
    return ModelInputs(features[None], valid[None], to_ref[None], raster[None])


def build_sample(
    frames: Sequence[FrameLike],
    elevation,
    config: MVFuseNetConfig,
    augmentation: np.ndarray | None = None,
) -> Sample:
    """A ``Sample`` from ``config.num_sweeps`` consecutive frames (oldest first; the last is the reference).

    elevation: the sensor's beam elevation table (H,) radians, descending (``dataset.sensor.elevation``).
    augmentation: a (4, 4) transform from ``random_transform`` to apply (training), or None.
    """
    frames = _window(frames, config, "a sample")
    e = check_elevation(elevation, config.rv.height)
    a = np.eye(4) if augmentation is None else np.asarray(augmentation, dtype=np.float64)
    if augmentation is not None:
        frames = augment_frames(frames, a)
    features, valid, to_ref = rv_inputs(frames, e, config.rv.width)
    ref = frames[-1]
    raster = map_raster(ref, config)
    heatmap, objects, gt = make_targets(ref, config)
    meta = SampleMeta(
        timestamp=float(ref.timestamp),
        ego_pose=np.asarray(ref.ego_pose, dtype=np.float64),
        augmentation=a,
        ground_truth=gt,
    )
    return Sample(
        rv_features=features,
        rv_valid=valid,
        sweep_to_ref=to_ref,
        map_raster=torch.from_numpy(raster),
        heatmap=heatmap,
        objects=objects,
        meta=meta,
    )
