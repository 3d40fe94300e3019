"""`mvfusenet eval`: a checkpoint over every full window of a dataset, the documented JSON, and the
checkpoints and datasets it refuses before any compute."""

from __future__ import annotations

import dataclasses
import json

import pytest
import torch

from mvfusenet.checkpoint import save_checkpoint
from mvfusenet.config import RVSpec, get_config
from mvfusenet.data import uniform_elevation
from mvfusenet.evaluation import read_predictions
from mvfusenet.evaluation.runner import check_same_sensor
from mvfusenet.model import MVFuseNet
from simlidar.errors import UsageError

TINY = get_config("tiny")


@pytest.fixture(scope="module")
def checkpoint(sensor_dataset, tmp_path_factory):
    import simlidar.dataset

    torch.manual_seed(0)
    model = MVFuseNet(TINY, simlidar.dataset.open(sensor_dataset).sensor.elevation)
    path = tmp_path_factory.mktemp("ckpt") / "model.pt"
    save_checkpoint(path, model, step=7)
    return path


def test_eval_writes_the_documented_json_and_every_full_window(checkpoint, sensor_dataset, tmp_path, mvf_cli):
    out, pred = tmp_path / "m.json", tmp_path / "p.parquet"
    args = ["eval", "--data", str(sensor_dataset), "--checkpoint", str(checkpoint), "--workers", "0", "--quiet"]
    proc = mvf_cli(*args, "--json", str(out), "--predictions", str(pred))
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "AP (%)" in proc.stdout and "cv (true velocity)" in proc.stdout and "cv (tracked)" in proc.stdout
    payload = json.loads(out.read_text())
    assert set(payload) == {"frames", "checkpoint", "config", "classes"}
    assert payload["frames"] == 30 - 2 * 4  # two sequences of 15 frames; each loses its first four
    assert payload["config"] == "tiny" and payload["checkpoint"] == str(checkpoint)
    assert set(payload["classes"]) == {"vehicle", "pedestrian", "bicycle"}
    assert set(payload["classes"]["vehicle"]["ap"]) == {"0.5", "0.7"}
    assert set(payload["classes"]["bicycle"]["ap"]) == {"0.1", "0.3"}
    for c in payload["classes"].values():
        assert set(c) == {"ap", "l2_cm", "yaw_error_deg", "gt", "detections", "l2_cv_true_velocity_cm",
                          "l2_cv_tracked_cm", "tracked_fraction"}  # fmt: skip
        assert set(c["l2_cm"]) == set(c["l2_cv_true_velocity_cm"]) == set(c["l2_cv_tracked_cm"]) == {"0", "1", "3"}
        assert set(c["yaw_error_deg"]) == {"median", "p90"}
        # every forecast starts at the detected centre
        assert c["l2_cv_tracked_cm"]["0"] == c["l2_cv_true_velocity_cm"]["0"] == c["l2_cm"]["0"]
    p = read_predictions(pred)
    assert len(p.header.frames) == payload["frames"] and p.header.checkpoint == str(checkpoint)
    # the file re-scores to the same numbers
    again = tmp_path / "again.json"
    proc = mvf_cli("score", "--data", str(sensor_dataset), "--predictions", str(pred), "--json", str(again))
    assert proc.returncode == 0, proc.stderr
    assert json.loads(again.read_text())["classes"] == payload["classes"]


def test_bad_checkpoints_and_datasets(checkpoint, sensor_dataset, tmp_path, mvf_cli):
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"not a checkpoint")
    rows64 = tmp_path / "rows64.pt"
    config = dataclasses.replace(TINY, rv=RVSpec(64, 256))
    save_checkpoint(rows64, MVFuseNet(config, uniform_elevation(64)))
    cases = [
        (["--checkpoint", str(garbage)], "not a readable checkpoint"),
        (["--checkpoint", str(rows64)], "64 rows"),
        (["--checkpoint", str(tmp_path)], "without best.pt"),
        (["--checkpoint", str(tmp_path / "none.pt")], "no such file"),
        (["--checkpoint", str(checkpoint), "--json", str(tmp_path / "no" / "m.json")], "does not exist"),
    ]
    for extra, message in cases:
        proc = mvf_cli("eval", "--data", str(sensor_dataset), "--quiet", *extra)
        lines = proc.stderr.strip().splitlines()
        assert proc.returncode == 2 and len(lines) == 1 and message in lines[0], (extra, proc.stderr)
    proc = mvf_cli("eval", "--data", str(tmp_path / "nope"), "--checkpoint", str(checkpoint))
    assert proc.returncode == 2 and "no such dataset" in proc.stderr


def test_eval_on_several_datasets_gives_a_row_each_and_the_change_from_the_first(
    checkpoint, sensor_dataset, ideal_dataset, tmp_path, mvf_cli
):
    out, one = tmp_path / "m.json", tmp_path / "one.json"
    common = ["--checkpoint", checkpoint, "--workers", "0", "--quiet"]
    proc = mvf_cli("eval", "--data", sensor_dataset, "--data", ideal_dataset, *common, "--json", out)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = [ln for ln in proc.stdout.splitlines() if ln.startswith(("ds (tiny-test)", "  ds (tiny-test)"))]
    assert len([r for r in rows if not r.startswith("  ")]) == 2  # a row per dataset (both directories are "ds")
    assert "change from ds (tiny-test)" in proc.stdout
    payload = json.loads(out.read_text())
    assert mvf_cli("eval", "--data", sensor_dataset, *common, "--json", one).returncode == 0
    alone = json.loads(one.read_text())
    assert {k: v for k, v in payload.items() if k != "datasets"} == alone  # the one-dataset schema, unchanged
    assert [d["data"] for d in payload["datasets"]] == [str(sensor_dataset), str(ideal_dataset)]
    assert payload["datasets"][0]["classes"] == alone["classes"]
    assert set(payload["datasets"][1]) == {"data", "scenario", "frames", "checkpoint", "config", "classes"}


def test_several_datasets_refuse_one_predictions_file_and_another_sensor(
    checkpoint, sensor_dataset, ideal_dataset, tmp_path, mvf_cli
):
    pred = tmp_path / "p.parquet"
    proc = mvf_cli("eval", "--data", sensor_dataset, "--data", ideal_dataset, "--checkpoint", checkpoint,
                   "--predictions", pred)  # fmt: skip
    assert proc.returncode == 2 and "give one --data, not 2" in proc.stderr and not pred.exists()

    class Sensor:
        def __init__(self, name):
            self.sensor = type("Spec", (), {"name": name})()

    with pytest.raises(UsageError, match=r"--data b: sensor os1-64, but a has hdl32e"):
        check_same_sensor([Sensor("hdl32e"), Sensor("hdl32e"), Sensor("os1-64")], ["a", "a2", "b"])
