"""The dataset commands as a user runs them: generate, validate, info, render, and bad input."""

import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar.cli import main
from simlidar.dataset.summary import summarize


def run(argv) -> int:
    try:
        return main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's own errors
        return exc.code


def test_info_describes_the_dataset(sensor_dataset, capsys):
    assert run(["info", sensor_dataset]) == 0
    out = capsys.readouterr().out
    assert "30 in 2 sequence(s)" in out and "hdl32e" in out
    for word in ("vehicle", "pedestrian", "bicycle", "points:", "MiB"):
        assert word in out
    # the size spread, per class and fine type, against the summary it prints
    summary = summarize(dataset.open(sensor_dataset), points=False)
    car = summary.type_sizes["car"]
    line = next(ln for ln in out.splitlines() if ln.startswith("  car "))
    assert line.split()[1:6] == [f"{car.percentiles(50)[0]:.2f}", "x", f"{car.percentiles(50)[1]:.2f}", "x",
                                 f"{car.percentiles(50)[2]:.2f}"]  # fmt: skip
    assert line.split()[-1] == str(car.distinct) and car.distinct > 1


def test_validate_ok_and_damaged(sensor_dataset, tmp_path, capsys):
    assert run(["validate", sensor_dataset]) == 0
    assert "ok" in capsys.readouterr().out
    import shutil

    broken = tmp_path / "broken"
    shutil.copytree(sensor_dataset, broken)
    shard = broken / "seq-0001" / "shard-0001.blosc"
    shard.write_bytes(shard.read_bytes()[:-100])
    assert run(["validate", broken]) == 2
    err = capsys.readouterr().err
    assert str(shard) in err and "problem" in err


def test_render_draws_a_png(sensor_dataset, tmp_path, capsys):
    out = tmp_path / "frame.png"
    assert run(["render", sensor_dataset, "--frame", 12, "--out", out]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 50_000
    assert run(["render", sensor_dataset, "--frame", -1, "--out", tmp_path / "h.png", "--colour", "height"]) == 0
    assert run(["render", sensor_dataset, "--frame", 30, "--out", tmp_path / "x.png"]) == 2
    assert "out of range" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


BAD = [
    (('[network]\ngenerator = "grid"', '[network]\nfile = "missing.net.xml"'), "missing.net.xml"),
    (("[traffic.bicycles]", "[traffic.trams]\ndensity = 1.0\n[traffic.bicycles]"), "traffic.trams"),
    (("density = 300.0", "density = -5.0"), "density"),
    (('route = "random"', 'route = ["no_such_edge", "nor_this"]'), "no_such_edge"),
    (('preset = "hdl32e"', 'preset = "hdl99"'), "hdl99"),
    (('preset = "hdl32e"', 'preset = "hdl32e"\nmount = { rpy = [0.0, 0.2, 0.0] }'), "sensor.mount.rpy: pitch 11.5 deg"),
]


@pytest.mark.parametrize(("change", "culprit"), BAD)
def test_bad_scenarios_are_refused_before_anything_is_written(tmp_path, tiny_scenario, capsys, change, culprit):
    path = tmp_path / "bad.toml"
    text = tiny_scenario.read_text()
    assert change[0] in text
    path.write_text(text.replace(*change))
    out = tmp_path / "out"
    assert run(["generate", path, "--out", out, "--frames", 5, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert culprit in err and str(path) in err and "Traceback" not in err
    assert not out.exists()


def test_generate_refuses_a_directory_holding_something_else(tmp_path, tiny_scenario, capsys):
    out = tmp_path / "busy"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    assert run(["generate", tiny_scenario, "--out", out, "--frames", 5, "--quiet"]) == 2
    assert "holds no simlidar dataset" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]


def test_generate_refuses_a_different_dataset_in_place(sensor_dataset, tiny_scenario, capsys):
    before = (sensor_dataset / "manifest.json").read_bytes()
    assert run(["generate", tiny_scenario, "--out", sensor_dataset, "--frames", 30, "--seed", 3, "--quiet"]) == 2
    assert "holds a different dataset" in capsys.readouterr().err
    assert (sensor_dataset / "manifest.json").read_bytes() == before


def test_generate_default_scenario_end_to_end(tmp_path, world_cache, capsys):
    out = tmp_path / "default"
    assert run(["generate", "--out", out, "--frames", 3, "--cache", world_cache, "--quiet"]) == 0
    assert "3 frames" in capsys.readouterr().out
    assert run(["validate", out]) == 0
    import simlidar.dataset as dataset

    ds = dataset.open(out)
    assert len(ds) == 3 and ds.manifest["scenario"]["name"] == "urban-grid"
    assert np.isfinite(ds[2].sweep.xyz).all()


def test_generate_sensor_option_takes_a_spec_file_and_records_it(tmp_path, tiny_scenario, world_cache, capsys):
    from importlib.resources import files

    import simlidar.dataset as dataset

    text = (files("simlidar") / "sensor" / "presets" / "hdl32e.toml").read_text()
    spec_file = tmp_path / "coarse.toml"
    coarse = text.replace('name = "hdl32e"', 'name = "coarse32"').replace("columns = 1085", "columns = 256")
    spec_file.write_text(coarse)
    out = tmp_path / "coarse"
    argv = ["generate", tiny_scenario, "--out", out, "--frames", 3, "--sensor", spec_file, "--cache", world_cache]
    assert run([*argv, "--quiet"]) == 0
    assert "coarse32" in capsys.readouterr().out
    ds = dataset.open(out)
    assert ds.manifest["sensor_from"] == "--sensor" and ds.sensor.name == "coarse32"
    assert ds[0].sweep.range.shape == (32, 256) and ds[0].sweep.valid.any()
    assert list(dataset.validate(out)) == []


def test_generate_refuses_a_sensor_file_tilted_beyond_ten_degrees_before_writing(tmp_path, tiny_scenario, capsys):
    from importlib.resources import files

    text = (files("simlidar") / "sensor" / "presets" / "hdl32e.toml").read_text()
    spec_file = tmp_path / "tilted.toml"
    spec_file.write_text(text.replace("rpy = [0.0, 0.0, 0.0]", "rpy = [-0.19, 0.0, 0.0]"))
    out = tmp_path / "none"
    assert run(["generate", tiny_scenario, "--out", out, "--frames", 3, "--sensor", spec_file, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{spec_file}: 'mount.rpy': roll -10.9 deg is beyond ±10 deg" in err
    assert not out.exists()


def test_generate_refuses_an_unknown_sensor_before_writing(tmp_path, tiny_scenario, capsys):
    out = tmp_path / "none"
    assert run(["generate", tiny_scenario, "--out", out, "--frames", 3, "--sensor", "hdl99", "--quiet"]) == 2
    assert "hdl99" in capsys.readouterr().err
    assert not out.exists()
