"""Velocities from the detector's own detections: hand-worked frames, and the vectorised association
against the plain loop over every pair (one frame pair and class at a time, pairs by distance)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mvfusenet.tracking import TRACK_GATES, FrameMotion, link_consecutive, previous_frames, tracked_velocities
from simlidar.classes import Semantic
from simlidar.geometry import pose_from_xyz_yaw

V, P, B = int(Semantic.VEHICLE), int(Semantic.PEDESTRIAN), int(Semantic.BICYCLE)


def motion(poses, stamps, index=None, sequence=None) -> FrameMotion:
    f = len(poses)
    return FrameMotion(
        index=np.arange(f) if index is None else np.asarray(index),
        sequence=np.zeros(f, np.int64) if sequence is None else np.asarray(sequence),
        timestamp=np.asarray(stamps, float),
        ego_pose=np.stack(poses),
    )


def in_sensor(pose: np.ndarray, world_xy) -> list[float]:
    """A world point (x, y, 0) in the sensor frame of ``pose``, with z."""
    p = np.linalg.inv(pose) @ np.array([*world_xy, 0.0, 1.0])
    return list(p[:3])


def test_two_frames_by_hand():
    # Frame 0 at t = 0, the ego at the origin; frame 1 at t = 0.1, the ego 1 m ahead and turned 90 degrees
    # left, so sensor axes differ: a world velocity (vx, vy) reads (vy, -vx) in frame 1.
    pose0, pose1 = np.eye(4), pose_from_xyz_yaw(1.0, 0.0, 0.0, math.pi / 2)
    m = motion([pose0, pose1], [0.0, 0.1])
    # previous vehicles A (20, 0), B (20, 3); current X (20, 2.2), Y (20, 3.5) (world). Greedy by distance:
    # Y-B 0.5 m first, then X-A 2.2 m (X's nearest, B, is taken). A pedestrian moves 1.5 m: beyond its gate
    # of 4 m/s * 0.1 s + 0.5 m, no track. A vehicle R appears only in frame 1.
    world = [(0, V, (20, 0)), (0, V, (20, 3)), (0, P, (5, 5)),
             (1, V, (20, 2.2)), (1, V, (20, 3.5)), (1, P, (5, 6.5)), (1, V, (-10, 0))]  # fmt: skip
    frame = np.array([f for f, _, _ in world])
    classes = np.array([c for _, c, _ in world], np.uint8)
    centres = np.array([in_sensor((pose0, pose1)[f], xy) for f, _, xy in world])
    link = link_consecutive(frame, classes, centres, m)
    np.testing.assert_array_equal(link, [-1, -1, -1, 0, 1, -1, -1])
    v = tracked_velocities(frame, classes, centres, m)
    # X: world (0, 22) m/s -> frame 1 axes (22, 0); Y: world (0, 5) -> (5, 0)
    np.testing.assert_allclose(v[3], [22.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(v[4], [5.0, 0.0], atol=1e-9)
    assert np.isnan(v[[0, 1, 2, 5, 6]]).all()
    # the gate: a vehicle at 45 m/s (4.5 m in 0.1 s) is within 40 * 0.1 + 1 = 5 m, at 55 m/s it is not
    for speed, linked in ((45.0, True), (55.0, False)):
        c = np.array([in_sensor(pose0, (30, 0)), in_sensor(pose1, (30 + speed * 0.1, 0))])
        assert (link_consecutive([0, 1], [V, V], c, m)[1] == 0) == linked


def test_a_track_over_five_frames_is_fitted_by_least_squares():
    # One bicycle at 4 m/s along world x from x = 10, seen by an ego driving 5 m/s along y; its centres
    # are off by +-0.1 m alternately. The least-squares slope over five frames: the noise (+0.1, -0.1,
    # +0.1, -0.1, +0.1 at t = 0 .. 0.4) has slope sum((t - 0.2) e) / sum((t - 0.2)^2) = 0 / 0.1: exactly 4.
    # With two frames (history 2) it is the last difference: (4 * 0.1 + 0.1 - (-0.1)) / 0.1 = 6 m/s.
    t = np.arange(5) * 0.1
    poses = [pose_from_xyz_yaw(0.0, 5.0 * s, 0.0, 0.0) for s in t]
    noise = 0.1 * np.array([1, -1, 1, -1, 1])
    centres = np.array([in_sensor(poses[k], (10 + 4 * t[k] + noise[k], 1.0)) for k in range(5)])
    m = motion(poses, t)
    v = tracked_velocities(np.arange(5), [B] * 5, centres, m)
    np.testing.assert_allclose(v[4], [4.0, 0.0], atol=1e-9)
    assert np.isnan(v[0]).all()
    np.testing.assert_allclose(v[1], [(10.3 - 10.1) / 0.1, 0.0], atol=1e-9)  # two centres: their difference
    np.testing.assert_allclose(tracked_velocities(np.arange(5), [B] * 5, centres, m, history=2)[4], [6.0, 0.0])
    # a missed frame (frame 2 not listed) breaks the track: frame 3 has no predecessor
    keep = [0, 1, 3, 4]
    m2 = motion([poses[k] for k in keep], t[keep], index=keep)
    np.testing.assert_array_equal(previous_frames(m2), [-1, 0, -1, 2])
    v2 = tracked_velocities(np.arange(4), [B] * 4, centres[keep], m2)
    assert np.isnan(v2[2]).all() and np.isfinite(v2[3]).all()


def test_previous_frames_stay_within_a_sequence():
    m = motion([np.eye(4)] * 5, [0.1, 0.2, 0.3, 0.1, 0.2], index=[3, 4, 5, 6, 7], sequence=[0, 0, 0, 1, 1])
    np.testing.assert_array_equal(previous_frames(m), [-1, 0, 1, -1, 3])


def reference_links(frame, classes, centres, m: FrameMotion) -> np.ndarray:
    """The plain definition: per frame and class, every pair within the gate, taken by ascending
    (distance, current, previous) when both ends are still free."""
    link = np.full(len(frame), -1)
    for k in range(len(m)):
        pk = k - 1
        if pk < 0 or m.index[pk] != m.index[k] - 1 or m.sequence[pk] != m.sequence[k]:
            continue
        to_k = np.linalg.inv(m.ego_pose[k]) @ m.ego_pose[pk]
        dt = m.timestamp[k] - m.timestamp[pk]
        pairs = []
        for i in range(len(frame)):
            for j in range(len(frame)):
                if frame[i] != k or frame[j] != pk or classes[i] != classes[j]:
                    continue
                q = to_k @ np.r_[centres[j], 1.0]
                d = math.hypot(centres[i, 0] - q[0], centres[i, 1] - q[1])
                speed, slack = TRACK_GATES[int(classes[i])]
                if d <= speed * dt + slack:
                    pairs.append((d, i, j))
        used_i, used_j = set(), set()
        for _, i, j in sorted(pairs):
            if i not in used_i and j not in used_j:
                link[i] = j
                used_i.add(i), used_j.add(j)
    return link


@pytest.mark.parametrize("seed", range(4))
def test_association_matches_the_plain_loop_on_crowded_frames(seed):
    rng = np.random.default_rng(seed)
    f = 6
    poses = [pose_from_xyz_yaw(*rng.normal(size=2) * 3, 0.0, rng.uniform(-3, 3)) for _ in range(f)]
    stamps = np.cumsum(rng.uniform(0.08, 0.12, f))
    m = motion(poses, stamps, index=[0, 1, 2, 4, 5, 6], sequence=[0, 0, 0, 0, 1, 1])
    # 30 actors moving in an 8 m square, each seen in a frame with probability 0.8 with 0.2 m noise (in
    # any order), plus 20 clutter detections: crowded, so gates overlap and the order of taking matters
    actors = 30
    start, speed = rng.uniform(-4, 4, (actors, 2)), rng.normal(size=(actors, 2)) * 2
    kind = rng.choice(np.array([V, P, B], np.uint8), actors)
    seen = [(k, a) for k in range(f) for a in range(actors) if rng.random() < 0.8]
    frame = np.array([k for k, _ in seen] + list(rng.integers(0, f, 20)))
    classes = np.r_[kind[[a for _, a in seen]], rng.choice(np.array([V, P, B], np.uint8), 20)]
    world = np.r_[[start[a] + speed[a] * m.timestamp[k] for k, a in seen], rng.uniform(-4, 4, (20, 2))]
    world += rng.normal(size=world.shape) * 0.2
    centres = np.array([in_sensor(m.ego_pose[k], xy) for k, xy in zip(frame, world, strict=True)])
    shuffle = rng.permutation(len(frame))
    frame, classes, centres = frame[shuffle], classes[shuffle], centres[shuffle]
    n = len(frame)
    got = link_consecutive(frame, classes, centres, m)
    np.testing.assert_array_equal(got, reference_links(frame, classes, centres, m))
    assert (got >= 0).sum() > 40
    # velocities by np.polyfit over the reference links' chains
    v = tracked_velocities(frame, classes, centres, m)
    ref_link = reference_links(frame, classes, centres, m)
    for i in range(n):
        chain = [i]
        while len(chain) < 5 and ref_link[chain[-1]] >= 0:
            chain.append(ref_link[chain[-1]])
        if len(chain) < 2:
            assert np.isnan(v[i]).all()
            continue
        k = frame[i]
        xy = [(np.linalg.inv(m.ego_pose[k]) @ m.ego_pose[frame[j]] @ np.r_[centres[j], 1.0])[:2] for j in chain]
        tau = [m.timestamp[frame[j]] - m.timestamp[k] for j in chain]
        np.testing.assert_allclose(v[i], np.polyfit(tau, np.array(xy), 1)[0], rtol=1e-7, atol=1e-7)


def test_no_detections_and_bad_motion():
    m = motion([np.eye(4)] * 2, [0.0, 0.1])
    assert link_consecutive(np.zeros(0, int), np.zeros(0, np.uint8), np.zeros((0, 3)), m).shape == (0,)
    assert tracked_velocities(np.zeros(0, int), np.zeros(0, np.uint8), np.zeros((0, 3)), m).shape == (0, 2)
    with pytest.raises(ValueError, match="ascending"):
        FrameMotion(np.array([1, 0]), np.zeros(2), np.zeros(2), np.stack([np.eye(4)] * 2))
    with pytest.raises(ValueError, match="ego_pose"):
        FrameMotion(np.array([0, 1]), np.zeros(2), np.zeros(2), np.eye(4))
    with pytest.raises(ValueError, match="history"):
        tracked_velocities(np.zeros(0, int), np.zeros(0, np.uint8), np.zeros((0, 3)), m, history=1)
