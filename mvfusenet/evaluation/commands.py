"""``mvfusenet eval`` and ``mvfusenet score``: a model's metrics on a dataset, or a predictions file's.

    mvfusenet eval  --data DIR [--data DIR ...] --checkpoint CKPT_OR_RUN [--json FILE]
                    [--predictions FILE.parquet] [--device cpu|cuda] [--batch-size B] [--workers W] [--quiet]
    mvfusenet score --data DIR --predictions FILE.parquet [--json FILE]

Both print the paper's Table 2 layout (``eval`` with several ``--data``: a row per dataset and each
one's change from the first, e.g. a held-out town against the training family); ``--json`` writes the
documented JSON (docs/evaluation.md). Every input is checked (datasets, checkpoint, its fit to each
dataset, the output paths) before any compute.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading torch.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from simlidar.errors import UsageError
from simlidar.io import atomic_write

__all__ = ["register"]


def _output(path: str | None, flag: str) -> Path | None:
    if path is None:
        return None
    p = Path(path)
    if p.is_dir():
        raise UsageError(f"{flag} {p}: is a directory, give a file name")
    if not p.parent.is_dir():
        raise UsageError(f"{flag} {p}: the directory {p.parent} does not exist")
    return p


def _write_json(path: Path, payload: dict) -> None:
    with atomic_write(path) as f:
        f.write((json.dumps(payload, indent=2) + "\n").encode())


def _eval(args: argparse.Namespace) -> int:
    import torch

    import simlidar.dataset

    from ..checkpoint import load_checkpoint, model_from, resolve_checkpoint
    from .predictions import write_predictions
    from .results import evaluation_json, format_drops, format_table
    from .runner import check_compatible, check_same_sensor, eval_windows, evaluate_model, predictions_header

    json_out = _output(args.json, "--json")
    pred_out = _output(args.predictions, "--predictions")
    if pred_out is not None and len(args.data) > 1:
        raise UsageError(f"--predictions writes one dataset's detections: give one --data, not {len(args.data)}")
    ckpt_path = resolve_checkpoint(args.checkpoint)
    if args.device == "cuda" and not torch.cuda.is_available():
        raise UsageError("--device cuda: no CUDA device is available")
    datasets = [simlidar.dataset.open(d) for d in args.data]
    ckpt = load_checkpoint(ckpt_path)
    model = model_from(ckpt, ckpt_path)
    for data, dataset in zip(args.data, datasets, strict=True):  # every dataset checked before any compute
        check_compatible(model.config, dataset, data)
    check_same_sensor(datasets, args.data)
    windows = [eval_windows(model.config, ds, data) for data, ds in zip(args.data, datasets, strict=True)]
    model = model.to(args.device)
    from tqdm import tqdm

    rows, results = [], []
    for data, dataset, w in zip(args.data, datasets, windows, strict=True):
        with tqdm(total=len(w), desc=f"evaluating {ckpt_path} on {data}", unit="frame", disable=args.quiet,
                  dynamic_ncols=True, file=sys.stderr) as bar:  # fmt: skip
            result, ev = evaluate_model(model, dataset, w, batch_size=args.batch_size, workers=args.workers,
                                        device=args.device, progress=bar.update)  # fmt: skip
        results.append(result)
        rows.append((_row_name(model.config, data, dataset, several=len(args.data) > 1), ev))
    print(format_table(rows))
    if len(rows) > 1:
        print(format_drops(rows))
    if pred_out is not None:
        header = predictions_header(model, datasets[0], results[0].frames, str(ckpt_path))
        write_predictions(pred_out, header, results[0].detections)
        print(f"predictions: {pred_out}")
    if json_out is not None:
        payload = evaluation_json(rows[0][1], str(ckpt_path), model.config.name)
        if len(rows) > 1:  # the first dataset's as before, and every dataset's in order
            payload["datasets"] = [
                {"data": str(data), "scenario": ds.manifest["scenario"]["name"], **evaluation_json(ev)}
                for data, ds, (_, ev) in zip(args.data, datasets, rows, strict=True)
            ]
        _write_json(json_out, payload)
        print(f"metrics: {json_out}")
    return 0


def _row_name(config, data: str, dataset, several: bool) -> str:
    if several:  # one checkpoint, several datasets: the rows are the datasets
        return f"{Path(data).name} ({dataset.manifest['scenario']['name']})"
    return f"{config.name} ({config.variant.temporal}/{config.variant.backbone}/{config.variant.strategy})"


def _score(args: argparse.Namespace) -> int:
    import simlidar.dataset

    from .predictions import read_predictions
    from .results import evaluation_json, format_table
    from .scoring import score_predictions

    json_out = _output(args.json, "--json")
    dataset = simlidar.dataset.open(args.data)
    predictions = read_predictions(args.predictions)
    ev = score_predictions(dataset, predictions, args.predictions)
    h = predictions.header
    print(format_table([(h.config or Path(args.predictions).name, ev)]))
    if json_out is not None:
        _write_json(json_out, evaluation_json(ev, h.checkpoint, h.config))
        print(f"metrics: {json_out}")
    return 0


def register(sub, positive_int) -> None:
    e = sub.add_parser("eval", help="run a checkpoint over a dataset and score it (AP, L2)")
    e.add_argument("--data", required=True, action="append",
                   help="dataset directory (simlidar generate); repeat to compare datasets: a row each")  # fmt: skip
    e.add_argument("--checkpoint", required=True, help="a checkpoint, or a run directory (its best.pt)")
    e.add_argument("--json", help="write the metrics as JSON to this file")
    e.add_argument("--predictions", help="write every detection and forecast to this Parquet file")
    e.add_argument("--device", default="cpu", choices=("cpu", "cuda"))
    e.add_argument("--batch-size", type=positive_int, default=4)
    e.add_argument("--workers", type=int, default=2, help="DataLoader worker processes (default 2)")
    e.add_argument("--quiet", action="store_true", help="no progress bar")
    e.set_defaults(func=_eval)
    s = sub.add_parser("score", help="score a predictions file against a dataset's labels")
    s.add_argument("--data", required=True, help="the dataset the predictions were made on")
    s.add_argument("--predictions", required=True, help="a predictions file (mvfusenet eval --predictions)")
    s.add_argument("--json", help="write the metrics as JSON to this file")
    s.set_defaults(func=_score)
