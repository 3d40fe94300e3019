"""Benchmark `mvfusenet score`: scoring a predictions file of N frames on one CPU core.

    .venv/bin/python tools/bench_score.py --data out/score-10k [--frames 10000] [--per-frame 30]

Makes (once) a dataset of the default scenario with --frames frames if --data does not hold one, then
a predictions file of its frames: every ground-truth actor detected with noise (0.3 m, 5 % of the size,
0.05 rad), a quarter of them missed, and false positives up to ``--per-frame`` detections a frame, each
with 30 waypoints. Times, in one process pinned to one core, reading the file and scoring it against
the dataset's labels (the work of `mvfusenet score`), and prints one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

# one core: no thread pools, and pinned where the platform allows
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import numpy as np  # noqa: E402


def _dataset(path: Path, frames: int) -> None:
    if (path / "manifest.json").is_file():
        return
    cmd = [sys.executable, "-m", "simlidar.cli", "generate", "--out", str(path), "--frames", str(frames),
           "--frames-per-sequence", "500", "--workers", "2", "--quiet"]  # fmt: skip
    subprocess.run(cmd, check=True)


def _predictions(ds, out: Path, per_frame: int, seed: int) -> int:
    from mvfusenet.config import get_config
    from mvfusenet.detections import FrameDetections
    from mvfusenet.evaluation.predictions import PredictionsHeader, write_predictions
    from mvfusenet.evaluation.scoring import dataset_ground_truth, manifest_sha256

    config = get_config("small")
    rng = np.random.default_rng(seed)
    frames = list(range(len(ds)))
    gts = dataset_ground_truth(ds, frames, config.bev.roi_m, config.min_points)
    dets = []
    half = config.bev.roi_m / 2
    for g in gts:
        found = rng.random(len(g)) < 0.75
        b = g.boxes[found] + rng.normal(0, 1, (found.sum(), 5)) * [0.3, 0.3, 0.0, 0.0, 0.05]
        b[:, 2:4] = g.boxes[found, 2:4] * rng.uniform(0.95, 1.05, (found.sum(), 2))
        extra = max(per_frame - len(b), 0)
        fp = np.column_stack([rng.uniform(-half, half, (extra, 2)), rng.uniform(0.5, 5, (extra, 2)),
                              rng.uniform(-3, 3, extra)])  # fmt: skip
        boxes = np.vstack([b, fp])
        classes = np.concatenate([g.classes[found], rng.choice(g.classes, extra) if len(g) else
                                  np.full(extra, 10, np.uint8)]).astype(np.uint8)  # fmt: skip
        n = len(boxes)
        waypoints = boxes[:, None, :2] + rng.normal(0, 0.5, (n, 30, 2)).cumsum(axis=1)
        dets.append(FrameDetections(boxes, classes, rng.random(n).astype(np.float32), waypoints,
                                    np.full((n, 30, 2), 0.5, np.float32), np.zeros(n),
                                    np.full(n, -1.0), np.full(n, 1.5)))  # fmt: skip
    header = PredictionsHeader(
        frames=tuple(frames), dataset=str(ds.path), dataset_sha256=manifest_sha256(ds), roi_m=config.bev.roi_m,
        min_points=config.min_points, horizon=30, dt=0.1, config="synthetic noise",
    )  # fmt: skip
    write_predictions(out, header, dets)
    return sum(len(d) for d in dets)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", default="out/score-10k", help="dataset directory (made if absent)")
    parser.add_argument("--frames", type=int, default=10000, help="frames of the dataset to make (default 10000)")
    parser.add_argument("--per-frame", type=int, default=30, help="detections per frame (default 30)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    path = Path(args.data)
    _dataset(path, args.frames)

    import simlidar.dataset
    from mvfusenet.evaluation.predictions import read_predictions
    from mvfusenet.evaluation.scoring import score_predictions

    ds = simlidar.dataset.open(path)
    pred_path = path.parent / f"{path.name}-predictions.parquet"
    count = _predictions(ds, pred_path, args.per_frame, args.seed)
    ds = simlidar.dataset.open(path)  # cold: no label already read
    t0 = time.perf_counter()
    predictions = read_predictions(pred_path)
    t1 = time.perf_counter()
    ev = score_predictions(ds, predictions)
    t2 = time.perf_counter()
    row = {
        "frames": ev.frames, "detections": count, "ground_truth": sum(m.num_gt for m in ev.classes.values()),
        "read_s": round(t1 - t0, 3), "score_s": round(t2 - t1, 3), "total_s": round(t2 - t0, 3),
        "vehicle_ap@0.5": round(ev.classes[next(iter(ev.classes))].ap[0.5], 2), "cores": 1,
    }  # fmt: skip
    print(json.dumps(row))


if __name__ == "__main__":
    main()
