"""The braking-lead and oncoming-vehicle events: read from a scenario file with their defaults, sweeps
and checks, and played where and when their scripts say (hand-worked kinematics on a straight route)."""

import math
import tomllib

import numpy as np
import pytest

from simlidar.envs.route import RoutePath
from simlidar.envs.scripted import EventPlayer
from simlidar.episode import BrakingLead, OncomingVehicle, ScriptedEvent, Trigger, draw_events
from simlidar.scenario import ScenarioError, load, parse, scenario_path

SUITE = "suite/braking-lead"


def _with_events(events: list[dict]):
    data = tomllib.loads(scenario_path(SUITE).read_text())
    data["events"] = events
    return parse(data, source=scenario_path(SUITE), check_network=False)


def test_the_two_kinds_read_with_their_defaults_and_sweeps():
    lead, oncoming = _with_events(
        [
            {"kind": "braking-lead", "trigger": {"time_s": 2.0}, "decel_mps2": {"uniform": [4.0, 8.0]}},
            {"kind": "oncoming-vehicle", "trigger": {"distance_m": 40.0}, "at_m": 90.0, "delay_s": -0.5},
        ]
    ).events
    assert lead.at_m is None and lead.trigger == Trigger("time", 2.0)  # happens wherever the ego is
    assert lead.params == BrakingLead(gap_m=12.0, decel_mps2=6.0, brake_after_s=2.0)  # nominal: the range's middle
    assert [p.name for p in lead.swept] == ["decel_mps2"]
    drawn = draw_events((lead,), seed=4)
    assert 4.0 <= drawn.events[0].params.decel_mps2 < 8.0 and drawn.events[0].params.decel_mps2 != 6.0
    assert oncoming == ScriptedEvent(Trigger("distance", 40.0), OncomingVehicle(delay_s=-0.5), at_m=90.0)
    assert (oncoming.params.speed_mps, oncoming.params.vtype) == (10.0, "car")


@pytest.mark.parametrize(
    "event, message",
    [
        ({"kind": "braking-lead", "trigger": {"time_s": 2.0}, "decel_mps2": 12.0}, "events[0].decel_mps2"),
        (
            {"kind": "braking-lead", "trigger": {"time_s": 2.0}, "decel_mps2": {"uniform": [4, 12]}},
            "decel_mps2.uniform",
        ),
        ({"kind": "braking-lead", "trigger": {"time_s": 2.0}, "gap_m": -3.0}, "events[0].gap_m"),
        ({"kind": "braking-lead", "trigger": {"time_s": 2.0}, "at_m": 50.0}, "no place for a braking-lead"),
        ({"kind": "braking-lead", "trigger": {"distance_m": 20.0}}, "missing required key 'events[0].at_m'"),
        ({"kind": "oncoming-vehicle", "trigger": {"time_s": 1.0}}, "missing required key 'events[0].at_m'"),
        ({"kind": "oncoming-vehicle", "trigger": {"time_s": 1.0}, "at_m": 5, "speed_mps": 0}, "events[0].speed_mps"),
        ({"kind": "oncoming-vehicle", "trigger": {"time_s": 1.0}, "at_m": 5, "gap_m": 3}, "gap_m"),
    ],
)
def test_bad_values_are_one_line_errors_naming_the_key(event, message):
    with pytest.raises(ScenarioError) as info:
        _with_events([event])
    assert message in str(info.value) and "\n" not in str(info.value)


ROUTE = RoutePath.from_points(np.array([[0.0, 0.0], [300.0, 0.0]]))  # straight along +x


def _player(*events: ScriptedEvent) -> EventPlayer:
    return EventPlayer(events, ROUTE, load(SUITE, check_network=False).vtypes)


def test_a_braking_lead_keeps_the_ego_speed_then_brakes_to_a_stop_and_stands():
    p = _player(ScriptedEvent(Trigger("time", 2.0), BrakingLead(gap_m=10.0, decel_mps2=5.0, brake_after_s=1.0)))
    p.step(1.9, 20.0, 10.0)
    assert p.actors == []  # not yet due
    p.step(2.0, 20.0, 10.0)  # the ego's centre 20 m along at 10 m/s
    (lead,) = p.actors
    # appears 10 + 5 m ahead of the ego's centre, in its lane; 10 m/s for 1 s, then 5 m/s² for 2 s: 10 + 10 m more
    for t, x, v in [(2.0, 35.0, 10.0), (3.0, 45.0, 10.0), (4.0, 52.5, 5.0), (5.0, 55.0, 0.0), (9.0, 55.0, 0.0)]:
        xy, yaw = lead.at(t)
        assert xy == pytest.approx([x, 0.0], abs=1e-6) and yaw == pytest.approx(0.0)
        assert lead.speed_at(t) == pytest.approx(v)


def test_an_oncoming_vehicle_drives_the_other_lane_and_passes_the_place_when_the_ego_would():
    event = ScriptedEvent(Trigger("distance", 40.0), OncomingVehicle(speed_mps=8.0, delay_s=0.5), at_m=60.0)
    p = _player(event)
    p.step(3.0, 20.0, 10.0)  # fires: the ego is 40 m short of the place at 10 m/s, there at t = 7 s
    (car,) = p.actors
    xy, yaw = car.at(3.0)
    assert xy == pytest.approx([60.0 + 8.0 * 4.5, 3.2]) and abs(abs(yaw) - math.pi) < 1e-9  # heading -x
    xy, _ = car.at(3.0 + 4.5)  # at the place 0.5 s after the ego would be
    assert xy == pytest.approx([60.0, 3.2])
    assert car.at(3.0 + 4.5 + 40.0 / 8.0 + 0.1) is None  # gone 40 m past it
