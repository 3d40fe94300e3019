"""Embree ray casting of fixed meshes, from several threads.

The engine keeps one BVH per mesh, each built once: the static world (in coordinates relative
to its own middle) and each actor asset (in its own frame), cast with rays transformed into each
actor's frame ("instancing by ray transform", DESIGN.md). The casts run in compiled loops that
call Embree directly (``simlidar.embree``) and release the GIL, so a ray batch split into chunks
runs on several threads.
"""

from __future__ import annotations

import itertools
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


CHUNKS_PER_THREAD = 8  # rays differ in cost (sky is cheap, ground is not): small jobs balance threads


def _chunks(n: int, threads: int, minimum: int = 4096) -> list[tuple[int, int]]:
    """Contiguous ranges splitting n items into jobs for ``threads`` workers."""
    parts = 1 if threads == 1 else threads * CHUNKS_PER_THREAD
    bounds = np.linspace(0, n, max(1, min(parts, n // minimum)) + 1).astype(int)
    return list(itertools.pairwise(bounds))


def _run_all(jobs: list, threads: int) -> None:
    if len(jobs) == 1 or threads == 1:
        for job in jobs:
            job()
        return
    for f in [_pool(threads).submit(job) for job in jobs]:
        f.result()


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

    def _run(self, origins, directions, far, prim, a: int, b: int) -> None:
        embree.cast_rays(embree.INTERSECT, self.scene.handle, embree.new_rayhit(), origins, directions, far, prim, a, b)

    def jobs(self, origins, directions, far, prim, a: int = 0, b: int | None = None) -> list:
        """Casting work for rays [a, b) as thread jobs, filling ``far`` (limits in, distances or ``inf``
        out, as :meth:`cast_into`) and ``prim`` in place."""
        b = len(origins) if b is None else b
        if self.scene is None:
            return []
        return [
            lambda lo=a + lo, hi=a + hi: self._run(origins, directions, far, prim, lo, hi)
            for lo, hi in _chunks(b - a, self.threads)
        ]

    def cast_into(self, origins: np.ndarray, directions: np.ndarray, dist: np.ndarray) -> np.ndarray:
        """Cast on the calling thread: ``dist`` (N,) float32 holds each ray's limit on entry and its
        hit distance (``inf`` for a miss) on return; returns the face index (N,) int32, -1 on a miss.
        Arrays must be C-contiguous float32.
        """
        prim = np.full(len(origins), -1, np.int32)
        if self.scene is None:
            dist[:] = MISS
        else:
            self._run(origins, directions, dist, prim, 0, len(origins))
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
        _run_all(self.jobs(origins, directions, far, prim), self.threads)
        return far, prim
