"""What a dataset holds, counted: frames, points per sweep, boxes and tracks per class, and the spread
of the actors' box sizes per class and fine type (``simlidar info`` prints it).

Sizes are counted per track (its box in the first frame that labels it): a parked car seen in 100
frames is one car, not a hundred.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..classes import ACTOR_CLASSES, Semantic
from .reader import Dataset

__all__ = ["DatasetSummary", "SizeSpread", "summarize"]


@dataclass(frozen=True)
class SizeSpread:
    """Box sizes (T, 3) of T tracks, [l, w, h] in metres."""

    sizes: np.ndarray

    @property
    def tracks(self) -> int:
        return len(self.sizes)

    @property
    def distinct(self) -> int:
        """Different sizes, to the millimetre."""
        return len(np.unique(np.round(self.sizes, 3), axis=0)) if self.tracks else 0

    def percentiles(self, q: float) -> np.ndarray:
        """(3,) the q-th percentile of length, width and height."""
        return np.percentile(self.sizes, q, axis=0) if self.tracks else np.full(3, np.nan)


@dataclass(frozen=True)
class DatasetSummary:
    """frames, sequences; points (F,) valid returns per sweep (empty unless asked for); self_return (F,)
    the fraction of each sweep's pixels the ego's body blocked (empty unless asked for and the sensor's
    ego_body is on); per class the boxes (label rows over all frames) and the tracks' sizes; per fine
    type the tracks' sizes."""

    frames: int
    sequences: int
    points: np.ndarray
    boxes: dict[Semantic, int]
    sizes: dict[Semantic, SizeSpread]
    type_sizes: dict[str, SizeSpread]
    self_return: np.ndarray = field(default_factory=lambda: np.zeros(0))


def summarize(dataset: Dataset, points: bool = True) -> DatasetSummary:
    """Count ``dataset``; ``points`` reads every sweep for its valid returns (the labels alone are
    much faster to read)."""
    boxes = {c: 0 for c in ACTOR_CLASSES}
    first: dict[tuple[int, int], tuple[Semantic, str, np.ndarray]] = {}
    counts, masked = [], []
    for i in range(len(dataset)):
        frame = dataset[i] if points else dataset.labels(i)
        if points:
            counts.append(int(frame.sweep.valid.sum()))
            if frame.self_return is not None:
                masked.append(float(frame.self_return.mean()))
        for c in ACTOR_CLASSES:
            boxes[c] += int((frame.classes == c).sum())
        for k, track in enumerate(frame.track_ids.tolist()):
            key = (frame.sequence, track)
            if key not in first:
                first[key] = (Semantic(int(frame.classes[k])), str(frame.types[k]), frame.boxes[k, 3:6])
    by_class: dict[Semantic, list] = {c: [] for c in ACTOR_CLASSES}
    by_type: dict[str, list] = {}
    for cls, fine, size in first.values():
        by_class.setdefault(cls, []).append(size)
        by_type.setdefault(fine, []).append(size)

    def spread(rows: list) -> SizeSpread:
        return SizeSpread(np.array(rows, np.float64).reshape(-1, 3))

    return DatasetSummary(
        frames=len(dataset),
        sequences=dataset.num_sequences,
        points=np.array(counts, np.int64),
        boxes=boxes,
        sizes={c: spread(rows) for c, rows in by_class.items()},
        type_sizes={t: spread(rows) for t, rows in sorted(by_type.items())},
        self_return=np.array(masked, np.float64),
    )
