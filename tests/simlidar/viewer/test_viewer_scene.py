"""The viewer's arrays (simlidar.viewer.scene): world frame, trajectories, the map texture's placement."""

from __future__ import annotations

import numpy as np
import pytest

import simlidar.dataset
from simlidar.geometry import make_pose, transform_boxes, transform_points
from simlidar.viewer import scene


@pytest.fixture(scope="module")
def frame(sensor_dataset):
    ds = simlidar.dataset.open(sensor_dataset)
    # The frame of the first sequence with the most boxes: trajectories of every kind are there.
    frames = [ds[i] for i in ds.sequence_frames(0)]
    return max(frames, key=len)


def test_world_points_are_the_valid_returns_in_the_world(frame):
    positions, labels = scene.world_points(frame)
    valid = frame.sweep.valid
    assert positions.shape == (int(valid.sum()), 3) and positions.dtype == np.float32
    np.testing.assert_array_equal(labels, frame.sweep.label[valid])
    np.testing.assert_allclose(positions, transform_points(frame.ego_pose, frame.sweep.xyz[valid]), atol=1e-3)


def test_world_boxes_rotate_about_z_by_the_world_yaw(frame):
    assert len(frame) > 0
    centres, half, quat = scene.world_boxes(frame)
    world = transform_boxes(frame.ego_pose, frame.boxes)
    np.testing.assert_allclose(centres, world[:, :3])
    np.testing.assert_allclose(half * 2.0, frame.boxes[:, 3:6])
    np.testing.assert_allclose(quat[:, :2], 0.0)
    np.testing.assert_allclose(np.linalg.norm(quat, axis=1), 1.0)
    yaw = 2.0 * np.arctan2(quat[:, 2], quat[:, 3])
    np.testing.assert_allclose(np.cos(yaw), np.cos(world[:, 6]), atol=1e-9)
    np.testing.assert_allclose(np.sin(yaw), np.sin(world[:, 6]), atol=1e-9)
    assert scene.box_labels(frame)[0] == f"{frame.types[0]} {frame.track_ids[0]}"


@pytest.mark.parametrize("which", ["past", "future"])
def test_trajectory_strips_hold_the_valid_steps_through_the_centre(frame, which):
    strips, owner = scene.trajectory_strips(frame, which)
    valid = getattr(frame, f"{which}_valid")
    np.testing.assert_array_equal(owner, np.flatnonzero(valid.any(axis=1)))
    assert len(strips) == len(owner) > 0
    centres = transform_boxes(frame.ego_pose, frame.boxes)[:, :3]
    steps = getattr(frame, which)
    for strip, j in zip(strips, owner, strict=True):
        assert len(strip) == 1 + valid[j].sum()
        at_centre = strip[-1] if which == "past" else strip[0]
        np.testing.assert_allclose(at_centre, centres[j], atol=1e-3)
        xy = steps[j][valid[j]]
        expect = transform_points(frame.ego_pose, np.c_[xy, np.full(len(xy), frame.boxes[j, 2])])
        np.testing.assert_allclose(strip[:-1] if which == "past" else strip[1:], expect, atol=1e-3)


def test_trajectory_strips_reject_other_names(frame):
    with pytest.raises(ValueError, match="'past' or 'future'"):
        scene.trajectory_strips(frame, "present")


def test_the_map_texture_lies_where_its_map_is(frame):
    """Pixel (i, j) mapped through the quad's UVs lands where the map has that pixel's layer."""
    layers = frame.map
    quad = scene.map_quad(layers, 0.0, frame.ego_pose[:2, 3])
    n = quad.texture.shape[0]
    assert quad.texture.shape == (n, n, 3) and quad.texture.dtype == np.uint8
    # World position of a pixel centre: the quad is affine in uv, vertex 0 at texcoords[0].
    v, t = quad.vertices, quad.texcoords
    drivable = np.array(scene.layer_rgb("drivable_area"), np.uint8)
    on = np.all(quad.texture == drivable, axis=-1)
    assert 0 < on.sum() < on.size
    rng = np.random.default_rng(0)
    rows = np.r_[rng.choice(np.flatnonzero(on), 40), rng.choice(np.flatnonzero(~on), 40)]
    i, j = np.divmod(rows, n)
    a = ((j + 0.5) / n - t[0, 0]) / (t[1, 0] - t[0, 0])  # along the top edge: columns
    b = ((i + 0.5) / n - t[0, 1]) / (t[3, 1] - t[0, 1])  # down the left edge: rows
    xy = v[0, :2] + a[:, None] * (v[1, :2] - v[0, :2]) + b[:, None] * (v[3, :2] - v[0, :2])
    res = float(np.linalg.norm(v[1, :2] - v[0, :2])) / (n - 1)
    names = list(layers.layers)
    for (x, y), expect in zip(xy, on[i, j], strict=True):
        cell = layers.rasterize(make_pose(np.eye(3), [x, y, 0.0]), res, res)[:, 0, 0]
        above = cell[names.index("sidewalks")] > 0.5 or cell[names.index("crossings")] > 0.5  # drawn over it
        is_drivable = cell[names.index("drivable_area")] > 0.5 and not above
        assert bool(is_drivable) == bool(expect), (x, y)
    np.testing.assert_allclose(quad.vertices[:, 2], 0.0)


def test_map_lines_are_the_map_segments_at_the_height_given(frame):
    lines = scene.map_lines(frame.map, 1.5)
    assert set(lines) == {"lane_centerlines", "lane_boundaries"}
    np.testing.assert_allclose(lines["lane_centerlines"][..., :2], frame.map.centerlines, atol=1e-3)
    np.testing.assert_allclose(lines["lane_boundaries"][..., 2], 1.5)


def test_class_annotations_cover_every_class_in_the_render_palette():
    from simlidar.classes import Semantic
    from simlidar.render import CLASS_COLOURS

    table = {cid: (name, rgb) for cid, name, rgb in scene.class_annotations()}
    assert set(table) == {int(c) for c in Semantic}
    assert table[int(Semantic.VEHICLE)] == ("vehicle", tuple(round(255 * c) for c in CLASS_COLOURS[Semantic.VEHICLE]))
