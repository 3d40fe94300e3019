"""From frames to samples: RV inputs, targets, map, collate, bad input."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import torch

from mvfusenet.config import DETECTION_CLASSES, POINT_FEATURES, get_config
from mvfusenet.data import FrameArrays, SweepArrays, build_sample, collate, make_targets
from mvfusenet.decode import decode_boxes
from simlidar.dataset import LABEL_NAMES, SIGNAL_NAMES, FrameLabels
from simlidar.geometry import invert, transform_points
from simlidar.sensor.rangeimage import project_points

TINY = get_config("tiny")


@pytest.fixture(scope="module")
def sample(scene_frames, elevation):
    return build_sample(scene_frames, elevation, TINY)


def test_sample_shapes(sample):
    s, h, w = TINY.num_sweeps, TINY.rv.height, TINY.rv.width
    assert sample.rv_features.shape == (s, len(POINT_FEATURES), h, w)
    assert sample.rv_valid.shape == (s, h, w) and sample.rv_valid.dtype == torch.bool
    assert sample.sweep_to_ref.shape == (s, 4, 4)
    assert sample.map_raster.shape == (TINY.map_channels, TINY.bev.n_in, TINY.bev.n_in)
    assert sample.heatmap.shape == (TINY.num_classes, TINY.bev.n_out, TINY.bev.n_out)
    torch.testing.assert_close(sample.sweep_to_ref[-1], torch.eye(4))


def test_rv_features_follow_the_contract(sample, scene_frames, elevation):
    """Every valid pixel holds one of its sweep's points, binned by the conventions.md mapping, the closest
    of those that fall there; channels 3:6 are that point in the reference frame."""
    ref_inv = invert(scene_frames[-1].ego_pose)
    for k, f in enumerate(scene_frames):
        pts = f.sweep.xyz[f.sweep.valid].astype(np.float64)
        rows, cols = project_points(pts, elevation, TINY.rv.width)
        rng = np.linalg.norm(pts, axis=1)
        best = np.full((TINY.rv.height, TINY.rv.width), np.inf)
        np.minimum.at(best, (rows, cols), rng)
        img = sample.rv_features[k].numpy()
        valid = sample.rv_valid[k].numpy()
        np.testing.assert_array_equal(valid, np.isfinite(best))
        np.testing.assert_allclose(np.linalg.norm(img[0:3], axis=0)[valid], best[valid], rtol=1e-5)
        ref = transform_points(ref_inv @ f.ego_pose, np.moveaxis(img[0:3], 0, -1).astype(np.float64))
        np.testing.assert_allclose(np.moveaxis(img[3:6], 0, -1)[valid], ref[valid], atol=1e-4)
        assert np.all(img[:, ~valid] == 0)
        np.testing.assert_allclose(sample.sweep_to_ref[k].numpy(), (ref_inv @ f.ego_pose).astype(np.float32), atol=1e-5)


def test_targets_encode_the_reference_boxes(sample, scene_frames):
    ref = scene_frames[-1]
    obj = sample.objects
    assert len(obj) == len(ref.boxes)  # every actor of the scene is seen and inside the tiny ROI
    # The centre cells are exactly 1 and nothing else is (the Gaussian around them stays below 1).
    assert (sample.heatmap == 1).sum() == len(obj)
    assert sample.heatmap[obj.class_index, obj.cell[:, 0], obj.cell[:, 1]].eq(1).all()
    decoded = decode_boxes(obj.box.double(), obj.cell, TINY.bev.roi_m, TINY.bev.out_cell_m).numpy()
    order = np.argsort(obj.track_id.numpy())
    want = ref.boxes[np.argsort(ref.track_ids)][:, [0, 1, 3, 4, 6]]
    np.testing.assert_allclose(decoded[order][:, :4], want[:, :4], atol=1e-5)
    np.testing.assert_allclose(np.cos(decoded[order][:, 4] - want[:, 4]), 1.0, atol=1e-6)
    assert (obj.box[:, :2].abs() <= 0.5).all()  # offsets within the cell, in cells
    cls = [DETECTION_CLASSES[k] for k in obj.class_index.tolist()]
    assert cls == [ref.classes[ref.track_ids.tolist().index(t)] for t in obj.track_id.tolist()]
    bike = obj.track_id.tolist().index(6)
    assert obj.future_valid[bike, :20].all() and not obj.future_valid[bike, 20:].any()
    gt = sample.meta.ground_truth
    assert len(gt) == len(ref.boxes)


def _with(frame: FrameArrays, **changes) -> FrameArrays:
    """The frame with some of its fields or labels replaced."""
    labels = {k: changes.pop(k) for k in list(changes) if k in LABEL_NAMES}
    return dataclasses.replace(frame, labels=dataclasses.replace(frame.labels, **labels), **changes)


def test_target_filters_and_same_cell_actors(scene_frames):
    ref = scene_frames[-1]
    boxes = ref.boxes.copy()
    # Vehicle 2 moves to the centre of vehicle 1's centre cell (tiny: 1 m cells), so it is the nearer one.
    boxes[1, :2] = np.floor(boxes[0, :2]) + 0.5
    boxes[2, 0] = 40.0  # vehicle 3 outside the ROI
    num_points = ref.num_points.copy()
    num_points[3] = 0  # a pedestrian with no point in the sweep
    classes = ref.classes.copy()
    classes[4] = 9  # not a detection class
    frame = _with(ref, boxes=boxes, num_points=num_points, classes=classes)
    heatmap, obj, gt = make_targets(frame, TINY)
    # GT keeps both same-cell vehicles; the target keeps the one nearer the cell centre.
    assert sorted(gt.track_ids.tolist()) == [1, 2, 6]
    assert sorted(obj.track_id.tolist()) == [2, 6]
    assert (heatmap == 1).sum() == 2


def test_empty_sweep_builds(scene_frames, elevation):
    ref = scene_frames[-1]
    s = ref.sweep
    empty = SweepArrays(
        xyz=np.zeros_like(s.xyz), valid=np.zeros_like(s.valid), intensity=np.zeros_like(s.intensity),
        range=np.zeros_like(s.range), time=s.time, label=np.zeros_like(s.label), instance=np.zeros_like(s.instance),
    )  # fmt: skip
    frames = [_with(f, sweep=empty, num_points=np.zeros_like(f.num_points)) for f in scene_frames]
    sample = build_sample(frames, elevation, TINY)
    assert not sample.rv_valid.any() and sample.rv_features.abs().sum() == 0
    assert len(sample.objects) == 0 and sample.heatmap.sum() == 0


def test_bad_input_is_refused(scene_frames, elevation):
    with pytest.raises(ValueError, match="needs 5 frames"):
        build_sample(scene_frames[:4], elevation, TINY)
    with pytest.raises(ValueError, match="strictly increasing"):
        build_sample(scene_frames[::-1], elevation, TINY)
    with pytest.raises(ValueError, match="32 entries"):
        build_sample(scene_frames, elevation[:16], TINY)
    with pytest.raises(ValueError, match="descending"):
        build_sample(scene_frames, elevation[::-1], TINY)
    s = scene_frames[2].sweep
    xyz = s.xyz.copy()
    xyz[np.nonzero(s.valid)[0][0], np.nonzero(s.valid)[1][0]] = np.nan
    frames = list(scene_frames)
    frames[2] = _with(frames[2], sweep=dataclasses.replace(s, xyz=xyz))
    with pytest.raises(ValueError, match=r"frame 2 .*NaN"):
        build_sample(frames, elevation, TINY)
    boxes = scene_frames[-1].boxes.copy()
    boxes[0, 3] = math.nan
    with pytest.raises(ValueError, match="NaN or inf in boxes"):
        build_sample([*scene_frames[:-1], _with(scene_frames[-1], boxes=boxes)], elevation, TINY)

    class TwoLayers:
        layers = ("a", "b")

        def rasterize(self, pose, size_m, resolution_m):
            n = round(size_m / resolution_m)
            return np.zeros((2, n, n), np.float32)

    with pytest.raises(ValueError, match="map raster has shape"):
        build_sample([*scene_frames[:-1], _with(scene_frames[-1], map=TwoLayers())], elevation, TINY)


def test_map_raster_is_the_maps_grid_around_the_reference(sample, scene_frames):
    ref = scene_frames[-1]
    want = ref.map.rasterize(ref.ego_pose, TINY.bev.roi_m, TINY.bev.in_cell_m)
    np.testing.assert_array_equal(sample.map_raster.numpy(), want)


def test_collate(scene_frames, elevation, sample):
    other = build_sample(scene_frames, elevation, TINY, augmentation=np.eye(4))
    batch = collate([sample, other])
    assert batch.inputs.rv_features.shape[0] == 2
    assert batch.targets.heatmap.shape[0] == 2
    n = len(sample.objects)
    assert batch.targets.objects.batch_index.tolist() == [0] * n + [1] * n
    assert len(batch.meta) == 2
    with pytest.raises(ValueError, match="empty"):
        collate([])


def test_gaussian_radius_and_heatmap_hand_case():
    from mvfusenet.data.build import gaussian_radius

    # A 9 x 4 cell box shifted d along both axes keeps IoU 0.1 where (9 - d)(4 - d) = 2 * 0.1 * 36 / 1.1.
    d = gaussian_radius(np.array([9.0]), np.array([4.0]), 0.1)[0]
    assert (9 - d) * (4 - d) == pytest.approx(7.2 / 1.1)
    # A 2 x 2 m vehicle of the tiny config (1 m cells) sits at a cell centre: radius max(int(0.6), 1) = 1,
    # sigma 0.5, so its 8 neighbours hold exp(-2) (diagonal) and exp(-1 / 0.5) ... exp(-d^2 / 0.5).
    labels = FrameLabels(
        boxes=np.array([[0.5, 0.5, -1.0, 2.0, 2.0, 1.5, 0.0]]), classes=np.array([DETECTION_CLASSES[0]], np.uint8),
        types=np.array(["car"]), track_ids=np.array([1]), actor_ids=np.array(["car0"]), velocities=np.zeros((1, 3)),
        num_points=np.array([10]), future=np.zeros((1, 30, 2)), future_valid=np.ones((1, 30), bool),
        past=np.zeros((1, 5, 2)), past_valid=np.ones((1, 5), bool),
        **{name: a for name, a in FrameLabels.empty().arrays().items() if name in SIGNAL_NAMES},
    )  # fmt: skip
    frame = FrameArrays(sweep=None, ego_pose=np.eye(4), timestamp=0.0, labels=labels, map=None)
    heatmap, obj, _ = make_targets(frame, TINY)
    i, j = obj.cell[0].tolist()
    patch = heatmap[0, i - 1 : i + 2, j - 1 : j + 2].numpy()
    want = np.exp(-np.array([[2, 1, 2], [1, 0, 1], [2, 1, 2]]) / (2 * 0.5**2))
    np.testing.assert_allclose(patch, want, rtol=1e-6)
    assert heatmap.sum() == pytest.approx(want.sum(), rel=1e-6)
    assert obj.box.shape == (1, 8) and obj.box[0, 6] == -1.0 and obj.box[0, 7] == pytest.approx(math.log(1.5))


def test_a_frame_without_actors_builds(scene_frames, elevation):
    """A quiet street: every label array of the reference frame empty, its (0, T, 2) futures keep T
    (a mixture's light-traffic town had such a frame; reshape(0, -1, 2) cannot infer T)."""
    ref = scene_frames[-1]
    nobody = {name: np.asarray(getattr(ref.labels, name))[:0] for name in LABEL_NAMES}
    frames = [*scene_frames[:-1], _with(ref, **nobody)]
    sample = build_sample(frames, elevation, TINY)
    assert len(sample.objects) == 0 and sample.heatmap.sum() == 0
    _, _, gt = make_targets(frames[-1], TINY)
    assert gt.future.shape == (0, TINY.trajectory.horizon, 2) and gt.future_valid.shape == (0, TINY.trajectory.horizon)
