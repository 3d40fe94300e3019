"""The varied fleet: its vTypes, the scenario switch, SUMO's draws, and labels that keep SUMO's sizes."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar import scenario as scenarios
from simlidar.classes import Semantic
from simlidar.dataset.summary import summarize
from simlidar.scenario import FINE_TYPES, FLEET_STYLES, ScenarioError, fleet_members
from simlidar.traffic import TrafficSim, build_inputs


def test_every_fine_type_has_a_fleet_whose_members_keep_its_class():
    assert set(FLEET_STYLES) == set(FINE_TYPES)
    for name, base in FINE_TYPES.items():
        members = fleet_members(base)
        assert sum(m.probability for m in members) == pytest.approx(1.0, abs=1e-5), name
        assert len({m.vtype.name for m in members}) == len(members)
        for m in members:
            v = m.vtype
            assert v.name.startswith(f"{name}.") and (v.vclass, v.gui_shape) == (base.vclass, base.gui_shape)
            assert v.length > 0 and v.width > 0 and v.height > 0 and m.probability > 0


def test_car_sizes_span_published_fleets():
    """Cars from compacts to pickups, pooled about nuScenes' mean car length (4.63 m)."""
    members = fleet_members(FINE_TYPES["car"])
    length = np.array([m.vtype.length for m in members])
    p = np.array([m.probability for m in members])
    assert length.min() < 3.8 and length.max() > 5.6
    assert 4.5 < float(p @ length) < 4.8
    drivers = {(m.vtype.sigma, m.vtype.tau, m.vtype.min_gap) for m in members}
    assert len(drivers) == 2  # two temperaments


def _parse(text: str) -> scenarios.Scenario:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.toml"
        path.write_text(text)
        return scenarios.load(path)


def test_the_fleet_is_varied_by_default_uniform_on_request_and_off_for_a_sized_type():
    default = scenarios.load("urban-grid")
    assert {fine for fine, _ in default.fleet} == set(FINE_TYPES)
    assert default.traffic_vtype("car") == "car.fleet"
    assert default.vtype("car") == FINE_TYPES["car"]  # the ego's and scripted actors' type
    uniform = _parse(scenarios.scenario_path("urban-grid").read_text() + '\n[vtypes]\nfleet = "uniform"\n')
    assert uniform.fleet == () and uniform.traffic_vtype("car") == "car"
    sized = _parse(scenarios.scenario_path("urban-grid").read_text() + "\n[vtypes]\ncar = { length = 4.2 }\n")
    assert "car" not in {fine for fine, _ in sized.fleet} and sized.traffic_vtype("truck") == "truck.fleet"
    assert sized.vtype("car").length == 4.2


def test_an_unknown_fleet_is_refused_naming_the_key():
    text = scenarios.scenario_path("urban-grid").read_text() + '\n[vtypes]\nfleet = "mixed"\n'
    with pytest.raises(ScenarioError, match=r"vtypes\.fleet: expected one of .uniform., .varied., got .mixed."):
        _parse(text)


def test_sumo_drives_each_road_user_at_its_members_size(tmp_path):
    scenario = scenarios.load("urban-grid").with_seed(2)
    members = {m.vtype.name: m.vtype for _, ms in scenario.fleet for m in ms}
    inputs = build_inputs(scenario, tmp_path / "in")
    seen: dict[str, set] = {}
    with TrafficSim(inputs, include_ego=True) as sim:
        for state in sim.states(until=12.0):
            for aid, vtype, size in zip(state.ids.tolist(), state.vtype.tolist(), state.size, strict=True):
                if aid == inputs.ego_id:
                    ego = FINE_TYPES["car"]
                    assert vtype == "car" and tuple(size) == pytest.approx((ego.length, ego.width, ego.height))
                    continue
                v = members[vtype]  # every other actor is a fleet member
                assert tuple(size) == pytest.approx((v.length, v.width, v.height)), vtype
                seen.setdefault(vtype.split(".")[0], set()).add(vtype)
    assert len(seen["car"]) >= 5 and len(seen["pedestrian"]) >= 3


def test_labels_carry_fine_types_and_the_fleets_sizes(sensor_dataset):
    ds = dataset.open(sensor_dataset)
    scenario = scenarios.load(Path(__file__).parents[1] / "data" / "tiny-test.toml")
    sizes = {m.vtype.name.split(".")[0]: set() for _, ms in scenario.fleet for m in ms}
    for _, ms in scenario.fleet:
        for m in ms:
            sizes[m.vtype.name.split(".")[0]].add((m.vtype.length, m.vtype.width, m.vtype.height))
    summary = summarize(ds, points=False)
    assert set(summary.type_sizes) <= set(FINE_TYPES)  # fine types, not the members' ids
    for fine, spread in summary.type_sizes.items():
        for row in spread.sizes:  # every box is one of its fine type's sizes (the asset store's 1 mm)
            assert min(np.abs(np.array(s) - row).max() for s in sizes[fine]) <= 1e-3, (fine, row)
    assert summary.sizes[Semantic.VEHICLE].distinct >= 3
