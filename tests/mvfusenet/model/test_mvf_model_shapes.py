"""Shapes through every stage for every variant (tiny config), and bad inputs."""

from __future__ import annotations

import dataclasses
import itertools

import pytest
import torch

from mvfusenet.config import BOX_PARAMS, STRATEGIES, VIEWS, get_config
from mvfusenet.data import synthetic_inputs, synthetic_queries, uniform_elevation
from mvfusenet.model import MVFuseNet, resolve

TINY = get_config("tiny")
VARIANTS = list(itertools.product(VIEWS, VIEWS, STRATEGIES))


@pytest.fixture(scope="module")
def inputs():
    return synthetic_inputs(TINY, 2)


@pytest.fixture(scope="module")
def queries():
    return synthetic_queries(TINY, 2, (3, 2, 2))


@pytest.mark.parametrize(("temporal", "backbone", "strategy"), VARIANTS)
def test_shapes_through_every_stage(temporal, backbone, strategy, inputs, queries):
    torch.manual_seed(0)
    config = TINY.with_variant(temporal=temporal, backbone=backbone, strategy=strategy)
    model = MVFuseNet(config, uniform_elevation(32)).eval()
    b, h, w, n_in, n_out = 2, config.rv.height, config.rv.width, config.bev.n_in, config.bev.n_out
    with torch.no_grad():
        fusion = model.fuse(inputs)
        rv_c = config.fusion.rv.channels if temporal != "bev" else 7
        assert fusion.rv.shape == (b, rv_c, h, w)
        assert fusion.rv_valid.shape == (b, h, w) and fusion.xyz_ref.shape == (b, 3, h, w)
        if temporal == "rv":
            assert fusion.bev is None
        else:
            assert fusion.bev.shape == (b, config.fusion.bev.channels, n_in, n_in)
        bb = model.backbone_features(fusion, inputs.map_raster)
        assert bb.features.shape == (b, model.backbone.out_channels, n_out, n_out)
        assert (bb.rv is None) == (backbone == "bev")
        if bb.rv is not None:
            assert bb.rv.shape[0] == b and bb.rv.shape[2:] == (h, w)
        dense = model.detect_dense(bb.features)
        assert dense.cls_logits.shape == (b, 3, n_out, n_out)
        assert dense.box.shape == (b, 3, BOX_PARAMS, n_out, n_out)
        traj = model.forecast(bb.features, queries)
        m = len(queries)
        assert traj.offset.shape == traj.log_scale.shape == (m, 30, 2)
        assert traj.frame_yaw.shape == (m,) and traj.waypoints().shape == (m, 30, 2)
        out = model(inputs, queries)
        torch.testing.assert_close(out.dense.cls_logits, dense.cls_logits)
    for t in (fusion.rv, bb.features, dense.cls_logits, dense.box, traj.offset, traj.log_scale):
        assert torch.isfinite(t).all()


@pytest.mark.parametrize("rroi", [True, False])
@pytest.mark.parametrize("actor_frame", [(True, True, True), (False, False, True)])
def test_trajectory_frames_follow_the_class(rroi, actor_frame, inputs, queries):
    config = TINY.with_variant(rroi=rroi)
    config = dataclasses.replace(config, trajectory=dataclasses.replace(config.trajectory, actor_frame=actor_frame))
    model = MVFuseNet(config, uniform_elevation(32)).eval()
    with torch.no_grad():
        traj = model(inputs, queries).trajectories
    for k in range(3):
        mine = queries.class_index == k
        own = actor_frame[k] or (k == 0 and rroi)  # the rotated ROI is always the actor's frame
        want = queries.yaw[mine] if own else torch.zeros(int(mine.sum()))
        torch.testing.assert_close(traj.frame_yaw[mine], want)
    torch.testing.assert_close(traj.origin, queries.centre)


def test_no_queries_and_empty_sweeps_are_defined(inputs):
    model = MVFuseNet(TINY, uniform_elevation(32)).train()
    empty = dataclasses.replace(
        inputs,
        rv_features=torch.zeros_like(inputs.rv_features),
        rv_valid=torch.zeros_like(inputs.rv_valid),
    )
    out = model(empty, synthetic_queries(TINY, 2, (0, 0, 0)))
    assert out.trajectories.offset.shape == (0, 30, 2)
    assert torch.isfinite(out.dense.cls_logits).all()


def test_nan_and_wrong_shapes_are_refused(inputs, queries):
    model = MVFuseNet(TINY, uniform_elevation(32))
    bad = inputs.rv_features.clone()
    bad[0, 1, 2, 3, 4] = float("nan")
    with pytest.raises(ValueError, match="rv_features holds NaN"):
        model(dataclasses.replace(inputs, rv_features=bad), queries)
    with pytest.raises(ValueError, match="map_raster has shape"):
        model(dataclasses.replace(inputs, map_raster=inputs.map_raster[:, :3]), queries)
    with pytest.raises(ValueError, match="32 entries"):
        MVFuseNet(TINY, uniform_elevation(16))


def test_variant_layouts_move_convolutions():
    f = TINY.fusion
    both = resolve(TINY)
    assert (both.rv_convs, both.bev_convs) == (f.rv.convs, f.bev.convs)
    bev = resolve(TINY.with_variant(temporal="bev"))
    assert (bev.rv_convs, bev.bev_convs) == (0, f.rv.convs + f.bev.convs)
    rv = resolve(TINY.with_variant(temporal="rv"))
    assert (rv.rv_convs, rv.bev_convs) == (f.rv.convs + f.bev.convs, 0)
    one = resolve(TINY.with_variant(strategy="one-shot"))
    assert (one.rv_convs, one.bev_convs) == (5 * f.rv.convs, 5 * f.bev.convs)
    b_rv = resolve(TINY.with_variant(backbone="rv"))
    assert b_rv.bev_unet is None and b_rv.bev_context_convs == TINY.backbone.rv_only_convs
    for got, a, c in zip(b_rv.rv_unet.stages, TINY.backbone.rv_unet.stages, TINY.backbone.bev_unet.stages, strict=True):
        assert got.blocks >= a.blocks + c.blocks
    b_bev = resolve(TINY.with_variant(backbone="bev"))
    assert b_bev.rv_unet is None and b_bev.bev_context_convs == 0
    for got, a, c in zip(
        b_bev.bev_unet.stages, TINY.backbone.bev_unet.stages, TINY.backbone.rv_unet.stages, strict=True
    ):
        assert got.blocks >= a.blocks + c.blocks
