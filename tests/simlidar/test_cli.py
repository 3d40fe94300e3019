import json

import numpy as np
import pytest
import trimesh

from simlidar.cli import main
from simlidar.errors import ExternalError, InputError


@pytest.fixture
def box_file(tmp_path):
    box = trimesh.creation.box((4.0, 2.0, 1.5))
    box.apply_translation((8.0, 0.0, 0.75))
    path = tmp_path / "box.obj"
    box.export(path)
    return path


def test_scan_writes_the_documented_arrays(box_file, tmp_path, capsys):
    out = tmp_path / "sweep.npz"
    assert main(["scan", str(box_file), "--sensor", "os1-64", "--out", str(out), "--pose", "0,0,1.0,0", "--ideal"]) == 0
    with np.load(out, allow_pickle=False) as data:
        assert data["range"].shape == (64, 2048)
        assert data["xyz"].shape == (64, 2048, 3)
        assert data["elevation"].shape == (64,) and data["azimuth"].shape == (2048,)
        for key in ("intensity", "valid", "time", "label", "instance"):
            assert data[key].shape == (64, 2048)
        hits = data["valid"]
        assert hits.sum() > 200
        # The box's near face is at x = 6 in the mesh frame; the sensor sits at the origin, 1 m up.
        assert data["xyz"][hits][:, 0].min() == pytest.approx(6.0, abs=1e-3)
    assert "returns" in capsys.readouterr().out


def test_scan_pose_moves_the_sensor(box_file, tmp_path):
    out = tmp_path / "sweep.npz"
    assert main(["scan", str(box_file), "--out", str(out), "--pose", "2,0,1.0,90", "--ideal"]) == 0
    with np.load(out, allow_pickle=False) as data:
        xyz = data["xyz"][data["valid"]]
        # Yawed 90 degrees, the box (4 m ahead in the world's +x) is on the sensor's right (-y).
        assert xyz[:, 1].max() == pytest.approx(-4.0, abs=1e-3)
    # Negative coordinates need no '=': 16 m behind the box's near face.
    assert main(["scan", str(box_file), "--out", str(out), "--pose", "-10,0,1.0,0", "--ideal"]) == 0
    with np.load(out, allow_pickle=False) as data:
        assert data["xyz"][data["valid"]][:, 0].min() == pytest.approx(16.0, abs=1e-3)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["scan", "{missing}", "--out", "{out}"], "mesh file not found"),
        (["scan", "{empty}", "--out", "{out}"], "holds no triangles"),
        (["scan", "{box}", "--sensor", "hdl99", "--out", "{out}"], "unknown sensor preset 'hdl99'"),
        (["scan", "{box}", "--out", "{out}", "--pose", "1,2,nan,0"], "--pose"),
        (["scan", "{box}", "--out", "{out}", "--pose", "1,2,3"], "--pose"),
        (["scan", "{box}", "--out", "{dir}/no/such/dir/x.npz"], "directory does not exist"),
        (["scan", "{box}", "--out", "{dir}/x.txt"], ".npz"),
    ],
)
def test_scan_bad_input(box_file, tmp_path, capsys, args, message):
    empty = tmp_path / "empty.obj"
    empty.write_text("# no faces\n")
    out = tmp_path / "x.npz"
    fill = {"missing": tmp_path / "missing.obj", "empty": empty, "box": box_file, "out": out, "dir": tmp_path}
    assert run([a.format(**fill) for a in args]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert "Traceback" not in err
    assert not out.exists() and not (tmp_path / "x.txt").exists()
    assert not list(tmp_path.glob(".*tmp"))


def run(argv) -> int:
    """main()'s exit status, whether it returns it or argparse exits with it."""
    try:
        return main(argv)
    except SystemExit as exc:
        return exc.code


def test_bench_json(capsys):
    assert main(["bench", "--sensor", "hdl32e", "--sweeps", "2", "--actors", "5", "--json"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(rows) == 1
    row = rows[0]
    assert {"sensor", "rays", "actors", "sweeps_per_s", "raw_sweeps_per_s", "ratio"} <= set(row)
    assert row["sensor"] == "hdl32e" and row["rays"] == 32 * 1085 and row["actors"] == 5
    assert row["sweeps_per_s"] > 0 and row["ratio"] == pytest.approx(
        row["sweeps_per_s"] / row["raw_sweeps_per_s"], rel=0.01
    )


def test_bench_unknown_sensor(capsys):
    assert main(["bench", "--sensor", "nope"]) == 2
    assert "unknown sensor preset 'nope'" in capsys.readouterr().err


def test_help_on_every_subcommand(capsys):
    for command in ("scan", "bench"):
        with pytest.raises(SystemExit) as info:
            main([command, "--help"])
        assert info.value.code == 0
        assert command in capsys.readouterr().out


@pytest.mark.parametrize("error", [ValueError("a bug"), RuntimeError("a bug"), KeyError("a bug")])
def test_a_bug_shows_its_traceback_not_a_one_line_error(monkeypatch, box_file, error, capsys):
    import simlidar.cli

    def broken(args):
        raise error

    monkeypatch.setattr(simlidar.cli, "_cmd_scan", broken)
    with pytest.raises(type(error), match="a bug"):
        main(["scan", str(box_file), "--sensor", "os1-64", "--out", "x.npz"])
    assert "error:" not in capsys.readouterr().err


@pytest.mark.parametrize(
    "error", [InputError("bad input"), ExternalError("netgenerate said no"), FileNotFoundError("no such file: x")]
)
def test_bad_input_and_outside_failures_are_one_line(monkeypatch, box_file, error, capsys):
    import simlidar.cli

    def failing(args):
        raise error

    monkeypatch.setattr(simlidar.cli, "_cmd_scan", failing)
    assert main(["scan", str(box_file), "--sensor", "os1-64", "--out", "x.npz"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("simlidar scan: error: ")
