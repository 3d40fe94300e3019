"""Shards of format v2: one file of Blosc2-compressed arrays, frame by frame, with an index at its end.

    b"SLIDARv2"                      magic
    chunk, chunk, ...                one Blosc2 chunk per array of each frame (LZ4 level 9, byte shuffle)
    footer                           JSON: {"frames": [{name: [offset, length, dtype, shape], ...}, ...]}
    uint64 little-endian             the footer's length in bytes
    b"SLIDARv2"                      magic again: a shard cut short is told from a whole one

Why this and not a zip of .npy (v1), Zarr v3 or Blosc2's own stores: measured on one os1-64 shard,
one thread, in docs/dataset-format.md. A Blosc2 chunk carries its own sizes and codec; the index
names each array's dtype and shape, so nothing is ever unpickled. Chunks are written as they come
(a shard never sits in memory) and the same arrays give the same bytes: compression uses one
thread and fixed parameters, the index is sorted JSON.
"""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path
from typing import BinaryIO

import blosc2
import numpy as np

from ..errors import InputError

__all__ = ["MAGIC", "ShardError", "ShardReader", "ShardWriter"]

MAGIC = b"SLIDARv2"
_TAIL = struct.Struct("<Q8s")
# LZ4 after a byte shuffle: reading is the hot path (training reads every frame many times), and LZ4
# decompresses v2's arrays 2.3x faster than zstd level 1 for 19 % more bytes (docs/dataset-format.md).
_CPARAMS = {"codec": blosc2.Codec.LZ4, "clevel": 9, "filters": [blosc2.Filter.SHUFFLE], "filters_meta": [0]}


class ShardError(InputError):
    """A shard file that is not whole or not a v2 shard; the message names the file."""


def _typesize(dtype: np.dtype) -> int:
    # Blosc2's shuffle works on items of at most 255 bytes; a unicode string shuffles by its UCS-4 code units.
    return 4 if dtype.kind == "U" else max(1, min(dtype.itemsize, 255))


class ShardWriter:
    """Append frames (dicts of arrays) to an open binary file; :meth:`close` writes the index."""

    def __init__(self, file: BinaryIO):
        self._file = file
        self._file.write(MAGIC)
        self._offset = len(MAGIC)
        self._frames: list[dict[str, list]] = []

    def add_frame(self, arrays: dict[str, np.ndarray]) -> None:
        entry: dict[str, list] = {}
        for name in sorted(arrays):
            a = np.asarray(arrays[name])  # (tobytes is C order; ascontiguousarray would make 0-d arrays 1-d)
            if a.dtype.hasobject:
                raise TypeError(f"{name}: object arrays cannot be stored without pickling")
            data = b""
            if a.nbytes:
                data = blosc2.compress2(a.tobytes(), typesize=_typesize(a.dtype), nthreads=1, **_CPARAMS)
                self._file.write(data)
            entry[name] = [self._offset, len(data), a.dtype.str, list(a.shape)]
            self._offset += len(data)
        self._frames.append(entry)

    def close(self) -> None:
        footer = json.dumps({"frames": self._frames}, sort_keys=True, separators=(",", ":")).encode()
        self._file.write(footer)
        self._file.write(_TAIL.pack(len(footer), MAGIC))


class ShardReader:
    """The frames of one v2 shard: ``reader.read(slot, names)`` decompresses only those arrays.

    Reads with ``os.pread``, which moves no shared file offset: a forked process may read through
    the same reader.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._fd = os.open(self.path, os.O_RDONLY)
        try:
            self._frames = self._index()
        except BaseException:
            self.close()
            raise

    def _index(self) -> list[dict[str, list]]:
        size = os.fstat(self._fd).st_size
        head = os.pread(self._fd, len(MAGIC), 0)
        if size < len(MAGIC) + _TAIL.size or head != MAGIC:
            raise ShardError(f"{self.path}: not a simlidar v2 shard")
        length, magic = _TAIL.unpack(os.pread(self._fd, _TAIL.size, size - _TAIL.size))
        if magic != MAGIC or length > size - len(MAGIC) - _TAIL.size:
            raise ShardError(f"{self.path}: cut short (no index at its end)")
        try:
            frames = json.loads(os.pread(self._fd, length, size - _TAIL.size - length))["frames"]
        except (ValueError, KeyError, TypeError) as exc:
            raise ShardError(f"{self.path}: damaged index ({exc})") from None
        return frames

    def __len__(self) -> int:
        return len(self._frames)

    def names(self, slot: int) -> list[str]:
        return list(self._frames[slot])

    def read(self, slot: int, names) -> dict[str, np.ndarray]:
        """Arrays ``names`` of the shard's frame ``slot``, each a new writable array."""
        entry = self._frames[slot]
        out = {}
        for name in names:
            try:
                offset, length, dtype, shape = entry[name]
            except KeyError:
                raise KeyError(name) from None
            dt = np.dtype(dtype)
            if dt.hasobject:
                raise ShardError(f"{self.path}: {name} is an object array (it would need unpickling)")
            array = np.empty(tuple(shape), dt)
            if array.nbytes:
                chunk = os.pread(self._fd, length, offset)
                if len(chunk) != length:
                    raise ShardError(f"{self.path}: {name} of frame {slot} is cut short")
                try:
                    held = blosc2.get_cbuffer_sizes(chunk)[0]
                except Exception as exc:  # not a Blosc2 chunk header
                    raise ShardError(f"{self.path}: {name} of frame {slot} is damaged ({exc})") from None
                if held != array.nbytes:
                    raise ShardError(f"{self.path}: {name} of frame {slot} holds {held} bytes, not {array.nbytes}")
                blosc2.decompress2(chunk, dst=array.reshape(-1).view(np.uint8), nthreads=1)
            out[name] = array
        return out

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1

    def __del__(self) -> None:
        if getattr(self, "_fd", -1) >= 0:
            self.close()

    def __enter__(self) -> ShardReader:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
