"""A study's table (markdown, the paper's layout) and its bar plot."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from simlidar.io import atomic_write

from ..evaluation.results import markdown_table

__all__ = ["study_markdown", "study_plot"]


def study_markdown(study: str, paper_table: str, base, rows: Sequence) -> str:
    """One table per class, one row per variant: parameters, steps, AP at both thresholds, L2 (cm) at
    0/1/3 s and the constant-velocity L2 of the same true positives (true and tracked velocities)."""
    if not rows:
        return ""
    budget = f"{base.steps} steps" if base.steps is not None else f"{base.minutes} minutes"
    lines = [
        f"# {study} (the paper's {paper_table}) on synthetic data",
        "",
        f"Config `{base.config}`, batch {base.batch_size}, {budget} per variant; trained on "
        f"{', '.join(f'`{d}`' for d in base.data)}, evaluated on every frame of `{base.val}`.",
        "",
        markdown_table(
            [(r.label, r.evaluation) for r in rows], [{"params": f"{r.params:,}", "steps": str(r.steps)} for r in rows]
        ),
    ]
    return "\n".join(lines) + "\n"


def study_plot(rows: Sequence, out: str | Path, title: str) -> None:
    """Grouped bars: AP per class and threshold (left), L2 at 3 s per class (right), one colour per variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
