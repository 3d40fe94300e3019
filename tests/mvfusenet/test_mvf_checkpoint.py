"""Checkpoints load with weights_only=True; warm start from a model pre-trained without RROI."""

from __future__ import annotations

import torch

from mvfusenet.checkpoint import load_checkpoint, model_from, save_checkpoint, warm_start
from mvfusenet.config import get_config
from mvfusenet.data import synthetic_inputs, synthetic_queries, uniform_elevation
from mvfusenet.model import MVFuseNet

TINY = get_config("tiny")


def test_round_trip(tmp_path):
    torch.manual_seed(0)
    model = MVFuseNet(TINY.with_variant(backbone="rv"), uniform_elevation(32) * 0.9).eval()
    path = tmp_path / "model.pt"
    save_checkpoint(path, model, step=12)
    assert not list(tmp_path.glob("*.tmp"))
    torch.load(path, weights_only=True)  # plain tensors and numbers only
    ckpt = load_checkpoint(path)
    assert ckpt.step == 12 and ckpt.config == model.config
    again = model_from(ckpt, path).eval()
    torch.testing.assert_close(again.elevation, model.elevation)
    inputs, queries = synthetic_inputs(TINY, 1), synthetic_queries(TINY, 1, (2, 1, 1))
    with torch.no_grad():
        a, b = model(inputs, queries), again(inputs, queries)
    torch.testing.assert_close(a.dense.cls_logits, b.dense.cls_logits)
    torch.testing.assert_close(a.trajectories.offset, b.trajectories.offset)


def test_warm_start_from_pretraining_without_rroi():
    pre = MVFuseNet(TINY.with_variant(rroi=False), uniform_elevation(32))
    fine = MVFuseNet(TINY.with_variant(rroi=True), uniform_elevation(32))
    report = warm_start(fine, pre.state_dict())
    # Everything but the vehicle trajectory head comes from the pre-trained model.
    assert report.missing and all(k.startswith("trajectory_head.heads.0.") for k in report.missing)
    assert all(k.startswith("trajectory_head.heads.0.") for k in report.unused)
    for k in report.loaded:
        torch.testing.assert_close(fine.state_dict()[k], pre.state_dict()[k])
