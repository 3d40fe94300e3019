"""The studies' commands:

- ``mvfusenet ablate --study NAME --data DIR --val DIR --out DIR (--steps N | --minutes M) [...]``: the
  training options of ``mvfusenet train`` apply to every variant of the study; OUT holds one run per
  variant and the study's table, JSON and plot.
- ``mvfusenet robustness --model NAME=CKPT ... --data DIR ... --out DIR``: every model on every dataset
  (weather, effects), a table, JSON and plot of AP by condition (``robustness.py``).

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


def _robustness(args: argparse.Namespace) -> int:
    from .robustness import parse_model, run_robustness

    models = [parse_model(m) for m in args.model]
    results = run_robustness(models, args.data, args.out, batch_size=args.batch_size, workers=args.workers,
                             device=args.device, quiet=args.quiet)  # fmt: skip
    out = Path(args.out)
    print((out / "robustness.md").read_text(encoding="utf-8"))
    print(f"{len(results)} evaluations: {out}/robustness.md, {out}/robustness.json, {out}/robustness.png")
    return 0


def register(sub, positive_int, count) -> None:
    from .ablate import STUDY_NAMES

    a = sub.add_parser("ablate", help="train and evaluate every variant of one of the paper's studies")
    a.add_argument("--study", required=True, choices=list(STUDY_NAMES), help="which study (the paper's Tables 2-4)")
    add_training_arguments(a, positive_int, count, variant=False)
    a.set_defaults(func=_ablate)

    r = sub.add_parser("robustness", help="every model on every dataset: AP by weather and sensor effects")
    r.add_argument("--model", required=True, action="append", metavar="NAME=CKPT",
                   help="a checkpoint or run directory (its best.pt) under a name; repeat a name for its "
                        "other training runs (the tables give their mean and range)")  # fmt: skip
    r.add_argument("--data", required=True, action="append", help="a dataset (repeatable): a row each")
    r.add_argument("--out", required=True, help="directory for robustness.md, .json and .png")
    r.add_argument("--device", choices=["cpu", "cuda"], default="cpu")
    r.add_argument("--batch-size", type=positive_int, default=4)
    r.add_argument("--workers", type=count, default=2, help="DataLoader worker processes (default 2)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=_robustness)
