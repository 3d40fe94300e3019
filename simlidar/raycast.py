"""Embree ray casting of fixed meshes, from several threads.

The engine keeps one BVH per mesh, each built once: the static world (in coordinates relative
to its own middle) and each actor asset (in its own frame), cast with rays transformed into each
actor's frame ("instancing by ray transform": docs/lidar.md). The casts run in compiled loops that
call Embree directly (``simlidar.embree``) and release the GIL, so a ray batch runs on several
threads, one job each.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import embree
from .mesh import LabelledMesh

__all__ = ["MISS", "RayCaster", "default_threads"]

MISS = np.float32(np.inf)
_EMBREE_FAR = np.float32(1e30)  # tfar of a ray that may go anywhere


def default_threads() -> int:
    """Threads to cast with: the CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


_POOLS: dict[int, ThreadPoolExecutor] = {}


def _pool(threads: int) -> ThreadPoolExecutor:
    if threads not in _POOLS:
        _POOLS[threads] = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="embree")
    return _POOLS[threads]


def _unit_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    n = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return (n / np.where(length > 0, length, 1.0)).astype(np.float32)


# Threads cast interleaved blocks of rays: neighbouring rays cost alike (sky is cheap, ground is not),
# so interleaving balances the threads with one job each.
_BLOCK = 1024


class RayCaster:
    """A fixed triangle mesh in one Embree BVH, built at construction.

    Coordinates handed to :meth:`cast` are *local*: world minus ``origin``. Keeping ``origin``
    near the mesh's middle keeps float32 coordinates small (kilometres of offset cost
    millimetres of range).
    """

    def __init__(self, mesh: LabelledMesh, origin: np.ndarray | None = None, threads: int | None = None):
        self.mesh = mesh
        self.threads = threads or default_threads()
        if origin is None:
            origin = mesh.bounds().mean(axis=0) if mesh.num_faces else np.zeros(3)
        self.origin = np.asarray(origin, dtype=np.float64)
        self.normals = _unit_normals(mesh.vertices, mesh.faces) if mesh.num_faces else np.zeros((0, 3), np.float32)
        self.scene = embree.TriangleScene(mesh.vertices - self.origin, mesh.faces) if mesh.num_faces else None

    def cast_into(self, origins: np.ndarray, directions: np.ndarray, dist: np.ndarray) -> np.ndarray:
        """Cast on the calling thread: ``dist`` (N,) float32 holds each ray's limit on entry and its
        hit distance (``inf`` for a miss) on return; returns the face index (N,) int32, -1 on a miss.
        Arrays must be C-contiguous float32.
        """
        prim = np.full(len(origins), -1, np.int32)
        if self.scene is None:
            dist[:] = MISS
        else:
            rayhit = embree.new_rayhit()
            embree.cast_rays(embree.INTERSECT, self.scene.handle, rayhit, origins, directions, dist, prim, 0, 1, _BLOCK)
        return prim

    def cast(
        self, origins: np.ndarray, directions: np.ndarray, tfar: np.ndarray | float = _EMBREE_FAR
    ) -> tuple[np.ndarray, np.ndarray]:
        """Nearest hits of rays (N, 3) float32 (unit directions, local coordinates).

        Returns distance (N,) float32 (``inf`` for a miss) and primitive (face) index (N,) int32
        (-1 for a miss). ``tfar`` bounds the search per ray.
        """
        n = len(origins)
        far = np.empty(n, np.float32)
        far[:] = tfar
        prim = np.full(n, -1, np.int32)
        if self.scene is None:
            far[:] = MISS
            return far, prim
        origins = np.ascontiguousarray(origins, dtype=np.float32)
        directions = np.ascontiguousarray(directions, dtype=np.float32)
        threads = min(self.threads, max(1, n // _BLOCK))

        def job(first: int) -> None:
            embree.cast_rays(
                embree.INTERSECT, self.scene.handle, embree.new_rayhit(), origins, directions, far, prim,
                first, threads, _BLOCK,
            )  # fmt: skip

        if threads == 1:
            job(0)
        else:
            for future in [_pool(threads).submit(job, first) for first in range(threads)]:
                future.result()
        return far, prim
