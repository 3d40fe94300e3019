"""``simlidar export``.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading the dataset reader and the exporters.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import UsageError

__all__ = ["add_commands"]

_FORMATS = ("nuscenes", "kitti")  # as simlidar.export.FORMATS, kept here so `simlidar --help` imports nothing


def _cmd_export(args: argparse.Namespace) -> None:
    from tqdm import tqdm

    from .. import dataset as datasets
    from . import DEFAULT_VERSION, export_kitti, export_nuscenes
    from ._output import check_target
    from .nuscenes import check_version

    if args.version is not None and args.format != "nuscenes":
        raise UsageError(f"--version names a nuScenes release; it does not apply to --format {args.format}")
    version = args.version or DEFAULT_VERSION
    if args.format == "nuscenes":
        check_version(version)
    dataset = datasets.open(args.dir)  # a DatasetError (a ValueError) names the file
    out = Path(args.out)
    check_target(out, dataset.path, args.force)  # before any work; checked again when renaming into place
    with tqdm(total=len(dataset), unit="frame", desc=f"export {args.format}", disable=not sys.stderr.isatty()) as bar:
        if args.format == "nuscenes":
            result = export_nuscenes(dataset, out, version=version, force=args.force, progress=bar.update)
        else:
            result = export_kitti(dataset, out, force=args.force, progress=bar.update)
    what = f"nuScenes {version}" if args.format == "nuscenes" else "KITTI object layout"
    print(f"{out}: {result.frames} frames, {result.boxes} boxes, {result.scenes} scene(s) ({what})")


def add_commands(sub: argparse._SubParsersAction) -> None:
    ex = sub.add_parser("export", help="a dataset as a nuScenes-style release or in KITTI's object layout")
    ex.add_argument("dir", help="dataset directory")
    ex.add_argument("--format", required=True, choices=_FORMATS, help="nuscenes or kitti")
    ex.add_argument("--out", required=True, help="output directory (must not exist unless --force)")
    ex.add_argument(
        "--version", default=None, help="nuScenes release name: the tables' directory (default v1.0-simlidar)"
    )
    ex.add_argument("--force", action="store_true", help="replace an existing --out (only once the new one is whole)")
    ex.set_defaults(run=_cmd_export)
