"""A study's table (markdown, the paper's layout) and its bar plot."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

__all__ = ["study_markdown", "study_plot"]


def _fmt(v: float | None, scale: float = 1.0) -> str:
    return "-" if v is None or math.isnan(v) else f"{v * scale:.1f}"


def study_markdown(study: str, paper_table: str, base, rows: Sequence) -> str:
    """One row per variant: params, steps, then per class AP at both thresholds and L2 (cm) at 0/1/3 s,
    with the constant-velocity L2 of the same true positives in a second row."""
    if not rows:
        return ""
    first = rows[0].evaluation
    head = ["variant", "params", "steps"]
    for semantic, m in first.classes.items():
        n = semantic.name.lower()
        head += [f"{n} AP@{t:g}" for t in m.ap] + [f"{n} L2 {h:g}s" for h in m.l2]
    budget = f"{base.steps} steps" if base.steps is not None else f"{base.minutes} minutes"
    lines = [
        f"# {study} (the paper's {paper_table}) on synthetic data",
        "",
        f"Config `{base.config}`, batch {base.batch_size}, {budget} per variant; trained on "
        f"{', '.join(f'`{d}`' for d in base.data)}, evaluated on every frame of `{base.val}`. AP in %, L2 in cm; "
        "*cv* rows: constant-velocity forecasts of the same true positives with their true velocities.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for r in rows:
        cells, cv = [r.label, f"{r.params:,}", str(r.steps)], [f"{r.label} (cv)", "", ""]
        for m in r.evaluation.classes.values():
            cells += [_fmt(v) for v in m.ap.values()] + [_fmt(v, 100) for v in m.l2.values()]
            cv += ["" for _ in m.ap] + [_fmt(v, 100) for v in m.l2_constant_velocity.values()]
        lines += ["| " + " | ".join(cells) + " |", "| " + " | ".join(cv) + " |"]
    return "\n".join(lines) + "\n"


def study_plot(rows: Sequence, out: str | Path, title: str) -> None:
    """Grouped bars: AP per class and threshold (left), L2 at 3 s per class (right), one colour per variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from simlidar.io import atomic_write

    if not rows:
        return
    first = rows[0].evaluation
    ap_keys = [(s, t) for s, m in first.classes.items() for t in m.ap]
    classes = list(first.classes)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    width = 0.8 / len(rows)
    for k, r in enumerate(rows):
        ev = r.evaluation
        ap = [ev.classes[s].ap[t] for s, t in ap_keys]
        l2 = [ev.classes[s].l2[3.0] * 100 for s in classes]
        x1 = np.arange(len(ap_keys)) + (k - (len(rows) - 1) / 2) * width
        x2 = np.arange(len(classes)) + (k - (len(rows) - 1) / 2) * width
        a1.bar(x1, np.nan_to_num(ap), width, label=r.label)
        a2.bar(x2, np.nan_to_num(l2), width, label=r.label)
    a1.set_xticks(range(len(ap_keys)), [f"{s.name.lower()}\nIoU {t:g}" for s, t in ap_keys], fontsize=8)
    a1.set(ylabel="AP (%)", ylim=(0, 100), title="detection")
    a2.set_xticks(range(len(classes)), [s.name.lower() for s in classes], fontsize=8)
    a2.set(ylabel="L2 at 3 s (cm)", title="forecast (true positives)")
    a1.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    with atomic_write(Path(out)) as f:
        fig.savefig(f, format="png", dpi=100)
    plt.close(fig)
