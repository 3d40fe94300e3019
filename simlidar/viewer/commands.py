"""``simlidar view``.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading rerun.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from ..errors import UsageError

__all__ = ["add_commands"]


def _check_save(path: str) -> Path:
    out = Path(path)
    if out.suffix.lower() != ".rrd":
        raise UsageError(f"--save must name a .rrd file, got '{out}'")
    if not out.parent.is_dir():
        raise UsageError(f"--save directory does not exist: {out.parent}")
    if out.is_dir():
        raise UsageError(f"--save names a directory: {out}")
    return out


def _check_display() -> None:
    """A spawned viewer needs a screen; without one rerun only fails after a 10 s connection timeout."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise UsageError("no display to spawn a viewer on (DISPLAY, WAYLAND_DISPLAY unset): use --save or --connect")


def _cmd_view(args: argparse.Namespace) -> None:
    from .. import dataset as datasets
    from .stream import log_sequence, new_recording, require_rerun, saved_recording

    out = _check_save(args.save) if args.save is not None else None
    if out is None and args.connect is None:
        _check_display()
    try:
        require_rerun()  # before the dataset is read: a missing extra is the first thing to hear of
    except ImportError as exc:
        raise UsageError(str(exc)) from None  # the extra is missing: the CLI's one-line error
    dataset = datasets.open(args.dir)  # DatasetError (a ValueError) names the file
    n = dataset.num_sequences
    if not 0 <= args.sequence < n:
        raise UsageError(f"--sequence {args.sequence} out of range: {args.dir} has {n} sequence(s) (0 .. {n - 1})")
    name = f"{dataset.path.name} sequence {args.sequence}"
    start = time.perf_counter()
    if out is not None:
        with saved_recording(out, name) as rec:
            frames = log_sequence(dataset, args.sequence, rec)
        where = str(out)
    else:
        rec = new_recording(name)
        if args.connect:
            rec.connect_grpc(args.connect)
        else:
            rec.spawn()
        frames = log_sequence(dataset, args.sequence, rec)
        rec.flush()
        where = args.connect or "the viewer"
    print(f"{where}: sequence {args.sequence} of {args.dir}, {frames} frames in {time.perf_counter() - start:.1f} s")


def add_commands(sub) -> None:
    """Add ``view`` to simlidar's subcommand parsers."""
    view = sub.add_parser("view", help="one sequence in the rerun 3D viewer, or a .rrd file (extra [viewer])")
    view.add_argument("dir", help="dataset directory")
    view.add_argument("--sequence", type=int, default=0, help="sequence index (default 0)")
    sink = view.add_mutually_exclusive_group()
    sink.add_argument("--save", metavar="FILE.rrd", default=None, help="write a recording file; no viewer is spawned")
    sink.add_argument(
        "--connect",
        metavar="URL",
        default=None,
        help="stream to a running viewer, e.g. rerun+http://127.0.0.1:9876/proxy (default: spawn one)",
    )
    view.set_defaults(run=_cmd_view)
