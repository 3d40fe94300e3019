"""The oracle planner's rules on hand-made situations (no SUMO): it brakes for a road user it would
meet going straight on even when the route bends away from it, and it comes to rest without a jolt;
and its kerb-aware pursuit keeps the wheels on the road through a junction's tight right turn where
plain pure pursuit strikes the kerb."""

import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np

from simlidar.closedloop.runner import mission_of
from simlidar.envs import DriveEnv
from simlidar.envs.ego_control import BicycleLimits, BicycleState, KinematicBicycle
from simlidar.envs.route import RoutePath
from simlidar.policies import Mission, RulePlanner
from simlidar.policies.tracking import route_headings, route_points
from simlidar.world.areas import AreaBit

LIMITS = BicycleLimits()


def _ego(x=0.0, y=0.0, yaw=0.0, speed=0.0, progress=0.0):
    return SimpleNamespace(x=x, y=y, yaw=yaw, speed=speed, progress_m=progress)


def _objects(*rows):
    """obs["objects"]: [valid, class, x, y, yaw, length, width, vx, vy] per road user, ego frame."""
    out = np.zeros((64, 9), np.float32)
    for k, row in enumerate(rows):
        out[k] = [1.0, 10.0, *row]
    return out


def _planner(route_points) -> RulePlanner:
    planner = RulePlanner()
    planner.reset(Mission(RoutePath.from_points(np.array(route_points)), 4.5, 1.8, LIMITS, 11.11))
    return planner


def test_route_points_and_headings_are_point_at_and_heading_at_for_many():
    route = RoutePath.from_points(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 30.0]]))
    s = np.linspace(-3.0, 50.0, 107)  # beyond both ends too: clamped
    heading = np.array([route.heading_at(v) for v in s])
    assert np.allclose(route_points(route, s), [route.point_at(v) for v in s])
    assert np.allclose(route_headings(route, s), heading)
    left = np.stack([-np.sin(heading), np.cos(heading)], axis=-1)
    assert np.allclose(route_points(route, s, 1.5), route_points(route, s) + 1.5 * left)


def _settled(planner, obs, info, steps=15) -> float:
    """The command once the jerk limit has let it settle."""
    for _ in range(steps):
        accel = float(planner.act(obs, info)[0])
    return accel


def test_a_car_straight_ahead_is_braked_for_though_the_route_runs_beside_it():
    # mid-turn the ego points away from its route, here 3 m to its right: a car stands 2 m ahead of
    # its bumper, outside the route's corridor but met in 0.5 s going straight on
    route = [[0.0, -3.0], [100.0, -3.0]]
    info = {"ego": _ego(speed=4.0), "next_signal": None}
    ahead = _settled(_planner(route), {"objects": _objects([6.5, 0.0, math.pi, 4.5, 1.8, 0.0, 0.0])}, info)
    behind = _settled(_planner(route), {"objects": _objects([-8.0, 0.0, math.pi, 4.5, 1.8, 0.0, 0.0])}, info)
    assert ahead < -2.0 and behind > 0.0


def test_stopping_for_a_stopped_car_stays_within_the_jerk_limit_and_short_of_it():
    planner, car = _planner([[0.0, 0.0], [200.0, 0.0]]), KinematicBicycle(4.5, LIMITS)
    state, other = BicycleState(0.0, 0.0, 0.0, 8.0), 40.0  # a car stands 40 m ahead
    speeds = [state.speed]
    for _ in range(150):
        obs = {"objects": _objects([other - state.x, 0.0, 0.0, 4.5, 1.8, 0.0, 0.0])}
        action = planner.act(obs, {"ego": _ego(state.x, 0.0, 0.0, state.speed, state.x), "next_signal": None})
        state = car.step(state, float(action[0]), float(action[1]), 0.1)
        speeds.append(state.speed)
    accel = np.diff(speeds) / 0.1
    assert state.speed == 0.0 and 0.0 < other - state.x - 4.5 < 6.0  # at rest, a car's gap short of it
    assert np.abs(np.diff(accel) / 0.1).max() <= 15.0  # the suite's comfort limit, measured as the env does


def _off_road_at(world_map, policy, route, start, car_length, car_width, limit_m) -> float | None:
    """Where (route progress, m) the policy's steering, driven through the kinematic bicycle with
    no one about, first puts a wheel off the carriageway within ``limit_m`` of the route; None if never."""
    car = KinematicBicycle(car_length, LIMITS)
    state, progress = start, 0.0
    ax, track = 0.5 * LIMITS.wheelbase_frac * car_length, 0.5 * car_width - 0.15  # the env's wheel centres
    wheels = np.array([[ax, track], [ax, -track], [-ax, -track], [-ax, track]])
    obs = {"objects": np.zeros((64, 9), np.float32)}
    while progress < limit_m:
        progress, _ = route.project(np.array([state.x, state.y]), progress)
        action = policy.act(obs, {"ego": _ego(state.x, state.y, state.yaw, state.speed, progress), "next_signal": None})
        state = car.step(state, float(action[0]), float(action[1]), 0.1)
        c, s = math.cos(state.yaw), math.sin(state.yaw)
        bits = world_map.area_bits(np.array([state.x, state.y]) + wheels @ np.array([[c, s], [-s, c]]))
        if np.any((bits & (AreaBit.DRIVABLE | AreaBit.CROSSING)) == 0):
            return progress
    return None


def test_the_planner_takes_a_tight_right_turn_without_striking_the_kerb_where_pure_pursuit_does():
    # episode seed 5 of signalised-traffic: the route turns right onto a one-lane street after 20 m
    env = DriveEnv("suite/signalised-traffic", oracle_objects=True)
    try:
        env.reset(options={"episode_seed": 5})
        mission = mission_of(env)
        r = env.unwrapped._readout
        start = BicycleState(r.x, r.y, r.yaw, r.speed)
        hits = {}
        for name, m in (("kerb-aware", mission), ("pure pursuit", replace(mission, map=None))):
            planner = RulePlanner()
            planner.reset(m)
            hits[name] = _off_road_at(mission.map, planner, m.route, start, mission.ego_length, mission.ego_width, 60.0)
    finally:
        env.close()
    assert hits["pure pursuit"] is not None and 15.0 < hits["pure pursuit"] < 40.0  # the turn is a real test
    assert hits["kerb-aware"] is None
