"""`mvfusenet report` writes a markdown page with the metrics, learning curves and BEV frames, from the
model or from eval's predictions file (the same metrics either way)."""

from __future__ import annotations

import json

import pytest

from mvfusenet.training import TrainOptions, train


@pytest.fixture(scope="module")
def run(sensor_dataset, ideal_dataset, tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "run"
    train(TrainOptions(data=(sensor_dataset,), val=ideal_dataset, out=out, config="tiny", steps=3, batch_size=2,
                       val_frames=2, workers=0, cache=out.parent / "cache", quiet=True))  # fmt: skip
    return out


def test_report_from_the_model_and_from_predictions(run, ideal_dataset, tmp_path, mvf_cli):
    a, b = tmp_path / "a", tmp_path / "b"
    proc = mvf_cli("report", str(run), "--data", str(ideal_dataset), "--out", str(a), "--frames", "2", "--quiet")
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (a / "report.md").read_text()
    assert "learning_curves.png" in text and "**vehicle**" in text
    assert "cv true L2 3 s" in text and "cv tracked L2 3 s" in text
    frames = sorted(a.glob("frame-*.png"))
    assert len(frames) == 2 and all(f.name in text for f in frames)
    assert (a / "learning_curves.png").stat().st_size > 10_000
    pred = tmp_path / "p.parquet"
    proc = mvf_cli("eval", "--data", ideal_dataset, "--checkpoint", run, "--predictions", pred, "--quiet")
    assert proc.returncode == 0, proc.stderr[-2000:]
    proc = mvf_cli("report", str(run), "--data", str(ideal_dataset), "--out", str(b), "--frames", "2", "--predictions",
                   str(pred))  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert json.loads((a / "metrics.json").read_text()) == json.loads((b / "metrics.json").read_text())


def test_report_refuses_what_is_not_a_run(tmp_path, ideal_dataset, mvf_cli):
    proc = mvf_cli("report", str(tmp_path), "--data", str(ideal_dataset), "--out", str(tmp_path / "r"))
    assert proc.returncode == 2 and "no best.pt or last.pt" in proc.stderr
    assert not (tmp_path / "r").exists()
