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
from mvfusenet.model import MVFuseNet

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
    assert "AP (%)" in proc.stdout and "constant velocity" in proc.stdout
    payload = json.loads(out.read_text())
    assert set(payload) == {"frames", "checkpoint", "config", "classes"}
    assert payload["frames"] == 30 - 2 * 4  # two sequences of 15 frames; each loses its first four
    assert payload["config"] == "tiny" and payload["checkpoint"] == str(checkpoint)
    assert set(payload["classes"]) == {"vehicle", "pedestrian", "bicycle"}
    assert set(payload["classes"]["vehicle"]["ap"]) == {"0.5", "0.7"}
    assert set(payload["classes"]["bicycle"]["ap"]) == {"0.1", "0.3"}
    for c in payload["classes"].values():
        assert set(c) == {"ap", "l2_cm", "gt", "detections"} and set(c["l2_cm"]) == {"0", "1", "3"}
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
