"""Benchmark `simlidar export`: frames per second for each format, on a dataset on disk.

    .venv/bin/python tools/bench_export.py [DIR] [--frames 1000] [--format nuscenes kitti] [--out TMPDIR]

Exports the first ``--frames`` frames of DIR (default /work/data/ug-val, all of its frames when it
has fewer) with the same code as the command line, into a scratch directory that is deleted
afterwards, and prints one JSON line per format: frames, boxes, seconds, frames/s. The target is
1,000 hdl32e frames in under a minute (>= 16.7 frames/s).
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path

import simlidar.dataset
from simlidar.export import export_kitti, export_nuscenes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", nargs="?", default="/work/data/ug-val", help="dataset (default /work/data/ug-val)")
    parser.add_argument("--frames", type=int, default=1000, help="frames exported (default 1000, or all)")
    parser.add_argument("--format", nargs="+", choices=("nuscenes", "kitti"), default=["nuscenes", "kitti"])
    parser.add_argument("--out", default=None, help="scratch directory's parent (default: the system's temp)")
    args = parser.parse_args()

    ds = simlidar.dataset.open(args.dir)
    frames = range(min(args.frames, len(ds)))
    scratch = Path(tempfile.mkdtemp(prefix="bench-export-", dir=args.out))
    try:
        for fmt in args.format:
            out = scratch / fmt
            t0 = time.perf_counter()
            if fmt == "nuscenes":
                result = export_nuscenes(ds, out, frames=frames)
            else:
                result = export_kitti(ds, out, frames=frames)
            seconds = time.perf_counter() - t0
            size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
            row = {
                "format": fmt,
                "dataset": str(ds.path),
                "sensor": ds.sensor.name,
                "frames": result.frames,
                "boxes": result.boxes,
                "seconds": round(seconds, 2),
                "frames_per_s": round(result.frames / seconds, 1),
                "mib_written": round(size / 2**20, 1),
            }
            print(json.dumps(row), flush=True)
            shutil.rmtree(out)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
