"""Decoding: peaks -> boxes -> NMS -> trajectories; an empty sweep gives no detections."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import torch

from mvfusenet.config import BOX_PARAMS, get_config
from mvfusenet.data import synthetic_inputs, uniform_elevation
from mvfusenet.decode import detect, find_candidates
from mvfusenet.model import DenseDetections, MVFuseNet
from simlidar.classes import Semantic

TINY = get_config("tiny")


def _box_params(dx, dy, length, width, yaw, z=-1.0, height=1.5):
    return torch.tensor([dx, dy, math.log(length), math.log(width), math.cos(yaw), math.sin(yaw), z, math.log(height)])


def test_peaks_boxes_and_nms_hand_made():
    n = TINY.bev.n_out  # 32 cells of 1 m: cell (i, j) centre x = 15.5 - i, y = 15.5 - j
    logits = torch.full((1, 3, n, n), -10.0)
    box = torch.zeros(1, 3, BOX_PARAMS, n, n)
    logits[0, 0, 5, 7] = 3.0  # a vehicle peak
    box[0, 0, :, 5, 7] = _box_params(0.25, -0.5, 4.5, 2.0, 0.3)
    logits[0, 0, 5, 8] = 2.0  # its neighbour: not a 3x3 maximum
    logits[0, 0, 5, 10] = 1.0  # a weaker peak 3 m away whose box overlaps the first (IoU > 0.1): NMS
    box[0, 0, :, 5, 10] = _box_params(0.0, 3.0, 4.5, 2.0, 0.3)
    logits[0, 0, 20, 20] = -3.0  # below the 0.1 threshold
    logits[0, 1, 25, 3] = 0.5  # a pedestrian
    box[0, 1, :, 25, 3] = _box_params(-0.1, 0.2, 0.6, 0.5, -1.0)
    (c,) = find_candidates(DenseDetections(logits, box), TINY)
    assert c.class_index.tolist() == [0, 1]
    np.testing.assert_allclose(c.scores, torch.sigmoid(torch.tensor([3.0, 0.5])).numpy(), rtol=1e-6)
    np.testing.assert_allclose(c.boxes[0], [15.5 - 5 + 0.25, 15.5 - 7 - 0.5, 4.5, 2.0, 0.3], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(c.boxes[1], [15.5 - 25 - 0.1, 15.5 - 3 + 0.2, 0.6, 0.5, -1.0], rtol=1e-6, atol=1e-6)
    assert c.cell.tolist() == [[5, 7], [25, 3]]
    np.testing.assert_allclose(c.vertical, [[-1.0, 1.5], [-1.0, 1.5]], rtol=1e-6)


def _model_that_fires_everywhere(config):
    torch.manual_seed(0)
    model = MVFuseNet(config, uniform_elevation(32)).eval()
    with torch.no_grad():
        model.detection_head.cls.bias.fill_(5.0)
    return model


def test_detect_outputs_typed_detections_with_forecasts():
    model = _model_that_fires_everywhere(TINY)
    inputs = synthetic_inputs(TINY, 2)
    dets = detect(model, inputs)
    assert len(dets) == 2
    for d in dets:
        assert 0 < len(d) <= TINY.decode.max_detections
        assert d.boxes.shape == (len(d), 5) and d.waypoints.shape == (len(d), 30, 2)
        assert d.waypoint_scales.shape == (len(d), 30, 2) and (d.waypoint_scales > 0).all()
        assert np.all(np.diff(d.scores) <= 0)
        assert set(d.classes.tolist()) <= {int(Semantic.VEHICLE), int(Semantic.PEDESTRIAN), int(Semantic.BICYCLE)}
        veh = d.classes == Semantic.VEHICLE
        np.testing.assert_allclose(d.scale_yaw[veh], d.boxes[veh, 4], atol=1e-6)  # RROI: the actor's frame
        assert np.all(d.scale_yaw[~veh] == 0)  # centre-cell heads: the sensor's axes by default


def test_empty_sweep_gives_no_detections():
    model = _model_that_fires_everywhere(TINY)
    inputs = synthetic_inputs(TINY, 2)
    valid = inputs.rv_valid.clone()
    valid[1] = False  # frame 1: an empty reference and past sweeps
    features = inputs.rv_features * valid[:, :, None]
    dets = detect(model, dataclasses.replace(inputs, rv_features=features, rv_valid=valid))
    assert len(dets[0]) > 0 and len(dets[1]) == 0
    assert dets[1].waypoints.shape == (0, 30, 2)
    none = dataclasses.replace(inputs, rv_features=torch.zeros_like(features), rv_valid=torch.zeros_like(valid))
    assert all(len(d) == 0 for d in detect(model, none))
