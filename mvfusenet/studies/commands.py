"""``mvfusenet ablate --study NAME --data DIR --val DIR --out DIR (--steps N | --minutes M) [...]``: the
training options of ``mvfusenet train`` apply to every variant of the study; OUT holds one run per variant
and the study's table, JSON and plot.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading torch.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..training.commands import add_training_arguments

__all__ = ["register"]


def _ablate(args: argparse.Namespace) -> int:
    from ..training.commands import options_from_args
    from .ablate import STUDY_NAMES, run_study

    out = Path(args.out)
    rows = run_study(args.study, options_from_args(args), out, workers=args.workers)
    print((out / f"{args.study}.md").read_text(encoding="utf-8"))
    name = f"{out}/{args.study}"
    print(f"{len(rows)} variants ({STUDY_NAMES[args.study][2]} of the paper): {name}.md, {name}.json, {name}.png")
    return 0


def register(sub, positive_int, count) -> None:
    from .ablate import STUDY_NAMES

    a = sub.add_parser("ablate", help="train and evaluate every variant of one of the paper's studies")
    a.add_argument("--study", required=True, choices=list(STUDY_NAMES), help="which study (the paper's Tables 2-4)")
    add_training_arguments(a, positive_int, count, variant=False)
    a.set_defaults(func=_ablate)
