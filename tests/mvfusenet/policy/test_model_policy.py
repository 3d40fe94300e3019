"""planner-model: the planner on MVFuseNet's detections runs in the loop; a checkpoint for another sensor
is refused with a clear error."""

import dataclasses

import numpy as np
import pytest

from mvfusenet.checkpoint import save_checkpoint
from mvfusenet.config import RVSpec, get_config
from mvfusenet.data import uniform_elevation
from mvfusenet.detections import FrameDetections
from mvfusenet.model import MVFuseNet
from mvfusenet.policy import ModelPlanner, detections_to_obstacles
from simlidar.closedloop.runner import run_scenario
from simlidar.policies import make_policy
from simlidar.scenario import load
from simlidar.sensor import load_spec


def test_detections_become_obstacles_in_the_ego_frame():
    n = 2
    boxes = np.array([[10.0, 0.0, 4.0, 2.0, 0.0], [5.0, 5.0, 0.6, 0.6, 1.0]])
    way = boxes[:, None, :2] + np.arange(1, 31)[None, :, None] * np.array([1.0, 0.0]) * 0.1
    dets = FrameDetections(boxes, np.array([10, 11], np.uint8), np.array([0.9, 0.1], np.float32), way,
                           np.ones((n, 30, 2), np.float32), np.zeros(n))  # fmt: skip
    to_ego = np.eye(4)
    to_ego[0, 3] = 1.0  # the sensor 1 m ahead of the box centre
    obs = detections_to_obstacles(dets, to_ego, dt=0.1, min_score=0.3)
    assert obs.xy.tolist() == [[11.0, 0.0]]  # the low-score one dropped, shifted into the ego frame
    assert obs.times.tolist() == pytest.approx([0.5, 1.0, 1.5, 2.0, 2.5, 3.0])
    assert obs.future[0, -1] == pytest.approx([11.0 + 3.0, 0.0])


def test_the_model_drives_an_episode(tmp_path):
    spec = load_spec("hdl32e")
    path = tmp_path / "tiny.pt"
    save_checkpoint(path, MVFuseNet(get_config("tiny"), spec.elevation))
    policy = make_policy("planner-model", checkpoint=str(path))
    assert isinstance(policy, ModelPlanner)
    (result,) = run_scenario(load("suite/stopped-vehicle"), policy, episodes=1, seed=0)
    assert len(result.trace.time) > 5 and set(result.verdicts) >= {"no_collision"}


def test_a_checkpoint_for_another_sensor_is_refused_at_reset(tmp_path):
    path = tmp_path / "rows64.pt"
    config = dataclasses.replace(get_config("tiny"), rv=RVSpec(64, 256))
    save_checkpoint(path, MVFuseNet(config, uniform_elevation(64)))
    with pytest.raises(ValueError, match="64-beam"):
        run_scenario(load("suite/stopped-vehicle"), make_policy("planner-model", checkpoint=str(path)), 1, 0)
