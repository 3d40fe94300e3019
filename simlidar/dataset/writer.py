"""Writing v2 shards from frames as the reader gives them (``generate`` and ``upgrade`` both write through this)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..io import atomic_write
from ..sensor import LidarSpec
from .points import beam_geometry, decode_points, encode_points
from .shardfile import ShardWriter

__all__ = ["FrameShardWriter"]


class FrameShardWriter:
    """A v2 shard being written: a temporary file renamed into place by :meth:`commit`.

    Frames come as the reader gives them (``FRAME_ARRAYS``) plus ``sensor_motion``; they are stored
    as ``STORED_ARRAYS[2]``: ``valid`` dropped (it is range > 0), ``xyz`` as points codes, checked
    to decode to the same bits before they are written.
    """

    def __init__(self, path: Path, spec: LidarSpec):
        self._path = Path(path)
        self._dirs, self._u = beam_geometry(spec)
        self._ctx = atomic_write(self._path)
        self._shard = ShardWriter(self._ctx.__enter__())

    def add(self, arrays: dict[str, np.ndarray]) -> None:
        stored = dict(arrays)
        xyz, valid, rng, motion = stored.pop("xyz"), stored.pop("valid"), stored["range"], stored["sensor_motion"]
        if not np.array_equal(valid, rng > 0):
            raise ValueError(f"{self._path}: valid is not range > 0; v2 cannot store this sweep")
        stored["points"] = encode_points(xyz, rng, self._dirs, self._u, motion)
        back = decode_points(stored["points"], rng, self._dirs, self._u, motion)
        if not np.array_equal(back.view(np.uint32), np.ascontiguousarray(xyz, np.float32).view(np.uint32)):
            raise AssertionError(f"{self._path}: the points do not decode to themselves")
        self._shard.add_frame(stored)

    def commit(self) -> None:
        self._shard.close()
        self._ctx.__exit__(None, None, None)

    def abort(self) -> None:
        """Drop the temporary file (the shard stays absent)."""
        try:
            self._ctx.__exit__(RuntimeError, RuntimeError("aborted"), None)
        except RuntimeError:
            pass
