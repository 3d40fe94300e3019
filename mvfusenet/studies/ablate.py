"""``mvfusenet ablate``: one of the paper's three studies, trained and evaluated on synthetic data.

    temporal-views  Table 2: temporal fusion in RV / BEV / both (BEV backbone, sequential)
    backbone-views  Table 3: backbone in RV / BEV / both (both-view temporal fusion, sequential)
    strategy        Table 4: one-shot / sequential fusion (both views everywhere)

Each variant (at matched parameter counts, ``model.architecture``) is trained with the same options and
budget into ``OUT/<variant>/`` (a normal run directory: rerunning the command resumes an unfinished
one and skips a finished one, so the three studies may share one OUT and the variants they have in
common), then its best.pt is evaluated on every frame of ``val``. Written, for study NAME:

    OUT/NAME.md     the paper's layout, one row per variant, with parameter counts and steps trained
    OUT/NAME.json   {"study", "config", "budget", "batch_size", "variants": [{"variant", "label", "params",
                    "steps", "run", "metrics": <the eval JSON>}]}
    OUT/NAME.png    AP per class and threshold, and L2 at 3 s, per variant
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import simlidar.dataset
from simlidar.errors import InputError
from simlidar.io import atomic_write

from ..checkpoint import load_checkpoint, model_from
from ..config import Variant
from ..data import WindowDataset
from ..evaluation.results import evaluation_json
from ..evaluation.runner import evaluate_model
from ..model.variants import STUDIES, count_parameters
from ..training.loop import train
from .tables import study_markdown, study_plot

__all__ = ["STUDY_NAMES", "StudyRow", "run_study", "study_rows"]

# command-line study name -> (model.variants.STUDIES key, label of each variant, the paper's table)
STUDY_NAMES: dict[str, tuple[str, Callable[[Variant], str], str]] = {
    "temporal-views": ("temporal", lambda v: v.temporal.upper().replace("BOTH", "Both"), "Table 2"),
    "backbone-views": ("backbone", lambda v: v.backbone.upper().replace("BOTH", "Both"), "Table 3"),
    "strategy": ("strategy", lambda v: {"sequential": "Sequential", "one-shot": "One Shot"}[v.strategy], "Table 4"),
}


@dataclass(frozen=True)
class StudyRow:
    """One trained and evaluated variant."""

    variant: Variant
    label: str
    params: int
    steps: int
    run: Path
    evaluation: object  # metrics.Evaluation


def study_rows(study: str) -> list[tuple[Variant, str]]:
    """The variants of a study with their table labels, in the paper's row order."""
    if study not in STUDY_NAMES:
        raise InputError(f"unknown study {study!r}; known: {', '.join(STUDY_NAMES)}")
    key, label, _ = STUDY_NAMES[study]
    variants = STUDIES[key]
    if key == "strategy":  # the paper lists one-shot first
        variants = tuple(reversed(variants))
    return [(v, label(v)) for v in variants]


def _slug(v: Variant) -> str:
    return f"temporal-{v.temporal}_backbone-{v.backbone}_{v.strategy}"


def run_study(study: str, base, out: str | Path, workers: int = 2) -> list[StudyRow]:
    """Train and evaluate every variant of ``study`` with ``base`` (a ``TrainOptions`` whose ``out`` is
    ignored), then write OUT's table, JSON and plot."""

    out = Path(out)
    rows = study_rows(study)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out}: exists and is not a directory")
    val = simlidar.dataset.open(base.val)
    done: list[StudyRow] = []
    for variant, label in rows:
        run = out / _slug(variant)
        opts = dataclasses.replace(
            base, out=run, temporal=variant.temporal, backbone=variant.backbone, strategy=variant.strategy,
            resume=(run / "last.pt").is_file(),
        )  # fmt: skip
        finished = _finished(run)
        if not finished:
            summary = train(opts)
            if summary.interrupted:
                raise KeyboardInterrupt(f"{label} stopped at step {summary.step}; rerun the command to resume")
        ckpt_path = run / "best.pt" if (run / "best.pt").is_file() else run / "last.pt"
        ckpt = load_checkpoint(ckpt_path)
        model = model_from(ckpt, ckpt_path).to(base.device)
        windows = WindowDataset(val, val.sensor.elevation, model.config)
        _, ev = evaluate_model(model, val, windows, workers=workers, device=base.device)
        steps = int(load_checkpoint(run / "last.pt").step)
        done.append(StudyRow(variant, label, count_parameters(model), steps, run, ev))
        _write(study, base, out, done)
    return done


def _finished(run: Path) -> bool:

    last = run / "last.pt"
    if not last.is_file():
        return False
    ckpt = load_checkpoint(last)
    return ckpt.step >= int(ckpt.extra["plan"]["total_steps"])


def _write(study: str, base, out: Path, rows: list[StudyRow]) -> None:

    budget = {"steps": base.steps} if base.steps is not None else {"minutes": base.minutes}
    payload = {
        "study": study,
        "config": base.config,
        "budget": budget,
        "batch_size": base.batch_size,
        "variants": [
            {
                "variant": dataclasses.asdict(r.variant),
                "label": r.label,
                "params": r.params,
                "steps": r.steps,
                "run": str(r.run),
                "metrics": evaluation_json(r.evaluation, str(r.run), base.config),
            }
            for r in rows
        ],
    }
    with atomic_write(out / f"{study}.json") as f:
        f.write((json.dumps(payload, indent=2) + "\n").encode())
    _, _, table = STUDY_NAMES[study]
    with atomic_write(out / f"{study}.md") as f:
        f.write(study_markdown(study, table, base, rows).encode())
    spent = f"{base.steps} steps" if base.steps is not None else f"{base.minutes} minutes"
    study_plot(rows, out / f"{study}.png", f"{study} ({base.config}, {spent} per variant)")
