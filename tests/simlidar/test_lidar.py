"""The spinning LiDAR against analytic geometry, a brute-force reference and its own invariants."""

import numpy as np
import pytest

from simlidar.classes import Semantic
from simlidar.geometry import (
    interpolate,
    invert,
    pose_from_xyz_yaw,
    transform_points,
)
from simlidar.lidar import ActorPoses, SpinningLidar, firing_fractions
from simlidar.mesh import LabelledMesh
from simlidar.raycast import RayCaster
from simlidar.scenes import box_mesh, ground_plane, quad, room
from simlidar.sensor import Effects, LidarSpec

IDEAL = Effects.ideal()


def small_spec(columns=360, offsets=None, **kw):
    el = np.radians([10.0, 5.0, 2.0, 0.0, -2.0, -5.0, -10.0, -20.0, -35.0])
    defaults = dict(min_range=0.3, max_range=150.0, range_noise_std=0.02, drop_probability=0.0, range_at_10pct=80.0)
    defaults.update(kw)
    return LidarSpec("test", elevation=el, columns=columns, rotation_hz=10.0, azimuth_offset=offsets, **defaults)


def still(x=0.0, y=0.0, z=0.0, yaw=0.0):
    p = pose_from_xyz_yaw(x, y, z, yaw)
    return p, p


def ray_triangle(origins, dirs, tri):
    """Möller-Trumbore in float64: distance along each ray to triangle (3, 3), inf on a miss."""
    v0, v1, v2 = tri
    e1, e2 = v1 - v0, v2 - v0
    p = np.cross(dirs, e2)
    det = p @ e1
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / det
        s = origins - v0
        u = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, e1)
        v = np.einsum("ij,ij->i", dirs, q) * inv
        t = q @ e2 * inv
    ok = (np.abs(det) > 1e-12) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    return np.where(ok, t, np.inf)


# -- analytic ranges, ideal mode -----------------------------------------------------------------------------


def test_ground_plane_ranges_to_a_millimetre():
    lidar = SpinningLidar(small_spec(), ground_plane(500.0))
    sweep = lidar.sweep(*still(3.0, -7.0, 1.8), t_end=1.0, effects=IDEAL)
    el = sweep.elevation
    down = el < 0
    expected = 1.8 / np.sin(-el[down])
    np.testing.assert_allclose(
        sweep.range[down], np.broadcast_to(expected[:, None], sweep.range[down].shape), atol=1e-3
    )
    assert sweep.valid[down].all() and not sweep.valid[~down].any()
    np.testing.assert_allclose(sweep.xyz[down][..., 2], -1.8, atol=1e-3)
    assert (sweep.label[down] == Semantic.ROAD).all()


def test_wall_ranges_and_directions():
    # A wall facing the sensor at x = 12 (sensor frame), 40 m wide, from the ground to 10 m.
    wall = quad([[12, -20, -5], [12, 20, -5], [12, 20, 10], [12, -20, 10]], Semantic.BUILDING, 0.4)
    spec = small_spec()
    lidar = SpinningLidar(spec, wall)
    sweep = lidar.sweep(*still(), t_end=0.0, effects=IDEAL)
    el, az = np.meshgrid(sweep.elevation, sweep.azimuth, indexing="ij")
    dx = np.cos(el) * np.cos(az)
    with np.errstate(divide="ignore"):
        r = 12.0 / dx
    y, z = r * np.cos(el) * np.sin(az), r * np.sin(el)
    hits = (dx > 0) & (np.abs(y) < 20 - 1e-6) & (z > -5) & (z < 10) & (r <= spec.max_range)
    np.testing.assert_array_equal(sweep.valid, hits)
    np.testing.assert_allclose(sweep.range[hits], r[hits], atol=1e-3)
    np.testing.assert_allclose(sweep.xyz[hits][:, 0], 12.0, atol=1e-3)


def test_tilted_triangle_at_a_known_pose():
    # A triangle tilted 30 degrees about x and 20 about z, seen from a yawed, raised sensor.
    tri_local = np.array([[0.0, -6.0, -3.0], [0.0, 6.0, -3.0], [0.0, 0.0, 6.0]])
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    tilt = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    place = pose_from_xyz_yaw(15.0, 4.0, 2.0, np.radians(20))
    tri = transform_points(place, tri_local @ tilt.T)
    sensor = pose_from_xyz_yaw(1.0, 2.0, 1.5, np.radians(10))
    lidar = SpinningLidar(small_spec(columns=720), LabelledMesh(tri, [[0, 1, 2]], Semantic.OTHER, 0.5))
    sweep = lidar.sweep(sensor, sensor, t_end=0.0, effects=IDEAL)
    el, az = np.meshgrid(sweep.elevation, sweep.azimuth, indexing="ij")
    dirs_s = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], -1).reshape(-1, 3)
    dirs_w = dirs_s @ sensor[:3, :3].T
    t = ray_triangle(np.broadcast_to(sensor[:3, 3], dirs_w.shape), dirs_w, tri).reshape(sweep.shape)
    inner = np.isfinite(t)
    assert inner.sum() > 50
    # Pixels right at the triangle's edges may go either way in float32; all others must agree.
    agree = sweep.valid == inner
    assert agree.mean() > 0.99
    both = sweep.valid & inner
    np.testing.assert_allclose(sweep.range[both], t[both], atol=1e-3)


# -- rays and firing times -----------------------------------------------------------------------------------


@pytest.mark.parametrize("offsets", [None, np.radians([3.0, -1.0, 1.0, -3.0, 2.0, 0.0, -2.0, 0.5, -0.5])])
def test_rays_follow_the_interpolated_sensor_pose(offsets):
    spec = small_spec(columns=90, offsets=offsets)
    lidar = SpinningLidar(spec, ground_plane())
    s0 = pose_from_xyz_yaw(0.0, 0.0, 1.8, 0.2)
    s1 = pose_from_xyz_yaw(1.5, 0.4, 1.9, 0.5)
    origins, dirs = lidar.rays(s0, s1)
    frac = firing_fractions(spec).reshape(-1)
    poses = interpolate(s0, s1, frac)
    el, az = np.meshgrid(spec.elevation, spec.azimuth, indexing="ij")
    beam = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], -1).reshape(-1, 3)
    np.testing.assert_allclose(dirs, np.einsum("nij,nj->ni", poses[:, :3, :3], beam), atol=2e-6)
    np.testing.assert_allclose(origins, poses[:, :3, 3] - lidar.static.origin, atol=1e-5)


def test_firing_times():
    spec = small_spec(columns=4, offsets=np.radians([0, 0, 0, 0, 0, 0, 0, 0, 90.0]))
    frac = firing_fractions(spec)
    np.testing.assert_allclose(frac[0], [0.125, 0.375, 0.625, 0.875])
    # A beam 90 degrees to the left of the rotor reaches a direction a quarter turn later (wrapping).
    np.testing.assert_allclose(frac[-1], [0.375, 0.625, 0.875, 0.125])
    sweep = SpinningLidar(spec, ground_plane()).sweep(*still(z=1.0), t_end=2.0, effects=IDEAL)
    np.testing.assert_allclose(sweep.time, 2.0 - 0.1 + 0.1 * frac)


# -- rolling shutter -----------------------------------------------------------------------------------------


def test_static_scene_from_a_moving_sensor_is_undistorted():
    # 20 m/s forward while turning at 1 rad/s: during one 0.1 s sweep the sensor moves 2 m and turns 5.7 deg.
    spec = small_spec(columns=720)
    lidar = SpinningLidar(spec, room(20.0, 5.0))
    s0 = pose_from_xyz_yaw(-1.0, 0.5, 1.8, 0.3)
    s1 = pose_from_xyz_yaw(1.0, 0.7, 1.8, 0.4)
    sweep = lidar.sweep(s0, s1, t_end=5.0, effects=IDEAL)
    world = transform_points(sweep.pose, sweep.xyz[sweep.valid].astype(np.float64))
    label = sweep.label[sweep.valid]
    floor = label == Semantic.ROAD
    np.testing.assert_allclose(world[floor, 2], 0.0, atol=1e-3)
    walls = world[~floor]
    on_wall = np.minimum(np.abs(np.abs(walls[:, 0]) - 20.0), np.abs(np.abs(walls[:, 1]) - 20.0))
    assert on_wall.max() < 1e-3
    # The check can fail: ignoring the motion (points as range * beam direction at the end pose) distorts.
    el, az = np.meshgrid(sweep.elevation, sweep.azimuth, indexing="ij")
    beam = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], -1)
    naive = transform_points(sweep.pose, (sweep.range[..., None] * beam)[sweep.valid])
    naive_err = np.minimum(np.abs(np.abs(naive[~floor, 0]) - 20.0), np.abs(np.abs(naive[~floor, 1]) - 20.0))
    assert naive_err.max() > 0.5


def test_fast_actor_is_sheared_by_exactly_its_motion():
    # A 4 m wide board 10 m ahead crossing from right to left at 40 m/s: 4 m in one sweep.
    board = box_mesh((0.2, 4.0, 3.0), semantic=Semantic.VEHICLE)
    spec = small_spec(columns=1440)
    lidar = SpinningLidar(spec, ground_plane(100.0, z=-1.8), [board])
    p0 = pose_from_xyz_yaw(10.0, -2.0, 0.0, 0.0)
    p1 = pose_from_xyz_yaw(10.0, 2.0, 0.0, 0.0)
    actors = ActorPoses([0], [5], p0[None], p1[None])
    sweep = lidar.sweep(*still(), t_end=1.0, actors=actors, effects=IDEAL)
    mine = sweep.instance == 5
    assert mine.sum() > 100
    pts = sweep.xyz[mine].astype(np.float64)
    t = sweep.time[mine]
    # Each point sits on the board's front face where the board was when that point was fired.
    centre_y = -2.0 + 40.0 * (t - 0.9)
    np.testing.assert_allclose(pts[:, 0], 9.9, atol=1e-3)
    assert np.all(np.abs(pts[:, 1] - centre_y) <= 2.0 + 1e-3)
    # The image of the board spans its width plus its motion while it was scanned (clockwise scan
    # against leftward motion: the sweep meets it late, so it looks narrower, exactly by the motion).
    seen_width = pts[:, 1].max() - pts[:, 1].min()
    scan_time = t.max() - t.min()
    assert abs(seen_width - (4.0 - 40.0 * scan_time)) < 0.1
    static = lidar.sweep(*still(), t_end=1.0, actors=ActorPoses([0], [5], p1[None], p1[None]), effects=IDEAL)
    assert abs(np.ptp(static.xyz[static.instance == 5][:, 1]) - 4.0) < 0.1


# -- ground truth --------------------------------------------------------------------------------------------


def point_mesh_distance(points, mesh: LabelledMesh):
    """Exact distance from points (M, 3) to the nearest triangle of a small mesh (brute force)."""
    tri = mesh.vertices[mesh.faces]  # (F, 3, 3)
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    best = np.full(len(points), np.inf)
    for p_chunk_start in range(0, len(points), 512):
        p = points[p_chunk_start : p_chunk_start + 512, None, :]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        d_plane = np.einsum("pfi,fi->pf", p - a, n)
        proj = p - d_plane[..., None] * n
        # barycentric inside test on the projection
        v0, v1, v2 = b - a, c - a, proj - a
        d00, d01, d11 = (v0 * v0).sum(-1), (v0 * v1).sum(-1), (v1 * v1).sum(-1)
        d20, d21 = (v2 * v0).sum(-1), (v2 * v1).sum(-1)
        den = d00 * d11 - d01 * d01
        v = (d11 * d20 - d01 * d21) / den
        w = (d00 * d21 - d01 * d20) / den
        inside = (v >= 0) & (w >= 0) & (v + w <= 1)
        dist = np.where(inside, np.abs(d_plane), np.inf)
        for e0, e1 in ((a, b), (b, c), (c, a)):
            seg = e1 - e0
            s = np.clip(np.einsum("pfi,fi->pf", p - e0, seg) / (seg * seg).sum(-1), 0, 1)
            dist = np.minimum(dist, np.linalg.norm(p - (e0 + s[..., None] * seg), axis=-1))
        best[p_chunk_start : p_chunk_start + 512] = dist.min(axis=1)
    return best


def busy_scene(offsets=None, columns=360):
    spec = small_spec(columns=columns, offsets=offsets)
    car = box_mesh((4.5, 1.8, 1.5), semantic=Semantic.VEHICLE, reflectivity=0.6)
    person = LabelledMesh.concatenate(
        [
            box_mesh((0.3, 0.5, 1.1), (0, 0, -0.3), Semantic.PEDESTRIAN, 0.3),
            box_mesh((0.25, 0.25, 0.3), (0, 0, 0.4), Semantic.PEDESTRIAN, 0.4),
        ]
    )
    lidar = SpinningLidar(spec, room(30.0, 6.0), [car, person])
    rng = np.random.default_rng(3)
    n = 8
    x, y = rng.uniform(-20, 20, n), rng.uniform(-20, 20, n)
    x[np.hypot(x, y) < 4] += 8  # keep clear of the sensor
    yaw = rng.uniform(-np.pi, np.pi, n)
    speed, turn = rng.uniform(0, 15, n), rng.uniform(-1.0, 1.0, n)
    asset = np.arange(n) % 2
    z = np.where(asset == 0, 0.75, 0.85)
    start = pose_from_xyz_yaw(x, y, z, yaw)
    end = pose_from_xyz_yaw(x + 0.1 * speed * np.cos(yaw), y + 0.1 * speed * np.sin(yaw), z, yaw + 0.1 * turn)
    actors = ActorPoses(asset, np.arange(1, n + 1) * 10, start, end)
    s0 = pose_from_xyz_yaw(0.0, 0.0, 1.8, 0.0)
    s1 = pose_from_xyz_yaw(1.2, 0.3, 1.85, 0.15)
    return lidar, actors, s0, s1


def test_every_actor_point_lies_on_its_actor():
    lidar, actors, s0, s1 = busy_scene()
    sweep = lidar.sweep(s0, s1, t_end=3.0, actors=actors, effects=IDEAL)
    seen = np.unique(sweep.instance[sweep.instance > 0])
    assert len(seen) >= 5
    period = lidar.spec.period
    for k, inst in enumerate(actors.instance):
        mine = sweep.instance == inst
        if not mine.any():
            continue
        world = transform_points(sweep.pose, sweep.xyz[mine].astype(np.float64))
        s = (sweep.time[mine] - (3.0 - period)) / period
        pose = interpolate(actors.pose_start[k], actors.pose_end[k], s)
        local = transform_points(invert(pose), world)
        mesh = lidar.assets[actors.asset[k]]
        assert point_mesh_distance(local, mesh).max() < 1e-3
        want = Semantic.VEHICLE if actors.asset[k] == 0 else Semantic.PEDESTRIAN
        assert (sweep.label[mine] == want).all()
    # Velocities: the chord of the material point over the sweep; zero on static surfaces.
    assert np.all(sweep.velocity[sweep.instance == 0] == 0)
    moving = sweep.instance > 0
    assert np.abs(sweep.velocity[moving]).max() > 1.0


@pytest.mark.parametrize("offsets", [None, np.radians([3.0, -1.0, 1.0, -3.0, 2.0, 0.0, -2.0, 0.5, -0.5])])
def test_engine_equals_brute_force_rebuild_per_firing_time(offsets):
    """The reference rebuilds one merged BVH per distinct firing time with every actor at its pose then."""
    lidar, actors, s0, s1 = busy_scene(offsets=offsets, columns=240)
    sweep = lidar.sweep(s0, s1, t_end=3.0, actors=actors, effects=IDEAL)
    origins, dirs = lidar.rays(s0, s1)
    frac = firing_fractions(lidar.spec).reshape(-1)
    ref_range = np.zeros(len(frac), np.float32)
    ref_instance = np.zeros(len(frac), np.int32)
    static = lidar.static.mesh
    for s in np.unique(frac):
        pix = np.flatnonzero(frac == s)
        poses = interpolate(actors.pose_start, actors.pose_end, s)
        meshes = [lidar.assets[a].transformed(p) for a, p in zip(actors.asset, poses, strict=True)]
        owner = np.concatenate(
            [np.zeros(static.num_faces, np.int32)]
            + [np.full(m.num_faces, i) for m, i in zip(meshes, actors.instance, strict=True)]
        )
        caster = RayCaster(LabelledMesh.concatenate([static, *meshes]), origin=lidar.static.origin, threads=1)
        t, prim = caster.cast(origins[pix], dirs[pix])
        ref_range[pix] = np.where(prim >= 0, t, 0)
        ref_instance[pix] = np.where(prim >= 0, owner[prim], 0)
    got_instance = sweep.instance.reshape(-1)
    mismatch = got_instance != ref_instance
    assert mismatch.sum() <= 2, f"{mismatch.sum()} pixels disagree on what they hit"
    same = ~mismatch
    np.testing.assert_allclose(sweep.range.reshape(-1)[same], ref_range[same], atol=1e-3)
    assert (ref_instance > 0).sum() > 100


def test_same_seed_same_bytes_whatever_the_threads():
    lidar, actors, s0, s1 = busy_scene()
    one = SpinningLidar(lidar.spec, lidar.static.mesh, lidar.assets, threads=1)
    a = lidar.sweep(s0, s1, 3.0, actors, rng=7).arrays()
    b = lidar.sweep(s0, s1, 3.0, actors, rng=7).arrays()
    c = one.sweep(s0, s1, 3.0, actors, rng=7).arrays()
    d = lidar.sweep(s0, s1, 3.0, actors, rng=8).arrays()
    for key in a:
        assert np.asarray(a[key]).tobytes() == np.asarray(b[key]).tobytes(), key
        assert np.asarray(a[key]).tobytes() == np.asarray(c[key]).tobytes(), key
    assert a["range"].tobytes() != d["range"].tobytes()


# -- bad input -----------------------------------------------------------------------------------------------


def test_bad_poses_and_actors():
    lidar, _, s0, s1 = busy_scene()
    bad = s0.copy()
    bad[0, 3] = np.nan
    with pytest.raises(ValueError, match="sensor_start holds NaN"):
        lidar.sweep(bad, s1, 1.0)
    with pytest.raises(ValueError, match="4x4"):
        lidar.sweep(s0[:3], s1, 1.0)
    with pytest.raises(ValueError, match="asset index"):
        lidar.sweep(s0, s1, 1.0, ActorPoses([5], [1], s0[None], s0[None]))
    with pytest.raises(ValueError, match="instance ids must be > 0"):
        ActorPoses([0], [0], s0[None], s0[None])
    nan_pose = s0.copy()
    nan_pose[1, 1] = np.nan
    with pytest.raises(ValueError, match="pose_end of actor with instance id 3"):
        ActorPoses([0], [3], s0[None], nan_pose[None])
