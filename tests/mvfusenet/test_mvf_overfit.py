"""A tiny model overfits one real generated sample (simlidar.dataset) to detection AP 100 at every IoU threshold."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

import simlidar.dataset
from mvfusenet.config import get_config
from mvfusenet.data import build_sample, collate
from mvfusenet.decode import detect
from mvfusenet.metrics import evaluate
from mvfusenet.model import MVFuseNet
from mvfusenet.training.step import CosineSchedule, make_optimizer, train_step

MAX_STEPS = 250
CHECK_EVERY = 25


@pytest.fixture(scope="module")
def real_window(sensor_dataset):
    """The 5 frames ending at the dataset frame with the most actors the tiny config can learn."""
    config = get_config("tiny")
    ds = simlidar.dataset.open(sensor_dataset)
    half = config.bev.roi_m / 2
    best, best_count = None, -1
    for seq in range(ds.num_sequences):
        frames = ds.sequence_frames(seq)
        for i in frames[config.num_sweeps - 1 :]:
            f = ds[i]
            seen = (np.abs(f.boxes[:, :2]).max(axis=1, initial=0) < half) & (f.num_points >= config.min_points)
            if int(seen.sum()) > best_count:
                best, best_count = i, int(seen.sum())
    return [ds[j] for j in range(best - config.num_sweeps + 1, best + 1)], ds.sensor.elevation


def test_tiny_overfits_one_real_sample(real_window):
    frames, elevation = real_window
    torch.manual_seed(0)
    config = get_config("tiny")
    batch = collate([build_sample(frames, elevation, config)])
    gt = batch.meta[0].ground_truth
    assert len(gt) >= 2
    model = MVFuseNet(config, elevation)
    optimizer = make_optimizer(model)
    schedule = CosineSchedule(MAX_STEPS, start_lr=3e-3, end_lr=1.5e-4)
    first = None
    for step in range(1, MAX_STEPS + 1):
        losses = train_step(model, optimizer, batch, lr=schedule(step - 1)).losses
        first = first or {k: float(getattr(losses, k)) for k in ("classification", "box", "trajectory")}
        if step % CHECK_EVERY and step != MAX_STEPS:
            continue
        model.eval()
        ev = evaluate(detect(model, batch.inputs), [gt])
        model.train()
        # AP is defined for the classes the sample has; a class without ground truth must get no detections.
        present = [m for m in ev.classes.values() if m.num_gt > 0]
        aps = [ap for m in present for ap in m.ap.values()]
        if all(ap == 100.0 for ap in aps):
            break
    assert all(ap == 100.0 for ap in aps), (step, ev.rows())
    assert all(m.num_pred == 0 for m in ev.classes.values() if m.num_gt == 0), ev.rows()
    assert float(losses.classification) < 0.1 * first["classification"]
    assert float(losses.box) < 0.1 * first["box"]
    assert float(losses.trajectory) < 0.5 * first["trajectory"]
    for m in present:
        assert m.num_tp == m.num_gt and not math.isnan(m.l2[0.0]) and m.l2[0.0] < 0.3
