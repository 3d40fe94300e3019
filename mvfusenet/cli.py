"""The ``mvfusenet`` command. Subcommands (each has --help):

    mvfusenet train   --data DIR --val DIR --out RUN (--steps N | --minutes M) [...]   (training/commands.py)
    mvfusenet eval    --data DIR --checkpoint CKPT_OR_RUN [--json F] [--predictions F] (evaluation/commands.py)
    mvfusenet score   --data DIR --predictions F [--json F]                            (evaluation/commands.py)
    mvfusenet report  RUN --data DIR --out DIR [--frames N]                            (report/commands.py)
    mvfusenet ablate  --study NAME --data DIR --val DIR --out DIR (--steps N | ...)   (studies/commands.py)
    mvfusenet robustness --model NAME=CKPT ... --data DIR ... --out DIR               (studies/commands.py)
    mvfusenet bench [--config NAME] [--temporal {rv,bev,both}] [--backbone {rv,bev,both}]
                    [--strategy {sequential,one-shot}] [--all-variants] [--json]
                    [--device {auto,cpu,cuda}] [--batch-size B] [--warmup N] [--repeats N] [--threads N]
                    [--backward] [--precision fp32|bf16|fp16]

``--json`` prints one object per line with the keys config, temporal, backbone, strategy, params, macs,
latency_ms, device; with ``--backward`` (latency of forward + loss + backward) it adds "pass", with
``--precision bf16`` or ``fp16`` (under autocast) "precision".

Bad arguments print one line, ``mvfusenet: error: ...``, and exit with status 2.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys

from simlidar.errors import ExternalError, InputError, UsageError

from .config import CONFIGS, STRATEGIES, VIEWS, get_config
from .evaluation import commands as evaluation_commands
from .report import commands as report_commands
from .studies import commands as study_commands
from .training import commands as training_commands

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, not argparse's usage block
        self.exit(2, f"mvfusenet: error: {message}\n")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be at least 0, got {value}")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="mvfusenet", description="MVFuseNet: joint LiDAR detection and motion forecasting.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    b = sub.add_parser("bench", help="parameters, MACs and forward latency per config and variant")
    b.add_argument("--config", default="nuscenes", choices=sorted(CONFIGS), help="configuration (default nuscenes)")
    b.add_argument("--temporal", choices=VIEWS, help="views of the temporal fusion (default: the config's)")
    b.add_argument("--backbone", choices=VIEWS, help="views of the backbone (default: the config's)")
    b.add_argument("--strategy", choices=STRATEGIES, help="temporal fusion strategy (default: the config's)")
    b.add_argument("--all-variants", action="store_true", help="every variant of the paper's three studies")
    b.add_argument("--json", action="store_true", help="one JSON object per line")
    b.add_argument("--device", default="auto", choices=("auto", "cpu", "cuda"), help="auto: CPU, and CUDA if present")
    b.add_argument("--batch-size", type=_positive_int, default=1)
    b.add_argument("--warmup", type=_count, default=2, help="untimed runs before timing")
    b.add_argument("--repeats", type=_positive_int, default=5, help="timed runs (the median is reported)")
    b.add_argument("--threads", type=_positive_int, help="torch CPU threads (default: torch's)")
    b.add_argument("--backward", action="store_true", help="time forward + loss + backward (a training pass)")
    b.add_argument("--precision", default="fp32", choices=("fp32", "bf16", "fp16"), help="autocast (default fp32)")
    b.set_defaults(func=_bench)
    training_commands.register(sub, _positive_int, _count)
    evaluation_commands.register(sub, _positive_int)
    report_commands.register(sub, _count)
    study_commands.register(sub, _positive_int, _count)
    return parser


def _bench(args: argparse.Namespace) -> int:
    import torch  # here, not at the top: argument errors answer without loading torch

    from .bench import bench
    from .model.variants import study_variants

    base = get_config(args.config)
    if args.all_variants:
        if args.temporal or args.backbone or args.strategy:
            raise UsageError("--all-variants runs every study variant; drop --temporal/--backbone/--strategy")
        configs = [
            base.with_variant(temporal=v.temporal, backbone=v.backbone, strategy=v.strategy) for v in study_variants()
        ]
    else:
        changes = {k: getattr(args, k) for k in ("temporal", "backbone", "strategy") if getattr(args, k)}
        configs = [base.with_variant(**changes)]
    if args.device == "cuda" and not torch.cuda.is_available():
        raise UsageError("--device cuda: no CUDA device is available")
    devices = ["cpu", "cuda"] if args.device == "auto" and torch.cuda.is_available() else [args.device]
    devices = ["cpu" if d == "auto" else d for d in devices]
    if args.threads:
        torch.set_num_threads(args.threads)
    if not args.json:
        what = "fwd+bwd ms" if args.backward else "latency ms"
        print(f"{'config':<9} {'temporal':<8} {'backbone':<8} {'strategy':<10} {'params':>10} {'GMACs':>9} "
              f"{what:>11}  device")  # fmt: skip
    for config in configs:
        for device in devices:
            r = bench(config, device, args.batch_size, args.warmup, args.repeats, args.backward, args.precision)
            if args.json:
                row = dataclasses.asdict(r)
                del row["backward"]
                if r.precision == "fp32":
                    del row["precision"]
                if r.backward:
                    row["pass"] = "forward+backward"
                print(json.dumps(row), flush=True)
            else:
                print(f"{r.config:<9} {r.temporal:<8} {r.backbone:<8} {r.strategy:<10} {r.params:>10,} "
                      f"{r.macs / 1e9:>9.2f} {r.latency_ms:>11.1f}  {r.device}", flush=True)  # fmt: skip
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except (InputError, ExternalError, OSError) as exc:  # bad input of any kind; anything else is a bug
        print(f"mvfusenet: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
