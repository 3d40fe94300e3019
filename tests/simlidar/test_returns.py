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
    """The pole scene's echoes per pixel the plain way (:func:`_reference_echoes`), against one BVH of the
    wall and the pole."""
    wall, pole, pose = _scene(pole_x)
    return _reference_echoes(s, LabelledMesh.concatenate([wall, pole.transformed(pose)]), wall.num_faces, lidar)


def _jump(a, d, b, floor):
    second = abs(a - 2 * d + b)
    return second > max(EDGE_THRESHOLD * d, floor) and second > 0.25 * abs(a - b)


def _edge_kind(central, r, c, floor):
    """docs/returns.md's edge test on the central ranges (H, W): 0 none, 2 a hit beside a miss or a jump
    along the row, -1 / 1 a jump along the column only, toward the row below / above."""
    h, w = central.shape
    d = central[r, c]
    left, right = central[r, (c - 1) % w], central[r, (c + 1) % w]
    up = central[r - 1, c] if r > 0 else d
    down = central[r + 1, c] if r < h - 1 else d
    if any(np.isfinite(x) != np.isfinite(d) for x in (left, right, up, down)):
        return 2
    if not np.isfinite(d):
        return 0
    if _jump(left, d, right, floor):
        return 2
    if h < 3:
        return 0
    m = min(max(r, 1), h - 2)  # a first or last row: the three rows nearest it
    if not _jump(central[m - 1, c], central[m, c], central[m + 1, c], floor):
        return 0
    return -1 if abs(down - d) >= abs(up - d) else 1


def _reference_echoes(s: LidarSpec, merged: LabelledMesh, n_static: int, lidar: SpinningLidar):
    """Every pixel's echoes the plain way: its sub-rays cast one by one against one BVH of the scene, each
    hit's pulse summed on a 0.5 mm grid, the grid's local maxima the echoes (range, height, whether the
    largest contribution there came from a face past ``n_static``); the edge test in Python. At a jump
    along the column only, the sub-rays on the jump's side are cast first; where each lands within the
    edge test's tolerance of the pixel's surface extended from its other column neighbour, the pixel is its
    central ray."""
    caster = RayCaster(merged, lidar.static.origin, threads=1)
    origins, dirs = lidar.rays(np.eye(4), np.eye(4))
    offsets, weights = footprint_subrays(s)
    big_l = pulse_length(s)
    h, w = s.shape
    floor = edge_floor(s)
    central = np.array([caster.cast(origins[i : i + 1], dirs[i : i + 1])[0][0] for i in range(h * w)], np.float64)
    grid2d = central.reshape(h, w)

    def cast(i, j):
        d0 = dirs[i].astype(np.float64)
        e1 = np.array([-d0[1], d0[0], 0.0]) / np.hypot(d0[0], d0[1])
        v = d0 + offsets[j, 0] * e1 + offsets[j, 1] * np.cross(d0, e1)
        v = (v / np.linalg.norm(v)).astype(np.float32)
        t, f = caster.cast(origins[i : i + 1], v[None])
        if f[0] < 0:
            return None
        cos = abs(float(caster.normals[f[0]] @ v))
        law = merged.reflectivity[f[0]] * cos * (NEAR_FIELD_RANGE / max(t[0], NEAR_FIELD_RANGE)) ** 2
        return float(t[0]), weights[j] * law, int(f[0] >= n_static)

    echoes = []
    for i in range(h * w):
        r, c = divmod(i, w)
        kind = _edge_kind(grid2d, r, c, floor)
        d = central[i]
        subs = list(range(1, len(weights))) if kind else []
        if kind in (-1, 1):
            other = i + w if kind > 0 else i - w
            slope = 0.0
            if 0 <= other < h * w:
                slope = (d - central[other]) / np.linalg.norm(dirs[other].astype(np.float64) - dirs[i])
            side = [j for j in subs if offsets[j, 1] * kind > 0]
            hits = [cast(i, j) for j in side]
            expected = [d + slope * abs(offsets[j, 1]) for j in side]
            tolerance = max(EDGE_THRESHOLD * d, floor)
            if all(x is not None and abs(x[0] - e) <= tolerance for x, e in zip(hits, expected, strict=True)):
                kind, subs = 0, []
        if not np.isfinite(d) and not kind:
            echoes.append([])
            continue
        if not kind:
            f = caster.cast(origins[i : i + 1], dirs[i : i + 1])[1][0]
            cos = abs(float(caster.normals[f] @ dirs[i]))
            law = merged.reflectivity[f] * cos * (NEAR_FIELD_RANGE / max(d, NEAR_FIELD_RANGE)) ** 2
            echoes.append([(d, law, int(f >= n_static))])
            continue
        found = [x for x in [cast(i, 0)] + [cast(i, j) for j in subs] if x is not None]
        if not found:
            echoes.append([])
            continue
        r_ = np.array([x[0] for x in found])
        a_ = np.array([x[1] for x in found])
        grid = np.arange(r_.min() - big_l, r_.max() + big_l, 5e-4)
        y = grid[:, None] - r_[None, :]
        pulses = np.where(np.abs(y) < big_l / 2, np.cos(np.pi * y / big_l) ** 2, 0.0) * a_
        wave = pulses.sum(axis=1)
        peak = np.flatnonzero((wave[1:-1] > 0) & (wave[1:-1] >= wave[:-2]) & (wave[1:-1] > wave[2:])) + 1
        echoes.append([(grid[k], wave[k], found[int(np.argmax(pulses[k]))][2]) for k in peak])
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


def test_a_horizontal_edge_casts_the_footprint_only_where_it_holds_the_edge():
    # rows 0.02 rad apart, the footprint's radius 0.01 rad: a box's top edge (z = 1 at x = 9, before a wall
    # at 20 m) runs between rows 0.12 and 0.10 rad, into row 0.10's footprint only away from azimuth 0
    s = spec(returns="dual", pulse_width=2e-9, columns=360, elevation=[0.16, 0.14, 0.12, 0.10, 0.08, 0.06])
    wall = quad([[20, -30, -10], [20, 30, -10], [20, 30, 10], [20, -30, 10]], Semantic.BUILDING, 0.6)
    box = box_mesh((2.0, 8.0, 11.0), (10.0, 0.0, -4.5), Semantic.OTHER, 0.5)
    merged = LabelledMesh.concatenate([wall, box])
    lidar = SpinningLidar(s, merged, threads=2)
    sweep = lidar.sweep(np.eye(4), np.eye(4), 1.0, effects=NO_NOISE, rng=1)
    reference = _reference_echoes(s, merged, wall.num_faces, lidar)
    for i, echoes in enumerate(reference):
        r, c = divmod(i, s.columns)
        first, second = _pick(echoes, "dual")
        assert sweep.valid[r, c] == (first is not None), i
        if first is not None:
            assert sweep.range[r, c] == pytest.approx(first[0], abs=3e-3), i
            assert sweep.intensity[r, c] == pytest.approx(first[1], rel=1e-2, abs=1e-6), i
            assert sweep.label[r, c] == (Semantic.OTHER if first[2] else Semantic.BUILDING), i
        assert sweep.second.valid[r, c] == (second is not None), i
        if second is not None:
            assert sweep.second.range[r, c] == pytest.approx(second[0], abs=3e-3), i
    # two echoes on row 0.10 exactly where the edge enters its footprint: its central ray on the box's
    # face, the ring's upper sub-rays (0.0065 rad up) over the edge, at elevation atan(cos(az) / 9)
    azimuth = sweep.azimuth
    front = (np.cos(azimuth) > 0) & (np.abs(np.tan(azimuth)) * 9.0 < 3.9)  # the box's face, off its sides
    holds = np.arctan(np.cos(azimuth) / 9.0) < 0.10 + 0.0065 - 1e-4
    clear = np.arctan(np.cos(azimuth) / 9.0) > 0.10 + 0.0065 + 1e-4
    assert (front & holds).sum() >= 4 and (front & clear).sum() >= 4
    assert sweep.second.valid[3][front & holds].all() and not sweep.second.valid[3][front & clear].any()
    assert not sweep.second.valid[[0, 1, 4, 5]][:, front].any()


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
