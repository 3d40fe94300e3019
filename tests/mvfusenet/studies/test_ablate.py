"""`mvfusenet ablate` trains every variant of a study into its own run and writes the study's table,
JSON and plot; a rerun resumes (a finished variant is not trained again)."""

from __future__ import annotations

import json

from mvfusenet.studies.ablate import study_rows


def test_study_rows_follow_the_paper():
    assert [label for _, label in study_rows("temporal-views")] == ["RV", "BEV", "Both"]
    assert [label for _, label in study_rows("backbone-views")] == ["RV", "BEV", "Both"]
    assert [label for _, label in study_rows("strategy")] == ["One Shot", "Sequential"]
    assert {v.backbone for v, _ in study_rows("temporal-views")} == {"bev"}


def test_strategy_study_on_the_tiny_config(sensor_dataset, ideal_dataset, tmp_path, mvf_cli):
    out = tmp_path / "study"
    cmd = ["ablate", "--study", "strategy", "--data", str(sensor_dataset),
           "--val", str(ideal_dataset), "--out", str(out), "--config", "tiny", "--steps", "3", "--batch-size", "2",
           "--val-frames", "2", "--workers", "0", "--cache", str(tmp_path / "cache"), "--quiet"]  # fmt: skip
    proc = mvf_cli(*cmd)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "One Shot" in proc.stdout and "Sequential" in proc.stdout
    payload = json.loads((out / "strategy.json").read_text())
    assert [v["label"] for v in payload["variants"]] == ["One Shot", "Sequential"]
    assert all(v["steps"] == 3 and v["params"] > 0 for v in payload["variants"])
    params = [v["params"] for v in payload["variants"]]
    assert abs(params[0] - params[1]) / max(params) < 0.05  # matched parameter counts
    assert set(payload["variants"][0]["metrics"]) == {"frames", "checkpoint", "config", "classes"}
    table = (out / "strategy.md").read_text()
    assert (out / "strategy.png").stat().st_size > 0 and "| One Shot |" in table
    assert "cv true L2 1 s" in table and "cv tracked L2 3 s" in table  # both constant-velocity baselines
    assert "l2_cv_tracked_cm" in payload["variants"][0]["metrics"]["classes"]["vehicle"]
    # a rerun finds both variants finished and only re-evaluates them
    first = (out / "temporal-both_backbone-both_one-shot" / "last.pt").stat().st_mtime_ns
    proc = mvf_cli(*cmd)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (out / "temporal-both_backbone-both_one-shot" / "last.pt").stat().st_mtime_ns == first
