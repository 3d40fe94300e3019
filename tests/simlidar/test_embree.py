"""The direct Embree binding: it agrees with embreex's own API, refuses bad meshes, and its thread helpers work."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh
from numba import njit

from simlidar import _atomics, embree
from simlidar.assets import make_asset
from simlidar.raycast import RayCaster


def _rays(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    angle = rng.uniform(0, 2 * np.pi, n)
    origins = np.stack([6 * np.cos(angle), 6 * np.sin(angle), rng.uniform(-0.5, 2.0, n)], axis=1)
    targets = rng.uniform(-1.5, 1.5, (n, 3))
    d = targets - origins
    return origins.astype(np.float32), (d / np.linalg.norm(d, axis=1, keepdims=True)).astype(np.float32)


def test_direct_casts_agree_with_embreex():
    mesh = make_asset("car", 4.6, 1.9, 1.5).mesh
    origins, dirs = _rays(20000)
    ref = rtcore_scene.EmbreeScene()
    TriangleMesh(ref, mesh.vertices.astype(np.float32), mesh.faces.astype(np.int32))
    want = ref.run(origins, dirs, output=1)
    scene = embree.TriangleScene(mesh.vertices, mesh.faces)
    dist = np.full(len(origins), 1e30, np.float32)
    prim = np.empty(len(origins), np.int32)
    embree.cast_rays(embree.INTERSECT, scene.handle, embree.new_rayhit(), origins, dirs, dist, prim, 0, 1, 4096)
    hit = want["primID"] >= 0
    assert 0.3 < hit.mean() < 0.95
    np.testing.assert_array_equal(prim, np.where(hit, want["primID"], -1))
    # The same triangles are hit, at the same distance to float32 rounding (a few ulps, 20 µm at
    # most): our BVH is built at high quality, whose triangle layout rounds differently.
    np.testing.assert_allclose(dist[hit], want["tfar"][hit], rtol=0, atol=2e-5)
    assert np.median(np.abs(dist[hit] - want["tfar"][hit])) == 0
    assert np.isinf(dist[~hit]).all()


def test_limits_and_threads():
    mesh = make_asset("truck", 7.1, 2.4, 2.4).mesh
    origins, dirs = _rays(10000, seed=1)
    one = RayCaster(mesh, origin=np.zeros(3), threads=1)
    two = RayCaster(mesh, origin=np.zeros(3), threads=2)
    t1, p1 = one.cast(origins, dirs)
    t2, p2 = two.cast(origins, dirs)
    assert t1.tobytes() == t2.tobytes() and p1.tobytes() == p2.tobytes()
    # a limit shorter than the hit turns it into a miss; a longer one keeps it
    near = np.where(p1 >= 0, t1 * 0.99, 1.0).astype(np.float32)
    t3, p3 = two.cast(origins, dirs, near)
    assert (p3 < 0).all() and np.isinf(t3).all()
    _, p4 = two.cast(origins, dirs, np.where(p1 >= 0, t1 * 1.01, 1e30).astype(np.float32))
    np.testing.assert_array_equal(p4, p1)
    # cast_into: the limits are read and overwritten in place
    dist = np.full(len(origins), 1e30, np.float32)
    np.testing.assert_array_equal(one.cast_into(origins, dirs, dist), p1)
    np.testing.assert_array_equal(dist, t1)


def test_rayhit_scratch_is_aligned():
    for _ in range(8):
        assert embree.new_rayhit().ctypes.data % 16 == 0


@pytest.mark.parametrize(
    ("vertices", "faces", "message"),
    [
        (np.zeros((3, 3)), np.zeros((0, 3), int), "at least one triangle"),
        (np.zeros((3, 3)), np.array([[0, 1, 3]]), r"face indices must lie in \[0, 3\)"),
        (np.array([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]]), np.array([[0, 1, 2]]), "NaN"),
        (np.zeros((3, 2)), np.array([[0, 1, 2]]), r"\(V, 3\) vertices"),
    ],
)
def test_bad_meshes_are_refused(vertices, faces, message):
    with pytest.raises(ValueError, match=message):
        embree.TriangleScene(vertices, faces)


@njit(nogil=True)
def _take_all(counters, taken, mark, done):
    while True:
        i = _atomics.claim(counters, 0)
        if i >= taken.size:
            return
        taken[i] = mark
        _atomics.publish(done, i)


def test_atomic_claims_split_work_without_overlap():
    n = 200000
    counters = np.zeros(1, np.int64)
    taken = np.zeros(n, np.int64)
    done = np.zeros(n, np.int64)
    with ThreadPoolExecutor(2) as pool:
        for f in [pool.submit(_take_all, counters, taken, mark, done) for mark in (1, 2)]:
            f.result()
    assert set(np.unique(taken)) <= {1, 2} and (taken > 0).all()
    assert counters[0] >= n and done.all()
    assert _atomics_check(done)


@njit
def _atomics_check(done):
    ok = True
    for i in range(done.size):
        ok = ok and _atomics.is_published(done, i)
    done[0] = 0
    return ok and not _atomics.is_published(done, 0)
