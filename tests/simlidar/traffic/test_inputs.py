"""The SUMO inputs on disk: deterministic, free of dates and absolute paths, and what SUMO runs."""

from __future__ import annotations

import dataclasses
import re
import xml.etree.ElementTree as ET

import pytest

from simlidar.scenario import ScenarioError, load
from simlidar.sumonet import RoadNet
from simlidar.traffic import CONFIG_NAME, SumoInputs, build_inputs


@pytest.fixture(scope="module")
def grid():
    return dataclasses.replace(load(None), duration=5.0, warmup=2.0)


def _files(directory):
    return {p.name: p.read_bytes() for p in sorted(directory.iterdir())}


def test_same_seed_gives_byte_identical_files(tmp_path, grid):
    a = build_inputs(grid, tmp_path / "a")
    b = build_inputs(grid, tmp_path / "elsewhere" / "b")
    files_a, files_b = _files(a.directory), _files(b.directory)
    assert (
        set(files_a)
        == set(a.files)
        == {
            CONFIG_NAME,
            "network.net.xml",
            "vtypes.add.xml",
            "ego.rou.xml",
            "traffic.rou.xml",
            "inputs.json",
        }
    )
    assert files_a == files_b
    for name, data in files_a.items():
        text = data.decode()
        assert not re.search(r"\d{4}-\d\d-\d\dT\d\d:\d\d", text), f"{name} holds a timestamp"
        assert str(tmp_path) not in text, f"{name} holds an absolute path"


def test_another_seed_gives_other_traffic(tmp_path, grid):
    a = build_inputs(grid, tmp_path / "a")
    b = build_inputs(grid.with_seed(grid.seed + 1), tmp_path / "b")
    assert (a.directory / "traffic.rou.xml").read_bytes() != (b.directory / "traffic.rou.xml").read_bytes()
    assert a.ego_route != b.ego_route


def test_inputs_are_consistent(tmp_path, grid):
    inputs = build_inputs(grid, tmp_path / "in")
    assert SumoInputs.read(inputs.directory) == inputs
    config = ET.parse(inputs.config).getroot()
    assert config.find("random_number/seed").get("value") == str(grid.seed)
    assert config.find("time/step-length").get("value") == "0.1"
    assert float(config.find("time/end").get("value")) == grid.end_time + 3.0
    routes = config.find("input/route-files").get("value").split(",")
    assert routes == ["ego.rou.xml", "traffic.rou.xml"]
    # Every trip was routed, and the ego's random route is long enough for the whole run.
    assert inputs.trips == inputs.routed > 0
    net = RoadNet(inputs.network)
    assert net.route_problem(inputs.ego_route, "passenger") is None
    assert net.route_length(inputs.ego_route) >= grid.sim_end * net.max_speed
    # All classes are there, each road user with a vType of its fine type's fleet: duarouter draws the
    # vehicles' (seeded), persons keep their distribution's id and SUMO draws theirs at departure.
    root = ET.parse(inputs.directory / "traffic.rou.xml").getroot()
    types = {e.get("type") for e in root}
    members = {v.name for v in grid.all_vtypes} - {v.name for v in grid.vtypes}
    assert types <= members | {"pedestrian.fleet"} and "pedestrian.fleet" in types
    assert {"car", "bicycle", "pedestrian"} <= {t.split(".")[0] for t in types}


def test_bad_scenario_writes_nothing(tmp_path, grid):
    # Validation that needs the network (here: a route over an edge it lacks) also runs when
    # building, before anything reaches the target directory.
    bad = dataclasses.replace(grid, ego=dataclasses.replace(grid.ego, route=("A0A1", "nowhere")))
    with pytest.raises(ScenarioError, match=r"ego\.route: .*'nowhere' does not exist"):
        build_inputs(bad, tmp_path / "out")
    assert list(tmp_path.iterdir()) == []


def test_refuses_a_directory_in_use(tmp_path, grid):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "something").write_text("mine")
    with pytest.raises(FileExistsError):
        build_inputs(grid, tmp_path / "out")
    assert (tmp_path / "out" / "something").read_text() == "mine"


def test_a_relative_directory_works(tmp_path, monkeypatch):
    """SUMO's tools run in other working directories: a relative output path must still do."""
    from simlidar import scenario as scenarios
    from simlidar.traffic import build_inputs

    monkeypatch.chdir(tmp_path)
    inputs = build_inputs(scenarios.load(None), "rel/sumo")
    assert inputs.config.is_file() and inputs.directory.is_absolute()
