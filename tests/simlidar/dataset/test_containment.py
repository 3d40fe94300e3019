"""box_excess: a hand-worked frame of two actors."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from simlidar.dataset.containment import box_excess


def test_box_excess_carries_each_point_to_the_sweeps_end_and_measures_it_in_its_box():
    # actor 7: a 4 x 2 x 2 box at the origin driving +x at 10 m/s; actor 9: a 3 x 1 x 2 box at (20, 0)
    # turned 90 degrees, standing still
    boxes = np.array([[0.0, 0.0, 0.0, 4.0, 2.0, 2.0, 0.0], [20.0, 0.0, 0.0, 3.0, 1.0, 2.0, math.pi / 2]])
    xyz = np.zeros((1, 4, 3))
    xyz[0, 0] = [1.9, 0.0, 0.0]  # actor 7, fired 0.01 s before the end: carried 0.1 m to 2.0, on the face
    xyz[0, 1] = [1.9, 0.0, 0.0]  # actor 7, fired at the end: 0.1 m inside
    xyz[0, 2] = [20.0, 1.7, 0.0]  # actor 9: 1.7 m along its length of 3, 0.2 m out
    xyz[0, 3] = [5.0, 5.0, 5.0]  # background
    frame = SimpleNamespace(
        track_ids=np.array([7, 9]),
        boxes=boxes,
        velocities=np.array([[10.0, 0.0, 0.0], [0.0, 0.0, 0.0]]),
        timestamp=1.0,
        sweep=SimpleNamespace(instance=np.array([[7, 7, 9, 0]]), time=np.array([[0.99, 1.0, 0.95, 0.9]])),
    )
    assert box_excess(frame, xyz) == pytest.approx([0.0, -0.1, 0.2], abs=1e-9)


def test_a_frame_without_actor_points_has_none():
    sweep = SimpleNamespace(instance=np.zeros((1, 2), int), time=np.zeros((1, 2)))
    frame = SimpleNamespace(track_ids=np.array([], int), boxes=np.zeros((0, 7)), velocities=np.zeros((0, 3)),
                            timestamp=0.0, sweep=sweep)  # fmt: skip
    assert box_excess(frame, np.zeros((1, 2, 3))).shape == (0,)
