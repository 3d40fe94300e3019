"""SUMO positions -> box centres and yaws, against motion we know; and where SUMO puts a person."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest

from simlidar.classes import Semantic
from simlidar.scenario import load
from simlidar.sumonet import run_tool
from simlidar.traffic import TrafficSim, build_inputs

# A probe vType that drives exactly at its desired speed: no speed deviation, no dawdling.
PROBES = """
<vType id="probe" vClass="passenger" length="5.0" width="2.0" height="1.6" maxSpeed="10" speedDev="0" sigma="0"/>
<vehicle id="to_east" type="probe" depart="0" departPos="50" departSpeed="10"><route edges="east"/></vehicle>
<vehicle id="to_north" type="probe" depart="0" departPos="50" departSpeed="10"><route edges="north"/></vehicle>
"""


def _lane_shape(lane: str) -> np.ndarray:
    return np.array(libsumo.lane.getShape(lane))


def test_vehicles_driving_east_and_north_at_known_speed(probe):
    inputs = probe(PROBES)
    with TrafficSim(inputs) as sim:
        east, north = _lane_shape("east_1"), _lane_shape("north_0")  # east_0 is the sidewalk
        for state in sim.states(until=4.0):
            t = state.time
            i, j = (int(np.flatnonzero(state.ids == name)[0]) for name in ("to_east", "to_north"))
            # The front starts at departPos and advances 10 m/s; the centre is 2.5 m behind it.
            np.testing.assert_allclose(state.center[i], [east[0, 0] + 50 + 10 * t - 2.5, east[0, 1], 0.8], atol=1e-6)
            np.testing.assert_allclose(state.center[j], [north[0, 0], north[0, 1] + 50 + 10 * t - 2.5, 0.8], atol=1e-6)
            assert state.yaw[i] == pytest.approx(0.0, abs=1e-9)
            assert state.yaw[j] == pytest.approx(np.pi / 2, abs=1e-9)
            np.testing.assert_allclose(state.velocity[[i, j]], [[10, 0, 0], [0, 10, 0]], atol=1e-9)
            np.testing.assert_allclose(state.size[[i, j]], [[5.0, 2.0, 1.6]] * 2)
            assert list(state.semantic[[i, j]]) == [Semantic.VEHICLE] * 2
            assert list(state.vtype[[i, j]]) == ["probe"] * 2 and list(state.vclass[[i, j]]) == ["passenger"] * 2
    assert t == pytest.approx(4.0)


WALKER = """
<vType id="walker" vClass="pedestrian" length="0.4" width="0.5" height="1.8" maxSpeed="1.2" speedDev="0"/>
<person id="walker" type="walker" depart="0" departPos="20"><walk edges="east" arrivalPos="390"/></person>
"""


def test_person_walking_east_at_known_speed(probe):
    inputs = probe(WALKER)
    # Dawdling off so that the walker keeps its speed (a test-only option: it changes the traffic).
    with TrafficSim(inputs, sumo_args=["--pedestrian.striping.dawdling", "0"]) as sim:
        states = list(sim.states(until=6.0))
        walker = [s for s in states if "walker" in s.ids]
        x = np.array([s.center[list(s.ids).index("walker"), 0] for s in walker])
        t = np.array([s.time for s in walker])
        reported = libsumo.person.getPosition("walker")
        last = walker[-1]
    k = list(last.ids).index("walker")
    assert last.semantic[k] == Semantic.PEDESTRIAN and last.vclass[k] == "pedestrian"
    np.testing.assert_allclose(last.size[k], [0.4, 0.5, 1.8])
    assert last.center[k, 2] == pytest.approx(0.9)
    assert last.yaw[k] == pytest.approx(0.0, abs=1e-9)
    # Once it walks, it covers 1.2 m per second, along +x.
    moving = t >= 1.0
    np.testing.assert_allclose(np.diff(x[moving]), 1.2 * np.diff(t[moving]), atol=1e-6)
    # Its box centre is half its length behind the point SUMO reports.
    assert last.center[k, 0] == pytest.approx(reported[0] - 0.2, abs=1e-9)
    assert last.center[k, 1] == pytest.approx(reported[1], abs=1e-9)


QUEUE = """
<vType id="slow" vClass="pedestrian" length="3.0" width="0.5" height="1.8" maxSpeed="0.3" speedDev="0" minGap="0.25"/>
<vType id="fast" vClass="pedestrian" length="0.2" width="0.5" height="1.8" maxSpeed="1.5" speedDev="0" minGap="0.25"/>
<person id="leader" type="slow" depart="0" departPos="20"><walk edges="east" arrivalPos="390"/></person>
<person id="follower" type="fast" depart="0" departPos="5"><walk edges="east" arrivalPos="390"/></person>
"""


def test_sumo_reports_the_front_of_a_person(probe):
    """Where is a person's body relative to the point SUMO reports? A fast walker catches up
    with a long slow one on a one-stripe sidewalk and follows it. SUMO keeps the follower
    minGap behind the leader's *body*; the follower's front settles 3.0 + 0.25 m behind the
    leader's reported point, so the leader's 3 m body lies entirely behind that point: SUMO
    reports the front of a person, as of a vehicle. (Were it the centre, the gap would be
    1.5 + 0.25 m.) The boxes built from it then keep exactly minGap between them."""
    inputs = probe(QUEUE, duration=40.0)
    with TrafficSim(inputs, sumo_args=["--pedestrian.striping.jamtime", "1000"]) as sim:
        sim.advance_to(35.0)
        front_gap = libsumo.person.getPosition("leader")[0] - libsumo.person.getPosition("follower")[0]
        state = sim.step()
    assert front_gap == pytest.approx(3.0 + 0.25, abs=0.05)
    lead, follow = (list(state.ids).index(p) for p in ("leader", "follower"))
    rear_of_leader = state.center[lead, 0] - 3.0 / 2
    front_of_follower = state.center[follow, 0] + 0.2 / 2
    assert rear_of_leader - front_of_follower == pytest.approx(0.25, abs=0.05)


def test_elevation_and_slope(tmp_path):
    """On a road climbing 10 %, the box sits on the road at its centre and moves uphill."""
    (tmp_path / "hill.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0" z="0"/><node id="b" x="400" y="0" z="40"/>'
        '<node id="p0" x="0" y="300" z="0"/><node id="p1" x="300" y="300" z="0"/></nodes>'
    )
    (tmp_path / "hill.edg.xml").write_text(
        '<edges><edge id="up" from="a" to="b" numLanes="1" speed="20"/>'
        '<edge id="park" from="p0" to="p1" numLanes="1" speed="5"/></edges>'
    )
    run_tool("netconvert", ["-n", "hill.nod.xml", "-e", "hill.edg.xml", "-o", "hill.net.xml"], cwd=tmp_path)
    (tmp_path / "probe.rou.xml").write_text(
        '<routes><vType id="probe" vClass="passenger" length="5.0" height="1.6" maxSpeed="10" speedDev="0" '
        'sigma="0"/><vehicle id="climber" type="probe" depart="0" departPos="50" departSpeed="10">'
        '<route edges="up"/></vehicle></routes>'
    )
    (tmp_path / "hill.toml").write_text(
        'duration = 3.0\nwarmup = 0.0\n[network]\nfile = "hill.net.xml"\n'
        '[traffic.vehicles]\nroute_files = ["probe.rou.xml"]\n[ego]\nroute = ["park"]\n'
    )
    inputs = build_inputs(load(tmp_path / "hill.toml", known_sensors={"hdl32e"}), tmp_path / "inputs")
    with TrafficSim(inputs) as sim:
        state = list(sim.states())[-1]
    k = list(state.ids).index("climber")
    slope = np.arctan(0.1)
    x, _, z = state.center[k]
    # The road's height under the box centre, plus half the box height.
    assert z == pytest.approx(0.1 * x + 0.8, abs=0.01)
    np.testing.assert_allclose(state.velocity[k], [10 * np.cos(slope), 0.0, 10 * np.sin(slope)], atol=1e-3)
