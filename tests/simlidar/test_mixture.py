"""Mixtures: families drawn per seed, reproducibly, with scaled traffic and speed limits."""

from __future__ import annotations

import json
import re
from collections import Counter
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from simlidar import scenario as scenarios
from simlidar.scenario import GeneratedNetwork, NetworkFile, ScenarioError

TINY = Path(__file__).parents[1] / "data" / "tiny-test.toml"


@pytest.fixture(scope="module")
def mixture():
    return scenarios.load("mixture", check_network=False)


def test_the_shipped_mixture_reads_with_weights_normalised(mixture):
    m = mixture.mixture
    assert [f.scenario.name for f in m.families] == [
        "urban-grid", "random-town", "radial", "dense-intersection", "arterial",
    ]  # fmt: skip
    assert sum(f.weight for f in m.families) == pytest.approx(1.0)
    assert mixture.drawn is not None and mixture.name == "mixture"
    assert mixture == m.draw(m.seed)  # reading gives the mixture's own seed's draw


def test_the_same_seed_draws_the_same(mixture):
    assert mixture.with_seed(123) == mixture.with_seed(123)
    assert mixture.with_seed(123).with_seed(9) == mixture.with_seed(9)  # a draw draws again


def test_families_and_weathers_are_drawn_by_their_weights(mixture):
    seeds = range(3000)
    draws = [mixture.mixture.draw(s) for s in seeds]
    counts = Counter(d.drawn.family for d in draws)
    for family in mixture.mixture.families:
        assert counts[family.scenario.name] / len(seeds) == pytest.approx(family.weight, abs=0.03)
    kinds = Counter(d.weather.kind for d in draws)
    for kind, weight, span in mixture.mixture.weathers:
        assert kinds[kind] / len(seeds) == pytest.approx(weight, abs=0.03)
        values = [d.weather.visibility_m or d.weather.rate_mm_h for d in draws if d.weather.kind == kind]
        if span is not None:
            assert span[0] <= min(values) and max(values) <= span[1]
    assert all(d.drawn.weather == d.weather for d in draws)


def test_a_draw_is_its_family_scaled(mixture):
    families = {f.scenario.name: f.scenario for f in mixture.mixture.families}
    seen = set()
    for seed in range(40):
        s = mixture.with_seed(seed)
        d, fam = s.drawn, families[s.drawn.family]
        seen.add(d.family)
        assert 0.6 <= d.traffic_scale <= 1.4
        for (_, got), (_, base) in zip(s.traffic.items(), fam.traffic.items(), strict=True):
            assert got.density == pytest.approx(base.density * d.traffic_scale)
            assert got.initial == round(base.initial * d.traffic_scale)
        if isinstance(fam.network, GeneratedNetwork):
            assert 0.8 <= d.speed_scale <= 1.2
            assert 2.9 <= d.lane_width <= 3.7 and s.network.lane_width == d.lane_width
            assert s.network.speed == pytest.approx(fam.network.speed * d.speed_scale, abs=1e-3)
            assert s.network.layout == fam.network.layout
        else:
            assert isinstance(s.network, NetworkFile) and s.network == fam.network
            assert d.speed_scale is None and d.lane_width is None
        style = dict(d.world)
        assert set(style) == {"interior_fill", "tall_fraction", "tree_probability"}
        assert 0.3 <= style["interior_fill"] <= 0.95 and 0.0 <= style["tall_fraction"] <= 0.25
        assert s.world == replace(fam.world, **style) and s.world.storeys == fam.world.storeys
        # the mixture's sensor, ROI and duration; the family's world, ego and warm-up
        assert (s.sensor, s.roi, s.duration, s.seed) == (mixture.sensor, 100.0, 60.0, seed)
        assert (s.ego, s.warmup, s.fleet) == (fam.ego, fam.warmup, fam.fleet)
    assert len(seen) >= 4


def _write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "mix.toml"
    path.write_text(body)
    return path


@pytest.mark.parametrize(
    "body, culprit",
    [
        ("[mixture]\nfamilies = { nowhere = 1.0 }\n", "mixture.families.nowhere: unknown scenario 'nowhere'"),
        ("[mixture]\nfamilies = { urban-grid = -1.0 }\n", "mixture.families.urban-grid: expected a number > 0"),
        ("[mixture]\nfamilies = { urban-grid = 0 }\n", "mixture.families.urban-grid: expected a number > 0"),
        ("[mixture]\nfamilies = {}\n", "mixture.families: expected at least one family"),
        ("[mixture]\nfamilies = { urban-grid = 1 }\ntraffic_scale = [1.4, 0.6]\n", "mixture.traffic_scale"),
        ("[mixture]\nfamilies = { urban-grid = 1 }\nspeed_scale = 1.2\n", "mixture.speed_scale"),
        ("[mixture]\nfamilies = { urban-grid = 1 }\nspeed_scale = [0, 1]\n", "mixture.speed_scale"),
        ("[mixture]\nfamilies = { urban-grid = 1 }\nweights = 2\n", "unknown key 'mixture.weights'"),
        ('[mixture]\nfamilies = { "mixture" = 1 }\n', "a family cannot itself be a mixture"),
        ('[mixture]\nfamilies = { urban-grid = 1 }\n[network]\ngenerator = "grid"\n', "unknown key 'network'"),
        ("[mixture]\n", "missing required key 'mixture.families'"),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nworld = { interior_fill = [0.5, 1.5] }\n",
            "mixture.world.interior_fill",
        ),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nworld = { storeys = [2, 4] }\n",
            "unknown key 'mixture.world.storeys'",
        ),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nweather = { hail = 1 }\n",
            "mixture.weather.hail: expected one of clear",
        ),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nweather = { fog = { weight = 1, visibility_m = [0, 9] } }\n",
            "mixture.weather.fog.visibility_m",
        ),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nweather = { rain = { weight = 1 } }\n",
            "mixture.weather.rain.rate_mm_h",
        ),
        (
            '[mixture]\nfamilies = { urban-grid = 1 }\nweather = { clear = 1 }\n[weather]\nkind = "fog"\n',
            "give either [weather]",
        ),
        (
            "[mixture]\nfamilies = { urban-grid = 1 }\nlane_width = [3.6, 3.0]\n",
            "mixture.lane_width: expected [low, high]",
        ),
        ("[mixture]\nfamilies = { urban-grid = 1 }\nlane_width = [2.0, 3.0]\n", "2.5 <= low <= high <= 5"),
    ],
)
def test_bad_mixtures_are_refused_with_the_key(tmp_path, body, culprit):
    path = _write(tmp_path, body)
    with pytest.raises(ScenarioError, match="^" + str(path).replace(".", r"\.") + r": .*") as err:
        scenarios.load(path, check_network=False)
    assert culprit in str(err.value)
    assert "\n" not in str(err.value)


def test_an_env_refuses_a_mixture(mixture):
    from simlidar.envs.world import ClosedLoopWorld

    with pytest.raises(ScenarioError, match=r"a mixture makes datasets.*urban-grid, random-town"):
        ClosedLoopWorld(mixture)


def test_a_mixture_dataset_records_each_sequences_draw(tmp_path, world_cache, capsys):
    """Two families (the tiny scenario and a copy on a different grid), drawn per sequence; the
    manifest says which, and `info` counts them."""
    other = tmp_path / "tiny-other.toml"
    other.write_text(
        TINY.read_text().replace('name = "tiny-test"', 'name = "tiny-other"').replace("x_number = 3", "x_number = 2")
    )
    path = _write(
        tmp_path,
        f'name = "tiny-mix"\nduration = 1.0\nroi = 80.0\n[mixture]\n'
        f'families = {{ "{TINY}" = 1, "tiny-other.toml" = 1 }}\ntraffic_scale = [0.8, 1.2]\n'
        "[mixture.weather]\nclear = 1\nrain = { weight = 1, rate_mm_h = [80, 120] }\n",
    )
    from simlidar.generate import generate, make_plan

    scenario = scenarios.load(path)
    plan = make_plan(scenario, path.read_text(), frames=12, frames_per_sequence=3)
    manifest = generate(tmp_path / "ds", plan, workers=1, cache_dir=world_cache)
    records = [s["mixture"] for s in manifest["sequences"]]
    assert records == [scenario.with_seed(s.seed).drawn.as_dict() for s in plan.sequences]
    assert {r["family"] for r in records} == {"tiny-test", "tiny-other"}  # both drawn in four sequences
    assert json.loads((tmp_path / "ds" / "manifest.json").read_text())["sequences"] == manifest["sequences"]
    assert sum(manifest["frames_written"]) == 12
    assert manifest["weather_from"] == "mixture" and "weather" not in manifest
    # each sequence swept in the weather it drew: rain drops' returns exactly where it rained
    import simlidar.dataset
    from simlidar.classes import Semantic

    ds = simlidar.dataset.open(tmp_path / "ds")
    rainy = [r["weather"]["kind"] == "rain" for r in records]
    assert any(rainy) and not all(rainy)
    drops = Counter()
    for i in range(len(ds)):
        drops[ds[i].sequence] += int((ds[i].sweep.label == Semantic.WEATHER).sum())
    assert [drops[k] > 0 for k in range(len(records))] == rainy, drops
    # `simlidar info` counts what the sequences drew
    from simlidar.cli import main

    assert main(["info", str(tmp_path / "ds")]) == 0
    lines = {line.split(":")[0]: line for line in capsys.readouterr().out.splitlines()}
    fams = Counter(r["family"] for r in records)
    assert lines["families"] == "families:  " + ", ".join(
        f"{f} {k} seq / {3 * k} frames" for f, k in sorted(fams.items())
    )
    assert f"rain {sum(rainy)} seq / {3 * sum(rainy)} frames" in lines["weather"]
    # a sequence's SUMO network is its family's: a 3 x 3 grid or a 2 x 3 one
    junctions = {}
    for i, r in enumerate(records):
        text = (tmp_path / "ds" / f"seq-{i:04d}" / "sumo" / "network.net.xml").read_text()
        junctions.setdefault(r["family"], set()).add(text.count("<junction "))
    assert all(len(v) == 1 for v in junctions.values())
    assert junctions["tiny-test"] != junctions["tiny-other"]


def test_a_family_alone_is_unchanged_by_the_mixture(mixture):
    """The families are the shipped scenarios themselves: reading one alone gives the same record."""
    family = next(f.scenario for f in mixture.mixture.families if f.scenario.name == "urban-grid")
    assert family == replace(scenarios.load("urban-grid", check_network=False))


def test_a_lane_width_reaches_the_network(tmp_path):
    """lane_width in [network] is netgenerate's --default.lanewidth: every vehicle lane that wide."""
    from simlidar.scenario import generate_network
    from simlidar.world.network import LaneKind, read_network

    base = scenarios.load(TINY, check_network=False)
    net = replace(base.network, lane_width=3.65)
    lanes = read_network(generate_network(net, 1, tmp_path / "n.net.xml")).of_kind(LaneKind.VEHICLE, internal=False)
    assert lanes and all(ln.width == 3.65 for ln in lanes)


@pytest.mark.parametrize("width", [2.0, 6.0])
def test_a_lane_width_out_of_range_is_refused(tmp_path, width):
    path = tmp_path / "w.toml"
    path.write_text(TINY.read_text().replace("[network]\n", f"[network]\nlane_width = {width}\n"))
    with pytest.raises(ScenarioError, match=r"network\.lane_width: expected a (number >= 2\.5|width in \[2\.5, 5\] m)"):
        scenarios.load(path, check_network=False)


def test_the_default_world_style_is_the_builders_default():
    """A scenario without [world] builds exactly the world (and cache entry) it built before styles."""
    from simlidar.scenario import WorldStyle
    from simlidar.world import WorldParams

    assert WorldParams.styled(**WorldStyle().as_dict()) == WorldParams()
    assert scenarios.load(TINY, check_network=False).world == WorldStyle()


@pytest.mark.parametrize(
    "table, culprit",
    [
        ("interior_fill = 1.5", "world.interior_fill: expected a fraction in [0, 1]"),
        ("storeys = [8, 2]", "world.storeys: expected [low, high] whole storeys"),
        ("light_spacing = 1.0", "world.light_spacing: expected a number >= 5"),
        ("trees = 0.5", "unknown key 'world.trees'"),
    ],
)
def test_a_bad_world_table_is_refused(tmp_path, table, culprit):
    path = tmp_path / "w.toml"
    path.write_text(TINY.read_text() + f"\n[world]\n{table}\n")
    with pytest.raises(ScenarioError, match=re.escape(culprit)):
        scenarios.load(path, check_network=False)


def test_a_drawn_mount_height_raises_each_sequences_sensor(tmp_path, world_cache, capsys):
    """Every sequence swept from its own mount height: the manifest keeps the preset's mount and records
    each draw; frames, boxes, ground returns and both exports follow the sequence's mount."""
    import simlidar.dataset
    from simlidar.classes import Semantic
    from simlidar.dataset.containment import box_excess
    from simlidar.export import export_kitti, export_nuscenes
    from simlidar.generate import generate, make_plan
    from simlidar.geometry import invert
    from simlidar.sensor import load_spec

    path = _write(
        tmp_path,
        f'name = "tiny-mount"\nduration = 1.0\nroi = 80.0\n[mixture]\nfamilies = {{ "{TINY}" = 1 }}\n'
        "mount_height = [0.3, 0.9]\n",
    )
    scenario = scenarios.load(path)
    plan = make_plan(scenario, path.read_text(), frames=6, frames_per_sequence=2, ideal=True)  # exact geometry
    manifest = generate(tmp_path / "ds", plan, workers=1, cache_dir=world_cache)
    preset = load_spec("hdl32e").mount
    assert manifest["sensor"]["mount"] == preset.tolist()  # the preset's; each sequence's draw beside it
    dz = [s["mixture"]["mount_dz_m"] for s in manifest["sequences"]]
    assert all(0.3 <= d <= 0.9 for d in dz) and len(set(dz)) == 3
    ds = simlidar.dataset.open(tmp_path / "ds")
    assert ds.mounts_vary
    for frame in ds:
        k = frame.sequence
        assert ds.mount(k)[2, 3] == pytest.approx(preset[2, 3] + dz[k], abs=1e-12)
        vehicle = frame.ego_pose @ invert(ds.mount(k))
        assert abs(vehicle[2, 3]) < 0.05  # the car stays on the flat road; its sensor went up
        ground = frame.sweep.valid & (frame.sweep.label == Semantic.ROAD)
        height = -np.median(frame.sweep.xyz[ground][:, 2])
        assert height == pytest.approx(preset[2, 3] + dz[k], abs=0.05)  # the road seen from the raised sensor
        assert box_excess(frame, frame.level_xyz).max() < 0.03  # boxes in the sensor frame hold their points
    from simlidar.cli import main

    assert main(["info", str(tmp_path / "ds")]) == 0
    heights = [preset[2, 3] + d for d in dz]
    assert f"mount:     {min(heights):.2f} to {max(heights):.2f} m high" in capsys.readouterr().out
    # KITTI: each frame's calib is its sequence's mount
    export_kitti(ds, tmp_path / "kitti")
    index = json.loads((tmp_path / "kitti" / "simlidar-export.json").read_text())["frames"]
    for entry in index:
        text = (tmp_path / "kitti" / "training" / "calib" / f"{entry['id']}.txt").read_text()
        row = next(line for line in text.splitlines() if line.startswith("Tr_imu_to_velo"))
        assert float(row.split()[-1]) == pytest.approx(-(preset[2, 3] + dz[entry["sequence"]]), abs=1e-9)
    # nuScenes: a calibrated sensor per scene, and ego poses of the vehicle
    export_nuscenes(ds, tmp_path / "nus", version="v1.0-test")
    tables = tmp_path / "nus" / "v1.0-test"
    calibrated = {c["token"]: c for c in json.loads((tables / "calibrated_sensor.json").read_text())}
    assert len(calibrated) == 3
    sample_data = json.loads((tables / "sample_data.json").read_text())
    poses = {p["token"]: p for p in json.loads((tables / "ego_pose.json").read_text())}
    scenes = {s["token"]: int(s["name"].split("-")[1]) for s in json.loads((tables / "scene.json").read_text())}
    samples = {s["token"]: scenes[s["scene_token"]] for s in json.loads((tables / "sample.json").read_text())}
    for sd in sample_data:
        k = samples[sd["sample_token"]]
        assert calibrated[sd["calibrated_sensor_token"]]["translation"][2] == pytest.approx(ds.mount(k)[2, 3])
        assert abs(poses[sd["ego_pose_token"]]["translation"][2]) < 0.05


def test_a_mount_height_range_is_checked(tmp_path):
    for value in ("[0.5, -0.5]", "[-2.0, 0.0]", "0.2"):
        path = _write(tmp_path, f"[mixture]\nfamilies = {{ urban-grid = 1 }}\nmount_height = {value}\n")
        with pytest.raises(ScenarioError, match=r"mixture\.mount_height: expected \[low, high\] with -1 <= low"):
            scenarios.load(path, check_network=False)
