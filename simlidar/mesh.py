"""Triangle meshes with per-face ground truth: the contract between world/asset builders and the ray caster."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .classes import Semantic
from .errors import InputError

__all__ = ["LabelledMesh", "load_mesh_file"]


@dataclass(frozen=True)
class LabelledMesh:
    """A triangle soup whose every face knows what it is.

    vertices:     (V, 3) float64, metres, in the mesh's own frame.
    faces:        (F, 3) int32 indices into ``vertices``.
    semantic:     (F,) uint8, a :class:`~simlidar.classes.Semantic` per face.
    reflectivity: (F,) float32 in [0, 1], Lambertian albedo at the LiDAR's wavelength.
    """

    vertices: np.ndarray
    faces: np.ndarray
    semantic: np.ndarray
    reflectivity: np.ndarray

    def __post_init__(self) -> None:
        v = np.ascontiguousarray(self.vertices, dtype=np.float64)
        f = np.ascontiguousarray(self.faces, dtype=np.int32)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"vertices must be (V, 3), got {v.shape}")
        if f.ndim != 2 or f.shape[1] != 3:
            raise ValueError(f"faces must be (F, 3), got {f.shape}")
        if f.size and (f.min() < 0 or f.max() >= len(v)):
            raise ValueError(f"faces index vertices outside [0, {len(v)})")
        if not np.all(np.isfinite(v)):
            raise ValueError("vertices contain NaN or infinity")
        sem = np.broadcast_to(np.asarray(self.semantic, dtype=np.uint8), (len(f),)).copy()
        refl = np.broadcast_to(np.asarray(self.reflectivity, dtype=np.float32), (len(f),)).copy()
        if refl.size and (refl.min() < 0 or refl.max() > 1):
            raise ValueError("reflectivity must lie in [0, 1]")
        for name, value in (("vertices", v), ("faces", f), ("semantic", sem), ("reflectivity", refl)):
            object.__setattr__(self, name, value)

    @property
    def num_faces(self) -> int:
        return len(self.faces)

    @classmethod
    def from_trimesh(cls, mesh, semantic: Semantic | int | np.ndarray, reflectivity: float | np.ndarray):
        """From a ``trimesh.Trimesh``; ``semantic`` and ``reflectivity`` are per face or one for all."""
        return cls(np.asarray(mesh.vertices), np.asarray(mesh.faces), semantic, reflectivity)

    @classmethod
    def concatenate(cls, meshes: Iterable[LabelledMesh]) -> LabelledMesh:
        meshes = list(meshes)
        if not meshes:
            return cls(np.zeros((0, 3)), np.zeros((0, 3), np.int32), np.zeros(0, np.uint8), np.zeros(0, np.float32))
        offsets = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
        return cls(
            np.concatenate([m.vertices for m in meshes]),
            np.concatenate([m.faces + o for m, o in zip(meshes, offsets, strict=True)]),
            np.concatenate([m.semantic for m in meshes]),
            np.concatenate([m.reflectivity for m in meshes]),
        )

    def transformed(self, pose: np.ndarray) -> LabelledMesh:
        """The same mesh with its vertices moved by a 4x4 pose."""
        pose = np.asarray(pose, dtype=np.float64)
        return LabelledMesh(self.vertices @ pose[:3, :3].T + pose[:3, 3], self.faces, self.semantic, self.reflectivity)

    def bounds(self) -> np.ndarray:
        """Axis-aligned bounds (2, 3): min and max corner."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])


def load_mesh_file(path: str | Path, semantic: Semantic = Semantic.OTHER, reflectivity: float = 0.5) -> LabelledMesh:
    """Any mesh file trimesh reads (OBJ, PLY, GLB, STL, ...), all geometry flattened into one mesh.

    Raises ``FileNotFoundError`` or ``ValueError`` naming the file when it is missing, unreadable
    or holds no triangles.
    """
    import trimesh

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"mesh file not found: {path}")
    try:
        loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds; the user needs the file name and the reason
        raise InputError(f"cannot read mesh file {path}: {exc}") from exc
    faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))))
    if faces.ndim != 2 or len(faces) == 0:
        raise InputError(f"mesh file {path} holds no triangles")
    return LabelledMesh.from_trimesh(loaded, semantic, reflectivity)
