"""A tilted sensor's frames in the model's pipeline: BEV coordinates, augmentation and tracking poses in
the label frame, range views as fired."""

from __future__ import annotations

import numpy as np
import pytest

import simlidar.dataset as dataset
from mvfusenet.config import get_config
from mvfusenet.data import augment_frames, build_sample
from mvfusenet.evaluation.scoring import frame_motion
from mvfusenet.training.frame_cache import FrameCache
from simlidar.geometry import box_poses, invert, pose_from_xyz_yaw, transform_points

TINY = get_config("tiny")


@pytest.fixture(scope="module")
def tilted(tilted_dataset):
    ds = dataset.open(tilted_dataset)
    assert ds.sensor.tilted and len(ds) == TINY.num_sweeps
    return ds


def test_reference_coordinates_are_levelled_and_own_coordinates_are_as_fired(tilted):
    frames = list(tilted)
    sample = build_sample(frames, tilted.sensor.elevation, TINY)
    feats, valid = sample.rv_features.numpy().astype(np.float64), sample.rv_valid.numpy()
    ref_inv = invert(frames[-1].ego_pose)
    for k, f in enumerate(frames):
        own, ref = feats[k, 0:3][:, valid[k]].T, feats[k, 3:6][:, valid[k]].T
        want = transform_points(tilted.level @ ref_inv @ f.ego_pose, own)  # into the reference's label frame
        np.testing.assert_allclose(ref, want, atol=2e-3)
    # sweep_to_ref stays sensor -> sensor: it warps one range view into another
    np.testing.assert_allclose(sample.sweep_to_ref[0].numpy(), ref_inv @ frames[0].ego_pose, atol=1e-4)
    assert np.abs(feats[-1, 5][valid[-1]] - feats[-1, 2][valid[-1]]).max() > 1.0  # 3 deg of pitch, 20 m away


def test_augmented_points_of_a_tilted_mount_stay_in_their_boxes(tilted):
    frames = list(tilted)
    a = pose_from_xyz_yaw(0.6, -0.8, 0.1, 0.7)
    checked = 0
    for f, g in zip(frames, augment_frames(frames, a), strict=True):
        np.testing.assert_array_equal(g.level, tilted.level)
        v = f.sweep.valid
        # the world is unchanged: the points, and the boxes through the label frame
        world = transform_points(f.ego_pose, f.sweep.xyz[v].astype(np.float64))
        np.testing.assert_allclose(transform_points(g.ego_pose, g.sweep.xyz[v].astype(np.float64)), world, atol=1e-3)
        label_f, label_g = dataset.label_pose(f.ego_pose, f.level), dataset.label_pose(g.ego_pose, g.level)
        np.testing.assert_allclose(
            transform_points(label_g, g.boxes[:, :3]), transform_points(label_f, f.boxes[:, :3]), atol=1e-9
        )
        np.testing.assert_allclose(label_g[:3, 2], [0.0, 0.0, 1.0], atol=1e-12)  # still upright
        levelled = dataset.level_points(g.sweep.xyz, g.level)
        for j, track in enumerate(g.track_ids):
            mine = f.sweep.instance == track
            if not mine.any():
                continue
            dt = f.timestamp - f.sweep.time[mine]
            points = levelled[mine].astype(np.float64) + dt[:, None] * g.velocities[j]
            local = transform_points(invert(box_poses(g.boxes[j])), points)
            assert (np.abs(local) - g.boxes[j, 3:6] / 2).max() < 0.03
            checked += int(mine.sum())
    assert checked > 300


def test_tracking_and_the_frame_cache_use_the_label_frame(tilted, tmp_path):
    motion = frame_motion(tilted, range(len(tilted)))
    for i in range(len(tilted)):
        np.testing.assert_array_equal(motion.ego_pose[i], tilted.labels(i).label_pose)
    cache = FrameCache.open_or_build(tilted, tmp_path)
    np.testing.assert_array_equal(cache[2].level, tilted.level)
    np.testing.assert_array_equal(cache[2].sweep.xyz, tilted[2].sweep.xyz)
