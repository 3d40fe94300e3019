"""`simlidar export` on the command line: the happy path, bad input, and output replaced only when whole."""

import json

import pytest

import simlidar.export.kitti as kitti_module
from simlidar.cli import main


def _siblings(path):
    return sorted(p.name for p in path.parent.iterdir())


@pytest.mark.parametrize("fmt", ["nuscenes", "kitti"])
def test_export_writes_the_release(sensor_dataset, tmp_path, capsys, fmt):
    out = tmp_path / "release"
    assert main(["export", str(sensor_dataset), "--format", fmt, "--out", str(out)]) == 0
    assert "30 frames" in capsys.readouterr().out
    assert json.loads((out / "simlidar-export.json").read_text())["format"] == fmt
    if fmt == "nuscenes":
        assert (out / "v1.0-simlidar" / "sample.json").is_file() and any((out / "maps").iterdir())
    else:
        assert len(list((out / "training" / "velodyne").iterdir())) == 30
    assert _siblings(out) == ["release"]  # no temporary directory left beside it


def _error(capsys):
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("simlidar export: error: ")
    return err


def test_not_a_dataset(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["export", str(tmp_path / "empty"), "--format", "kitti", "--out", str(tmp_path / "o")]) == 2
    assert "manifest.json" in _error(capsys)
    assert main(["export", str(tmp_path / "nowhere"), "--format", "kitti", "--out", str(tmp_path / "o")]) == 2
    assert "no such dataset directory" in _error(capsys)
    assert not (tmp_path / "o").exists()


def test_existing_out_is_refused_unless_forced(sensor_dataset, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "old.txt").write_text("old")
    assert main(["export", str(sensor_dataset), "--format", "kitti", "--out", str(out)]) == 2
    assert "exists; pass --force" in _error(capsys)
    assert (out / "old.txt").read_text() == "old"
    assert main(["export", str(sensor_dataset), "--format", "kitti", "--out", str(out), "--force"]) == 0
    assert not (out / "old.txt").exists() and (out / "training" / "label_2" / "000029.txt").is_file()
    assert _siblings(out) == ["out"]


def test_a_failed_forced_export_leaves_the_old_output(sensor_dataset, tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    (out / "old.txt").write_text("old")
    calls = []

    def failing(frame):
        calls.append(1)
        if len(calls) == 5:
            raise OSError("disk full (simulated)")
        return real(frame)

    real = kitti_module._velodyne
    monkeypatch.setattr(kitti_module, "_velodyne", failing)
    assert main(["export", str(sensor_dataset), "--format", "kitti", "--out", str(out), "--force"]) == 2
    assert "disk full" in _error(capsys)
    assert (out / "old.txt").read_text() == "old" and _siblings(out) == ["out"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--format", "kitti", "--version", "v1.0-x"], "--version"),
        (["--format", "nuscenes", "--version", "a/b"], "--version"),
        (["--format", "nuscenes", "--version", "maps"], "--version"),
    ],
)
def test_bad_version(sensor_dataset, tmp_path, capsys, extra, message):
    assert main(["export", str(sensor_dataset), "--out", str(tmp_path / "o"), *extra]) == 2
    assert message in _error(capsys)
    assert not (tmp_path / "o").exists()


def test_out_overlapping_the_dataset_is_refused(sensor_dataset, capsys):
    for out in (sensor_dataset, sensor_dataset / "export", sensor_dataset.parent):
        assert main(["export", str(sensor_dataset), "--format", "kitti", "--out", str(out), "--force"]) == 2
        assert "overlaps the dataset" in _error(capsys)
    assert (sensor_dataset / "manifest.json").is_file()


def test_unknown_format_is_argparses(sensor_dataset, tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["export", str(sensor_dataset), "--format", "waymo", "--out", str(tmp_path / "o")])
    assert exc.value.code == 2
    assert "invalid choice: 'waymo'" in capsys.readouterr().err
