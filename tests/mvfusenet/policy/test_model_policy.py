"""planner-model: the planner on MVFuseNet's detections runs in the loop; a checkpoint for another sensor
is refused with a clear error; ``closed-loop --compare`` sets several models' AP against their passes."""

import dataclasses
import json
import re

import numpy as np
import pytest
import torch

import simlidar.cli
from mvfusenet.checkpoint import save_checkpoint
from mvfusenet.config import RVSpec, get_config
from mvfusenet.data import uniform_elevation
from mvfusenet.detections import FrameDetections
from mvfusenet.model import MVFuseNet
from mvfusenet.policy import ModelPlanner, detections_to_obstacles
from simlidar.closedloop.runner import run_scenario
from simlidar.policies import make_policy
from simlidar.scenario import load, scenario_path
from simlidar.sensor import load_spec


@pytest.fixture(scope="module")
def short_scenario(tmp_path_factory):
    """suite/stopped-vehicle cut to 0.9 s (the model's first 0.4 s blind, then half a second of driving):
    a model in the loop costs a forward pass of its whole window a step."""
    text = scenario_path("suite/stopped-vehicle").read_text()
    for key, value in (("name", '"short-stopped-vehicle"'), ("duration", "0.9"), ("warmup", "1.0")):
        text = re.sub(rf"^{key} = .*$", f"{key} = {value}", text, count=1, flags=re.M)
    goal = "route_completion = { distance_m = 1.0, within_s = 0.9 }"
    text = re.sub(r"^route_completion = .*$", goal, text, flags=re.M)
    path = tmp_path_factory.mktemp("scenario") / "short.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def tiny_checkpoints(tmp_path_factory):
    """Two tiny hdl32e models of different initialisations, as run directories run-a and run-b."""
    root = tmp_path_factory.mktemp("runs")
    paths = []
    for seed, name in ((0, "run-a"), (1, "run-b")):
        torch.manual_seed(seed)
        (root / name).mkdir()
        save_checkpoint(root / name / "best.pt", MVFuseNet(get_config("tiny"), load_spec("hdl32e").elevation))
        paths.append(root / name / "best.pt")
    return paths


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


def test_the_model_drives_an_episode(short_scenario, tiny_checkpoints):
    policy = make_policy("planner-model", checkpoint=str(tiny_checkpoints[0]))
    assert isinstance(policy, ModelPlanner)
    (result,) = run_scenario(load(short_scenario), policy, episodes=1, seed=0)
    assert len(result.trace.time) == 10 and set(result.verdicts) >= {"no_collision"}


def test_compare_sets_each_models_ap_by_eval_against_its_pass_rate(
    short_scenario, tiny_checkpoints, sensor_dataset, tmp_path, mvf_cli
):
    out = tmp_path / "cmp"
    args = ["closed-loop", str(short_scenario), "--compare", "--perception", str(sensor_dataset), "--out", str(out)]
    for c in tiny_checkpoints:
        args += ["--checkpoint", str(c)]
    assert simlidar.cli.main(args) == 0
    payload = json.loads((out / "compare.json").read_text())
    rows = payload["policies"]
    assert [r["policy"] for r in rows] == ["planner", "planner-model-run-a-best", "planner-model-run-b-best"]
    assert rows[0]["perception"] is None and rows[0]["checkpoint"] is None
    for row, ckpt in zip(rows[1:], tiny_checkpoints, strict=True):
        assert row["checkpoint"] == str(ckpt) and row["episodes"] == 1
        report = json.loads((out / row["policy"] / "report.json").read_text())
        assert report["perception"] == row["perception"] and report["checkpoint"] == str(ckpt)
    # the figures are mvfusenet eval's on the same data (checked for one model: an eval is seconds)
    ev = tmp_path / "eval.json"
    code = mvf_cli("eval", "--data", sensor_dataset, "--checkpoint", tiny_checkpoints[1], "--quiet", "--json", ev)
    assert code.returncode == 0
    classes = json.loads(ev.read_text())["classes"]
    assert rows[2]["perception"] == {f"{c} AP@{t}": v for c, m in classes.items() for t, v in m["ap"].items()}
    assert payload["perception_data"] == str(sensor_dataset)
    assert (payload["plot"] is None) == (payload["headline"] is None)
    md = (out / "report.md").read_text()
    assert "| planner | ground truth |" in md and f"| planner-model-run-b-best | {tiny_checkpoints[1]} |" in md


def test_compare_refuses_an_unreadable_checkpoint_or_data_it_cannot_read_before_running(
    short_scenario, tiny_checkpoints, sensor_dataset, tmp_path, capsys
):
    rows64 = tmp_path / "rows64.pt"
    config = dataclasses.replace(get_config("tiny"), rv=RVSpec(64, 256))
    save_checkpoint(rows64, MVFuseNet(config, uniform_elevation(64)))
    good = str(tiny_checkpoints[0])
    for bad, message in ((tmp_path / "missing.pt", "missing.pt"), (rows64, "64 rows")):
        out = tmp_path / "cmp"
        args = ["closed-loop", str(short_scenario), "--compare", "--checkpoint", good, "--checkpoint", str(bad),
                "--perception", str(sensor_dataset), "--out", str(out)]  # fmt: skip
        assert simlidar.cli.main(args) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err
        assert not out.exists()


def test_a_checkpoint_for_another_sensor_is_refused_at_reset(tmp_path):
    path = tmp_path / "rows64.pt"
    config = dataclasses.replace(get_config("tiny"), rv=RVSpec(64, 256))
    save_checkpoint(path, MVFuseNet(config, uniform_elevation(64)))
    with pytest.raises(ValueError, match="64-beam"):
        run_scenario(load("suite/stopped-vehicle"), make_policy("planner-model", checkpoint=str(path)), 1, 0)
