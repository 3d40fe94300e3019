"""The predictions file and `mvfusenet score`: ground truth written as predictions scores AP 100 and L2 0;
files that do not fit are refused with a one-line error naming the culprit, and nothing is written."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import simlidar.dataset
from mvfusenet.detections import FrameDetections
from mvfusenet.evaluation.predictions import (
    METADATA_KEY,
    PredictionsError,
    PredictionsHeader,
    read_predictions,
    write_predictions,
)
from mvfusenet.evaluation.results import evaluation_json
from mvfusenet.evaluation.scoring import dataset_ground_truth, frame_motion, manifest_sha256, score_predictions
from mvfusenet.tracking import link_consecutive

ROI, MIN_POINTS = 60.0, 1


def _header(ds, frames, **changes) -> PredictionsHeader:
    h = PredictionsHeader(
        frames=tuple(frames), dataset=str(ds.path), dataset_sha256=manifest_sha256(ds), roi_m=ROI,
        min_points=MIN_POINTS, horizon=30, dt=0.1,
    )  # fmt: skip
    return replace(h, **changes)


def _truth_as_predictions(ds, frames) -> list[FrameDetections]:
    out = []
    for g in dataset_ground_truth(ds, frames, ROI, MIN_POINTS):
        n = len(g)
        # Waypoints past an actor's last valid one are not scored: repeat anything finite there.
        out.append(
            FrameDetections(
                boxes=g.boxes, classes=g.classes, scores=np.linspace(1.0, 0.5, n), waypoints=g.future,
                waypoint_scales=np.full((n, 30, 2), 0.1, np.float32), scale_yaw=np.zeros(n), z=g.z, height=g.height,
            )
        )  # fmt: skip
    return out


@pytest.fixture(scope="module")
def truth_file(sensor_dataset, tmp_path_factory):
    ds = simlidar.dataset.open(sensor_dataset)
    frames = list(range(0, len(ds), 2))
    path = tmp_path_factory.mktemp("pred") / "truth.parquet"
    write_predictions(path, _header(ds, frames), _truth_as_predictions(ds, frames))
    return ds, frames, path


def test_round_trip_keeps_every_field(truth_file):
    ds, frames, path = truth_file
    p = read_predictions(path)
    assert p.header.frames == tuple(frames)
    dets = _truth_as_predictions(ds, frames)
    assert len(p) == sum(len(d) for d in dets)
    np.testing.assert_array_equal(p.boxes, np.concatenate([d.boxes_3d for d in dets]))
    np.testing.assert_array_equal(p.waypoints, np.concatenate([d.waypoints for d in dets]))
    np.testing.assert_array_equal(p.classes, np.concatenate([d.classes for d in dets]))
    # self-describing: plain Parquet with a JSON header, readable without this code
    table = pq.read_table(path)
    assert table.column_names == ["frame", "class", "score", "box", "waypoints", "waypoint_scale", "scale_yaw"]
    assert json.loads(table.schema.metadata[METADATA_KEY])["format"] == "mvfusenet-predictions"


def test_ground_truth_scores_100_and_zero_l2(truth_file):
    ds, _, path = truth_file
    ev = score_predictions(ds, read_predictions(path))
    payload = evaluation_json(ev)
    assert set(payload) == {"frames", "checkpoint", "config", "classes"}
    for name, c in payload["classes"].items():
        assert c["gt"] > 0, name  # the tiny scenario has every class
        assert all(v == 100.0 for v in c["ap"].values()), (name, c)
        assert all(v == 0.0 for v in c["l2_cm"].values()), (name, c)
        assert c["detections"] == c["gt"]
        # every other frame is listed: no detection has its previous frame's, none is tracked
        assert c["tracked_fraction"] == 0.0 and c["l2_cv_tracked_cm"]["0"] == 0.0


def test_the_truth_of_consecutive_frames_links_by_track_id_and_scores_its_baseline(sensor_dataset, tmp_path):
    # The ground truth of every frame as detections: the association through the ego's poses links each
    # actor to itself in the frame before (its track id), and the tracked baseline is scored.
    ds = simlidar.dataset.open(sensor_dataset)
    frames = list(range(len(ds)))
    gts = dataset_ground_truth(ds, frames, ROI, MIN_POINTS)
    frame = np.concatenate([np.full(len(g), k) for k, g in enumerate(gts)])
    classes = np.concatenate([g.classes for g in gts])
    centres = np.concatenate([np.column_stack([g.boxes[:, :2], g.z]) for g in gts])
    ids = np.concatenate([g.track_ids for g in gts])
    motion = frame_motion(ds, frames)
    link = link_consecutive(frame, classes, centres, motion)
    previous_of = {(int(f), int(t)): k for k, (f, t) in enumerate(zip(frame, ids, strict=True))}
    want = np.array([previous_of.get((int(f) - 1, int(t)), -1) for f, t in zip(frame, ids, strict=True)])
    want[np.isin(frame, [0, len(ds) // 2])] = -1  # two sequences: their first frames have no previous frame
    np.testing.assert_array_equal(link, want)
    assert (link >= 0).mean() > 0.8
    path = tmp_path / "all.parquet"
    write_predictions(path, _header(ds, frames), _truth_as_predictions(ds, frames))
    payload = evaluation_json(score_predictions(ds, read_predictions(path)))
    for name, c in payload["classes"].items():
        assert 0.8 < c["tracked_fraction"] <= 1.0, name
        assert c["l2_cv_tracked_cm"]["0"] == 0.0 and c["l2_cv_tracked_cm"]["1"] > 0.0, name


def test_score_cli_prints_table_and_writes_json(truth_file, tmp_path, mvf_cli):
    ds, _, path = truth_file
    out = tmp_path / "m.json"
    proc = mvf_cli("score", "--data", ds.path, "--predictions", path, "--json", out)
    assert proc.returncode == 0, proc.stderr
    assert "vehicle" in proc.stdout and "100.0" in proc.stdout and "cv (tracked)" in proc.stdout
    payload = json.loads(out.read_text())
    assert payload["classes"]["vehicle"]["ap"] == {"0.5": 100.0, "0.7": 100.0}
    assert payload["classes"]["pedestrian"]["l2_cm"] == {"0": 0.0, "1": 0.0, "3": 0.0}


def _rewrite(src, dst, change_table=None, change_meta=None):
    table = pq.read_table(src)
    meta = json.loads(table.schema.metadata[METADATA_KEY])
    if change_meta:
        change_meta(meta)
    if change_table:
        table = change_table(table)
    table = table.replace_schema_metadata({METADATA_KEY: json.dumps(meta).encode()})
    pq.write_table(table, dst)


def _set_row(column: str, row: int, value):
    def change(table):
        values = table.column(column).to_pylist()
        values[row] = value
        i = table.column_names.index(column)
        return table.set_column(i, table.schema.field(column), pa.array(values, table.schema.field(column).type))

    return change


@pytest.mark.parametrize(
    ("change_table", "change_meta", "message"),
    [
        (_set_row("score", 3, float("nan")), None, "row 3"),
        (_set_row("box", 5, [0.0, 0.0, 0.0, -1.0, 1.0, 1.0, 0.0]), None, "row 5"),
        (_set_row("frame", 2, 10**6), None, "row 2"),
        (lambda t: t.drop_columns(["waypoints"]), None, "'waypoints' missing"),
        (None, lambda m: m.update(version=99), "version 99"),
        (None, lambda m: m.update(dataset_sha256="0" * 64), "another dataset"),
        (None, lambda m: m.update(horizon=40), "type"),
    ],
)
def test_malformed_files_are_refused_with_one_line(truth_file, tmp_path, change_table, change_meta, message, mvf_cli):
    ds, _, path = truth_file
    bad = tmp_path / "bad.parquet"
    _rewrite(path, bad, change_table, change_meta)
    out = tmp_path / "m.json"
    proc = mvf_cli("score", "--data", ds.path, "--predictions", bad, "--json", out)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mvfusenet: error:") and message in lines[0], proc.stderr
    assert str(bad) in lines[0]
    assert not out.exists()


def test_not_a_parquet_file(tmp_path):
    path = tmp_path / "x.parquet"
    path.write_text('{"frame": 1}\n')
    with pytest.raises(PredictionsError, match="not a readable Parquet"):
        read_predictions(path)
    with pytest.raises(PredictionsError, match="no such"):
        read_predictions(tmp_path / "missing.parquet")


def test_write_is_atomic_and_checks_its_input(truth_file, tmp_path):
    ds, frames, _ = truth_file
    dets = _truth_as_predictions(ds, frames)
    with pytest.raises(ValueError, match="header frames"):
        write_predictions(tmp_path / "p.parquet", _header(ds, frames[:-1]), dets)
    assert not list(tmp_path.iterdir())
