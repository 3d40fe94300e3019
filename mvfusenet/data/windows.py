"""A torch ``Dataset`` of K + 1-frame windows over a sequence of frames (e.g. the dataset reader's)."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence

import numpy as np
import torch

from ..config import MVFuseNetConfig
from .augment import random_transform
from .build import build_sample, check_elevation
from .contract import FrameLike
from .sample import Sample

__all__ = ["WindowDataset"]


class WindowDataset(torch.utils.data.Dataset):
    """Windows frames[i : i + S] whose consecutive timestamps are one sweep period apart (within half a
    period); windows across a gap (a new sequence, a dropped frame) are skipped.

    With ``augment``, sample ``k`` of epoch ``e`` is augmented by ``random_transform`` drawn from
    ``numpy.random.default_rng([seed, e, k])``: reproducible, and independent of worker scheduling. The
    key may be ``k`` (epoch ``self.epoch``) or ``(e, k)``: loader workers hold copies of the dataset, so
    a sampler that names the epoch in the key needs no ``set_epoch`` to reach them.

    The last ``2 S`` frames read are kept, so windows taken in order read each frame once.
    """

    def __init__(
        self,
        frames: Sequence[FrameLike],
        elevation,
        config: MVFuseNetConfig,
        augment: bool = False,
        seed: int = 0,
    ) -> None:
        self.frames = frames
        self.config = config
        self.elevation = check_elevation(elevation, config.rv.height)
        self.augment = augment
        self.seed = seed
        self.epoch = 0
        self._recent: OrderedDict[int, FrameLike] = OrderedDict()
        s = config.num_sweeps
        # The dataset reader gives the timestamps alone; other sequences of frames are read through.
        stamps = getattr(frames, "timestamps", None)
        times = np.asarray(stamps() if callable(stamps) else [f.timestamp for f in frames], dtype=np.float64)
        dt = np.diff(times)
        ok = np.abs(dt - config.sweep_period_s) <= 0.5 * config.sweep_period_s
        if len(frames) >= s > 1:
            # window i is good when the s - 1 gaps after frame i are all good
            good = np.convolve(ok.astype(np.int64), np.ones(s - 1, dtype=np.int64), "valid") == s - 1
        if len(frames) < s:
            self.starts = np.zeros(0, dtype=np.int64)
        elif s == 1:
            self.starts = np.arange(len(frames))
        else:
            self.starts = np.nonzero(good)[0]

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.starts)

    def reference_frame(self, k: int) -> int:
        """Index (into ``frames``) of window k's reference (last) frame."""
        return int(self.starts[k]) + self.config.num_sweeps - 1

    def _frame(self, i: int) -> FrameLike:
        recent = self._recent
        if i in recent:
            recent.move_to_end(i)
            return recent[i]
        frame = self.frames[i]
        recent[i] = frame
        if len(recent) > 2 * self.config.num_sweeps:
            recent.popitem(last=False)
        return frame

    def __getitem__(self, key) -> Sample:
        epoch, k = key if isinstance(key, tuple) else (self.epoch, key)
        start = int(self.starts[k])
        window = [self._frame(i) for i in range(start, start + self.config.num_sweeps)]
        a = None
        if self.augment:
            a = random_transform(np.random.default_rng([self.seed, int(epoch), int(k)]), self.config.augment)
        return build_sample(window, self.elevation, self.config, a)
