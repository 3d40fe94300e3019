"""An ``Evaluation`` as the paper shows it (Table 2's layout) and as the JSON of ``eval`` / ``score``.

JSON (docs/evaluation.md), AP in percent, L2 in centimetres, ``null`` where a value is undefined (a
class without ground truth has no AP; without a true positive, no L2):

    {"frames": int, "checkpoint": str|null, "config": str|null,
     "classes": {"vehicle": {"ap": {"0.5": %, "0.7": %}, "l2_cm": {"0": cm, "1": cm, "3": cm},
                             "yaw_error_deg": {"median": deg, "p90": deg},
                             "gt": int, "detections": int,
                             "l2_cv_true_velocity_cm": {"0": cm, ...}, "l2_cv_tracked_cm": {"0": cm, ...},
                             "tracked_fraction": share}, "pedestrian": {...}, "bicycle": {...}}}

The two constant-velocity baselines forecast the same true positives from their detected centres: with
the actors' true velocities (an oracle), and with the velocities tracked from the detections themselves
(the fair one; ``tracked_fraction`` of the true positives had a track, the others stay put).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..metrics import Evaluation

__all__ = ["evaluation_json", "format_drops", "format_table", "headline", "markdown_table"]


def _number(value: float, scale: float = 1.0) -> float | None:
    return None if value is None or math.isnan(value) else round(value * scale, 4)


def _key(value: float) -> str:
    return f"{value:g}"


def evaluation_json(evaluation: Evaluation, checkpoint: str | None = None, config: str | None = None) -> dict:
    """The documented JSON object of an evaluation."""
    classes = {}
    for semantic, m in evaluation.classes.items():
        classes[semantic.name.lower()] = {
            "ap": {_key(t): _number(v) for t, v in m.ap.items()},
            "l2_cm": {_key(h): _number(v, 100.0) for h, v in m.l2.items()},
            "yaw_error_deg": {k: _number(v) for k, v in m.yaw_error_deg.items()},
            "gt": m.num_gt,
            "detections": m.num_pred,
            "l2_cv_true_velocity_cm": {_key(h): _number(v, 100.0) for h, v in m.l2_constant_velocity.items()},
            "l2_cv_tracked_cm": {_key(h): _number(v, 100.0) for h, v in m.l2_cv_tracked.items()},
            "tracked_fraction": _number(m.tracked_fraction),
        }
    return {"frames": evaluation.frames, "checkpoint": checkpoint, "config": config, "classes": classes}


def headline(evaluation: Evaluation) -> dict[str, float]:
    """Every class's AP (%) at each IoU threshold, by name (``"vehicle AP@0.5"``), in the evaluation's
    class order (vehicles first): the figures set against closed-loop safety. NaN without ground truth."""
    return {f"{c.name.lower()} AP@{_key(t)}": float(v) for c, m in evaluation.classes.items() for t, v in m.ap.items()}


# the baseline rows under each evaluation: label -> ClassMetrics attribute
_BASELINES = {"  cv (true velocity)": "l2_constant_velocity", "  cv (tracked)": "l2_cv_tracked"}


def _cell(value: float | None, width: int) -> str:
    return f"{'-':>{width}}" if value is None or math.isnan(value) else f"{value:>{width}.1f}"


def format_table(rows: Sequence[tuple[str, Evaluation]], baseline: bool = True) -> str:
    """Table 2's layout: one row per named evaluation; per class AP at both IoU thresholds and L2 (cm) at
    each horizon. With ``baseline``, two rows under each evaluation show the L2 of constant-velocity
    forecasts from the same true positives: "cv (true velocity)" with their actors' true velocities (an
    oracle), "cv (tracked)" with the velocities tracked from the detections (the fair baseline)."""
    if not rows:
        return ""
    first = rows[0][1]
    label_w = max(12, *(len(name) + 2 for name, _ in rows), *(len(b) for b in _BASELINES))
    w = 6
    head1, head2, head3 = [" " * label_w], [" " * label_w], [f"{'':<{label_w}}"]
    for semantic, m in first.classes.items():
        n_ap, n_l2 = len(m.ap), len(m.l2)
        group = (n_ap + n_l2) * (w + 1) - 1
        head1.append(f"{semantic.name.lower():^{group}}")
        head2.append(f"{'AP (%)':^{n_ap * (w + 1) - 1}} {'L2 (cm)':^{n_l2 * (w + 1) - 1}}")
        head3.append(" ".join([f"{t:>{w}g}" for t in m.ap] + [f"{h:>{w - 1}g}s" for h in m.l2]))
    lines = [" | ".join(head1), " | ".join(head2), " | ".join(head3)]
    lines.append("-" * len(lines[-1]))
    for name, ev in rows:
        cells = [f"{name:<{label_w}}"]
        for m in ev.classes.values():
            ap = [_cell(v, w) for v in m.ap.values()]
            l2 = [_cell(v * 100.0, w) for v in m.l2.values()]
            cells.append(" ".join(ap + l2))
        lines.append(" | ".join(cells))
        for label, attribute in _BASELINES.items() if baseline else ():
            cv_cells = [f"{label:<{label_w}}"]
            for m in ev.classes.values():
                cv = [" " * w for _ in m.ap] + [_cell(v * 100.0, w) for v in getattr(m, attribute).values()]
                cv_cells.append(" ".join(cv))
            lines.append(" | ".join(cv_cells))
    for s, m in first.classes.items():
        yaw = m.yaw_error_deg
        heading = "" if math.isnan(yaw["median"]) else f"; heading error {yaw['median']:.1f} deg median"
        heading += "" if math.isnan(yaw["median"]) else f", {yaw['p90']:.1f} p90"
        heading += "" if math.isnan(m.tracked_fraction) else f"; {100 * m.tracked_fraction:.0f}% tracked"
        lines.append(f"{s.name.lower():>10}: {m.num_gt} ground truth, {m.num_pred} detections, {m.num_tp} true "
                     f"positives (at IoU {min(m.ap):g}){heading}")  # fmt: skip
    lines.append(f"{first.frames} frames" + (" (counts: first row)" if len(rows) > 1 else ""))
    return "\n".join(lines)


def format_drops(rows: Sequence[tuple[str, Evaluation]]) -> str:
    """Each row's change from the first, in AP points per class and threshold (negative: worse), and in
    L2 (cm) at the longest horizon: how much a model loses on, say, a town it never saw."""
    name0, first = rows[0]
    lines = [f"change from {name0} (AP points; L2 cm at {max(next(iter(first.classes.values())).l2):g} s):"]
    for name, ev in rows[1:]:
        parts = []
        for semantic, m in ev.classes.items():
            m0 = first.classes[semantic]
            ap = "/".join(_signed(m.ap[t] - m0.ap[t]) for t in m.ap)
            h = max(m.l2)
            parts.append(f"{semantic.name.lower()} {ap}, L2 {_signed((m.l2[h] - m0.l2[h]) * 100.0)}")
        lines.append(f"  {name}: " + "; ".join(parts))
    return "\n".join(lines)


def _signed(value: float) -> str:
    return "-" if value is None or math.isnan(value) else f"{value:+.1f}"


def markdown_table(rows: Sequence[tuple[str, Evaluation]], extra: Sequence[dict[str, str]] | None = None) -> str:
    """The metrics as markdown, one table per class (Table 2's column groups side by side are too wide for
    a page): a row per named evaluation with AP at both IoU thresholds, L2 (cm) at each horizon and the
    constant-velocity L2 of the same true positives, with true velocities (*cv true*) and with tracked
    ones (*cv tracked*); ``extra`` adds columns per row (e.g. parameters)."""
    if not rows:
        return ""
    extra = list(extra) if extra is not None else [{} for _ in rows]
    extra_keys = list(extra[0]) if extra else []

    def fmt(v: float) -> str:
        return "-" if v is None or math.isnan(v) else f"{v:.1f}"

    out = []
    for semantic, m0 in rows[0][1].classes.items():
        head = ["", *extra_keys]
        head += [f"AP@{t:g}" for t in m0.ap] + [f"L2 {h:g} s" for h in m0.l2]
        head += [f"cv true L2 {h:g} s" for h in m0.l2 if h > 0] + [f"cv tracked L2 {h:g} s" for h in m0.l2 if h > 0]
        title = "(AP %, L2 cm; cv: constant velocity with the true / the tracked velocity)"
        lines = [f"**{semantic.name.lower()}** {title}", "",
                 "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]  # fmt: skip
        for (name, ev), more in zip(rows, extra, strict=True):
            m = ev.classes[semantic]
            cells = [name, *(more[k] for k in extra_keys)]
            cells += [fmt(v) for v in m.ap.values()] + [fmt(v * 100) for v in m.l2.values()]
            cells += [fmt(m.l2_constant_velocity[h] * 100) for h in m.l2 if h > 0]
            cells += [fmt(m.l2_cv_tracked.get(h, math.nan) * 100) for h in m.l2 if h > 0]
            lines.append("| " + " | ".join(cells) + " |")
        out.append("\n".join(lines))
    return "\n\n".join(out)
