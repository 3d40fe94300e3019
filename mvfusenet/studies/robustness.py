"""How detection holds up as the sensor's conditions change: several models, each on several datasets.

``mvfusenet robustness --model NAME=CKPT ... --data DIR ... --out OUT`` scores every model on every
dataset as ``mvfusenet eval`` does. A name given more than once is one model trained several times
(other seeds): its figures are the mean over those runs and their range. Each dataset's condition is
read from its manifest (its weather, ideal or sensor effects, return mode, footprint), so the rows of a
weather sweep order themselves and the plot draws AP against visibility and rate. OUT holds:

- ``robustness.json``::

    {"models": [{"name": str, "checkpoints": [str]}],
     "datasets": [{"data": str, "label": str, "condition": {"weather": str, "value": float|null,
                   "effects": "sensor"|"ideal", "sensor": str, "returns": str, "footprint": str}}],
     "results": [{"model": str, "checkpoint": str, "data": str, "metrics": EVAL}],
     "summary": [{"model": str, "data": str,
                  "ap": {"vehicle AP@0.5": {"mean": %, "min": %, "max": %}|null, ...}}]}

  (EVAL: the JSON of ``mvfusenet eval``, docs/evaluation.md; ``null`` where no run has a value);
- ``robustness.md``: a table per class, a row per dataset, each model's AP at both thresholds;
- ``robustness.png``: AP against fog's visibility and rain's and snow's rate, a line per model (its
  range over runs shaded) and the clear datasets as dashed lines; bars per dataset where no dataset
  has weather.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import torch

import simlidar.dataset
from simlidar.errors import UsageError
from simlidar.io import atomic_write

from ..checkpoint import load_checkpoint, model_from, resolve_checkpoint
from ..evaluation.results import evaluation_json, headline
from ..evaluation.runner import eval_windows, evaluate_model
from ..metrics import Evaluation

__all__ = [
    "Condition",
    "Result",
    "condition_of",
    "parse_model",
    "robustness_markdown",
    "robustness_plot",
    "run_robustness",
    "summarise",
]

WEATHER_KINDS = ("fog", "rain", "snow")  # the swept kinds, in the plot's column order


@dataclass(frozen=True)
class Condition:
    """What a dataset's sensor saw, from its manifest.

    weather:   "clear", "fog", "rain", "snow", or "drawn" (a mixture's per-sequence draw).
    value:     fog's meteorological optical range (m), rain's or snow's rate (mm/h); else None.
    effects:   "sensor" (the preset's noise and drop) or "ideal" (exact geometry).
    sensor, returns, footprint: the sensor's name, return mode and beam footprint.
    """

    weather: str
    value: float | None
    effects: str
    sensor: str
    returns: str
    footprint: str

    @property
    def label(self) -> str:
        """``clear``, ``fog, MOR 100 m``, ``rain, 25 mm/h``, ``weather drawn per sequence``, with the
        effects, returns and footprint where they are not the preset's defaults."""
        if self.weather == "fog":
            parts = [f"fog, MOR {self.value:g} m"]
        elif self.weather in ("rain", "snow"):
            parts = [f"{self.weather}, {self.value:g} mm/h"]
        elif self.weather == "drawn":
            parts = ["weather drawn per sequence"]
        else:
            parts = ["clear"]
        if self.effects == "ideal":
            parts.append("ideal")
        if self.returns != "strongest":
            parts.append(f"{self.returns} returns")
        if self.footprint != "off":
            parts.append(f"{self.footprint} footprint")
        return "; ".join(parts)

    def sort_key(self) -> tuple:
        """Clear first, then fog from the thinnest to the thickest, rain and snow by rate; ideal effects
        before the sensor's."""
        order = {"clear": 0, "drawn": 1, "fog": 2, "rain": 3, "snow": 4}
        value = -self.value if self.weather == "fog" else (self.value or 0.0)
        return order[self.weather], value, self.effects, self.returns, self.footprint


def condition_of(manifest: Mapping) -> Condition:
    """The condition a dataset was generated in (``simlidar generate``'s manifest, docs/dataset-format.md)."""
    weather = manifest.get("weather") or {}
    kind = weather.get("kind", "clear")
    if kind == "clear" and manifest.get("weather_from") == "mixture":
        kind = "drawn"
    value = weather.get("visibility_m") if kind == "fog" else weather.get("rate_mm_h")
    sensor = manifest.get("sensor", {})
    return Condition(
        weather=kind,
        value=None if value is None else float(value),
        effects=manifest.get("effects", "sensor"),
        sensor=str(sensor.get("name", "?")),
        returns=str(sensor.get("returns", "strongest")),
        footprint=str(sensor.get("footprint", "off")),
    )


def parse_model(text: str) -> tuple[str, str]:
    """``NAME=CKPT`` of ``--model``: a UsageError naming it otherwise."""
    name, sep, path = text.partition("=")
    if not sep or not name.strip() or not path:
        raise UsageError(f"--model {text}: expected NAME=CHECKPOINT (a checkpoint file or a run directory)")
    return name.strip(), path


@dataclass(frozen=True)
class Result:
    """One model run's evaluation on one dataset."""

    model: str
    checkpoint: str
    data: str
    condition: Condition
    evaluation: Evaluation


def summarise(results: Sequence[Result]) -> dict[tuple[str, str], dict[str, tuple[float, float, float]]]:
    """Per (model, data): each headline AP (``"vehicle AP@0.5"``) as (mean, min, max) over the model's runs,
    NaN runs (no ground truth of the class) left out; all NaN where every run is."""
    groups: dict[tuple[str, str], list[dict[str, float]]] = {}
    for r in results:
        groups.setdefault((r.model, r.data), []).append(headline(r.evaluation))
    out = {}
    for key, runs in groups.items():
        stats = {}
        for metric in runs[0]:
            values = [run[metric] for run in runs if not math.isnan(run[metric])]
            stats[metric] = (sum(values) / len(values), min(values), max(values)) if values else (math.nan,) * 3
        out[key] = stats
    return out


def _by_class(results: Sequence[Result]) -> dict[str, list[str]]:
    """The headline metrics (``"vehicle AP@0.5"``) grouped by class, thresholds in order."""
    out: dict[str, list[str]] = {}
    for metric in headline(results[0].evaluation):
        out.setdefault(metric.split(" AP@")[0], []).append(metric)
    return out


def _models(results: Sequence[Result]) -> list[str]:
    return list(dict.fromkeys(r.model for r in results))


def _datasets(results: Sequence[Result]) -> list[tuple[str, Condition]]:
    """Each dataset once, in the conditions' order (clear, fog thinning to thick, rain, snow)."""
    seen = {r.data: r.condition for r in results}
    return sorted(seen.items(), key=lambda item: item[1].sort_key())


def _cell(stats: tuple[float, float, float], runs: int) -> str:
    mean, lo, hi = stats
    if math.isnan(mean):
        return "-"
    return f"{mean:.1f}" if runs == 1 else f"{mean:.1f} ({lo:.1f} to {hi:.1f})"


def robustness_markdown(results: Sequence[Result]) -> str:
    """A table per class: a row per dataset (its condition), a column per model and IoU threshold."""
    if not results:
        return ""
    summary = summarise(results)
    models = _models(results)
    runs = {m: sum(1 for r in results if r.model == m and r.data == results[0].data) for m in models}
    datasets = _datasets(results)
    lines = ["# Detection across sensor conditions", ""]
    for m in models:
        paths = ", ".join(f"`{r.checkpoint}`" for r in results if r.model == m and r.data == results[0].data)
        lines.append(f"- **{m}**: {runs[m]} run{'s' if runs[m] > 1 else ''} ({paths})")
    lines += ["", "AP (%), the mean over a model's runs and, with several, their range in brackets.", ""]
    for cls, cols in _by_class(results).items():
        head = ["dataset", *(f"{m} {k.split(' ', 1)[1]}" for m in models for k in cols)]
        lines += [f"**{cls}**", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for data, cond in datasets:
            cells = [_cell(summary[(m, data)][k], runs[m]) for m in models for k in cols]
            lines.append(f"| {cond.label} (`{Path(data).name}`) | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def robustness_json(results: Sequence[Result]) -> dict:
    """The documented ``robustness.json`` (see the module's docstring)."""
    summary = summarise(results)

    def stat(v: tuple[float, float, float]) -> dict | None:
        return None if math.isnan(v[0]) else {"mean": round(v[0], 4), "min": round(v[1], 4), "max": round(v[2], 4)}

    models = _models(results)
    datasets = _datasets(results)
    return {
        "models": [
            {"name": m, "checkpoints": list(dict.fromkeys(r.checkpoint for r in results if r.model == m))}
            for m in models
        ],
        "datasets": [{"data": d, "label": c.label, "condition": asdict(c)} for d, c in datasets],
        "results": [
            {"model": r.model, "checkpoint": r.checkpoint, "data": r.data, "metrics": evaluation_json(r.evaluation)}
            for r in results
        ],
        "summary": [
            {"model": m, "data": d, "ap": {k: stat(v) for k, v in summary[(m, d)].items()}}
            for m in models
            for d, _ in datasets
        ],
    }


def robustness_plot(results: Sequence[Result], out: str | Path) -> None:
    """AP against each swept weather's value, a row per class at its looser threshold (see the module)."""
    import matplotlib  # plotting only here: the rest of the study needs no matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary = summarise(results)
    models = _models(results)
    datasets = _datasets(results)
    loose = [metrics[0] for metrics in _by_class(results).values()]  # each class's looser threshold
    kinds = [k for k in WEATHER_KINDS if any(c.weather == k for _, c in datasets)]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    cols = max(len(kinds), 1)
    fig, axes = plt.subplots(len(loose), cols, figsize=(4.2 * cols + 1, 2.8 * len(loose)), squeeze=False)
    for row, metric in enumerate(loose):
        if not kinds:  # no sweep: grouped bars, a group per dataset
            ax = axes[row][0]
            width = 0.8 / len(models)
            for j, m in enumerate(models):
                stats = [summary[(m, d)][metric] for d, _ in datasets]
                x = [i + (j - (len(models) - 1) / 2) * width for i in range(len(datasets))]
                err = [[s[0] - s[1] for s in stats], [s[2] - s[0] for s in stats]]
                ax.bar(x, [s[0] for s in stats], width, yerr=err, label=m, color=colours[j % len(colours)])
            ax.set_xticks(range(len(datasets)), [c.label for _, c in datasets], fontsize=7)
            ax.set(ylabel=f"{metric} (%)", ylim=(0, 100))
            continue
        for col, kind in enumerate(kinds):
            ax = axes[row][col]
            swept = sorted((c.value, d) for d, c in datasets if c.weather == kind)
            clear = [d for d, c in datasets if c.weather == "clear"]
            for j, m in enumerate(models):
                colour = colours[j % len(colours)]
                stats = [summary[(m, d)][metric] for _, d in swept]
                xs = [v for v, _ in swept]
                ax.plot(xs, [s[0] for s in stats], "o-", color=colour, label=m)
                ax.fill_between(xs, [s[1] for s in stats], [s[2] for s in stats], color=colour, alpha=0.2)
                for d in clear[:1]:
                    ax.axhline(summary[(m, d)][metric][0], color=colour, ls="--", lw=1)
            if kind == "fog":
                ax.set_xscale("log")
                ax.invert_xaxis()  # thicker fog to the right, as heavier rain and snow
                ax.set_xticks(xs, [f"{v:g}" for v in xs])  # the swept values, not log-scale decades
                ax.minorticks_off()
                ax.set_xlabel("fog: meteorological optical range (m)")
            else:
                ax.set_xlabel(f"{kind}: rate (mm/h)")
            ax.set(ylabel=f"{metric} (%)", ylim=(0, 100))
    axes[0][0].legend(fontsize=8, title="dashed: clear" if kinds else None, title_fontsize=7)
    fig.suptitle("Detection across sensor conditions (mean over runs, range shaded)", fontsize=10)
    fig.tight_layout()
    with atomic_write(Path(out)) as f:
        fig.savefig(f, format="png", dpi=100)
    plt.close(fig)


def run_robustness(
    models: Sequence[tuple[str, str]],
    data: Sequence[str],
    out: str | Path,
    batch_size: int = 4,
    workers: int = 2,
    device: str = "cpu",
    quiet: bool = False,
) -> list[Result]:
    """Score every ``(name, checkpoint)`` on every dataset of ``data``, then write OUT's JSON, table and
    plot. Every checkpoint, dataset and pairing is checked before any compute; nothing is written
    before the last evaluation."""
    from tqdm import tqdm  # the progress bar only

    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a directory")
    if device == "cuda" and not torch.cuda.is_available():
        raise UsageError("--device cuda: no CUDA device is available")
    if len(set(data)) != len(data):
        raise UsageError(f"--data {next(d for d in data if data.count(d) > 1)}: given twice")
    paths = [(name, resolve_checkpoint(path)) for name, path in models]
    files = [p for _, p in paths]
    if len(set(files)) != len(files):
        raise UsageError(f"--model {next(p for p in files if files.count(p) > 1)}: given twice")
    checkpoints = [(name, path, load_checkpoint(path)) for name, path in paths]
    datasets = [simlidar.dataset.open(d) for d in data]
    pairs = list(zip(data, datasets, strict=True))
    windows = [  # every pairing refused before any compute
        [eval_windows(ckpt.config, ds, f"--data {d} (for --model {name}={path})") for d, ds in pairs]
        for name, path, ckpt in checkpoints
    ]
    conditions = [condition_of(ds.manifest) for ds in datasets]
    results = []
    total = sum(len(w) for row in windows for w in row)
    with tqdm(total=total, desc="robustness", unit="frame", disable=quiet, dynamic_ncols=True) as bar:
        for (name, path, ckpt), row in zip(checkpoints, windows, strict=True):
            model = model_from(ckpt, path).to(device)
            for d, ds, cond, w in zip(data, datasets, conditions, row, strict=True):
                bar.set_postfix_str(f"{name} on {Path(d).name}")
                _, ev = evaluate_model(model, ds, w, batch_size=batch_size, workers=workers, device=device,
                                       progress=bar.update)  # fmt: skip
                results.append(Result(name, str(path), d, cond, ev))
    out.mkdir(parents=True, exist_ok=True)
    with atomic_write(out / "robustness.json") as f:
        f.write((json.dumps(robustness_json(results), indent=2) + "\n").encode())
    with atomic_write(out / "robustness.md") as f:
        f.write(robustness_markdown(results).encode())
    robustness_plot(results, out / "robustness.png")
    return results
