"""Several policies' closed-loop reports side by side, and perception quality against safety.

``closed-loop --compare`` runs the oracle planner on ground truth and the planner on each given
model checkpoint through the same episodes; with ``--perception DATA`` each model's AP on that
labelled dataset (:class:`~simlidar.policies.Perceiving`) is set against its pass rate and driving
score: how good must perception be before the car drives safely. ``compare.json``::

    {"perception_data": str|null, "headline": str|null, "plot": str|null,
     "policies": [{"policy": str, "checkpoint": str|null, "perception": {NAME: float|null}|null,
                   "episodes": int, "passed": int, "pass_rate": float, "pass_ci95": [float, float],
                   "driving_score": float|null}]}

Each row pools its report's scenarios (``passed`` of ``episodes``, the Wilson interval of the pooled
rate, the driving score's mean over every episode); ``perception`` is null for a policy on ground
truth; ``headline`` names the figure plotted (the first of the perception figures a model has, null
where none has one: for MVFuseNet, vehicle AP at IoU 0.5, unless the data hold no vehicle);
``plot`` is ``compare.png`` where there is a headline, else null.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path, PurePath

from ..episode.pass_rate import wilson_interval
from ..io import atomic_write
from .report import _fmt

__all__ = ["checkpoint_labels", "compare_markdown", "compare_rows", "safety_png", "write_compare"]


def checkpoint_labels(paths: list[str]) -> list[str]:
    """Short distinct names of checkpoint paths: the fewest trailing path parts (``.pt`` dropped) that
    tell them apart, ``run-a/best`` and ``run-b/best`` for ``out/run-a/best.pt`` and ``out/run-b/best.pt``."""
    parts = [list(PurePath(p[:-3] if p.endswith(".pt") else p).parts) or [p] for p in paths]
    for n in range(1, max(len(p) for p in parts) + 1):
        labels = ["/".join(p[-n:]) for p in parts]
        if len(set(labels)) == len(labels):
            return labels
    return [f"{i + 1}" for i in range(len(paths))]  # the same path given twice: numbered


def _pooled(report: dict) -> tuple[int, int, float | None]:
    """(episodes, passed, driving score) over every scenario of one report."""
    scenarios = report["scenarios"]
    episodes = sum(s["episodes"] for s in scenarios)
    passed = sum(s["passed"] for s in scenarios)
    return episodes, passed, report.get("driving_score")


def compare_rows(reports: list[dict]) -> list[dict]:
    """One ``compare.json`` row per report (see the module's docstring)."""
    rows = []
    for r in reports:
        episodes, passed, score = _pooled(r)
        perception = r.get("perception")
        rows.append({
            "policy": r["policy"],
            "checkpoint": r.get("checkpoint"),
            "perception": None if perception is None else dict(perception),  # as report.json has it
            "episodes": episodes,
            "passed": passed,
            "pass_rate": round(passed / episodes, 4) if episodes else None,
            "pass_ci95": [round(v, 3) for v in wilson_interval(passed, episodes)],
            "driving_score": score,
        })  # fmt: skip
    return rows


def compare_markdown(reports: list[dict]) -> str:
    """Several policies' reports side by side: pooled over the scenarios, each policy's perception
    figures (where it has them), passes and driving score; then per scenario, each policy's passes,
    driving score and safety figures (a report written before the driving score shows ``—`` for it)."""
    names = [r["policy"] for r in reports]
    rows = compare_rows(reports)
    keys = list(dict.fromkeys(k for row in rows for k in (row["perception"] or {})))
    lines = [f"# Closed-loop comparison: {' vs '.join(f'`{n}`' for n in names)}", ""]
    lines += ["| policy | checkpoint | " + "".join(f"{k} | " for k in keys)
              + "passed | pass rate, 95 % interval | driving score |",
              "|---|---|" + "---|" * len(keys) + "---|---|---|"]  # fmt: skip
    for row in rows:
        got = row["perception"] or {}
        lo, hi = row["pass_ci95"]
        lines.append(
            f"| {row['policy']} | {row['checkpoint'] or 'ground truth'} | "
            + "".join(f"{_fmt(got.get(k))} | " for k in keys)
            + f"{row['passed']} / {row['episodes']} | {lo:.2f} to {hi:.2f} | {_fmt(row['driving_score'])} |"
        )
    lines.append("")
    head = " | ".join(f"{n}: passed | {n}: driving score | {n}: collisions | {n}: min TTC (s)" for n in names)
    lines += [f"| scenario | {head} |", "|---|" + "---|---|---|---|" * len(names)]
    by_policy = [{s["scenario"]: s for s in r["scenarios"]} for r in reports]
    for scenario in by_policy[0]:
        cells = []
        for p in by_policy:
            s = p[scenario]
            cells += [f"{s['passed']} / {s['episodes']}", _fmt(s.get("driving_score")), _fmt(s["collision_rate"]),
                      _fmt(s["min_ttc_s"])]  # fmt: skip
        lines.append(f"| {scenario} | " + " | ".join(cells) + " |")
    lines += ["", "Each policy's own report: " + ", ".join(f"[{n}]({n}/report.md)" for n in names) + "."]
    return "\n".join(lines) + "\n"


def safety_png(rows: list[dict], headline: str) -> bytes:
    """The PNG bytes of each model's pass rate (with its 95 % interval) and driving score against its
    ``headline`` perception figure, a point per model; policies on ground truth as dashed lines."""
    import matplotlib  # heavy: only a comparison with perception figures draws

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    models = [r for r in rows if r["perception"] is not None and r["perception"].get(headline) is not None]
    truth = [r for r in rows if r["perception"] is None]
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), dpi=100)
    x = [r["perception"][headline] for r in models]
    for ax, key, label in ((axes[0], "pass_rate", "pass rate"), (axes[1], "driving_score", "driving score")):
        y = [r[key] if r[key] is not None else math.nan for r in models]
        if key == "pass_rate":
            err = [[r["pass_rate"] - r["pass_ci95"][0] for r in models],
                   [r["pass_ci95"][1] - r["pass_rate"] for r in models]]  # fmt: skip
            ax.errorbar(x, y, yerr=err, fmt="o", color="tab:blue", capsize=3, label="model (95 % interval)")
        else:
            ax.plot(x, y, "o", color="tab:blue", label="model")
        for xi, yi, r in zip(x, y, models, strict=True):
            ax.annotate(r["policy"].removeprefix("planner-model-"), (xi, yi), textcoords="offset points",
                        xytext=(4, 4), fontsize=7)  # fmt: skip
        for r in truth:
            if r[key] is not None:
                ax.axhline(r[key], color="tab:green", linestyle="--", linewidth=1, label=f"{r['policy']}, ground truth")
        ax.set_xlabel(f"{headline} (%)")
        ax.set_ylabel(label)
        ax.set_ylim(-0.05, 1.05)
        ax.set_xlim(0.0, 100.0)  # a percentage, so that two comparisons read alike
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle("perception against closed-loop safety", fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def _headline(rows: list[dict]) -> str | None:
    """The perception figure to plot: the first that some model has (not null: a class the data holds)."""
    keys = dict.fromkeys(k for r in rows for k in (r["perception"] or {}))
    return next((k for k in keys if any(r["perception"] and r["perception"].get(k) is not None for r in rows)), None)


def write_compare(out: str | Path, reports: list[dict], perception_data: str | None = None) -> dict:
    """Write ``out/report.md``, ``out/compare.json`` and (with perception figures) ``out/compare.png``;
    returns the JSON."""
    out = Path(out)
    rows = compare_rows(reports)
    headline = _headline(rows)
    plot = None
    if headline is not None:
        plot = "compare.png"
        with atomic_write(out / plot) as f:
            f.write(safety_png(rows, headline))
    payload = {"perception_data": perception_data, "headline": headline, "plot": plot, "policies": rows}
    with atomic_write(out / "compare.json") as f:
        f.write((json.dumps(payload, indent=2) + "\n").encode())
    text = compare_markdown(reports)
    if plot is not None:
        text += f"\n![{headline} against pass rate and driving score]({plot})\n"
    with atomic_write(out / "report.md") as f:
        f.write(text.encode())
    return payload
