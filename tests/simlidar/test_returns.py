"""Multiple returns and the beam footprint (docs/returns.md) against slow plain references."""

from __future__ import annotations

from importlib import resources

import numpy as np
import pytest

from simlidar import dataset
from simlidar.classes import Semantic
from simlidar.dataset.shardfile import ShardReader
from simlidar.export.kitti import export_kitti
from simlidar.export.nuscenes import export_nuscenes
from simlidar.geometry import pose_from_xyz_yaw
from simlidar.lidar import ActorPoses, SpinningLidar
from simlidar.mesh import LabelledMesh
from simlidar.raycast import RayCaster
from simlidar.scenes import box_mesh, quad
from simlidar.sensor import Effects, LidarSpec, SpecError, load_spec
from simlidar.sensor.effects import NEAR_FIELD_RANGE
from simlidar.sensor.returns import EDGE_THRESHOLD, edge_floor, footprint_subrays, pulse_length

NO_NOISE = Effects(noise=False, drop=False, range_cut=False)
POLE_ID = 7


def spec(**kw) -> LidarSpec:
    values = dict(
        name="ret", elevation=[0.0], columns=720, rotation_hz=10.0, min_range=0.5, max_range=100.0,
        range_noise_std=0.0, range_at_10pct=60.0, beam_divergence=0.02, footprint="adaptive",
    )  # fmt: skip
    values.update(kw)
    return LidarSpec(**values)


POLE_WIDTH = 0.3  # m: wider than the pixels' spacing, so that central rays find its edges


def _scene(pole_x: float):
    """A wall at x = 20 m and a pole (an actor, 0.3 m square) at x = pole_x, seen from the origin."""
    wall = quad([[20, -30, -10], [20, 30, -10], [20, 30, 10], [20, -30, 10]], Semantic.BUILDING, 0.6)
    pole = box_mesh((POLE_WIDTH, POLE_WIDTH, 20.0), (0.0, 0.0, 0.0), Semantic.PEDESTRIAN, 0.3)
    pose = pose_from_xyz_yaw(pole_x, 0.0, 0.0, 0.0)
    return wall, pole, pose


def _engine(s: LidarSpec, pole_x: float):
    wall, pole, pose = _scene(pole_x)
    lidar = SpinningLidar(s, wall, [pole], threads=2)
    actors = ActorPoses([0], [POLE_ID], pose[None], pose[None])
    return lidar.sweep(np.eye(4), np.eye(4), 1.0, actors, effects=NO_NOISE, rng=3), lidar


def _reference(s: LidarSpec, pole_x: float, lidar: SpinningLidar):
    """Every pixel's echoes the plain way: its sub-rays cast one by one against one BVH of the wall and the
    pole, each hit's pulse summed on a 0.5 mm grid, the grid's local maxima the echoes (range, height,
    label, instance of the largest contribution there); the edge test on the central ranges in Python."""
    wall, pole, pose = _scene(pole_x)
    merged = LabelledMesh.concatenate([wall, pole.transformed(pose)])
    n_wall = wall.num_faces
    caster = RayCaster(merged, lidar.static.origin, threads=1)
    origins, dirs = lidar.rays(np.eye(4), np.eye(4))
    offsets, weights = footprint_subrays(s)
    big_l = pulse_length(s)
    w = s.columns
    central = np.array([caster.cast(origins[i : i + 1], dirs[i : i + 1])[0][0] for i in range(w)], np.float64)
    echoes = []
    for i in range(w):
        d, left, right = central[i], central[(i - 1) % w], central[(i + 1) % w]
        hits = [np.isfinite(x) for x in (d, left, right)]
        edge = hits[0] != hits[1] or hits[0] != hits[2]
        if not edge and hits[0]:
            second = abs(left - 2 * d + right)
            edge = second > max(EDGE_THRESHOLD * d, edge_floor(s)) and second > 0.25 * abs(left - right)
        d0 = dirs[i].astype(np.float64)
        e1 = np.array([-d0[1], d0[0], 0.0]) / np.hypot(d0[0], d0[1])
        e2 = np.cross(d0, e1)
        subs = []
        for j in range(len(weights) if edge else 1):
            v = d0 + offsets[j, 0] * e1 + offsets[j, 1] * e2
            v = (v / np.linalg.norm(v)).astype(np.float32)
            t, f = caster.cast(origins[i : i + 1], v[None])
            if f[0] < 0:
                continue
            cos = abs(float(caster.normals[f[0]] @ v))
            law = merged.reflectivity[f[0]] * cos * (NEAR_FIELD_RANGE / max(t[0], NEAR_FIELD_RANGE)) ** 2
            subs.append((float(t[0]), (weights[j] if edge else 1.0) * law, int(f[0] >= n_wall)))
        if not subs:
            echoes.append([])
            continue
        r = np.array([x[0] for x in subs])
        a = np.array([x[1] for x in subs])
        if not edge:
            echoes.append([(r[0], a[0], subs[0][2])])
            continue
        grid = np.arange(r.min() - big_l, r.max() + big_l, 5e-4)
        y = grid[:, None] - r[None, :]
        pulses = np.where(np.abs(y) < big_l / 2, np.cos(np.pi * y / big_l) ** 2, 0.0) * a
        wave = pulses.sum(axis=1)
        peak = np.flatnonzero((wave[1:-1] > 0) & (wave[1:-1] >= wave[:-2]) & (wave[1:-1] > wave[2:])) + 1
        echoes.append([(grid[k], wave[k], subs[int(np.argmax(pulses[k]))][2]) for k in peak])
    return echoes


def _pick(echoes, mode):
    """(first, second) echo per the mode: strongest; last; dual = strongest + last (second strongest if
    the strongest is the last), as Velodyne's manuals say."""
    if not echoes:
        return None, None
    strong = max(range(len(echoes)), key=lambda n: echoes[n][1])
    far = max(range(len(echoes)), key=lambda n: echoes[n][0])
    if mode == "last":
        return echoes[far], None
    if mode == "strongest" or len(echoes) == 1:
        return echoes[strong], None
    if far != strong:
        return echoes[strong], echoes[far]
    rest = [n for n in range(len(echoes)) if n != strong]
    return echoes[strong], echoes[max(rest, key=lambda n: echoes[n][1])]


def _check_against_reference(s: LidarSpec, pole_x: float):
    sweep, lidar = _engine(s, pole_x)
    reference = _reference(s, pole_x, lidar)
    for i, echoes in enumerate(reference):
        first, second = _pick(echoes, s.returns)
        assert sweep.valid[0, i] == (first is not None), i
        if first is not None:
            assert sweep.range[0, i] == pytest.approx(first[0], abs=3e-3), i
            assert sweep.intensity[0, i] == pytest.approx(first[1], rel=1e-2, abs=1e-6), i
            assert sweep.instance[0, i] == (POLE_ID if first[2] else 0), i
            assert sweep.label[0, i] == (Semantic.PEDESTRIAN if first[2] else Semantic.BUILDING), i
        if sweep.second is not None:
            assert sweep.second.valid[0, i] == (second is not None), i
            if second is not None:
                assert sweep.second.range[0, i] == pytest.approx(second[0], abs=3e-3), i
                assert sweep.second.intensity[0, i] == pytest.approx(second[1], rel=1e-2, abs=1e-6), i
                assert sweep.second.instance[0, i] == (POLE_ID if second[2] else 0), i
    return sweep, reference


def test_mixed_pixels_match_explicit_subray_casting():
    # the pole's face 0.45 m before the wall: closer than the 20 ns pulse resolves (L / 2 = 3 m): one echo
    sweep, reference = _check_against_reference(spec(returns="strongest"), 19.7)
    front = 19.7 - POLE_WIDTH / 2
    mixed = (sweep.range[0] > front + 0.01) & (sweep.range[0] < 20.0 - 0.01)
    assert mixed.sum() >= 2  # the pole's edges: ranges between foreground and background
    assert all(len(e) <= 1 for e in reference)
    # both surfaces lit: the mixed intensity lies between the pole's (0.3) and the wall's (0.6)
    pole_i = 0.3 * (NEAR_FIELD_RANGE / front) ** 2
    wall_i = 0.6 * (NEAR_FIELD_RANGE / 20.0) ** 2
    assert np.all((sweep.intensity[0][mixed] > pole_i) & (sweep.intensity[0][mixed] < wall_i))


def test_dual_returns_exactly_where_two_surfaces_share_a_footprint():
    s = spec(returns="dual", pulse_width=2e-9)  # L = 0.6 m: the pole at 8 m and the wall at 20 m resolve
    sweep, reference = _check_against_reference(s, 8.0)
    two = np.array([len(e) == 2 for e in reference])
    assert two.sum() >= 2 and np.array_equal(sweep.second.valid[0], two)  # present exactly there
    assert set(np.unique(sweep.second.instance[0][two])) | set(np.unique(sweep.instance[0][two])) == {0, POLE_ID}
    assert not sweep.second.valid[0][~two].any() and np.all(sweep.second.range[0][~two] == 0)
    _check_against_reference(spec(returns="last", pulse_width=2e-9), 8.0)


def test_a_box_edge_gives_dual_returns_only_at_its_silhouette():
    s = spec(returns="dual", pulse_width=2e-9, columns=360)
    wall = quad([[20, -30, -10], [20, 30, -10], [20, 30, 10], [20, -30, 10]], Semantic.BUILDING, 0.6)
    box = box_mesh((2.0, 4.0, 20.0), (10.0, 0.0, 0.0), Semantic.OTHER, 0.5)
    lidar = SpinningLidar(s, LabelledMesh.concatenate([wall, box]), threads=2)
    sweep = lidar.sweep(np.eye(4), np.eye(4), 1.0, effects=NO_NOISE, rng=1)
    on_box = np.abs(sweep.range[0] - 9.0 / np.cos(sweep.azimuth)) < 0.05
    # within 45 deg of the box (the wall's far ends are seen so obliquely that the 7 sub-rays' ranges
    # spread over more than the 0.6 m pulse: docs/returns.md, "Limits")
    ahead = np.abs(sweep.azimuth) < np.pi / 4
    cols = np.flatnonzero(sweep.second.valid[0] & ahead)
    edges = np.flatnonzero(np.diff(on_box.astype(int)) != 0)
    assert len(cols) >= 2 and len(edges) == 2
    # every second return lies next to one of the box's two silhouette edges, and both edges have one
    assert all(min(abs(c - edges)) <= 1 for c in cols)
    assert all(min(abs(e - cols)) <= 1 for e in edges)


# -- today's bytes ------------------------------------------------------------------------------------------


def test_strongest_without_footprint_gives_todays_bytes(city_sweep):
    today = city_sweep.sweep()
    assert today.second is None and city_sweep.digest(today) == city_sweep.todays_sha256
    # dual without a footprint, in clear air: one echo per pixel, so the first return is today's (the third
    # pass's compiled arithmetic rounds the intensity law to within one float32 unit of finish_pixels'), and
    # there is no second
    dual = city_sweep.sweep(returns="dual")
    for k in ("range", "xyz", "valid", "label", "instance", "velocity"):
        assert np.array_equal(getattr(dual, k), getattr(today, k)), k
    np.testing.assert_allclose(dual.intensity, today.intensity, rtol=2e-7, atol=0)
    assert not dual.second.valid.any()
    footprint = city_sweep.sweep(footprint="adaptive", returns="dual")
    assert city_sweep.digest(footprint) != city_sweep.todays_sha256  # the check can fail
    assert footprint.second.valid.any()
    # ground truth: every second return's instance is one of the actors' or the static world's
    assert set(np.unique(footprint.second.instance)) <= {0, 3, 9}
    assert not (footprint.second.valid & ~footprint.valid).any()


# -- bad input ----------------------------------------------------------------------------------------------


def test_bad_returns_footprint_and_divergence_are_one_line_errors(tmp_path):
    with pytest.raises(SpecError, match=r"returns = 'triple' is invalid, expected one of 'strongest'"):
        spec(returns="triple")
    with pytest.raises(SpecError, match="footprint = 'always' is invalid"):
        spec(footprint="always")
    with pytest.raises(SpecError, match=r"beam_divergence = -0.001 is invalid"):
        spec(beam_divergence=-1e-3)
    text = (resources.files("simlidar.sensor") / "presets" / "hdl32e.toml").read_text()
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("[mount]", 'returns = "third"\n[mount]'))
    with pytest.raises(SpecError, match=r"bad.toml: .*returns = 'third' is invalid") as err:
        load_spec(path)
    assert "\n" not in str(err.value)


# -- datasets and exports -----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def dual_dataset(tmp_path_factory, make_dataset):
    root = tmp_path_factory.mktemp("dual")
    text = (resources.files("simlidar.sensor") / "presets" / "hdl32e.toml").read_text()
    sensor = root / "hdl32e-dual.toml"
    sensor.write_text(text.replace("[mount]", 'returns = "dual"\nfootprint = "adaptive"\n[mount]'))
    make_dataset(root / "ds", sensor=str(sensor))
    return root / "ds"


def test_a_dual_dataset_and_an_old_one_read(dual_dataset, sensor_dataset):
    ds = dataset.open(dual_dataset)
    assert ds.has_second_return and ds.sensor.returns == "dual" and ds.sensor.footprint == "adaptive"
    seen = 0
    for i in range(len(ds)):
        second = ds[i].sweep.second
        assert second is not None and not (second.valid & ~ds[i].sweep.valid).any()
        assert np.array_equal(second.valid, second.range > 0)
        seen += int(second.valid.sum())
        # points decoded along their beams (motion-compensated: off by at most the ego's motion in a sweep)
        gap = np.abs(np.linalg.norm(second.xyz[second.valid], axis=1) - second.range[second.valid])
        assert np.all(gap < 1.0)
    assert seen > 0
    old = dataset.open(sensor_dataset)
    assert not old.has_second_return and old[0].sweep.second is None
    with pytest.raises(ValueError, match="range2"):
        old.read(0, ["range2"])
    # a strongest dataset's shards hold no second-return array; a dual one's do
    shard = next(sensor_dataset.glob("seq-*/shard-*.blosc"))
    dual_shard = next(dual_dataset.glob("seq-*/shard-*.blosc"))
    assert not any(n.endswith("2") for n in ShardReader(shard).names(0))
    assert {"range2", "points2", "label2", "instance2", "intensity2"} <= set(ShardReader(dual_shard).names(0))


def test_exports_write_both_returns(dual_dataset, tmp_path):
    ds = dataset.open(dual_dataset)
    frame = ds[0]
    first, second = int(frame.sweep.valid.sum()), int(frame.sweep.second.valid.sum())
    assert second > 0
    export_nuscenes(ds, tmp_path / "nu", frames=[0])
    (pcd,) = (tmp_path / "nu").rglob("*.pcd.bin")
    points = np.fromfile(pcd, np.float32).reshape(-1, 5)
    assert len(points) == first + second
    ranges = np.linalg.norm(points[:, :3], axis=1)
    second_xyz = frame.sweep.second.xyz[frame.sweep.second.valid]
    assert np.allclose(ranges[first:], np.linalg.norm(second_xyz, axis=1), atol=1e-4)  # LIDAR_TOP axes: a rotation
    export_kitti(ds, tmp_path / "kitti", frames=[0])
    (bin_file,) = (tmp_path / "kitti").rglob("velodyne/*.bin")
    velo = np.fromfile(bin_file, np.float32).reshape(-1, 4)
    assert len(velo) == first + second
    assert np.array_equal(velo[first:, :3], second_xyz)
