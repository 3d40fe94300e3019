"""One training step in each precision the CPU runs, and inference under bfloat16 autocast."""

from __future__ import annotations

import math

import pytest
import torch

from mvfusenet.config import get_config
from mvfusenet.data import synthetic_inputs, synthetic_queries, synthetic_targets, uniform_elevation
from mvfusenet.data.sample import Batch
from mvfusenet.evaluation.runner import predict
from mvfusenet.model import MVFuseNet
from mvfusenet.training.step import CosineSchedule, make_optimizer, train_step

TINY = get_config("tiny")


@pytest.mark.parametrize("precision", ["fp32", "bf16"])
def test_a_step_in_each_precision_moves_the_weights(precision):
    torch.manual_seed(0)
    model = MVFuseNet(TINY, uniform_elevation(32))
    queries = synthetic_queries(TINY, 2, (3, 2, 1))
    batch = Batch(synthetic_inputs(TINY, 2), synthetic_targets(TINY, queries, 2), meta=())
    before = [p.detach().clone() for p in model.parameters()]
    result = train_step(model, make_optimizer(model), batch, lr=1e-3, precision=precision)
    assert result.losses.total.dtype == torch.float32 and math.isfinite(float(result.losses.total))
    assert math.isfinite(result.grad_norm) and result.grad_norm > 0
    assert any(not torch.equal(a, b) for a, b in zip(before, model.parameters(), strict=True))
    with pytest.raises(ValueError, match="precision"):
        train_step(model, make_optimizer(model), batch, precision="int8")


def test_cosine_schedule_ends():
    s = CosineSchedule(10, 1e-3, 2e-5)
    assert s(0) == pytest.approx(1e-3) and s(10) == pytest.approx(2e-5) and s(20) == pytest.approx(2e-5)
    assert s(5) == pytest.approx((1e-3 + 2e-5) / 2)


def test_inference_under_bfloat16_autocast(scene_frames, elevation):
    from mvfusenet.data import WindowDataset

    windows = WindowDataset(scene_frames, elevation, TINY)
    model = MVFuseNet(TINY, elevation)
    with torch.no_grad():
        model.detection_head.cls.bias.fill_(3.0)  # detections everywhere: every output path runs
    result = predict(model, windows, precision="bf16")
    assert len(result.detections) == len(windows) and len(result.detections[0]) > 0
    assert result.detections[0].waypoints.dtype.name == "float64"
