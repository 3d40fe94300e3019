"""Scenario files: the shipped ones load, and every kind of bad input is refused with an error
that names the file, the key and what was expected."""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap

import pytest

from simlidar.scenario import (
    DEFAULT_SCENARIO,
    Criteria,
    CutIn,
    GeneratedNetwork,
    GridLayout,
    NetworkFile,
    PedestrianCrossing,
    RedLightRunner,
    RouteCompletion,
    ScenarioError,
    ScriptedEvent,
    StoppedVehicle,
    Trigger,
    generate_network,
    load,
    scenario_path,
    shipped_scenarios,
)

KNOWN = {"hdl32e", "os1-64"}

BASE = """\
name = "tiny"
seed = 5
duration = 10.0
warmup = 5.0
step_length = 0.1
roi = 80.0

[network]
generator = "grid"
grid = { x_number = 3, y_number = 3, x_length = 80.0, y_length = 80.0 }

[traffic.vehicles]
density = 100.0
types = { car = 3, bus = 1 }

[traffic.pedestrians]
density = 50.0

[ego]
route = "random"

[sensor]
preset = "hdl32e"
"""


def write(tmp_path, text: str, name: str = "scenario.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def error_of(path, **kwargs) -> str:
    with pytest.raises(ScenarioError) as info:
        load(path, known_sensors=kwargs.pop("known_sensors", KNOWN), **kwargs)
    message = str(info.value)
    assert str(path) in message, "the error names the file"
    return message


@pytest.fixture(scope="module")
def small_net(tmp_path_factory):
    path = tmp_path_factory.mktemp("net") / "small.net.xml"
    return generate_network(GeneratedNetwork(GridLayout(x_number=2, y_number=2)), 0, path)


# -- the shipped scenarios -------------------------------------------------------------------


def test_the_shipped_scenarios_load():
    names = shipped_scenarios()
    assert {"urban-grid", "dense-intersection", "arterial", "large-area"} <= set(names)
    for name in names:
        scenario = load(name)  # the sensor presets shipped with simlidar.sensor
        assert scenario.name == name
        assert scenario.source == scenario_path(name)


def test_none_gives_the_default():
    default = load(None)
    assert default.name == DEFAULT_SCENARIO == "urban-grid"
    assert default == load(scenario_path("urban-grid"))
    net = default.network
    assert isinstance(net, GeneratedNetwork) and net.sidewalks and net.crossings
    assert default.traffic.vehicles.active and default.traffic.bicycles.active and default.traffic.pedestrians.active


def test_a_valid_file(tmp_path):
    path = write(tmp_path, BASE + "[vtypes.car]\nlength = 4.8\n[sensor.mount]\nxyz = [0.5, 0, 1.9]\n")
    s = load(path, known_sensors=KNOWN)
    assert (s.name, s.seed, s.duration, s.warmup, s.roi, s.end_time, s.sim_end) == ("tiny", 5, 10, 5, 80, 15, 18)
    assert s.traffic.vehicles.types == (("bus", 0.25), ("car", 0.75))
    assert s.traffic.pedestrians.density == 50.0 and not s.traffic.bicycles.active
    assert s.vtype("car").length == 4.8 and s.vtype("bus").length == 12.0
    assert s.sensor.preset == "hdl32e" and s.sensor.mount.xyz == (0.5, 0.0, 1.9) and s.sensor.mount.rpy is None
    assert s.ego.route is None and s.ego.vtype == "car"
    assert s.with_seed(9).seed == 9


def test_finer_steps(tmp_path):
    assert (
        load(write(tmp_path, BASE.replace("step_length = 0.1", "step_length = 0.025")), known_sensors=KNOWN).substeps
        == 4
    )
    message = error_of(write(tmp_path, BASE.replace("step_length = 0.1", "step_length = 0.03")))
    assert "step_length: expected 0.1 or 0.1/k s" in message


def test_a_network_file_beside_the_scenario(tmp_path, small_net):
    (tmp_path / "roads.net.xml").write_bytes(small_net.read_bytes())
    text = BASE.replace(
        'generator = "grid"\ngrid = { x_number = 3, y_number = 3, x_length = 80.0, y_length = 80.0 }',
        'file = "roads.net.xml"',
    )
    text = text.replace('route = "random"', 'route = ["A0B0", "B0B1"]')
    s = load(write(tmp_path, text), known_sensors=KNOWN)
    assert s.network == NetworkFile(tmp_path / "roads.net.xml")
    assert s.ego.route == ("A0B0", "B0B1")


# -- bad input ---------------------------------------------------------------------------------


def test_missing_network_file(tmp_path):
    text = BASE.replace(
        'generator = "grid"\ngrid = { x_number = 3, y_number = 3, x_length = 80.0, y_length = 80.0 }',
        'file = "gone.net.xml"',
    )
    message = error_of(write(tmp_path, text))
    assert "network.file: file not found" in message and "gone.net.xml" in message


def test_unknown_class(tmp_path):
    message = error_of(write(tmp_path, BASE + "[traffic.trams]\ndensity = 3.0\n"))
    assert "traffic.trams: unknown class 'trams'" in message and "vehicles, bicycles, pedestrians" in message


def test_unknown_vehicle_type(tmp_path):
    message = error_of(write(tmp_path, BASE.replace("car = 3, bus = 1", "car = 3, tank = 1")))
    assert "traffic.vehicles.types.tank: expected a vehicle type, one of car, truck, bus, motorcycle" in message


def test_negative_density(tmp_path):
    message = error_of(write(tmp_path, BASE.replace("density = 50.0", "density = -5.0")))
    assert "traffic.pedestrians.density: expected a number >= 0, got -5.0" in message


def test_density_and_rate_together(tmp_path):
    message = error_of(write(tmp_path, BASE.replace("density = 50.0", "density = 50.0\nper_hour = 10.0")))
    assert "traffic.pedestrians: expected at most one of 'density' and 'per_hour'" in message


def test_route_over_edges_that_do_not_exist(tmp_path):
    message = error_of(write(tmp_path, BASE.replace('route = "random"', 'route = ["A0A1", "Q7Q8"]')))
    assert "ego.route" in message and "edge 1 'Q7Q8' does not exist in the network" in message


def test_route_over_edges_that_do_not_connect(tmp_path):
    message = error_of(write(tmp_path, BASE.replace('route = "random"', 'route = ["A0A1", "C2C1"]')))
    assert "ego.route" in message and "edges 0 'A0A1' and 1 'C2C1' are not connected" in message


def test_route_file_with_an_unknown_edge(tmp_path):
    (tmp_path / "extra.rou.xml").write_text(
        '<routes><vehicle id="x" depart="0"><route edges="A0A1 A1Z9"/></vehicle></routes>'
    )
    message = error_of(write(tmp_path, BASE + '[traffic.bicycles]\nroute_files = ["extra.rou.xml"]\n'))
    assert "traffic.bicycles.route_files[0]" in message and "edge 'A1Z9'" in message


def test_missing_route_file(tmp_path):
    message = error_of(write(tmp_path, BASE + '[traffic.bicycles]\nroute_files = ["nope.rou.xml"]\n'))
    assert "traffic.bicycles.route_files[0]: file not found" in message


def test_unknown_sensor(tmp_path):
    message = error_of(write(tmp_path, BASE.replace('preset = "hdl32e"', 'preset = "hdl999"')))
    assert "sensor.preset: unknown sensor 'hdl999' (known: hdl32e, os1-64)" in message
    # The set of known sensors can be a predicate; by default it is the shipped presets.
    assert load(write(tmp_path, BASE), known_sensors=lambda name: name.startswith("hdl")).sensor.preset == "hdl32e"
    message = error_of(write(tmp_path, BASE.replace('preset = "hdl32e"', 'preset = "hdl999"')), known_sensors=None)
    assert "unknown sensor 'hdl999'" in message and "hdl32e" in message


def test_sensor_spec_file(tmp_path):
    message = error_of(write(tmp_path, BASE.replace('preset = "hdl32e"', 'preset = "my-lidar.toml"')))
    assert "sensor.preset: file not found" in message
    (tmp_path / "my-lidar.toml").write_text("")
    s = load(write(tmp_path, BASE.replace('preset = "hdl32e"', 'preset = "my-lidar.toml"')), known_sensors=KNOWN)
    assert s.sensor.preset == str(tmp_path / "my-lidar.toml")


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        ("duration = 10.0", 'duration = "long"', "duration: expected a finite number > 0, got 'long'"),
        ("duration = 10.0", "duration = 0", "duration: expected a number > 0, got 0"),
        ("seed = 5", "seed = true", "seed: expected an integer in [0, 2147483647], got True"),
        ("roi = 80.0", "roi = [80]", "roi: expected a finite number > 0, got [80]"),
        (
            'generator = "grid"',
            'generator = "hexagons"',
            "network.generator: expected one of 'grid', 'random', 'spider'",
        ),
        ("x_number = 3", "x_number = 2.5", "network.grid.x_number: expected an integer in [2, 50], got 2.5"),
        ('route = "random"', "route = []", 'ego.route: expected "random" or a non-empty list of edge ids, got []'),
        ('route = "random"', 'vtype = "tank"', "ego.vtype: expected one of 'bus', 'car', 'motorcycle', 'truck'"),
        ('preset = "hdl32e"', "preset = 32", "sensor.preset: expected a string, got 32"),
        ("seed = 5", "seed = 5\nsidewalks = 1", "unknown key 'sidewalks'"),
        ("density = 50.0", "densty = 50.0", "unknown key 'traffic.pedestrians.densty'"),
        ("grid = {", 'lanes = "two"\ngrid = {', "network.lanes: expected an integer in [1, 8], got 'two'"),
        (
            "grid = {",
            "sidewalks = false\ncrossings = true\ngrid = {",
            "network.crossings: expected false when sidewalks = false",
        ),
    ],
)
def test_wrong_values_and_types(tmp_path, old, new, expected):
    assert old in BASE
    message = error_of(write(tmp_path, BASE.replace(old, new, 1)))
    assert expected in message, message


def test_mount_must_be_three_numbers(tmp_path):
    message = error_of(write(tmp_path, BASE + "[sensor.mount]\nxyz = [0, 1.9]\n"))
    assert "sensor.mount.xyz: expected a list of 3 finite numbers, got [0, 1.9]" in message


def test_unknown_vtype_override(tmp_path):
    message = error_of(write(tmp_path, BASE + "[vtypes.tank]\nlength = 9.0\n"))
    assert "vtypes.tank: expected a fine type" in message


def test_network_needs_exactly_one_source(tmp_path):
    message = error_of(write(tmp_path, BASE.replace('generator = "grid"', 'generator = "grid"\nfile = "x.net.xml"')))
    assert "expected exactly one of 'file' (a .net.xml) or 'generator'" in message


def test_not_toml_and_not_found(tmp_path):
    assert "not valid TOML" in error_of(write(tmp_path, "name = \n"))
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load(tmp_path / "absent.toml")
    with pytest.raises(ScenarioError, match=re.escape("unknown scenario 'no-such' (shipped: ")):
        load("no-such")


def test_loading_writes_nothing(tmp_path):
    path = write(tmp_path, BASE)
    load(path, known_sensors=KNOWN)
    assert [p.name for p in tmp_path.iterdir()] == ["scenario.toml"]


@pytest.mark.parametrize(
    "layout",
    [
        'generator = "spider"\nspider = { arms = 5, circles = 2, radius = 80.0 }',
        'generator = "random"\nrandom = { iterations = 30, min_distance = 80.0, max_distance = 160.0 }',
    ],
)
def test_spider_and_random_networks(tmp_path, layout):
    text = BASE.replace(
        'generator = "grid"\ngrid = { x_number = 3, y_number = 3, x_length = 80.0, y_length = 80.0 }', layout
    )
    s = load(write(tmp_path, text), known_sensors=KNOWN)
    assert s.network.layout.kind == layout.split('"')[1]


def test_a_network_generated_again_in_the_process_has_the_bytes_netgenerate_writes(tmp_path, monkeypatch):
    from simlidar.scenario import network

    net = GeneratedNetwork(GridLayout(x_number=2, y_number=3))
    monkeypatch.setattr(network, "_GENERATED", type(network._GENERATED)())
    first = generate_network(net, 0, tmp_path / "a.net.xml").read_bytes()  # netgenerate runs
    with monkeypatch.context() as m:
        calls = []
        m.setattr(network, "run_tool", lambda *a, **k: calls.append(a))
        again = generate_network(net, 0, tmp_path / "b.net.xml").read_bytes()  # kept: no netgenerate
    assert calls == [] and again == first
    network._GENERATED.clear()
    assert generate_network(net, 0, tmp_path / "c.net.xml").read_bytes() == first  # netgenerate again


# -- closed-loop criteria and scripted events ------------------------------------------------

CLOSED_LOOP = """
[criteria]
no_collision = true
min_ttc_s = 1.5
stay_on_road = true
route_completion = { distance_m = 150.0, within_s = 40.0 }
max_jerk = 6
max_lateral_accel = 3.5
no_red_light = true
max_off_route_m = 0.5

[[events]]
kind = "cut-in"
trigger = { time_s = 4.0 }
gap_m = 8.0
side = "right"

[[events]]
kind = "pedestrian-crossing"
trigger = { distance_m = 30.0 }
at_m = 60.0
occluder = true

[[events]]
kind = "stopped-vehicle"
trigger = { time_s = 0 }
at_m = 120.0
vtype = "truck"

[[events]]
kind = "red-light-runner"
trigger = { distance_m = 25.0 }
at_m = 200.0
speed_mps = 15.0
"""


def test_criteria_and_events(tmp_path):
    s = load(write(tmp_path, BASE + CLOSED_LOOP), known_sensors=KNOWN, check_network=False)
    assert s.criteria == Criteria(
        no_collision=True,
        min_ttc_s=1.5,
        stay_on_road=True,
        route_completion=RouteCompletion(distance_m=150.0, within_s=40.0),
        max_jerk=6.0,
        max_lateral_accel=3.5,
        no_red_light=True,
        max_off_route_m=0.5,
    )
    assert [e.kind for e in s.events] == ["cut-in", "pedestrian-crossing", "stopped-vehicle", "red-light-runner"]
    cut_in, crossing, stopped, runner = s.events
    assert cut_in == ScriptedEvent(Trigger("time", 4.0), CutIn(gap_m=8.0, side="right"), at_m=None)
    assert cut_in.params.speed_mps == 8.0 and cut_in.params.vtype == "car"  # the defaults
    assert crossing == ScriptedEvent(Trigger("distance", 30.0), PedestrianCrossing(occluder=True), at_m=60.0)
    assert (crossing.params.offset_m, crossing.params.speed_mps, crossing.params.side) == (3.5, 1.4, "right")
    assert stopped == ScriptedEvent(Trigger("time", 0.0), StoppedVehicle(vtype="truck"), at_m=120.0)
    assert runner == ScriptedEvent(Trigger("distance", 25.0), RedLightRunner(speed_mps=15.0), at_m=200.0)
    # Only what is set is checked; a false flag is not a check.
    flags = write(tmp_path, BASE + "[criteria]\nno_collision = false\nmax_jerk = 2.0\n")
    assert load(flags, known_sensors=KNOWN, check_network=False).criteria.names == ("max_jerk",)


def test_without_criteria_or_events_nothing_changes(tmp_path):
    s = load(write(tmp_path, BASE), known_sensors=KNOWN, check_network=False)
    assert s.criteria == Criteria() and s.criteria.names == () and s.events == ()
    empty = load(write(tmp_path, "events = []\n" + BASE + "[criteria]\n"), known_sensors=KNOWN, check_network=False)
    assert empty == s
    assert all(load(name).events == () and load(name).criteria == Criteria() for name in ("urban-grid", "arterial"))


EVENT = '[[events]]\nkind = "stopped-vehicle"\ntrigger = { time_s = 2.0 }\nat_m = 50.0\n'


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        (
            "[criteria]\nmax_speed = 3.0\n",
            "unknown key 'criteria.max_speed' (known keys here: max_jerk, max_lateral_accel, max_off_route_m, "
            "min_ttc_s, no_collision, no_red_light, route_completion, stay_on_road)",
        ),
        ("[criteria]\nno_collision = 1\n", "criteria.no_collision: expected true or false, got 1"),
        ("[criteria]\nmin_ttc_s = -1.0\n", "criteria.min_ttc_s: expected a number > 0, got -1.0"),
        ("[criteria]\nmax_jerk = 0\n", "criteria.max_jerk: expected a number > 0, got 0"),
        ("[criteria]\nno_red_light = 'yes'\n", "criteria.no_red_light: expected true or false, got 'yes'"),
        ("[criteria]\nmax_off_route_m = -0.5\n", "criteria.max_off_route_m: expected a number > 0, got -0.5"),
        ("[criteria]\nmax_lateral_accel = '3'\n", "criteria.max_lateral_accel: expected a finite number > 0, got '3'"),
        ("[criteria]\nmin_ttc_s = inf\n", "criteria.min_ttc_s: expected a finite number > 0, got inf"),
        ("[criteria]\nroute_completion = 150\n", "criteria.route_completion: expected a table, got 150"),
        (
            "[criteria]\nroute_completion = { distance_m = 150.0 }\n",
            "missing required key 'criteria.route_completion.within_s'",
        ),
        (
            "[criteria]\nroute_completion = { distance_m = -1.0, within_s = 4.0 }\n",
            "criteria.route_completion.distance_m: expected a number > 0, got -1.0",
        ),
        (
            "[criteria]\nroute_completion = { distance = 1.0, within_s = 4.0 }\n",
            "unknown key 'criteria.route_completion.distance' (known keys here: distance_m, within_s)",
        ),
        ("criteria = true\n", "criteria: expected a table, got True"),
        ("[events]\nkind = 'cut-in'\n", "events: expected an array of tables ([[events]]), got {'kind': 'cut-in'}"),
        ("events = [1]\n", "events[0]: expected a table, got 1"),
        (
            EVENT.replace("stopped-vehicle", "meteor"),
            "events[0].kind: expected one of 'braking-lead', 'cut-in', 'oncoming-vehicle', 'pedestrian-crossing', "
            "'red-light-runner', 'stopped-vehicle', got 'meteor'",
        ),
        (EVENT.replace('kind = "stopped-vehicle"\n', ""), "missing required key 'events[0].kind'"),
        (
            EVENT + "speed_mps = 3.0\n",
            "unknown key 'events[0].speed_mps' (known keys here: at_m, kind, trigger, vtype)",
        ),
        (EVENT.replace("trigger = { time_s = 2.0 }\n", ""), "missing required key 'events[0].trigger'"),
        (EVENT.replace("time_s = 2.0", "time_s = 2.0, distance_m = 5.0"), "events[0].trigger: expected exactly one"),
        (EVENT.replace("time_s = 2.0", ""), "events[0].trigger: expected exactly one of 'time_s' or 'distance_m'"),
        (EVENT.replace("time_s = 2.0", "at = 2.0"), "unknown key 'events[0].trigger.at'"),
        (EVENT.replace("time_s = 2.0", "time_s = -1.0"), "events[0].trigger.time_s: expected a number >= 0, got -1.0"),
        (
            EVENT.replace("time_s = 2.0", "time_s = 10.0"),
            "events[0].trigger.time_s: expected a time before the end of the episode (duration = 10 s), got 10.0",
        ),
        (
            EVENT.replace("time_s = 2.0", "distance_m = 'far'"),
            "events[0].trigger.distance_m: expected a finite number >= 0, got 'far'",
        ),
        ("[[events]]\nkind = 'stopped-vehicle'\ntrigger = { time_s = 2.0 }\n", "missing required key 'events[0].at_m'"),
        (EVENT.replace("at_m = 50.0", "at_m = -5.0"), "events[0].at_m: expected a number >= 0, got -5.0"),
        (EVENT + 'vtype = "tank"\n', "events[0].vtype: expected one of 'bus', 'car', 'motorcycle', 'truck'"),
        (
            "[[events]]\nkind = 'cut-in'\ntrigger = { distance_m = 20.0 }\n",
            "missing required key 'events[0].at_m' (where the cut-in happens",
        ),
        (
            "[[events]]\nkind = 'cut-in'\ntrigger = { time_s = 2.0 }\nat_m = 40.0\n",
            "events[0].at_m: expected no place for a cut-in triggered by time",
        ),
        (
            "[[events]]\nkind = 'cut-in'\ntrigger = { time_s = 2.0 }\ngap_m = 0.0\n",
            "events[0].gap_m: expected a number > 0, got 0.0",
        ),
        (
            "[[events]]\nkind = 'cut-in'\ntrigger = { time_s = 2.0 }\nside = 'up'\n",
            "events[0].side: expected one of 'left', 'right', got 'up'",
        ),
        (
            "[[events]]\nkind = 'cut-in'\ntrigger = { time_s = 2.0 }\noccluder = true\n",
            "unknown key 'events[0].occluder' (known keys here: at_m, gap_m, kind, side, speed_mps, trigger, vtype)",
        ),
        (
            "[[events]]\nkind = 'pedestrian-crossing'\ntrigger = { time_s = 2.0 }\nat_m = 9.0\noccluder = 'yes'\n",
            "events[0].occluder: expected true or false, got 'yes'",
        ),
        (
            "[[events]]\nkind = 'pedestrian-crossing'\ntrigger = { time_s = 2.0 }\nat_m = 9.0\noffset_m = -1\n",
            "events[0].offset_m: expected a number >= 0, got -1",
        ),
        (
            "[[events]]\nkind = 'red-light-runner'\ntrigger = { time_s = 2.0 }\nat_m = 9.0\nspeed_mps = 0\n",
            "events[0].speed_mps: expected a number > 0, got 0",
        ),
        (
            EVENT + EVENT.replace("at_m = 50.0", "at_m = true"),
            "events[1].at_m: expected a finite number >= 0, got True",
        ),
    ],
)
def test_bad_criteria_and_events(tmp_path, extra, expected):
    # Tables go after the base file's last table; top-level keys before its first.
    message = error_of(write(tmp_path, BASE + extra if extra.startswith("[") else extra + BASE))
    assert expected in message, message


def test_loading_imports_no_libsumo(tmp_path):
    # Without the network check load reads a file whose route is not in the network; with it, it
    # refuses the file. Neither reading nor checking (sumolib and netgenerate) loads libsumo.
    path = write(tmp_path, BASE.replace('route = "random"', 'route = ["A0A1", "Q7Q8"]'))
    code = (
        "import sys; from simlidar import scenario; "
        f"s = scenario.load({str(path)!r}, known_sensors={{'hdl32e'}}, check_network=False); "
        "assert s.ego.route[1] == 'Q7Q8'; scenario.load(None); "
        "assert not any(m.startswith(('simlidar.traffic', 'libsumo')) for m in sys.modules), sorted(sys.modules)"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
    assert "does not exist in the network" in error_of(path)


def test_a_scenario_mount_tilted_beyond_ten_degrees_is_refused(tmp_path):
    message = error_of(write(tmp_path, BASE + "[sensor.mount]\nrpy = [0.0, 0.2, 0.0]\n"))
    assert "sensor.mount.rpy" in message and "pitch 11.5 deg is beyond ±10 deg" in message
    ok = load(write(tmp_path, BASE + "[sensor.mount]\nrpy = [0.0, 0.02, 1.5]\n"), known_sensors=KNOWN)
    assert ok.sensor.mount.rpy == (0.0, 0.02, 1.5)
