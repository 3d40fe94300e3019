"""Every frame of a training dataset decoded once, into memory-mapped arrays that any number of loader
workers and DDP ranks share through the page cache.

A training window is K + 1 = 5 consecutive frames and a shuffled epoch visits each frame in five windows,
at random times: read through the dataset reader, each frame would be decompressed five times an epoch.
The cache holds what the model's pipeline reads of a frame (its points as the range image's xyz,
intensity and valid, the pose, every label) uncompressed; a window is then five memory copies.

Layout of ``ROOT/<manifest sha256[:16]>-v2/`` (``.npy`` files, ``np.load(mmap_mode="r")``; F frames,
L labelled actors and G signalised links over all frames, H x W the sensor's image; dtypes as the
dataset's frame schema):

    meta.json                   cache version, dataset path and manifest checksum, F, L, H, W
    xyz (F, H, W, 3) float32    intensity (F, H, W) float32    valid (F, H, W) bool
    ego_pose (F, 4, 4) float64  timestamp (F,) float64         sequence (F,) int64
    offset (F + 1,) int64       frame k's actors are rows offset[k] : offset[k + 1] of:
    one file per label of ``simlidar.dataset.LABEL_NAMES``: boxes (L, 7), classes (L,), types (L,),
    track_ids (L,), ..., future (L, 30, 2), future_valid (L, 30), past (L, 5, 2), past_valid (L, 5)
    signal_offset (F + 1,) int64   frame k's signalised links are rows signal_offset[k] : signal_offset[k + 1]
    of the per-link labels (``SIGNAL_NAMES``): signal_xyz (G, 3), signal_state (G,), ...

A cache is written to a temporary directory and renamed into place: a killed build leaves nothing that
could be mistaken for a cache. It is keyed by the dataset's manifest checksum, so a regenerated dataset
gets a new one.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

import simlidar.dataset
from simlidar.dataset import LABEL_NAMES, SIGNAL_NAMES, FrameLabels

from ..data.contract import FrameArrays, SweepArrays, SweepLike

__all__ = ["CACHE_VERSION", "FrameCache", "default_cache_root"]

CACHE_VERSION = 3  # 2: every label of the schema (1 lacked types, actor_ids and past_valid); 3: the signals
_SWEEP = tuple(SweepLike.__annotations__)  # what the model reads of a sweep: xyz, valid, intensity


def default_cache_root() -> Path:
    """``$MVFUSENET_CACHE``, else ``~/.cache/mvfusenet/frames``."""
    env = os.environ.get("MVFUSENET_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "mvfusenet" / "frames"


def _key(dataset) -> str:
    return hashlib.sha256((Path(dataset.path) / "manifest.json").read_bytes()).hexdigest()


class _Reader:
    """Picklable frame reader for the loader workers that fill a cache."""

    def __init__(self, path: str):
        self.path = path
        self._ds = None

    def __call__(self, index: int) -> dict[str, np.ndarray]:
        if self._ds is None:
            self._ds = simlidar.dataset.open(self.path)
        return self._ds.read(index, _SWEEP)


class FrameCache(Sequence[FrameArrays]):
    """The frames of one dataset (``FrameLike``, in dataset order), from a cache directory."""

    def __init__(self, directory: Path, maps: dict[int, object], level: np.ndarray | None = None):
        self.directory = Path(directory)
        # the dataset's level <- sensor (its labels' frame), a function of the manifest the cache is keyed by
        self.level = np.eye(4) if level is None else np.asarray(level, dtype=np.float64)
        self.meta = json.loads((self.directory / "meta.json").read_text(encoding="utf-8"))
        self._a = {p.stem: np.load(p, mmap_mode="r") for p in self.directory.glob("*.npy")}
        self._maps = maps

    @classmethod
    def open_or_build(
        cls, dataset, root: str | Path | None = None, workers: int = 0, progress: Callable[[int], None] | None = None
    ) -> FrameCache:
        """The cache of ``dataset`` (a ``simlidar.dataset.Dataset``) under ``root``, built first if absent.

        ``workers`` loader processes read the sweeps (0: this process); ``progress(n)`` is called as
        frames are done."""
        root = Path(root) if root is not None else default_cache_root()
        key = _key(dataset)
        final = root / f"{key[:16]}-v{CACHE_VERSION}"
        maps = {s: dataset.map(s) for s in range(dataset.num_sequences)}
        if (final / "meta.json").is_file():
            cache = cls(final, maps, dataset.level)
            if cache.meta.get("manifest_sha256") == key and cache.meta.get("version") == CACHE_VERSION:
                return cache
        root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=final.name + ".tmp-", dir=root))
        try:
            cls._build(dataset, tmp, key, workers, progress)
            try:
                os.rename(tmp, final)
            except OSError:  # another process finished the same cache first (or a stale one is there)
                if not (final / "meta.json").is_file():
                    shutil.rmtree(final, ignore_errors=True)
                    os.rename(tmp, final)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        return cls(final, maps, dataset.level)

    @staticmethod
    def _build(dataset, out: Path, key: str, workers: int, progress) -> None:
        import torch

        n = len(dataset)
        h, w = dataset.sensor.rows, dataset.sensor.columns
        labels = [dataset.labels(i) for i in range(n)]
        counts = np.array([len(lab) for lab in labels], dtype=np.int64)
        offset = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        links = np.array([len(lab.signal_state) for lab in labels], dtype=np.int64)
        signal_offset = np.concatenate([[0], np.cumsum(links)]).astype(np.int64)

        def save(name: str, array: np.ndarray) -> None:
            np.save(out / f"{name}.npy", np.ascontiguousarray(array), allow_pickle=False)

        save("offset", offset)
        save("signal_offset", signal_offset)
        save("ego_pose", np.stack([lab.ego_pose for lab in labels]) if n else np.zeros((0, 4, 4)))
        save("timestamp", np.array([lab.timestamp for lab in labels], dtype=np.float64))
        save("sequence", np.array([lab.sequence for lab in labels], dtype=np.int64))
        none = FrameLabels.empty().arrays()  # the right dtype and trailing shape when there is no frame
        for name in LABEL_NAMES:
            save(name, np.concatenate([none[name], *(getattr(lab, name) for lab in labels)]))
        arrays = {}
        for name in _SWEEP:
            spec = simlidar.dataset.spec(name)
            shape, dtype = (n, *spec.expected_shape(h, w, None)), spec.dtype
            arrays[name] = np.lib.format.open_memmap(out / f"{name}.npy", mode="w+", dtype=dtype, shape=shape)
        loader = torch.utils.data.DataLoader(
            range(n), batch_size=None, num_workers=workers, collate_fn=_Reader(str(dataset.path))
        )
        for i, frame in enumerate(loader):
            for name in _SWEEP:
                arrays[name][i] = frame[name]
            if progress is not None:
                progress(1)
        for a in arrays.values():
            a.flush()
        del arrays
        meta = {
            "version": CACHE_VERSION, "dataset": str(dataset.path), "manifest_sha256": key,
            "frames": n, "actors": int(offset[-1]), "rows": h, "columns": w,
        }  # fmt: skip
        (out / "meta.json").write_text(json.dumps(meta, indent=1), encoding="utf-8")

    def __len__(self) -> int:
        return int(self.meta["frames"])

    def timestamps(self) -> np.ndarray:
        """(F,) float64, read from the cache alone."""
        return np.asarray(self._a["timestamp"])

    def __getitem__(self, index: int) -> FrameArrays:
        n = len(self)
        if not -n <= index < n:
            raise IndexError(f"frame {index} out of range for {n} frames")
        k = int(index) % n
        a = self._a
        rows = {"N": slice(int(a["offset"][k]), int(a["offset"][k + 1]))}
        rows["S"] = slice(int(a["signal_offset"][k]), int(a["signal_offset"][k + 1]))
        valid = np.array(a["valid"][k])
        sweep = SweepArrays(xyz=np.array(a["xyz"][k]), valid=valid, intensity=np.array(a["intensity"][k]))
        labels = FrameLabels(
            **{name: np.array(a[name][rows["S" if name in SIGNAL_NAMES else "N"]]) for name in LABEL_NAMES}
        )
        return FrameArrays(
            sweep=sweep,
            ego_pose=np.array(a["ego_pose"][k]),
            timestamp=float(a["timestamp"][k]),
            labels=labels,
            map=self._maps[int(a["sequence"][k])],
            level=self.level,
        )
