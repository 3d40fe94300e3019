"""TrafficSim: subscriptions, determinism, replay by plain SUMO, the ego, and the event log."""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET

import libsumo
import numpy as np
import pytest

from simlidar.geometry import sumo_to_center
from simlidar.scenario import load
from simlidar.sumonet import tool_path
from simlidar.traffic import EventKind, TrafficSim, build_inputs, events_from_json, events_to_json


@pytest.fixture(scope="module")
def grid_inputs(tmp_path_factory):
    scenario = dataclasses.replace(load(None), duration=4.0, warmup=2.0)
    return build_inputs(scenario, tmp_path_factory.mktemp("grid") / "inputs")


def _index(state):
    return {name: k for k, name in enumerate(state.ids)}


def test_subscriptions_deliver_what_the_getters_say(grid_inputs):
    """The slow reference: every actor's values fetched one by one agree with the state."""
    with TrafficSim(grid_inputs) as sim:
        checked = 0
        for state in sim.states():
            if round(state.time * 10) % 20:
                continue
            walking = [p for p in libsumo.person.getIDList() if not libsumo.person.getVehicle(p)]
            vehicles = [v for v in libsumo.vehicle.getIDList() if v != grid_inputs.ego_id]
            assert sorted(state.ids) == sorted(vehicles + walking)
            for name, k in _index(state).items():
                api = libsumo.vehicle if name in vehicles else libsumo.person
                x, y, z = api.getPosition3D(name)
                length, width, height = api.getLength(name), api.getWidth(name), api.getHeight(name)
                cx, cy, yaw = sumo_to_center(x, y, api.getAngle(name), length / 2)
                np.testing.assert_allclose(state.center[k], [cx, cy, z + height / 2], atol=1e-9)
                assert state.yaw[k] == pytest.approx(yaw, abs=1e-12)
                np.testing.assert_allclose(state.size[k], [length, width, height])
                assert np.hypot(*state.velocity[k, :2]) == pytest.approx(api.getSpeed(name))
                assert state.vtype[k] == api.getTypeID(name)
                assert state.vclass[k] == api.getVehicleClass(name)
                checked += 1
    assert checked > 50


def _run(inputs, **kwargs):
    with TrafficSim(inputs, **kwargs) as sim:
        return list(sim.states()), list(sim.events)


def test_two_runs_are_identical(grid_inputs):
    (a, events_a), (b, events_b) = _run(grid_inputs), _run(grid_inputs)
    assert events_a == events_b
    assert [s.time for s in a] == [s.time for s in b] == [round(0.1 * k, 6) for k in range(len(a))]
    for sa, sb in zip(a, b, strict=True):
        for field in ("ids", "semantic", "vtype", "vclass", "center", "yaw", "size", "velocity", "segment", "jumped"):
            np.testing.assert_array_equal(getattr(sa, field), getattr(sb, field))
        np.testing.assert_array_equal(sa.ego.box, sb.ego.box)


def test_plain_sumo_replays_the_same_traffic(grid_inputs, tmp_path):
    """``sumo -c`` on the written config: its fcd-output agrees with the libsumo states."""
    import subprocess

    fcd = tmp_path / "fcd.xml"
    subprocess.run(
        [str(tool_path("sumo")), "-c", str(grid_inputs.config), "--fcd-output", str(fcd), "--precision", "6"],
        cwd=tmp_path,
        check=True,
        capture_output=True,
    )
    states, _ = _run(grid_inputs, include_ego=True)
    by_time = {round(s.time, 6): s for s in states}
    compared = 0
    for step in ET.parse(fcd).getroot():
        state = by_time.get(round(float(step.get("time")), 6))
        if state is None or round(state.time * 10) % 10:
            continue
        index = _index(state)
        rows = [(e.get("id"), float(e.get("x")), float(e.get("y")), float(e.get("angle"))) for e in step]
        assert sorted(r[0] for r in rows) == sorted(index)
        k = np.array([index[r[0]] for r in rows])
        cx, cy, _ = sumo_to_center(
            [r[1] for r in rows], [r[2] for r in rows], [r[3] for r in rows], state.size[k, 0] / 2
        )
        np.testing.assert_allclose(state.center[k, 0], cx, atol=1e-5)
        np.testing.assert_allclose(state.center[k, 1], cy, atol=1e-5)
        compared += len(rows)
    assert compared > 100


def test_the_ego_is_apart_unless_asked(grid_inputs):
    with TrafficSim(grid_inputs, include_ego=False) as sim:
        sim.advance_to(1.0)
        apart = sim.step()
    with TrafficSim(grid_inputs, include_ego=True) as sim:
        sim.advance_to(1.0)
        included = sim.step()
    assert apart.time == included.time == pytest.approx(1.1)
    assert "ego" not in apart.ids and "ego" in included.ids
    k = _index(included)["ego"]
    np.testing.assert_array_equal(included.boxes[k], apart.ego.box)
    ego = apart.ego
    assert ego.vtype == "car" and ego.vclass == "passenger"
    np.testing.assert_allclose(ego.size, [4.5, 1.8, 1.5])
    np.testing.assert_allclose(ego.pose[:3, 3], [*ego.center[:2], 0.0])
    np.testing.assert_allclose(ego.pose[:2, 0], [np.cos(ego.yaw), np.sin(ego.yaw)])


def test_finer_steps_still_give_states_every_tenth_of_a_second(probe):
    routes = """
    <vType id="probe" vClass="passenger" length="5.0" maxSpeed="10" speedDev="0" sigma="0"/>
    <vehicle id="v" type="probe" depart="0" departPos="50" departSpeed="10"><route edges="north"/></vehicle>
    """
    inputs = probe(routes, step_length=0.025)
    assert inputs.substeps == 4
    with TrafficSim(inputs) as sim:
        states = list(sim.states(until=2.0))
        start = libsumo.lane.getShape("north_0")[0][1]
    assert [s.time for s in states] == [round(0.1 * k, 6) for k in range(21)]
    for s in states:
        assert s.center[_index(s)["v"], 1] == pytest.approx(start + 50 + 10 * s.time - 2.5, abs=1e-6)


BLOCKED = """
<vType id="probe" vClass="passenger" length="5.0" maxSpeed="10" speedDev="0" sigma="0"/>
<vehicle id="blocker" type="probe" depart="0" departPos="100" departSpeed="0">
    <route edges="east beyond"/><stop lane="east_1" endPos="120" duration="1000"/>
</vehicle>
<vehicle id="stuck" type="probe" depart="0" departPos="40" departSpeed="10"><route edges="east beyond"/></vehicle>
"""


def test_a_teleport_is_logged_and_marks_the_jump(probe):
    inputs = probe(BLOCKED, duration=20.0, extra="[sumo]\ntime_to_teleport = 3.0\n")
    with TrafficSim(inputs) as sim:
        states = list(sim.states())
        events = list(sim.events)
    kinds = [(e.kind, e.actor_id) for e in events if e.actor_id == "stuck"]
    assert kinds[:3] == [
        (EventKind.DEPART, "stuck"),
        (EventKind.TELEPORT_START, "stuck"),
        (EventKind.TELEPORT_END, "stuck"),
    ]
    start = next(e.time for e in events if e.kind == EventKind.TELEPORT_START)
    end = next(e.time for e in events if e.kind == EventKind.TELEPORT_END)
    seen = [(s.time, s.segment[_index(s)["stuck"]], s.jumped[_index(s)["stuck"]]) for s in states if "stuck" in s.ids]
    before = [x for x in seen if x[0] < start]
    after = [x for x in seen if x[0] >= end]
    assert before and after
    assert all(seg == 0 and not j for _, seg, j in before)
    # Absent while teleporting; then a new segment, marked as a jump on its first state only.
    assert not [x for x in seen if start <= x[0] < end]
    assert after[0][1:] == (1, True) and all(seg == 1 and not j for _, seg, j in after[1:])
    assert events_from_json(events_to_json(events)) == events


def test_a_collision_is_logged_and_both_leave(probe):
    inputs = probe(BLOCKED.replace('id="stuck"', 'id="rammer"'), duration=20.0)
    with TrafficSim(inputs) as sim:
        sim.step()
        # Only a test perturbs SUMO: the rammer ignores safe speeds and drives into the blocker.
        libsumo.vehicle.setSpeedMode("rammer", 0)
        libsumo.vehicle.setSpeed("rammer", 10)
        states = list(sim.states())
        events = list(sim.events)
    collision = [e for e in events if e.kind == EventKind.COLLISION]
    assert collision and {collision[0].actor_id, collision[0].other_id} == {"rammer", "blocker"}
    arrived = {e.actor_id for e in events if e.kind == EventKind.ARRIVE}
    assert {"rammer", "blocker"} <= arrived
    assert not {"rammer", "blocker"} & set(states[-1].ids)


def test_the_run_ends_when_the_ego_leaves(probe):
    # The ego's route is the 500 m "park" road at 5 m/s: it arrives after about 100 s.
    inputs = probe("", duration=150.0)
    with TrafficSim(inputs) as sim:
        states = list(sim.states())
        assert sim.ego_left
        events = list(sim.events)
    assert 95.0 < states[-1].time < 120.0
    assert states[0].ego is not None
    assert [e.kind for e in events if e.actor_id == "ego"] == [EventKind.DEPART, EventKind.ARRIVE]


def test_time_only_moves_forward_on_the_grid(grid_inputs):
    with TrafficSim(grid_inputs) as sim:
        assert sim.time is None
        with pytest.raises(RuntimeError, match="no state before the first step"):
            sim.state()
        assert sim.step().time == 0.0
        sim.advance_to(1.5)
        assert sim.time == 1.5 and sim.step().time == pytest.approx(1.6)
        with pytest.raises(ValueError, match="cannot go back"):
            sim.advance_to(1.0)
        with pytest.raises(ValueError, match=r"not on the simulation's 0\.1 s step grid"):
            sim.advance_to(2.05)
        with pytest.raises(RuntimeError, match="one simulation per process"):
            TrafficSim(grid_inputs)
