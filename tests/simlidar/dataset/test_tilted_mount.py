"""A sensor mounted off level: boxes upright in its level frame, and its points inside them there."""

import json
import shutil

import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar.dataset.containment import box_excess
from simlidar.geometry import invert, transform_points
from simlidar.sensor.spec import rpy_matrix

TILT_ROLL, TILT_PITCH = np.radians(-2.0), np.radians(3.0)  # tests/conftest.py's tilted_dataset


@pytest.fixture(scope="module")
def tilted(tilted_dataset):
    return dataset.open(tilted_dataset)


def _worst_excess(frame, xyz: np.ndarray) -> float:
    """The largest distance (m) by which an actor's point lies outside its box (as test_dataset_labels
    measures it)."""
    return float(box_excess(frame, xyz).max(initial=-np.inf))


def test_the_level_frame_is_the_mounts_roll_and_pitch(tilted):
    assert tilted.sensor.tilted and list(dataset.validate(tilted.path)) == []
    np.testing.assert_allclose(tilted.level[:3, :3], rpy_matrix(TILT_ROLL, TILT_PITCH, 0.0), atol=1e-12)
    frame = tilted.labels(0)
    # label frame -> world: the sensor's position, and z up (the vehicle is level on the road)
    np.testing.assert_allclose(frame.label_pose[:3, 3], frame.ego_pose[:3, 3])
    np.testing.assert_allclose(frame.label_pose[:3, 2], [0.0, 0.0, 1.0], atol=1e-12)


def test_boxes_of_a_tilted_mount_contain_their_actors_points(tilted):
    checked = 0
    for frame in tilted:
        points = int(sum(np.count_nonzero(frame.sweep.instance == t) for t in frame.track_ids))
        if not points:
            continue
        assert _worst_excess(frame, frame.level_xyz) < 0.03, frame.index_in_sequence
        # the same points as fired (sensor frame) miss their boxes: 3 deg is 0.5 m at 10 m
        assert _worst_excess(frame, frame.sweep.xyz) > 0.3, frame.index_in_sequence
        checked += points
    assert checked > 300


def test_trajectories_of_a_tilted_mount_follow_the_label_poses(tilted):
    frames = list(tilted)
    compared = 0
    for a, f in enumerate(frames):
        for b in range(a + 1, len(frames)):
            g = frames[b]
            to_f = invert(f.label_pose) @ g.label_pose
            for j, track in enumerate(f.track_ids):
                k = np.flatnonzero(g.track_ids == track)
                if len(k):
                    centre = transform_points(to_f, g.boxes[k[0], :3])[:2]
                    np.testing.assert_allclose(f.future[j, b - a - 1], centre, atol=1e-4)
                    compared += 1
    assert compared > 20


def test_a_tilted_dataset_from_before_the_label_frame_reads_as_it_was_written(tilted, tmp_path):
    assert tilted.manifest["label_frame"] == "level"
    old = tmp_path / "old"
    shutil.copytree(tilted.path, old)
    manifest = json.loads((old / "manifest.json").read_text())
    del manifest["label_frame"]  # what generate wrote before: boxes upright in the (tilted) sensor frame
    (old / "manifest.json").write_text(json.dumps(manifest))
    frame = dataset.open(old).labels(0)
    assert np.array_equal(frame.level, np.eye(4)) and np.array_equal(frame.label_pose, frame.ego_pose)
