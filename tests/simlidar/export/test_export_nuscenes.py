"""`simlidar export --format nuscenes`: the official devkit opens the release, and it holds the native ground truth."""

import re

import matplotlib
import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar.export import export_nuscenes
from simlidar.export._geometry import quaternions_from_rotations
from simlidar.export.nuscenes import SENSOR_FROM_LIDAR_TOP
from simlidar.geometry import rotation_exp, transform_boxes, transform_points, wrap_angle

matplotlib.use("Agg")

nuscenes = pytest.importorskip("nuscenes.nuscenes")
from nuscenes.utils.data_classes import LidarPointCloud  # noqa: E402
from nuscenes.utils.geometry_utils import transform_matrix  # noqa: E402
from pyquaternion import Quaternion  # noqa: E402

VERSION = "v1.0-test"


@pytest.fixture(scope="module")
def release(sensor_dataset, tmp_path_factory):
    out = tmp_path_factory.mktemp("nuscenes") / "nus"
    result = export_nuscenes(dataset.open(sensor_dataset), out, version=VERSION)
    assert result.frames == 30 and result.scenes == 2
    return out


@pytest.fixture(scope="module")
def nusc(release):
    return nuscenes.NuScenes(version=VERSION, dataroot=str(release), verbose=False)


def _samples_in_order(nusc):
    """(dataset frame order) sample records, walked scene by scene along the next links."""
    out = []
    for scene in nusc.scene:
        token = scene["first_sample_token"]
        while token:
            sample = nusc.get("sample", token)
            assert sample["scene_token"] == scene["token"]
            out.append(sample)
            token = sample["next"]
        assert out[-1]["token"] == scene["last_sample_token"]
    return out


def test_every_sample_holds_its_frames_boxes(nusc, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    samples = _samples_in_order(nusc)
    assert len(samples) == len(ds) == len(nusc.sample)
    assert [s["nbr_samples"] for s in nusc.scene] == [len(ds.sequence_frames(i)) for i in range(ds.num_sequences)]
    for i, sample in enumerate(samples):
        labels = ds.labels(i)
        assert len(sample["anns"]) == len(labels.boxes)
        assert sample["timestamp"] == round(labels.timestamp * 1e6)
        sd = nusc.get("sample_data", sample["data"]["LIDAR_TOP"])
        assert sd["is_key_frame"] and sd["timestamp"] == sample["timestamp"]
        pts = [nusc.get("sample_annotation", a)["num_lidar_pts"] for a in sample["anns"]]
        assert sorted(pts) == sorted(labels.num_points.tolist())


def test_box_global_pose_matches_the_native_frame(nusc, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    i = 7
    frame = ds[i]
    world = transform_boxes(frame.ego_pose, frame.boxes)
    boxes = [nusc.get_box(a) for a in _samples_in_order(nusc)[i]["anns"]]
    centres = np.array([b.center for b in boxes])
    assert len(frame.boxes) > 3
    for j in range(len(frame.boxes)):
        centre = transform_points(frame.ego_pose, frame.boxes[j, :3])
        k = int(np.argmin(np.linalg.norm(centres - centre, axis=1)))
        np.testing.assert_allclose(boxes[k].center, centre, atol=1e-9)
        np.testing.assert_allclose(boxes[k].wlh, frame.boxes[j, [4, 3, 5]], atol=1e-9)
        assert abs(wrap_angle(boxes[k].orientation.yaw_pitch_roll[0] - world[j, 6])) < 1e-9
        ann = nusc.get("sample_annotation", boxes[k].token)
        np.testing.assert_allclose(np.linalg.norm(ann["velocity"]), np.linalg.norm(frame.velocities[j]), atol=1e-5)
        assert ann["num_lidar_pts"] == frame.num_points[j]


def test_points_read_by_the_devkit_are_the_valid_returns(nusc, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    samples = _samples_in_order(nusc)
    for i in (0, 20):
        frame = ds[i]
        sd_token = samples[i]["data"]["LIDAR_TOP"]
        pc = LidarPointCloud.from_file(nusc.get_sample_data_path(sd_token))
        valid = frame.sweep.valid
        assert pc.points.shape == (4, int(valid.sum()))
        raw = np.fromfile(nusc.get_sample_data_path(sd_token), np.float32).reshape(-1, 5)
        assert np.all((raw[:, 3] >= 0) & (raw[:, 3] <= 255) & (raw[:, 3] == np.rint(raw[:, 3])))
        np.testing.assert_array_equal(raw[:, 4], np.nonzero(valid)[0])
        # LIDAR_TOP -> ego -> global through the tables lands where the native frame's pose puts the points.
        sd = nusc.get("sample_data", sd_token)
        cs = nusc.get("calibrated_sensor", sd["calibrated_sensor_token"])
        ego = nusc.get("ego_pose", sd["ego_pose_token"])
        to_global = transform_matrix(ego["translation"], Quaternion(ego["rotation"])) @ transform_matrix(
            cs["translation"], Quaternion(cs["rotation"])
        )
        got = transform_points(to_global, pc.points[:3].T.astype(np.float64))
        want = transform_points(frame.ego_pose, frame.sweep.xyz[valid].astype(np.float64))
        np.testing.assert_allclose(got, want, atol=1e-4)
        # nuScenes' LIDAR_TOP axes: y forward, x right; and the ego pose is the vehicle's, not the sensor's.
        np.testing.assert_allclose(pc.points[1], frame.sweep.xyz[valid][:, 0], atol=1e-6)
        ego_native = frame.ego_pose @ np.linalg.inv(ds.sensor.mount)
        np.testing.assert_allclose(ego["translation"], ego_native[:3, 3], atol=1e-9)


def test_instances_link_their_annotations(nusc, sensor_dataset):
    ds = dataset.open(sensor_dataset)
    tracks = {(ds.labels(i).sequence, int(t)) for i in range(len(ds)) for t in ds.labels(i).track_ids}
    assert len(nusc.instance) == len(tracks)
    for inst in nusc.instance:
        token, n, last = inst["first_annotation_token"], 0, ""
        while token:
            ann = nusc.get("sample_annotation", token)
            assert ann["instance_token"] == inst["token"]
            last, token, n = token, ann["next"], n + 1
        assert n == inst["nbr_annotations"] and last == inst["last_annotation_token"]


def test_categories_attributes_and_visibility(nusc):
    names = {c["name"] for c in nusc.category}
    assert {"vehicle.car", "human.pedestrian.adult", "vehicle.bicycle", "vehicle.truck", "vehicle.bus.rigid"} <= names
    used = {a["category_name"] for a in nusc.sample_annotation}
    assert used <= names and "vehicle.car" in used and "human.pedestrian.adult" in used
    attr = {a["token"]: a["name"] for a in nusc.attribute}
    for ann in nusc.sample_annotation:
        speed = np.hypot(*ann["velocity"][:2])
        (name,) = [attr[t] for t in ann["attribute_tokens"]]
        if ann["category_name"].startswith("human.pedestrian"):
            assert name == ("pedestrian.moving" if speed >= 0.3 else "pedestrian.standing")
        elif ann["category_name"] in ("vehicle.bicycle", "vehicle.motorcycle"):
            assert name == "cycle.with_rider"
        else:
            assert name == "vehicle.moving" if speed >= 0.5 else name in ("vehicle.stopped", "vehicle.parked")
        assert ann["visibility_token"] in {"1", "2", "3", "4"} and ann["num_radar_pts"] == 0
        if ann["num_lidar_pts"] == 0:
            assert ann["visibility_token"] == "1"
    assert {a["visibility_token"] for a in nusc.sample_annotation} >= {"1", "4"}


def test_tokens_are_32_hex(release):
    import json

    for path in (release / VERSION).glob("*.json"):
        for rec in json.loads(path.read_text()):
            if path.stem != "visibility":  # nuScenes' own visibility tokens are "1".."4"
                assert re.fullmatch(r"[0-9a-f]{32}", rec["token"]), (path.stem, rec["token"])


def test_the_devkit_renders_a_sample_and_the_map_lies_under_the_ego(nusc, tmp_path):
    sd_token = nusc.sample[3]["data"]["LIDAR_TOP"]
    out = tmp_path / "render.png"
    # underlay_map=False: the devkit's map underlay itself fails on numpy >= 2.3 (int() of a 1-element array).
    nusc.render_sample_data(sd_token, out_path=str(out), verbose=False, underlay_map=False)
    assert out.stat().st_size > 10_000
    mask = nusc.get("map", nusc.get("log", nusc.scene[0]["log_token"])["map_token"])["mask"]
    xy = np.array([e["translation"][:2] for e in nusc.ego_pose])
    assert mask.is_on_mask(xy[:, 0], xy[:, 1]).all()  # the ego drives on the drivable-area mask
    assert not mask.is_on_mask(xy[:, 0] + 25.0, xy[:, 1] + 25.0).all()


def test_reexport_is_byte_identical(sensor_dataset, release, tmp_path):
    again = export_nuscenes(dataset.open(sensor_dataset), tmp_path / "again", version=VERSION).out
    files = sorted(p.relative_to(release) for p in release.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file())
    for rel in files:
        assert (release / rel).read_bytes() == (again / rel).read_bytes(), rel


def test_quaternions_from_rotations_agree_with_pyquaternion():
    rng = np.random.default_rng(0)
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.concatenate([rng.uniform(0, np.pi, 190), np.full(10, np.pi)])  # half-turns included
    rot = rotation_exp(axes * angles[:, None])
    q = quaternions_from_rotations(rot)
    assert np.all(q[:, 0] >= 0)
    for qi, ri in zip(q, rot, strict=True):
        np.testing.assert_allclose(Quaternion(qi).rotation_matrix, ri, atol=1e-12)


def test_a_tilted_mounts_points_fall_in_its_upright_global_boxes(tilted_dataset, tmp_path):
    ds = dataset.open(tilted_dataset)
    export_nuscenes(ds, tmp_path / "nus", version=VERSION)
    nusc = nuscenes.NuScenes(version=VERSION, dataroot=str(tmp_path / "nus"), verbose=False)
    cs = nusc.calibrated_sensor[0]
    # the calibrated sensor holds the mount's whole rotation, roll and pitch included
    lidar_top = transform_matrix(cs["translation"], Quaternion(cs["rotation"]))
    np.testing.assert_allclose(lidar_top @ np.linalg.inv(SENSOR_FROM_LIDAR_TOP), ds.sensor.mount, atol=1e-9)
    checked = 0
    for i, sample in enumerate(_samples_in_order(nusc)):
        frame = ds[i]
        sd = nusc.get("sample_data", sample["data"]["LIDAR_TOP"])
        ego = nusc.get("ego_pose", sd["ego_pose_token"])
        to_global = transform_matrix(ego["translation"], Quaternion(ego["rotation"])) @ lidar_top
        points = LidarPointCloud.from_file(nusc.get_sample_data_path(sd["token"])).points[:3].T.astype(np.float64)
        instance = frame.sweep.instance[frame.sweep.valid]
        dt = frame.timestamp - frame.sweep.time[frame.sweep.valid]
        centres = transform_points(frame.label_pose, frame.boxes[:, :3])  # the boxes' frame -> global
        for ann_token in sample["anns"]:
            ann, box = nusc.get("sample_annotation", ann_token), nusc.get_box(ann_token)
            j = int(np.argmin(np.linalg.norm(centres - box.center, axis=1)))
            np.testing.assert_allclose(box.center, centres[j], atol=1e-9)
            assert np.abs(box.orientation.yaw_pitch_roll[1:]).max() < 1e-12  # upright in the world
            mine = instance == frame.track_ids[j]
            # the devkit's chain to global, each point carried with its actor to the sweep's end
            world = transform_points(to_global, points[mine]) + dt[mine, None] * np.asarray(ann["velocity"])
            local = (world - box.center) @ box.rotation_matrix
            assert (np.abs(local) - box.wlh[[1, 0, 2]] / 2).max() < 0.03
            checked += int(mine.sum())
    assert checked > 300
