"""``mvfusenet train``: the arguments of ``TrainOptions``, then ``train``.

    mvfusenet train --data DIR [--data DIR ...] --val DIR --out RUN (--steps N | --minutes M)
                    [--config NAME] [--temporal V] [--backbone V] [--strategy S] [--no-rroi]
                    [--set KEY=VALUE ...]
                    [--batch-size B] [--lr LR] [--end-lr LR] [--pretrain-fraction F]
                    [--val-every K] [--val-frames N] [--checkpoint-every K] [--keep-every K] [--workers W]
                    [--device cpu|cuda] [--precision fp32|bf16|fp16] [--compile] [--seed S]
                    [--resume] [--cache DIR] [--threads N] [--quiet]

Under ``torchrun --nproc-per-node N`` each process is one rank of a DDP run (docs/training.md).

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading torch.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..config import CONFIGS, STRATEGIES, VIEWS

__all__ = ["add_training_arguments", "options_from_args", "register"]


def options_from_args(args: argparse.Namespace):
    from .options import TrainOptions

    return TrainOptions(
        data=tuple(Path(p) for p in args.data),
        val=Path(args.val),
        out=Path(args.out),
        config=args.config,
        temporal=getattr(args, "temporal", None),
        backbone=getattr(args, "backbone", None),
        strategy=getattr(args, "strategy", None),
        rroi=not args.no_rroi,
        signal_channel=args.signal_channel,
        overrides=tuple(args.set or ()),
        steps=args.steps,
        minutes=args.minutes,
        batch_size=args.batch_size,
        lr=args.lr,
        end_lr=args.end_lr,
        pretrain_fraction=args.pretrain_fraction,
        val_every=args.val_every,
        val_frames=args.val_frames,
        checkpoint_every=args.checkpoint_every,
        keep_every=args.keep_every,
        workers=args.workers,
        device=args.device,
        precision=args.precision,
        compile=args.compile,
        seed=args.seed,
        resume=args.resume,
        cache=Path(args.cache) if args.cache else None,
        threads=args.threads,
        stop_after=args.stop_after,
        quiet=args.quiet,
    )


def _train(args: argparse.Namespace) -> int:
    from .loop import train

    summary = train(options_from_args(args))
    if not summary.main:  # under torchrun, rank 0 alone reports
        return 0
    run = summary.run
    if summary.interrupted:
        asked = args.stop_after is not None and summary.step >= args.stop_after
        print(f"stopped at step {summary.step} of {summary.total_steps}{' as asked' if asked else ''}: {run}/last.pt; "
              "continue with the same command and --resume", file=sys.stderr)  # fmt: skip
        return 0 if asked else 130
    best = summary.best
    print(f"trained {summary.step} steps: {run}/last.pt")
    if best is not None:
        print(f"best: {run}/best.pt ({best['metric']} = {best['value']:.2f} at step {best['step']})")
    print(f"logs: {run}/metrics.csv, {run}/tensorboard/ (tensorboard --logdir {run}/tensorboard)")
    return 0


def add_training_arguments(t: argparse.ArgumentParser, positive_int, count, variant: bool = True) -> None:
    """The options of ``TrainOptions`` (without the variant's when ``variant`` is False: ``ablate``)."""
    t.add_argument("--data", action="append", required=True, help="training dataset directory (repeatable)")
    t.add_argument("--val", required=True, help="validation dataset directory (another seed)")
    t.add_argument("--out", required=True, help="run directory: checkpoints, metrics.csv, tensorboard/")
    budget = t.add_mutually_exclusive_group(required=True)
    budget.add_argument("--steps", type=positive_int, help="train this many steps")
    budget.add_argument("--minutes", type=float, help="train for about this many minutes (steps fixed after a probe)")
    t.add_argument("--config", default="small", choices=sorted(CONFIGS), help="configuration (default small)")
    if variant:
        t.add_argument("--temporal", choices=VIEWS, help="views of the temporal fusion (default: the config's)")
        t.add_argument("--backbone", choices=VIEWS, help="views of the backbone (default: the config's)")
        t.add_argument("--strategy", choices=STRATEGIES, help="temporal fusion strategy (default: the config's)")
    t.add_argument("--no-rroi", action="store_true", help="one phase without the rotated ROI (no warm start)")
    t.add_argument(
        "--signal-channel", action="store_true", help="feed the traffic signals at their stop lines as a map channel"
    )
    t.add_argument(
        "--set",
        action="append",
        metavar="KEY=VALUE",
        help="change one configuration value, e.g. loss.box_weight=0.5 or loss.smooth_l1_beta=0.111,1,1 "
        "(per class: vehicle, pedestrian, bicycle); repeatable",
    )
    t.add_argument("--batch-size", type=positive_int, default=4, help="global batch (default 4)")
    t.add_argument("--lr", type=float, default=1e-3, help="start of each phase's cosine schedule (default 1e-3)")
    t.add_argument("--end-lr", type=float, default=2e-5, help="end of the schedule (default 2e-5)")
    t.add_argument(
        "--pretrain-fraction",
        type=float,
        default=20 / 26,
        help="share of the steps trained without RROI (default 20/26: the paper's 20 + 6 epochs)",
    )
    t.add_argument("--val-every", type=count, default=0, help="validate every K steps (default: per phase end)")
    t.add_argument("--val-frames", type=count, default=200, help="validation frames, evenly spaced (0: all)")
    t.add_argument("--checkpoint-every", type=positive_int, default=100, help="write last.pt every K steps")
    t.add_argument(
        "--keep-every",
        type=count,
        default=0,
        help="also keep the model every K steps as RUN/steps/step-NNNNNN.pt (default 0: none)",
    )
    t.add_argument("--workers", type=count, default=2, help="DataLoader worker processes per rank (default 2)")
    t.add_argument("--device", default="cpu", choices=("cpu", "cuda"))
    t.add_argument("--precision", choices=("fp32", "bf16", "fp16"), help="default: bf16 on CUDA, fp32 on CPU")
    t.add_argument("--compile", action="store_true", help="torch.compile the model's dense stages")
    t.add_argument("--seed", type=int, default=0, help="initialisation, data order, augmentation (default 0)")
    t.add_argument("--resume", action="store_true", help="continue RUN from its last.pt")
    t.add_argument("--stop-after", type=positive_int, help="stop (saving last.pt) after this step; --resume later")
    t.add_argument("--cache", help="frame cache directory (default $MVFUSENET_CACHE or ~/.cache/mvfusenet/frames)")
    t.add_argument("--threads", type=positive_int, help="torch CPU threads (default: torch's)")
    t.add_argument("--quiet", action="store_true", help="no progress bars")


def register(sub, positive_int, count) -> None:
    t = sub.add_parser("train", help="train a model on datasets (the paper's recipe, resumable, DDP)")
    add_training_arguments(t, positive_int, count)
    t.set_defaults(func=_train)
