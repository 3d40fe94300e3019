"""`simlidar validate`: every checksum, every array's shape and dtype, the frames' consistency."""

from __future__ import annotations

import zipfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from ..io import sha256_file
from ..schema import EGO_BODY, SECOND_RETURN, SECOND_RETURN_READ, frame_size, signal_count
from .format import FRAME_ARRAYS, STORED_ARRAYS, frame_member, sequence_dir, shard_name
from .reader import Dataset, DatasetError, frame_arrays
from .shardfile import ShardError, ShardReader

__all__ = ["Problem", "validate"]


class Problem(str):
    """One thing wrong with a dataset: a line that starts with the file it is about."""


def validate(path: str | Path) -> Iterator[Problem]:
    """Yield every problem found (nothing for a sound dataset). The manifest must be readable."""
    dataset = Dataset(path)  # DatasetError for an unreadable manifest
    root = dataset.path
    damaged: set[str] = set()
    for rel, digest in sorted(dataset.files().items()):
        file = root / rel
        if not file.is_file():
            damaged.add(rel)
            yield Problem(f"{file}: missing")
        elif sha256_file(file) != digest:
            damaged.add(rel)
            yield Problem(f"{file}: checksum mismatch (damaged or changed since it was written)")
    per_shard = int(dataset.manifest["frames_per_shard"])
    for seq, frames in zip(dataset.manifest["sequences"], dataset.manifest["frames_written"], strict=True):
        seq_dir = sequence_dir(seq["index"])
        previous = None
        for shard in range((frames + per_shard - 1) // per_shard):
            rel = f"{seq_dir}/{shard_name(shard, dataset.version)}"
            if rel not in dataset.files():
                yield Problem(f"{root / rel}: not listed in the manifest")
                continue
            if rel in damaged:
                continue
            count = min(per_shard, frames - shard * per_shard)
            check = _check_shard if dataset.version == 1 else _check_shard_v2
            for problem, stamp in check(root / rel, count, dataset, previous):
                if problem:
                    yield Problem(problem)
                previous = stamp
        try:
            dataset.map(seq["index"])
        except DatasetError as exc:
            if f"{seq_dir}/map.npz" not in damaged:
                yield Problem(str(exc))


def _check_shard(path: Path, count: int, dataset: Dataset, previous: float | None):
    """(problem or None, timestamp) per frame of one v1 shard."""
    h, w = dataset.sensor.shape
    specs = STORED_ARRAYS[1]
    try:
        data = np.load(path, allow_pickle=False)
        names = set(data.files)
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        yield f"{path}: unreadable ({exc})", previous
        return
    with data:
        expected = {frame_member(i, spec.name) for i in range(count) for spec in specs}
        for extra in sorted(names - expected)[:1]:
            yield f"{path}: unexpected member {extra}", previous
        for i in range(count):
            missing = [spec.name for spec in specs if frame_member(i, spec.name) not in names]
            if missing:
                yield f"{path}: frame {i} lacks {', '.join(missing)}", previous
                continue
            try:
                stored = {spec.name: data[frame_member(i, spec.name)] for spec in specs}
            except Exception as exc:  # a damaged member: zlib, CRC or header errors
                yield f"{path}: frame {i} is damaged ({exc})", previous
                continue
            if bad := _array_problems(path, i, stored, specs, h, w):
                yield bad, previous
                continue
            arrays = frame_arrays(stored, FRAME_ARRAYS, 1, dataset.beams)
            yield _frame_consistency(path, i, arrays, previous), float(arrays["timestamp"])
            previous = float(arrays["timestamp"])


def _array_problems(path: Path, i: int, arrays: dict[str, np.ndarray], specs, h: int, w: int) -> str | None:
    """What is wrong with the shapes and dtypes of frame ``i``'s arrays, or None."""
    n, s = frame_size(arrays), signal_count(arrays)
    bad = [f"{spec.name}: {why}" for spec in specs if (why := spec.check(arrays[spec.name], h, w, n, s))]
    return f"{path}: frame {i}: {'; '.join(bad)}" if bad else None


def _check_shard_v2(path: Path, count: int, dataset: Dataset, previous: float | None):
    """(problem or None, timestamp) per frame of one v2 shard."""
    h, w = dataset.sensor.shape
    specs = STORED_ARRAYS[dataset.version]
    if dataset.has_second_return:  # a dual-return sensor's frames store their second return too
        specs = specs + tuple(a for a in SECOND_RETURN if a.storage_in(dataset.version).kind == "stored")
    if dataset.has_self_return:  # so do a sensor's with the ego's body on their self-returns
        specs = specs + tuple(a for a in EGO_BODY if a.storage_in(dataset.version).kind == "stored")
    try:
        shard = ShardReader(path)
    except (OSError, ShardError) as exc:
        yield f"{path}: unreadable ({exc})", previous
        return
    u = dataset.beams[1]
    with shard:
        if len(shard) != count:
            yield f"{path}: {len(shard)} frames, expected {count}", previous
        for i in range(min(count, len(shard))):
            names = set(shard.names(i))
            missing = [spec.name for spec in specs if spec.name not in names]
            extra = sorted(names - {spec.name for spec in specs})
            if missing or extra:
                what = (["lacks " + ", ".join(missing)] if missing else []) + (
                    ["has " + ", ".join(extra)] if extra else []
                )
                yield f"{path}: frame {i} {'; '.join(what)}", previous
                continue
            try:
                stored = shard.read(i, [spec.name for spec in specs])
            except Exception as exc:  # a damaged chunk: Blosc2 or size errors
                yield f"{path}: frame {i} is damaged ({exc})", previous
                continue
            if bad := _array_problems(path, i, stored, specs, h, w):
                yield bad, previous
                continue
            wanted = FRAME_ARRAYS + (SECOND_RETURN_READ if dataset.has_second_return else ())
            arrays = frame_arrays(stored, wanted, dataset.version, dataset.beams)
            fitted = "upgraded_from" in dataset.manifest
            problem = _frame_consistency(path, i, arrays, previous) or _points_consistency(
                path, i, arrays, u, stored["sensor_motion"], fitted
            )
            if problem is None and dataset.has_second_return:
                second = {"valid": arrays["valid2"], "range": arrays["range2"], "xyz": arrays["xyz2"]}
                problem = _points_consistency(path, i, second, u, stored["sensor_motion"], fitted, "second-return ")
            yield problem, float(arrays["timestamp"])
            previous = float(arrays["timestamp"])


def _points_consistency(
    path: Path, i: int, a: dict[str, np.ndarray], u: np.ndarray, motion: np.ndarray, fitted: bool, which: str = ""
) -> str | None:
    """Each decoded point lies at its range from where the sensor fired it (to float32 rounding).

    ``fitted``: the motion was fitted to the points (an upgraded v1 dataset), not the sensor's own,
    so the firing position is known only to centimetres: the point lies within the sweep's shift
    (and 5 cm) of its range from the sensor's end position.
    """
    valid = a["valid"]
    rng = a["range"][valid]
    if fitted:
        reach = np.linalg.norm(a["xyz"][valid].astype(np.float64), axis=1)
        tolerance = np.linalg.norm(motion[:3]) + 0.05
    else:
        reach = np.linalg.norm(a["xyz"][valid].astype(np.float64) - u[valid][:, None] * motion[:3], axis=1)
        tolerance = 1e-5 * np.maximum(rng, 1.0) + 1e-5
    if np.any(np.abs(reach - rng) > tolerance):
        return f"{path}: frame {i}: {which}points do not lie at their ranges (damaged points codes)"
    return None


def _frame_consistency(path: Path, i: int, a: dict[str, np.ndarray], previous: float | None) -> str | None:
    where = f"{path}: frame {i}"
    t = float(a["timestamp"])
    if previous is not None and abs(t - previous - 0.1) > 1e-6:
        return f"{where}: timestamp {t} does not follow {previous} by 0.1 s"
    if not np.all(np.isfinite(a["ego_pose"])) or not np.allclose(a["ego_pose"][3], [0, 0, 0, 1]):
        return f"{where}: ego_pose is not a finite rigid pose"
    valid = a["valid"]
    if np.any(a["range"][~valid] != 0) or np.any(a["range"][valid] <= 0):
        return f"{where}: range and valid disagree"
    if np.any(a["label"][~valid] != 0):
        return f"{where}: labels on pixels without a return"
    if len(a["track_ids"]) and (a["track_ids"].min() <= 0 or len(np.unique(a["track_ids"])) != len(a["track_ids"])):
        return f"{where}: track ids must be positive and distinct"
    counts = np.bincount(a["instance"].reshape(-1), minlength=int(a["track_ids"].max(initial=0)) + 1)
    if len(a["track_ids"]) and np.any(counts[a["track_ids"]] != a["num_points"]):
        return f"{where}: num_points disagree with the instance image"
    return None
