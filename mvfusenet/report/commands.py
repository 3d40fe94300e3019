"""``mvfusenet report RUN --data DIR --out DIR [--frames N] [--predictions FILE] [--workers W] [--device D]
[--quiet]``.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading torch or matplotlib.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["register"]


def _report(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    import simlidar.dataset

    from .build import write_report

    total = len(simlidar.dataset.open(args.data))
    quiet = args.quiet or args.predictions is not None
    with tqdm(total=total, desc="evaluating", unit="frame", disable=quiet, dynamic_ncols=True,
              file=sys.stderr) as bar:  # fmt: skip
        paths = write_report(args.run, args.data, args.out, args.frames, args.workers, args.device, bar.update,
                             args.predictions)  # fmt: skip
    print(f"report: {paths.report}")
    return 0


def register(sub, count) -> None:
    r = sub.add_parser("report", help="markdown report of a run: metrics, learning curves, BEV frames")
    r.add_argument("run", help="a training run directory (mvfusenet train --out)")
    r.add_argument("--data", required=True, help="dataset to evaluate and draw (e.g. the validation split)")
    r.add_argument("--out", required=True, help="directory for report.md and its pictures")
    r.add_argument("--frames", type=count, default=6, help="BEV pictures of evenly spaced frames (default 6)")
    r.add_argument("--workers", type=count, default=2, help="DataLoader worker processes (default 2)")
    r.add_argument("--device", default="cpu", choices=("cpu", "cuda"))
    r.add_argument(
        "--predictions", help="reuse this predictions file of the run's checkpoint on DIR (eval --predictions)"
    )
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=_report)
