"""Built assets on disk, so that a new process (one per sequence, one per environment) loads them.

Building an actor mesh takes about 8 ms; a sequence shows a hundred or so, which made asset
building a second of every sequence's start. An entry is a plain ``.npz`` (written atomically,
never pickled) keyed by the request (kind, size in quanta, variant, phase) and by a digest of the
asset builders' own source: any change to how assets are built misses the old entries.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..io import read_npz, write_npz_atomic
from ..mesh import LabelledMesh

__all__ = ["AssetStore", "builder_digest"]

_KEYS = ("vertices", "faces", "semantic", "reflectivity", "name", "size")


@lru_cache(maxsize=1)
def builder_digest() -> str:
    """sha256 over the source of everything that shapes an asset (simlidar/assets/*.py and mesh.py)."""
    here = Path(__file__).parent
    h = hashlib.sha256()
    for path in [*sorted(here.glob("*.py")), here.parent / "mesh.py"]:
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


class AssetStore:
    """``get(key)`` / ``put(key, asset)`` of assets under ``cache_dir/assets-<builder digest>/``."""

    def __init__(self, cache_dir: str | Path):
        self.root = Path(cache_dir) / f"assets-{builder_digest()[:16]}"

    def _path(self, key: tuple) -> Path:
        kind, steps, variant, phase = key
        return self.root / f"{kind}-{'x'.join(map(str, steps))}-v{variant}-p{phase}.npz"

    def get(self, key: tuple) -> tuple[str, tuple[float, float, float], LabelledMesh] | None:
        """(name, size, mesh) of a stored asset, or None (missing, unreadable or damaged: rebuilt)."""
        arrays = read_npz(self._path(key), _KEYS)
        if arrays is None:
            return None
        try:
            mesh = LabelledMesh(arrays["vertices"], arrays["faces"], arrays["semantic"], arrays["reflectivity"])
            size = tuple(float(v) for v in arrays["size"])
            return str(arrays["name"]), (size[0], size[1], size[2]), mesh
        except (ValueError, TypeError, IndexError):
            return None

    def put(self, key: tuple, name: str, size: tuple[float, float, float], mesh: LabelledMesh) -> None:
        write_npz_atomic(
            self._path(key),
            {
                "vertices": mesh.vertices,
                "faces": mesh.faces,
                "semantic": mesh.semantic,
                "reflectivity": mesh.reflectivity,
                "name": np.array(name),
                "size": np.array(size, np.float64),
            },
        )
