"""Running a model over a dataset: every frame with a full window of K + 1 sweeps, in order.

``check_compatible`` refuses, before any compute, a dataset the model cannot read (another beam count,
frame period, map layers or label horizon); ``predict`` returns each reference frame's detections and
its evaluation ground truth (by the rule of ``detections.ground_truth_mask``, the model's ROI and
point count, the same rule ``score`` applies to a predictions file).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import torch

from simlidar.errors import InputError, UsageError

from ..config import MVFuseNetConfig
from ..data import WindowDataset, collate
from ..decode import detect
from ..detections import FrameDetections, GroundTruth
from ..metrics import Evaluation
from ..model.mvfusenet import MVFuseNet
from .predictions import PredictionsHeader
from .scoring import evaluate_detections, manifest_sha256

__all__ = [
    "ModelPredictions",
    "check_compatible",
    "check_same_sensor",
    "eval_windows",
    "evaluate_model",
    "predict",
    "predictions_header",
]


def check_same_sensor(datasets: Sequence, names: Sequence[str]) -> None:
    """Refuse datasets of different sensors (by preset name) for one comparison, naming the first that differs:
    a row's change from the first would mix the model's transfer with the sensor's."""
    first = datasets[0].sensor.name
    for name, ds in zip(names, datasets, strict=True):
        if ds.sensor.name != first:
            raise UsageError(f"--data {name}: sensor {ds.sensor.name}, but {names[0]} has {first}: "
                             "a comparison is on one sensor")  # fmt: skip


@dataclass(frozen=True)
class ModelPredictions:
    """frames: dataset indices of the reference frames; detections and ground_truth: one per frame."""

    frames: list[int]
    detections: list[FrameDetections]
    ground_truth: list[GroundTruth]


def check_compatible(config: MVFuseNetConfig, dataset, where: str) -> None:
    """ValueError naming ``where`` (the dataset) when ``config``'s model cannot read ``dataset``."""
    sensor = dataset.sensor
    if sensor.rows != config.rv.height:
        raise InputError(
            f"{where}: its sensor {sensor.name} has {sensor.rows} beams, the {config.name} config's range view "
            f"{config.rv.height} rows"
        )
    period = float(dataset.manifest["frame_period"])
    if abs(period - config.sweep_period_s) > 1e-9:
        raise InputError(
            f"{where}: frames every {period} s, the {config.name} config's sweeps every {config.sweep_period_s} s"
        )
    if len(dataset) == 0:
        raise InputError(f"{where}: the dataset has no frames")
    labels = dataset.labels(0)
    if labels.future.shape[1] < config.trajectory.horizon:
        raise InputError(
            f"{where}: labels hold {labels.future.shape[1]} future waypoints, the model forecasts "
            f"{config.trajectory.horizon}"
        )
    layers = dataset.map(labels.sequence).layers
    if len(layers) != config.map_channels:
        raise InputError(f"{where}: {len(layers)} map layers {tuple(layers)}, the model reads {config.map_channels}")


def eval_windows(config: MVFuseNetConfig, dataset, where: str) -> WindowDataset:
    """The frames of ``dataset`` a ``config`` model is evaluated on (every frame with a full window),
    refusing before any compute a dataset it cannot read or one without a full window (naming ``where``)."""
    check_compatible(config, dataset, where)
    windows = WindowDataset(dataset, dataset.sensor.elevation, config)
    if len(windows) == 0:
        raise UsageError(f"{where}: no frame has a full window of {config.num_sweeps} sweeps")
    return windows


def predictions_header(model: MVFuseNet, dataset, frames: Sequence[int], checkpoint: str | None) -> PredictionsHeader:
    c = model.config
    return PredictionsHeader(
        frames=tuple(int(f) for f in frames),
        dataset=str(dataset.path),
        dataset_sha256=manifest_sha256(dataset),
        roi_m=c.bev.roi_m,
        min_points=c.min_points,
        horizon=c.trajectory.horizon,
        dt=c.sweep_period_s,
        checkpoint=checkpoint,
        config=c.name,
        variant=c.variant.name,
    )


@torch.no_grad()
def predict(
    model: MVFuseNet,
    windows: WindowDataset,
    indices: Sequence[int] | None = None,
    batch_size: int = 4,
    workers: int = 0,
    device: str | torch.device = "cpu",
    precision: str = "fp32",
    progress: Callable[[int], None] | None = None,
) -> ModelPredictions:
    """Detections and ground truth of ``windows`` (all, or those of ``indices``) in eval mode."""
    was_training = model.training
    model.eval()
    keys = list(range(len(windows))) if indices is None else [int(k) for k in indices]
    loader = torch.utils.data.DataLoader(
        torch.utils.data.Subset(windows, keys), batch_size=batch_size, num_workers=workers, collate_fn=collate
    )
    device = torch.device(device)
    dtype = {"bf16": torch.bfloat16, "fp16": torch.float16}.get(precision)
    dets: list[FrameDetections] = []
    gts: list[GroundTruth] = []
    for batch in loader:
        inputs = batch.inputs.to(device, non_blocking=True)
        with torch.autocast(device.type, dtype=dtype or torch.bfloat16, enabled=dtype is not None):
            dets.extend(detect(model, inputs))
        gts.extend(m.ground_truth for m in batch.meta)
        if progress is not None:
            progress(len(batch.meta))
    model.train(was_training)
    frames = [windows.reference_frame(k) for k in keys]
    return ModelPredictions(frames=frames, detections=dets, ground_truth=gts)


def evaluate_model(
    model: MVFuseNet,
    dataset,
    windows: WindowDataset,
    batch_size: int = 4,
    workers: int = 0,
    device: str | torch.device = "cpu",
    progress: Callable[[int], None] | None = None,
) -> tuple[ModelPredictions, Evaluation]:
    """``predict`` over every window of ``dataset`` (from ``eval_windows``), scored as ``mvfusenet eval``
    scores it: the predictions and their evaluation."""
    result = predict(model, windows, batch_size=batch_size, workers=workers, device=device, progress=progress)
    ev = evaluate_detections(dataset, result.frames, result.detections, result.ground_truth,
                             dt=model.config.sweep_period_s)  # fmt: skip
    return result, ev


def evenly_spaced(count: int, limit: int) -> np.ndarray:
    """At most ``limit`` indices of ``range(count)``, evenly spread (all when limit is 0 or enough)."""
    if limit <= 0 or limit >= count:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, limit).round().astype(np.int64))
