"""The kinematic bicycle against the circle a constant command drives, and its limits."""

import math

import numpy as np
import pytest

from simlidar.envs import BicycleLimits, BicycleState, KinematicBicycle
from simlidar.envs.route import RoutePath


def test_constant_steering_drives_the_exact_circle():
    limits = BicycleLimits(steer_rate=1e9)  # the wheel is at its angle at once
    car = KinematicBicycle(length=4.5, limits=limits)
    delta, v, dt, steps = 0.2, 5.0, 0.1, 40
    state = BicycleState(0.0, 0.0, 0.0, v, delta)
    for _ in range(steps):
        state = car.step(state, 0.0, delta, dt)
    wheelbase = 0.6 * 4.5
    turn = v * steps * dt * math.tan(delta) / wheelbase
    assert state.yaw == pytest.approx(math.atan2(math.sin(turn), math.cos(turn)), abs=1e-9)
    # the rear axle stays on the circle of radius L / tan(δ) about (0 - L/2, R)
    radius = wheelbase / math.tan(delta)
    rear = np.array([state.x, state.y]) - 0.5 * wheelbase * np.array([math.cos(state.yaw), math.sin(state.yaw)])
    assert np.linalg.norm(rear - [-0.5 * wheelbase, radius]) == pytest.approx(radius, abs=1e-9)


def test_limits_clamp_acceleration_steering_rate_and_speed():
    car = KinematicBicycle(length=4.0)
    s = car.step(BicycleState(0.0, 0.0, 0.0, 1.0), accel=-100.0, steer=5.0, dt=0.1)
    assert s.speed == pytest.approx(max(1.0 - 8.0 * 0.1, 0.0))  # braking limit 8 m/s²
    assert s.steer == pytest.approx(0.1)  # 1 rad/s of wheel rate over 0.1 s
    s = car.step(BicycleState(0.0, 0.0, 0.0, 0.1), accel=-8.0, steer=0.0, dt=0.1)
    assert s.speed == 0.0  # never reverses
    s = car.step(BicycleState(0.0, 0.0, 0.0, 24.9), accel=3.0, steer=0.0, dt=1.0)
    assert s.speed == 25.0


def test_route_progress_follows_the_line_and_never_jumps_to_a_far_branch():
    # a U: out along +x, back along the line y = 10 (parallel, 10 m away)
    route = RoutePath.from_points(np.array([[0.0, 0.0], [50.0, 0.0], [50.0, 10.0], [0.0, 10.0]]))
    assert route.length == pytest.approx(110.0)
    s, d = route.project(np.array([20.0, 1.0]), last=15.0)
    assert (s, d) == (pytest.approx(20.0), pytest.approx(1.0))
    # near the return leg's start too, but the search window keeps it on the first leg
    s, _ = route.project(np.array([5.0, 6.0]), last=3.0)
    assert s == pytest.approx(5.0)
    assert route.point_at(75.0) == pytest.approx([35.0, 10.0])
    assert route.heading_at(75.0) == pytest.approx(math.pi)
