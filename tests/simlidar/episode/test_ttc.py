"""Time to collision under constant velocity: hand-worked cases."""

import numpy as np
import pytest

from simlidar.episode import time_to_collision, times_to_collision

CAR = 4.5, 1.8  # length, width (m)


def car(x, y=0.0, yaw=0.0):
    return [x, y, *CAR, yaw]


def test_head_on():
    # Nose to nose 20 m apart, 5 m/s each: they close at 10 m/s and touch after 2 s.
    other = car(CAR[0] + 20.0, yaw=np.pi)
    ttc = time_to_collision(car(0.0), [5.0, 0.0], other, [-5.0, 0.0], dt=0.05)
    assert 2.0 <= ttc <= 2.0 + 0.05 + 1e-9


def test_moving_away_never_collides():
    assert time_to_collision(car(0.0), [5.0, 0.0], car(10.0), [8.0, 0.0]) == np.inf
    assert time_to_collision(car(0.0), [5.0, 0.0], car(-10.0), [-1.0, 0.0]) == np.inf


def test_overlapping_now_is_zero():
    assert time_to_collision(car(0.0), [5.0, 0.0], car(1.0, 0.5), [0.0, 0.0]) == 0.0


def test_horizon_and_no_actors():
    # A stopped car 50 m ahead of the ego's nose at 10 m/s: 5 s away, so at the default horizon's
    # last sample; with a shorter horizon, never.
    ahead = car(CAR[0] + 50.0)
    assert time_to_collision(car(0.0), [10.0, 0.0], ahead, [0.0, 0.0]) == pytest.approx(5.0)
    assert time_to_collision(car(0.0), [10.0, 0.0], ahead, [0.0, 0.0], horizon_s=4.0) == np.inf
    assert time_to_collision(car(0.0), [10.0, 0.0], np.zeros((0, 5)), np.zeros((0, 2))) == np.inf


def test_several_actors_and_a_crossing_path():
    # Actor 0 comes from the left, heading -y at 5 m/s: its footprint spans x 9.1..10.9 and
    # y (10 - 5t) +- 2.25. The ego (+x at 5 m/s) spans x 5t +- 2.25 and y +-0.9. Both the x and
    # the y intervals first meet at t = 1.37 s. Actor 1 follows the ego, slower: never.
    boxes = np.array([car(10.0, 10.0, -np.pi / 2), car(-20.0)])
    velocities = np.array([[0.0, -5.0], [2.0, 0.0]])
    times = times_to_collision(car(0.0), [5.0, 0.0], boxes, velocities, dt=0.01)
    assert times.shape == (2,) and times[1] == np.inf
    assert 1.37 - 1e-9 <= times[0] <= 1.37 + 0.01 + 1e-9
    assert time_to_collision(car(0.0), [5.0, 0.0], boxes, velocities, dt=0.01) == times[0]
    # The first of 0, dt, 2 dt, ...: with dt = 0.5 the first sample at which they overlap is 1.5.
    assert time_to_collision(car(0.0), [5.0, 0.0], boxes, velocities, dt=0.5) == 1.5


def test_shapes_are_checked():
    with pytest.raises(ValueError, match="ego_box must have shape"):
        time_to_collision(np.zeros(7), [0.0, 0.0], car(5.0), [0.0, 0.0])
    with pytest.raises(ValueError, match="one row per actor"):
        time_to_collision(car(0.0), [0.0, 0.0], np.zeros((3, 5)), np.zeros((2, 2)))
