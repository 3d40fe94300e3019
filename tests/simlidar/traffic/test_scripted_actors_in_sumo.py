"""Scripted vehicles as SUMO road users (simlidar.envs.sumo_actors): SUMO's drivers brake for them.

On the straight test network ("east", 400 m at 20 m/s, then "beyond"): a scripted car drives at
10 m/s and brakes hard to a stop; a SUMO car follows it. Were the scripted car a ghost (in the
labels only), SUMO's driver would not see it and would drive on through it.
"""

from __future__ import annotations

import libsumo
import numpy as np
import pytest

from simlidar.envs.route import RoutePath
from simlidar.envs.scripted import ScriptedActor
from simlidar.envs.sumo_actors import SumoActors, lane_run
from simlidar.geometry import center_to_sumo
from simlidar.scenario import VType, load
from simlidar.sumonet import run_tool
from simlidar.traffic import EventKind, TrafficSim, build_inputs

CAR = VType("car", "passenger", 4.5, 1.8, 1.5)  # the scenarios' "car" (the probe's vtypes name it)
FOLLOWER = """
<vType id="probe" vClass="passenger" length="5.0" maxSpeed="10" speedDev="0" sigma="0" decel="4.5" minGap="2.5"/>
<vehicle id="follower" type="probe" depart="0" departPos="20" departSpeed="10"><route edges="east beyond"/></vehicle>
"""


def _lane_start(lane: str) -> np.ndarray:
    """(2,) where ``lane`` starts (netconvert shifts the network's coordinates)."""
    return np.asarray(libsumo.lane.getShape(lane))[0]


def _drive(sim: TrafficSim, actors: SumoActors, scripted: list[ScriptedActor], until: float):
    """States every 0.1 s to ``until``, the counterparts placed before each SUMO step."""
    states = []
    while sim.time is None or sim.time < until - 1e-9:
        t = 0.0 if sim.time is None else round(sim.time + 0.1, 6)
        actors.drive(scripted, t)
        states.append(sim.step())
    return states


def _follow(inputs, lead_in_sumo: bool):
    """(the follower's speeds (T,) m/s, its centre x (T,) m from the lane's start, the lead, x0, the log,
    the last state, the counterparts) over 13 s behind a scripted lead."""
    with TrafficSim(inputs) as sim:
        x0, y = _lane_start("east_1")
        # 10 m/s from 60 m along "east", braking at 6 m/s² from 2 s on: at rest 28.3 m on from 3.7 s
        path = RoutePath.from_points(np.array([[x0 + 60.0, y], [x0 + 390.0, y]]))
        lead = ScriptedActor("event-0", CAR, path, 10.0, 0.0, 2.0, 6.0)
        actors = SumoActors(sim)
        states = _drive(sim, actors, [lead] if lead_in_sumo else [], 13.0)
        if lead_in_sumo:
            # where SUMO has the counterpart: the script's exact place (keepRoute=3), its front at the script's
            (cx, cy), yaw = lead.at(13.0)
            fx, fy, _ = center_to_sumo(cx, cy, yaw, CAR.length / 2.0)
            np.testing.assert_allclose(libsumo.vehicle.getPosition("event-0"), [fx, fy], atol=1e-6)
            assert libsumo.vehicle.getSpeed("event-0") == 0.0
        log = list(sim.events)
    rows = [list(s.ids).index("follower") for s in states]
    speed = np.array([np.hypot(*s.velocity[k, :2]) for s, k in zip(states, rows, strict=True)])
    x = np.array([s.center[k, 0] for s, k in zip(states, rows, strict=True)]) - x0
    return speed, x, lead, log, states[-1], actors


def test_a_scripted_vehicle_is_braked_for_by_a_sumo_driver_behind_it(probe):
    inputs = probe(FOLLOWER, duration=14.0)
    speed, x, lead, log, last, actors = _follow(inputs, lead_in_sumo=True)
    assert lead.travelled(13.0) == pytest.approx(20.0 + 10.0**2 / (2 * 6.0))  # 2 s at 10 m/s, then 8.3 m braking
    # the SUMO driver (40 m behind at 10 m/s) kept its speed while the lead did, then braked and stopped behind it
    assert speed[:20].min() > 9.9
    assert np.all(np.diff(speed[50:]) <= 1e-9) and speed[-1] < 0.05  # slowing from 5 s on, to rest
    assert x[-1] - x[-11] < 0.1  # still over the last second
    lead_rear = 60.0 + lead.travelled(13.0) - CAR.length / 2.0
    gap = lead_rear - (x[-1] + 2.5)  # from the follower's front (half its 5 m ahead of its centre)
    assert 2.0 < gap < 3.5  # its minGap of 2.5 m, give or take its last creeping
    assert not [e for e in log if e.kind == EventKind.COLLISION]
    # the state lists the counterpart as SUMO has it; hide() takes it out, for the script's row to stand in
    assert "event-0" in last.ids
    hidden = actors.hide(last)
    assert "event-0" not in hidden.ids and len(hidden) == len(last) - 1 and "follower" in hidden.ids
    # the same lead as a ghost (labels only): SUMO's driver never sees it and drives through it at 10 m/s
    ghost_speed, ghost_x, *_ = _follow(probe(FOLLOWER, duration=14.0, name="ghost"), lead_in_sumo=False)
    assert ghost_speed.min() > 9.9 and ghost_x[-1] > lead_rear + 20.0


def test_counterparts_follow_lanes_only_and_leave_when_their_script_ends(probe):
    inputs = probe(FOLLOWER.replace('departPos="20"', 'departPos="300"'), duration=12.0)
    with TrafficSim(inputs) as sim:
        sim.step()
        x0, y = _lane_start("east_1")
        # along "east" and on over the junction onto "beyond", ending 40 m into it: 100 m, 10 s
        along = ScriptedActor(
            "event-0", CAR, RoutePath.from_points(np.array([[x0 + 340.0, y], [x0 + 440.0, y]])), 10.0, 0.0
        )
        # across "east" at right angles, from one verge to the other: no stretch along a lane
        across_path = RoutePath.from_points(np.array([[x0 + 200.0, y - 30.0], [x0 + 200.0, y + 30.0]]))
        across = ScriptedActor("event-1", CAR, across_path, 8.0, 0.0)
        run = lane_run(along)
        assert run is not None and run.edges == ("east", "beyond")
        assert run.s_from == 0.0 and run.s_to == pytest.approx(along.path.length)
        assert lane_run(across) is None
        # off the end of "beyond", where the network ends
        end = np.asarray(libsumo.lane.getShape("beyond_0"))[-1]
        off_end = ScriptedActor(
            "event-2", CAR, RoutePath.from_points(end + np.array([[-30.0, 0.0], [20.0, 0.0]])), 10.0, 0.0
        )
        assert lane_run(off_end).edges == ("beyond",)
        actors = SumoActors(sim)
        states = _drive(sim, actors, [along, across, off_end], 12.0)
        present = [tuple(i in s.ids for i in ("event-0", "event-1", "event-2")) for s in states]
        gone_at = next(k for k, p in enumerate(present) if not p[2])
        ends = [(e.kind, e.detail) for e in sim.events if e.actor_id == "event-2"]
    # event-0 in SUMO until its script ends (10 s), then removed (no "not known" from libsumo's next step)
    assert all(p[0] for p in present[:95]) and not any(p[0] for p in present[-5:])
    assert not any(p[1] for p in present)
    assert [e.kind for e in sim.events if e.actor_id == "event-0"] == [EventKind.DEPART, EventKind.ARRIVE]
    # event-2 kept in SUMO with its front past the lane's end (from 2.8 s), removed when its centre leaves the lane
    assert gone_at == 31 and not any(p[2] for p in present[gone_at:])
    assert ends == [(EventKind.DEPART, ""), (EventKind.ARRIVE, "removed")]


# A scripted pedestrian as a SUMO person: on a grid's unsignalised junction B1 (150, 150), a car
# drives east towards it while the pedestrian walks the crossing of its arm, north to south.
CROSSING_SCENARIO = """
name = "crossing"
seed = 3
duration = 16.0
warmup = 0.0
[network]
file = "{net}"
[traffic.vehicles]
route_files = ["car.rou.xml"]
[ego]
route = ["A0B0"]  # out of the way, on the grid's southern edge
[sensor]
preset = "hdl32e"
"""
CROSSING_CAR = """<routes>
<vType id="probe" vClass="passenger" length="5.0" maxSpeed="14" speedDev="0" sigma="0" decel="4.5"/>
<vehicle id="car" type="probe" depart="0" departPos="60" departSpeed="10"><route edges="A1B1 B1C1"/></vehicle>
</routes>
"""


@pytest.fixture(scope="module")
def crossing(tmp_path_factory):
    """The scenario: a 3 x 3 grid of 150 m blocks with pavements and crossings, the one car."""
    d = tmp_path_factory.mktemp("grid")
    args = ["--grid", "--grid.number", "3", "--grid.length", "150", "--sidewalks.guess", "--crossings.guess",
            "--no-turnarounds", "true", "-o", "grid.net.xml"]  # fmt: skip
    run_tool("netgenerate", args, cwd=d)
    (d / "car.rou.xml").write_text(CROSSING_CAR)
    (d / "crossing.toml").write_text(CROSSING_SCENARIO.format(net=d / "grid.net.xml"))
    return load(d / "crossing.toml", known_sensors={"hdl32e"})


def _cross(scenario, directory, walker_in_sumo: bool):
    """The car's speed and front x (T,) over 16 s, the walker, the states, the state at 7 s as hide() leaves
    it, the log, the crossing's x."""
    with TrafficSim(build_inputs(scenario, directory)) as sim:
        sim.step()
        shape = np.asarray(libsumo.lane.getShape(":B1_c3_0"))  # the crossing over the car's arm
        x, north, south = shape[:, 0].mean(), shape[:, 1].max(), shape[:, 1].min()
        # from 4 m north of the crossing at 1.4 m/s from 2 s on: on it from about 4.9 s to 9.4 s, off at 13.6 s
        path = RoutePath.from_points(np.array([[x, north + 4.0], [x, south - 6.0]]))
        walker = ScriptedActor("event-0", scenario.vtype("pedestrian"), path, 1.4, 2.0)
        actors = SumoActors(sim)
        scripted = [walker] if walker_in_sumo else []
        states = _drive(sim, actors, scripted, 7.0)
        hidden = actors.hide(states[-1])  # at 7 s, the walker on the crossing
        states += _drive(sim, actors, scripted, 16.0)
        log = list(sim.events)
    rows = [list(s.ids).index("car") for s in states]
    speed = np.array([np.hypot(*s.velocity[k, :2]) for s, k in zip(states, rows, strict=True)])
    front = np.array([s.center[k, 0] for s, k in zip(states, rows, strict=True)]) + 2.5
    return speed, front, walker, states, hidden, log, float(x)


def test_a_scripted_pedestrian_on_a_crossing_is_waited_for_by_a_sumo_driver(crossing, tmp_path):
    speed, front, walker, states, hidden, log, x = _cross(crossing, tmp_path / "in-sumo", walker_in_sumo=True)
    t = np.array([s.time for s in states])
    # the car stops short of the crossing (its kerb-side edge 2 m before the centre line) while the walker is on it
    stopped = speed < 0.05
    assert stopped.any() and front[stopped].max() < x - 1.5
    assert t[stopped].min() < 9.4 and t[stopped].max() > 8.0
    assert speed[-1] > 5.0 and front[-1] > x + 20.0  # then drives on
    assert not [e for e in log if e.kind == EventKind.COLLISION]
    # SUMO had the person where the script was (its front: half its length ahead), and hide() takes its row out
    mid = next(k for k, s in enumerate(states) if abs(s.time - 7.0) < 1e-6)
    assert "event-0" in states[mid].ids and "event-0" not in hidden.ids and list(hidden.ids) == ["car"]
    row = list(states[mid].ids).index("event-0")
    np.testing.assert_allclose(states[mid].center[row, :2], walker.at(7.0)[0], atol=1e-6)
    # the script over (13.6 s), the person is removed, once, and SUMO's next steps go on
    assert [(e.kind, e.detail) for e in log if e.actor_id == "event-0"] == [
        (EventKind.DEPART, ""),
        (EventKind.ARRIVE, "removed"),
    ]
    assert "event-0" not in states[-1].ids
    # the same walker as a ghost (labels only): the car slows for the junction (to 5.7 m/s) but never stops
    ghost_speed, ghost_front, *_ = _cross(crossing, tmp_path / "ghost", walker_in_sumo=False)
    assert ghost_speed.min() > 4.0 and ghost_front[-1] > front[-1] + 30.0
