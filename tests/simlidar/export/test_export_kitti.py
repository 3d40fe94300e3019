"""`simlidar export --format kitti`: KITTI's label layout and geometry, back to the native boxes through calib."""

import json

import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar.export import export_kitti
from simlidar.export.kitti import IMAGE_SIZE, KITTI_TYPES
from simlidar.geometry import transform_points, wrap_angle

CALIB_KEYS = ("P0", "P1", "P2", "P3", "R0_rect", "Tr_velo_to_cam", "Tr_imu_to_velo")


@pytest.fixture(scope="module")
def kitti(sensor_dataset, tmp_path_factory):
    out = tmp_path_factory.mktemp("kitti") / "kitti"
    result = export_kitti(dataset.open(sensor_dataset), out)
    assert result.frames == 30
    return out


def _calib(path):
    out = {}
    for line in path.read_text().splitlines():
        key, values = line.split(":", 1)
        out[key] = np.array([float(v) for v in values.split()])
    return out


def _labels(path):
    return [line.split() for line in path.read_text().splitlines()]


def _homogeneous(m3x4):
    out = np.eye(4)
    out[:3] = m3x4.reshape(3, 4)
    return out


def test_layout_and_label_fields(kitti, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    ids = (kitti / "ImageSets" / "train.txt").read_text().split()
    assert ids == [f"{i:06d}" for i in range(len(ds))]
    index = json.loads((kitti / "simlidar-export.json").read_text())["frames"]
    for i, fid in enumerate(ids):
        labels = ds.labels(i)
        assert (index[i]["sequence"], index[i]["frame"]) == (labels.sequence, labels.index_in_sequence)
        assert tuple(_calib(kitti / "training" / "calib" / f"{fid}.txt")) == CALIB_KEYS
        rows = _labels(kitti / "training" / "label_2" / f"{fid}.txt")
        assert len(rows) == len(labels.boxes)
        for row in rows:
            assert len(row) == 15 and row[0] in KITTI_TYPES
            truncated, occluded = float(row[1]), int(row[2])
            assert 0.0 <= truncated <= 1.0 and occluded in (0, 1, 2, 3)
            left, top, right, bottom = map(float, row[4:8])
            assert 0 <= left <= right <= IMAGE_SIZE[0] and 0 <= top <= bottom <= IMAGE_SIZE[1]
            assert abs(float(row[3])) <= np.pi + 1e-4 and abs(float(row[14])) <= np.pi + 1e-4  # 4 decimals
    types = {row[0] for fid in ids for row in _labels(kitti / "training" / "label_2" / f"{fid}.txt")}
    assert {"Car", "Pedestrian"} <= types


def test_boxes_round_trip_through_calib(kitti, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    checked = 0
    for i in (0, 12, 25):
        fid = f"{i:06d}"
        calib = _calib(kitti / "training" / "calib" / f"{fid}.txt")
        rect = np.eye(4)
        rect[:3, :3] = calib["R0_rect"].reshape(3, 3)
        cam_from_velo = rect @ _homogeneous(calib["Tr_velo_to_cam"])
        velo_from_cam = np.linalg.inv(cam_from_velo)
        labels = ds.labels(i)
        for row, box in zip(_labels(kitti / "training" / "label_2" / f"{fid}.txt"), labels.boxes, strict=True):
            h, w, l = map(float, row[8:11])
            bottom_cam = np.array([*map(float, row[11:14]), 1.0])
            rotation_y = float(row[14])
            # KITTI: location is the bottom centre in camera coordinates (y down).
            bottom = (velo_from_cam @ bottom_cam)[:3]
            centre = bottom + np.array([0.0, 0.0, h / 2])
            np.testing.assert_allclose(centre, box[:3], atol=1e-4)
            np.testing.assert_allclose([l, w, h], box[3:6], atol=1e-4)
            # rotation_y = 0 faces camera +x; the heading vector is (cos ry, 0, -sin ry) in the camera frame.
            heading_cam = np.array([np.cos(rotation_y), 0.0, -np.sin(rotation_y), 0.0])
            heading = velo_from_cam @ heading_cam
            assert abs(wrap_angle(np.arctan2(heading[1], heading[0]) - box[6])) < 2e-4
            assert abs(wrap_angle(rotation_y - (-box[6] - np.pi / 2))) < 2e-4
            # alpha: rotation_y relative to the ray to the box centre.
            centre_cam = cam_from_velo @ np.array([*box[:3], 1.0])
            alpha = wrap_angle(rotation_y - np.arctan2(centre_cam[0], centre_cam[2]))
            assert abs(wrap_angle(float(row[3]) - alpha)) < 2e-4
            checked += 1
    assert checked > 10


def test_2d_boxes_are_projections_and_truncation_follows_the_view(kitti, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    seen = behind = 0
    for i in range(0, len(ds), 5):
        fid = f"{i:06d}"
        p2 = _calib(kitti / "training" / "calib" / f"{fid}.txt")["P2"].reshape(3, 4)
        for row in _labels(kitti / "training" / "label_2" / f"{fid}.txt"):
            h = float(row[8])
            x, y, z = map(float, row[11:14])
            bbox = np.array(list(map(float, row[4:8])))
            if z < -5:  # well behind the camera
                assert float(row[1]) == 1.0 and not bbox.any()
                behind += 1
            elif z > 5 and abs(x) < 0.3 * z:  # well inside the view
                uvw = p2 @ [x, y - h / 2, z, 1.0]
                u, v = uvw[:2] / uvw[2]
                assert bbox[0] <= u <= bbox[2] and bbox[1] <= v <= bbox[3]
                assert float(row[1]) == 0.0
                seen += 1
    assert seen > 0 and behind > 0


def test_velodyne_holds_the_valid_returns(kitti, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    for i in (0, 29):
        frame = ds[i]
        scan = np.fromfile(kitti / "training" / "velodyne" / f"{i:06d}.bin", np.float32).reshape(-1, 4)
        valid = frame.sweep.valid
        assert len(scan) == int(valid.sum())
        np.testing.assert_array_equal(scan[:, :3], frame.sweep.xyz[valid])
        assert scan[:, 3].min() >= 0.0 and scan[:, 3].max() <= 1.0
        np.testing.assert_allclose(scan[:, 3], np.clip(frame.sweep.intensity[valid], 0, 1))


def _excess_in_kitti_box(row, points_cam: np.ndarray) -> float:
    """The largest distance (m) by which camera-frame points (M, 3) lie outside a KITTI label's box
    (location: bottom centre, camera y down; rotation_y about y, 0 along camera x)."""
    h, w, l = map(float, row[8:11])
    ry = float(row[14])
    d = points_cam - (np.array(list(map(float, row[11:14]))) - [0.0, h / 2, 0.0])
    along = d @ [np.cos(ry), 0.0, -np.sin(ry)]
    across = d @ [np.sin(ry), 0.0, np.cos(ry)]
    return float(max((np.abs(along) - l / 2).max(), (np.abs(across) - w / 2).max(), (np.abs(d[:, 1]) - h / 2).max()))


def test_a_tilted_mounts_points_fall_in_their_boxes_through_calib(tilted_dataset, tmp_path):
    ds = dataset.open(tilted_dataset)
    export_kitti(ds, tmp_path / "k")
    checked, untreated = 0, 0.0
    for i in range(len(ds)):
        frame = ds[i]
        calib = _calib(tmp_path / "k" / "training" / "calib" / f"{i:06d}.txt")
        cam_from_velo = _homogeneous(calib["Tr_velo_to_cam"])
        assert abs(cam_from_velo[1, 0]) > 0.04  # the pitch is in it: camera y (down) has a velo x part
        rows = _labels(tmp_path / "k" / "training" / "label_2" / f"{i:06d}.txt")
        for row, track, velocity in zip(rows, frame.track_ids, frame.velocities, strict=True):
            mine = frame.sweep.instance == track
            if not mine.any():
                continue
            # carried with the actor to the sweep's end in the level frame, then back into velo coordinates
            dt = frame.timestamp - frame.sweep.time[mine]
            level = frame.level_xyz[mine].astype(np.float64) + dt[:, None] * velocity
            velo = level @ frame.level[:3, :3]
            assert _excess_in_kitti_box(row, transform_points(cam_from_velo, velo)) < 0.03
            checked += int(mine.sum())
            # without the tilt in Tr_velo_to_cam (the camera axes alone), the points would miss the boxes
            untilted = transform_points(cam_from_velo @ frame.level.T, velo)
            untreated = max(untreated, _excess_in_kitti_box(row, untilted))
    assert checked > 300 and untreated > 0.3
