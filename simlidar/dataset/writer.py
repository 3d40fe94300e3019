"""Writing shards (format v3, v2's container) from frames as the reader gives them (``generate`` and
``upgrade`` both write through this)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np

from ..io import atomic_write
from ..schema import BY_NAME, EGO_BODY, SECOND_RETURN, SECOND_RETURN_WRITTEN, WRITER_ARRAYS, frame_size, signal_count
from ..sensor import LidarSpec
from .format import FORMAT_VERSION, STORED_ARRAYS
from .points import beam_geometry, encode_points
from .reader import Beams, frame_arrays
from .shardfile import ShardWriter

__all__ = ["ENCODINGS", "FrameShardWriter", "frame_problems"]

# How each codec array of the schema is made from a frame's arrays.
ENCODINGS: dict[str, Callable[[dict[str, np.ndarray], Beams], np.ndarray]] = {
    "points": lambda a, beams: encode_points(a["xyz"], a["range"], *beams, a["sensor_motion"]),
    "points2": lambda a, beams: encode_points(a["xyz2"], a["range2"], *beams, a["sensor_motion"]),
}


def _written(second: bool, body: bool) -> dict:
    extra = (SECOND_RETURN_WRITTEN if second else ()) + (EGO_BODY if body else ())
    return {a.name: a for a in WRITER_ARRAYS + extra}


def frame_problems(
    arrays: dict[str, np.ndarray], h: int, w: int, second: bool = False, body: bool = False
) -> list[str]:
    """What keeps ``arrays`` from being a frame a writer takes (``schema.WRITER_ARRAYS``, with ``second``
    (a dual-return sensor) ``schema.SECOND_RETURN_WRITTEN`` too, with ``body`` (the ego's body on)
    ``schema.EGO_BODY`` too: every name present, no other, each of its dtype and shape for H x W pixels,
    the frame's N actors and S signalised links), each naming the array; [] for a good frame."""
    written = _written(second, body)
    missing = [name for name in written if name not in arrays]
    unknown = sorted(name for name in arrays if name not in written)
    out = [f"missing frame array {name!r}" for name in missing]
    out += [
        f"unknown frame array {name!r}" + (" (the writer makes it)" if name in BY_NAME else " (not in simlidar.schema)")
        for name in unknown
    ]
    n, s = frame_size(arrays), signal_count(arrays)
    out += [
        f"frame array {name!r}: {why}"
        for name, spec in written.items()
        if name in arrays and (why := spec.check(arrays[name], h, w, n, s))
    ]
    return out


class FrameShardWriter:
    """A v2 shard being written: a temporary file renamed into place by :meth:`commit`.

    Frames come as ``schema.WRITER_ARRAYS`` (what the reader gives plus ``sensor_motion``); they are
    stored as ``STORED_ARRAYS[2]``: what v2 derives dropped, its codecs made (``ENCODINGS``), and each
    derived array checked to come back bit for bit before anything is written. A dual-return sensor's
    frames carry the second return (``schema.SECOND_RETURN``) too, stored the same way; no other's do;
    and a sensor with the ego's body on, its self-returns (``schema.EGO_BODY``).
    """

    def __init__(self, path: Path, spec: LidarSpec):
        self._path = Path(path)
        self._shape = spec.shape
        self._second = spec.returns == "dual"
        self._body = spec.ego_body != "off"
        extra = (SECOND_RETURN if self._second else ()) + (EGO_BODY if self._body else ())
        self._stored = STORED_ARRAYS[FORMAT_VERSION] + tuple(
            a for a in extra if a.storage_in(FORMAT_VERSION).kind == "stored"
        )
        self._lost = [
            s for s in _written(self._second, self._body).values() if s.storage_in(FORMAT_VERSION).kind != "stored"
        ]
        self._beams = beam_geometry(spec)
        self._ctx = atomic_write(self._path)
        self._shard = ShardWriter(self._ctx.__enter__())

    def add(self, arrays: dict[str, np.ndarray]) -> None:
        """Append one frame; a ValueError naming the array, with nothing written, for a frame that is not one."""
        if problems := frame_problems(arrays, *self._shape, second=self._second, body=self._body):
            raise ValueError(f"{self._path}: {'; '.join(problems)}")
        a = {name: np.asarray(value) for name, value in arrays.items()}
        stored = {}
        for spec in self._stored:
            stored[spec.name] = ENCODINGS[spec.name](a, self._beams) if spec.stage == "codec" else a[spec.name]
        lost = self._lost
        back = frame_arrays(stored, lost, FORMAT_VERSION, self._beams)
        for spec in lost:
            if not _same_bits(back[spec.name], a[spec.name]):
                raise ValueError(
                    f"{self._path}: {spec.name} does not come back from what v{FORMAT_VERSION} stores "
                    f"({spec.storage_in(FORMAT_VERSION)}); v{FORMAT_VERSION} cannot store this frame"
                )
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


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """The same dtype, shape and bytes (so -0.0 is not 0.0 and a NaN equals itself)."""
    return a.dtype == b.dtype and a.shape == b.shape and np.ascontiguousarray(a).tobytes() == b.tobytes()
