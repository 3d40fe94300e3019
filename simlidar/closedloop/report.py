"""The closed-loop report: ``report.json`` (the schema below), ``report.md`` and failure animations.

``report.json``::

    {"policy": str, "checkpoint": str|null, "perception": {NAME: float|null}|null, "driving_score": float,
     "scenarios": [{"scenario": str, "episodes": int, "passed": int, "pass_ci95": [float, float],
       "criteria": {NAME: {"threshold": float, "passed": int, "worst": float|null}},
       "collision_rate": float, "min_ttc_s": float|null, "mean_progress_m": float, "max_jerk": float,
       "driving_score": float, "route_completion": float, "infraction_penalty": float,
       "infractions": {INFRACTION: int},
       "swept": [KEY], "failing_draws": [{"seed": int, "params": {KEY: float}, "failed": [NAME]}],
       "plot": str|null,
       "runs": [{"seed": int, "end": str, "passed": bool, "driving_score": float, "route_completion": float,
                 "infraction_penalty": float, "infractions": {INFRACTION: int}, "off_route_fraction": float,
                 "params": {KEY: float}}]}]}

``checkpoint`` is the model a policy ran (null for one without); ``perception`` its figures on a
labelled dataset where asked for (``--perception``, :class:`~simlidar.policies.Perceiving`; NaN as
null), else null.

``passed`` counts episodes that met every criterion (per criterion: that met it), ``pass_ci95`` is
the 95 % Wilson interval of the pass rate (simlidar.episode.pass_rate); ``worst`` is the
worst value over the episodes (the smallest for ``min_ttc_s``, the largest otherwise);
``collision_rate`` the share of episodes with a collision or a kerb strike; ``min_ttc_s`` the
smallest time to collision seen; ``max_jerk`` the largest |jerk| (m/s³). JSON has no infinity: a
value that is infinite (no actor ever within reach, a route never completed) is written as null.

The driving score is CARLA's (simlidar.episode.score): per episode (``runs``, in seed order) route
completion R times the infraction penalty P; a scenario's ``driving_score``, ``route_completion``
and ``infraction_penalty`` are the means over its episodes, its ``infractions`` the counts summed
over them (INFRACTION: collisions_pedestrian, collisions_vehicle, collisions_static, red_lights,
stop_signs); the top-level ``driving_score`` is the mean over every episode of every scenario.

Swept event parameters (simlidar.episode.draws): KEY is the parameter's key in the scenario file,
``events[0].gap_m``. Each run's ``params`` are the values its episode drew (``{}`` with nothing
swept, exactly as drawn); ``swept`` lists the keys; ``failing_draws`` has every failed episode's
seed, values and failed criteria; ``plot`` is the PNG of pass/fail over the swept parameters
(``plots/<scenario>.png``, relative to the report) where one or two are swept, else null.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..episode.pass_rate import wilson_interval
from ..episode.score import PENALTIES
from ..io import atomic_write
from .runner import EpisodeResult
from .sweep_plot import pass_fail_png

__all__ = ["scenario_summary", "write_report"]

_SMALLER_IS_WORSE = {"min_ttc_s"}


def _num(x: float) -> float | None:
    return None if not math.isfinite(x) else round(float(x), 4)


def _run(r: EpisodeResult) -> dict:
    """One episode's entry of a scenario's ``runs``."""
    score = r.score
    return {
        "seed": r.seed,
        "end": r.end,
        "passed": r.passed,
        "driving_score": round(score.score, 4),
        "route_completion": round(score.route_completion, 4),
        "infraction_penalty": round(score.penalty, 4),
        "infractions": score.infractions.counts(),
        "off_route_fraction": round(score.infractions.off_route_fraction, 4),
        "params": dict(r.params),
    }


def _mean(values: list[float]) -> float | None:
    return round(float(np.mean(values)), 4) if values else None


def scenario_summary(name: str, results: list[EpisodeResult]) -> dict:
    """One scenario's entry of ``report.json``."""
    criteria: dict[str, dict] = {}
    for key in results[0].verdicts if results else ():
        verdicts = [r.verdicts[key] for r in results]
        pick = min if key in _SMALLER_IS_WORSE else max
        criteria[key] = {
            "threshold": _num(verdicts[0].threshold),
            "passed": sum(v.passed for v in verdicts),
            "worst": _num(pick(v.worst for v in verdicts)),
        }
    passed = sum(r.passed for r in results)
    swept = list(dict.fromkeys(k for r in results for k in r.params))
    failing = [
        {"seed": r.seed, "params": dict(r.params), "failed": [k for k, v in r.verdicts.items() if not v.passed]}
        for r in results
        if not r.passed
    ]
    return {
        "scenario": name,
        "episodes": len(results),
        "passed": passed,
        "pass_ci95": [round(v, 3) for v in wilson_interval(passed, len(results))],
        "criteria": criteria,
        "collision_rate": _num(np.mean([r.trace.collided.any() for r in results])) if results else None,
        "min_ttc_s": _num(min(float(r.trace.min_ttc_s.min()) for r in results)) if results else None,
        "mean_progress_m": _num(np.mean([r.trace.progress_m[-1] for r in results])) if results else None,
        "max_jerk": _num(max(float(np.abs(r.trace.jerk).max(initial=0.0)) for r in results)) if results else None,
        "driving_score": _mean([r.score.score for r in results]),
        "route_completion": _mean([r.score.route_completion for r in results]),
        "infraction_penalty": _mean([r.score.penalty for r in results]),
        "infractions": {k: sum(r.score.infractions.counts()[k] for r in results) for k in PENALTIES},
        "swept": swept,
        "failing_draws": failing,
        "plot": None,
        "runs": [_run(r) for r in results],
    }


def _fmt(x) -> str:
    return "—" if x is None else (f"{x:.2f}" if isinstance(x, float) else str(x))


# report.md's short names of the infractions, in the order of PENALTIES
_INFRACTION_NAMES = {
    "collisions_pedestrian": "pedestrian",
    "collisions_vehicle": "vehicle",
    "collisions_static": "static",
    "red_lights": "red light",
    "stop_signs": "stop sign",
}


def _infraction_text(counts: dict[str, int], off_route: float = 0.0) -> str:
    """``vehicle 1, red light 2`` (with the share of the route outside its lanes); ``—`` for none."""
    parts = [f"{_INFRACTION_NAMES[k]} {n}" for k, n in counts.items() if n]
    if off_route > 0:
        parts.append(f"off route {100 * off_route:.0f} %")
    return ", ".join(parts) or "—"


def _drawn(x: float | None) -> str:
    return "—" if x is None else f"{x:.4g}"


def _failing_text(failing: list[dict]) -> str:
    """``seed 3 (events[0].gap_m 4.21: no_collision)``, one per failed episode."""
    return "; ".join(
        f"seed {f['seed']} ({', '.join(f'{k} {_drawn(v)}' for k, v in f['params'].items())}: {', '.join(f['failed'])})"
        for f in failing
    )


def _markdown(
    policy: str,
    summaries: list[dict],
    failures: dict[str, list[str]],
    mean_score: float | None,
    checkpoint: str | None = None,
    perception: dict[str, float | None] | None = None,
) -> str:
    lines = [f"# Closed-loop report: policy `{policy}`", ""]
    if checkpoint is not None:
        lines += [f"Model: `{checkpoint}`", ""]
    if perception is not None:
        lines += ["Perception: " + ", ".join(f"{k} {_fmt(v)}" for k, v in perception.items()), ""]
    lines += [
        f"Driving score (CARLA leaderboard: route completion times infraction penalties, mean over all episodes): "
        f"**{_fmt(mean_score)}**",
        "",
        "| scenario | passed | pass rate, 95 % interval | driving score | route completion | infraction penalty "
        "| infractions | collision rate | min TTC (s) | mean progress (m) | max jerk (m/s³) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s in summaries:
        lines.append(
            f"| {s['scenario']} | {s['passed']} / {s['episodes']} | {s['pass_ci95'][0]:.2f} to {s['pass_ci95'][1]:.2f} "
            f"| {_fmt(s['driving_score'])} | {_fmt(s['route_completion'])} | {_fmt(s['infraction_penalty'])} "
            f"| {_infraction_text(s['infractions'])} "
            f"| {_fmt(s['collision_rate'])} "
            f"| {_fmt(s['min_ttc_s'])} "
            f"| {_fmt(s['mean_progress_m'])} | {_fmt(s['max_jerk'])} |"
        )
    for s in summaries:
        lines += ["", f"## {s['scenario']}", "", "| criterion | threshold | passed | worst |", "|---|---|---|---|"]
        for name, c in s["criteria"].items():
            lines.append(f"| {name} | {_fmt(c['threshold'])} | {c['passed']} / {s['episodes']} | {_fmt(c['worst'])} |")
        swept = s["swept"]
        lines += [
            "",
            "| seed | end | passed | driving score | route completion | infraction penalty | infractions |"
            + "".join(f" {k} |" for k in swept),
            "|---|---|---|---|---|---|---|" + "---|" * len(swept),
        ]
        for run in s["runs"]:
            lines.append(
                f"| {run['seed']} | {run['end']} | {'yes' if run['passed'] else 'no'} | {run['driving_score']:.3f} "
                f"| {run['route_completion']:.2f} | {run['infraction_penalty']:.2f} "
                f"| {_infraction_text(run['infractions'], run['off_route_fraction'])} |"
                + "".join(f" {_drawn(run['params'].get(k))} |" for k in swept)
            )
        if swept:
            lines += ["", f"Failing draws: {_failing_text(s['failing_draws']) or 'none'}."]
        if s["plot"]:
            lines += ["", f"![pass/fail over {', '.join(swept)}]({s['plot']})"]
        for gif in failures.get(s["scenario"], []):
            lines += ["", f"![failure]({gif})"]
    return "\n".join(lines) + "\n"


def _save_gif(frames: np.ndarray, path: Path) -> None:
    from PIL import Image

    images = [Image.fromarray(f) for f in frames]
    with atomic_write(path) as f:
        images[0].save(f, format="GIF", save_all=True, append_images=images[1:], duration=200, loop=0)


def write_report(
    out: str | Path,
    policy: str,
    results: dict[str, list[EpisodeResult]],
    *,
    checkpoint: str | None = None,
    perception: dict[str, float] | None = None,
) -> dict:
    """Write ``out/report.json``, ``out/report.md`` and one GIF per failed episode; returns the JSON."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summaries, failures = [], {}
    for name, episodes in results.items():
        summary = scenario_summary(name, episodes)
        if 1 <= len(summary["swept"]) <= 2 and episodes:
            keys = tuple(summary["swept"])
            values = np.array([[r.params.get(k, np.nan) for k in keys] for r in episodes], float)
            png = pass_fail_png(name, keys, values, np.array([r.passed for r in episodes]))
            summary["plot"] = f"plots/{name.replace('/', '-')}.png"
            (out / "plots").mkdir(exist_ok=True)
            with atomic_write(out / summary["plot"]) as f:
                f.write(png)
        summaries.append(summary)
        for r in episodes:
            if not r.passed and r.frames is not None:
                gif = f"failures/{name.replace('/', '-')}-seed{r.seed}-{r.end}.gif"
                (out / "failures").mkdir(exist_ok=True)
                _save_gif(r.frames, out / gif)
                failures.setdefault(name, []).append(gif)
    mean_score = _mean([r.score.score for episodes in results.values() for r in episodes])
    if perception is not None:
        perception = {k: _num(v) for k, v in perception.items()}
    report = {"policy": policy, "checkpoint": checkpoint, "perception": perception, "driving_score": mean_score,
              "scenarios": summaries}  # fmt: skip
    with atomic_write(out / "report.json") as f:
        f.write((json.dumps(report, indent=2) + "\n").encode())
    with atomic_write(out / "report.md") as f:
        f.write(_markdown(policy, summaries, failures, mean_score, checkpoint, perception).encode())
    return report
