"""The predictions file: a model's detections and forecasts over a dataset, in a self-describing Parquet
file that anyone can re-score (docs/evaluation.md). Nothing in it is pickled.

One row per detection:

    frame           int64      index of the reference frame in the dataset (``simlidar.dataset.open(d)[frame]``)
    class           string     "vehicle", "pedestrian" or "bicycle"
    score           float32    confidence in [0, 1]
    box             float64[7] [x, y, z, l, w, h, yaw]: the sensor frame of that frame at its sweep end
    waypoints       float64[T][2]  future centres (x, y) at +dt ... +T dt, same frame
    waypoint_scale  float32[T][2]  Laplace scales (m) along the axes of the frame the waypoints were
                                   forecast in, whose heading (same frame) is scale_yaw
    scale_yaw       float64

The file's key-value metadata ``mvfusenet.predictions`` holds a JSON header (``PredictionsHeader``): which
frames were predicted (a frame without detections is still listed), the dataset's manifest checksum,
the checkpoint and config, the ROI and point rule of the ground truth to score against, T and dt.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from simlidar.errors import InputError

from ..detections import DETECTION_SEMANTICS, FrameDetections

__all__ = [
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "METADATA_KEY",
    "Predictions",
    "PredictionsError",
    "PredictionsHeader",
    "read_predictions",
    "write_predictions",
]

FORMAT_NAME = "mvfusenet-predictions"
FORMAT_VERSION = 1
METADATA_KEY = b"mvfusenet.predictions"
CLASS_NAMES: tuple[str, ...] = tuple(c.name.lower() for c in DETECTION_SEMANTICS)
_SEMANTIC_OF = {c.name.lower(): int(c) for c in DETECTION_SEMANTICS}


class PredictionsError(InputError):
    """A predictions file that cannot be used; the message names the file and the culprit."""


@dataclass(frozen=True)
class PredictionsHeader:
    """What a predictions file is about.

    frames:          dataset indices of every frame predicted, ascending (frames without detections too).
    dataset:         the dataset directory as given when predicting.
    dataset_sha256:  sha256 of that dataset's manifest.json (``score`` refuses another dataset).
    checkpoint, config, variant: what made the predictions (None for a file made otherwise).
    roi_m, min_points: the ground truth to score against (``detections.ground_truth_mask``).
    horizon, dt:     T waypoints, dt seconds apart.
    """

    frames: tuple[int, ...]
    dataset: str
    dataset_sha256: str
    roi_m: float
    min_points: int
    horizon: int
    dt: float
    checkpoint: str | None = None
    config: str | None = None
    variant: str | None = None

    def to_json(self) -> str:
        d = asdict(self)
        d["frames"] = list(self.frames)
        return json.dumps({"format": FORMAT_NAME, "version": FORMAT_VERSION, **d}, sort_keys=True)

    @classmethod
    def from_json(cls, text: str, where: str) -> PredictionsHeader:
        try:
            d = json.loads(text)
        except ValueError as exc:
            raise PredictionsError(f"{where}: header is not JSON ({exc})") from None
        if not isinstance(d, dict) or d.get("format") != FORMAT_NAME:
            raise PredictionsError(f"{where}: not an {FORMAT_NAME} file")
        if d.get("version") != FORMAT_VERSION:
            raise PredictionsError(
                f"{where}: predictions format version {d.get('version')!r}, this reads {FORMAT_VERSION}"
            )
        d.pop("format"), d.pop("version")
        names = {f for f in cls.__dataclass_fields__}
        missing = sorted(names - set(d) - {"checkpoint", "config", "variant"})
        if missing or set(d) - names:
            raise PredictionsError(f"{where}: header fields missing {missing} or unknown {sorted(set(d) - names)}")
        try:
            header = cls(**{**d, "frames": tuple(int(f) for f in d["frames"])})
        except (TypeError, ValueError) as exc:
            raise PredictionsError(f"{where}: bad header ({exc})") from None
        f = np.asarray(header.frames, dtype=np.int64)
        if len(f) and (f.min() < 0 or np.any(np.diff(f) <= 0)):
            raise PredictionsError(f"{where}: header frames must be distinct, ascending and non-negative")
        if not (header.roi_m > 0 and header.horizon > 0 and header.dt > 0 and header.min_points >= 0):
            raise PredictionsError(f"{where}: header roi_m, horizon, dt must be positive and min_points >= 0")
        return header


@dataclass(frozen=True)
class Predictions:
    """A predictions file in memory: its header and every detection (P rows), in file order.

    frame (P,) int64 dataset indices; classes (P,) uint8 Semantic; scores (P,) float32; boxes (P, 7);
    waypoints (P, T, 2) float64; waypoint_scales (P, T, 2) float32; scale_yaw (P,) float64.
    """

    header: PredictionsHeader
    frame: np.ndarray
    classes: np.ndarray
    scores: np.ndarray
    boxes: np.ndarray
    waypoints: np.ndarray
    waypoint_scales: np.ndarray
    scale_yaw: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)

    def frame_detections(self) -> list[FrameDetections]:
        """The detections of each header frame, in header order (FrameDetections with BEV boxes)."""
        order = np.argsort(self.frame, kind="stable")
        frames = np.asarray(self.header.frames, dtype=np.int64)
        bounds = np.searchsorted(self.frame[order], np.r_[frames, np.iinfo(np.int64).max], side="left")
        out = []
        for k in range(len(frames)):
            i = order[bounds[k] : bounds[k + 1]]
            b = self.boxes[i]
            out.append(
                FrameDetections(
                    boxes=b[:, [0, 1, 3, 4, 6]], classes=self.classes[i], scores=self.scores[i],
                    waypoints=self.waypoints[i], waypoint_scales=self.waypoint_scales[i], scale_yaw=self.scale_yaw[i],
                    z=b[:, 2], height=b[:, 5],
                )
            )  # fmt: skip
        return out


def _schema(horizon: int):
    import pyarrow as pa

    return pa.schema(
        [
            ("frame", pa.int64()),
            ("class", pa.dictionary(pa.int8(), pa.string())),
            ("score", pa.float32()),
            ("box", pa.list_(pa.float64(), 7)),
            ("waypoints", pa.list_(pa.list_(pa.float64(), 2), horizon)),
            ("waypoint_scale", pa.list_(pa.list_(pa.float32(), 2), horizon)),
            ("scale_yaw", pa.float64()),
        ]
    )


def _fixed(values: np.ndarray, inner: tuple[int, ...], dtype):
    import pyarrow as pa

    arr = pa.array(np.ascontiguousarray(values, dtype=dtype).reshape(-1))
    for size in reversed(inner):
        arr = pa.FixedSizeListArray.from_arrays(arr, size)
    return arr


def write_predictions(path: str | Path, header: PredictionsHeader, detections: Sequence[FrameDetections]) -> None:
    """Write ``detections[k]`` (the detections of dataset frame ``header.frames[k]``) atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(path)
    if len(detections) != len(header.frames):
        raise ValueError(f"{len(detections)} frames of detections for {len(header.frames)} header frames")
    t = header.horizon
    for k, d in enumerate(detections):
        if d.waypoints.shape[1] != t:
            raise ValueError(f"frame {header.frames[k]}: {d.waypoints.shape[1]} waypoints, the header says {t}")
    counts = np.array([len(d) for d in detections], dtype=np.int64)
    frame = np.repeat(np.asarray(header.frames, dtype=np.int64), counts)

    def cat(get, tail, dtype):
        parts = [get(d) for d in detections]
        return np.concatenate(parts).astype(dtype) if parts else np.zeros((0, *tail), dtype)

    semantic = cat(lambda d: d.classes, (), np.uint8)
    names = {int(c): c.name.lower() for c in DETECTION_SEMANTICS}
    unknown = set(np.unique(semantic).tolist()) - set(names)
    if unknown:
        raise ValueError(f"detections of classes {sorted(unknown)} are not detection classes")
    lookup = np.zeros(256, dtype=np.int8)
    for k, c in enumerate(DETECTION_SEMANTICS):
        lookup[int(c)] = k
    cls = pa.DictionaryArray.from_arrays(pa.array(lookup[semantic], pa.int8()), pa.array(list(CLASS_NAMES)))
    table = pa.Table.from_arrays(
        [
            pa.array(frame, pa.int64()),
            cls,
            pa.array(cat(lambda d: d.scores, (), np.float32), pa.float32()),
            _fixed(cat(lambda d: d.boxes_3d, (7,), np.float64), (7,), np.float64),
            _fixed(cat(lambda d: d.waypoints, (t, 2), np.float64), (t, 2), np.float64),
            _fixed(cat(lambda d: d.waypoint_scales, (t, 2), np.float32), (t, 2), np.float32),
            pa.array(cat(lambda d: d.scale_yaw, (), np.float64), pa.float64()),
        ],
        schema=_schema(t).with_metadata({METADATA_KEY: header.to_json().encode()}),
    )
    tmp = path.with_name(path.name + ".tmp")
    try:
        pq.write_table(table, tmp, compression="zstd", row_group_size=1 << 20)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _first_bad(mask: np.ndarray) -> int:
    return int(np.argmax(mask))


def read_predictions(path: str | Path) -> Predictions:
    """Read and check a predictions file; a ``PredictionsError`` names the file, column or row at fault."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    where = str(path)
    if not Path(path).is_file():
        raise PredictionsError(f"{where}: no such predictions file")
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise PredictionsError(f"{where}: not a readable Parquet file ({exc})") from None
    meta = table.schema.metadata or {}
    if METADATA_KEY not in meta:
        raise PredictionsError(f"{where}: no '{METADATA_KEY.decode()}' header in the file's metadata")
    header = PredictionsHeader.from_json(meta[METADATA_KEY].decode(), where)
    want = _schema(header.horizon)
    for f in want:
        if f.name not in table.column_names:
            raise PredictionsError(f"{where}: column '{f.name}' missing")
        got = table.schema.field(f.name).type
        ok = pa.types.is_dictionary(got) and got.value_type == pa.string() if f.name == "class" else got == f.type
        if not ok:
            raise PredictionsError(f"{where}: column '{f.name}' has type {got}, expected {f.type}")
    for f in want:
        if table.column(f.name).null_count:
            row = _first_bad(np.asarray(table.column(f.name).is_null()))
            raise PredictionsError(f"{where}: row {row}: '{f.name}' is null")
    t = header.horizon
    n = table.num_rows

    def values(name: str, dtype, tail: tuple[int, ...]) -> np.ndarray:
        col = table.column(name).combine_chunks()
        for _ in tail:
            col = col.flatten()
        return np.asarray(col.to_numpy(zero_copy_only=False), dtype=dtype).reshape(n, *tail)

    frame = values("frame", np.int64, ())
    names = np.asarray(table.column("class").combine_chunks().cast(pa.string()).to_numpy(zero_copy_only=False))
    classes = np.zeros(n, dtype=np.uint8)
    known = np.zeros(n, dtype=bool)
    for name, semantic in _SEMANTIC_OF.items():
        hit = names == name
        classes[hit] = semantic
        known |= hit
    if not known.all():
        row = _first_bad(~known)
        raise PredictionsError(f"{where}: row {row}: class '{names[row]}' is not one of {list(CLASS_NAMES)}")
    scores = values("score", np.float32, ())
    boxes = values("box", np.float64, (7,))
    waypoints = values("waypoints", np.float64, (t, 2))
    scales = values("waypoint_scale", np.float32, (t, 2))
    scale_yaw = values("scale_yaw", np.float64, ())
    listed = np.asarray(header.frames, dtype=np.int64)
    pos = np.minimum(np.searchsorted(listed, frame), max(len(listed) - 1, 0))
    in_header = listed[pos] == frame if len(listed) else np.zeros(n, dtype=bool)
    checks = (
        (~in_header, "frame {f} is not among the header's frames"),
        (~((scores >= 0) & (scores <= 1)), "score must be in [0, 1]"),
        (~np.all(np.isfinite(boxes[:, [0, 1, 3, 4, 6]]), axis=1), "box x, y, l, w, yaw must be finite"),
        (~((boxes[:, 3] > 0) & (boxes[:, 4] > 0)), "box length and width must be positive"),
        (~np.all(np.isfinite(waypoints), axis=(1, 2)), "waypoints must be finite"),
    )
    for bad, message in checks:
        if bad.any():
            row = _first_bad(bad)
            raise PredictionsError(f"{where}: row {row} (frame {frame[row]}): {message.format(f=frame[row])}")
    return Predictions(header, frame, classes, scores, boxes, waypoints, scales, scale_yaw)
