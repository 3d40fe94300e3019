"""Pictures of a run: learning curves from metrics.csv, and BEV frames with the model's real outputs.

BEV frames follow the paper's Figure 4: ground truth in green (boxes and their true 3 s futures),
detections in a colour per class with their forecast waypoints, over the reference sweep's points and
the map's drivable area. Forward is up and left is left (docs/conventions.md).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from simlidar.classes import Semantic
from simlidar.geometry import bev_box_corners
from simlidar.io import atomic_write

from ..detections import FrameDetections, GroundTruth

__all__ = ["DETECTION_COLOURS", "GT_COLOUR", "plot_bev_frame", "plot_learning_curves"]

GT_COLOUR = (0.1, 0.7, 0.2)
DETECTION_COLOURS = {
    int(Semantic.VEHICLE): (0.9, 0.1, 0.1),
    int(Semantic.PEDESTRIAN): (1.0, 0.55, 0.0),
    int(Semantic.BICYCLE): (0.55, 0.2, 0.85),
}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path, dpi: int) -> None:
    with atomic_write(path) as f:
        fig.savefig(f, format="png", dpi=dpi, bbox_inches="tight")


def plot_learning_curves(rows: Sequence[dict], out: str | Path, title: str = "", dpi: int = 100) -> None:
    """Losses, learning rate and validation metrics against the step, from metrics.csv rows."""
    plt = _pyplot()
    series: dict[str, list[tuple[int, float]]] = defaultdict(list)
    for r in rows:
        series[r["name"]].append((int(r["step"]), float(r["value"])))
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    ax = axes[0, 0]
    for name in ("loss/total", "loss/classification", "loss/box", "loss/trajectory"):
        if series.get(name):
            s, v = zip(*series[name], strict=True)
            ax.plot(s, v, label=name.split("/")[1], linewidth=1)
    ax.set(title="training loss", xlabel="step", yscale="log")
    ax.legend(fontsize=8)
    ax = axes[0, 1]
    if series.get("train/lr"):
        s, v = zip(*series["train/lr"], strict=True)
        ax.plot(s, v, color="k", linewidth=1)
    ax.set(title="learning rate", xlabel="step", yscale="log")
    ax = axes[1, 0]
    for name in sorted(n for n in series if n.startswith("val/") and "/ap@" in n):
        s, v = zip(*series[name], strict=True)
        ax.plot(s, v, marker="o", markersize=3, label=name[4:], linewidth=1)
    if series.get("val/mean_ap"):
        s, v = zip(*series["val/mean_ap"], strict=True)
        ax.plot(s, v, marker="s", color="k", label="mean AP", linewidth=2)
    ax.set(title="validation AP (%)", xlabel="step", ylim=(0, 100))
    if ax.lines:
        ax.legend(fontsize=7, ncol=2)
    ax = axes[1, 1]
    for name in sorted(n for n in series if n.startswith("val/") and n.endswith("l2@3s")):
        s, v = zip(*series[name], strict=True)
        ax.plot(s, np.asarray(v) * 100, marker="o", markersize=3, label=name[4:], linewidth=1)
    ax.set(title="validation L2 at 3 s (cm)", xlabel="step")
    if ax.lines:
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    _save(fig, Path(out), dpi)
    plt.close(fig)


def _box_patch(ax, box: np.ndarray, colour, width: float, style: str = "-") -> None:
    from matplotlib.patches import Polygon

    c = bev_box_corners(box[None])[0]
    ax.add_patch(Polygon(np.stack([c[:, 1], c[:, 0]], axis=1), closed=True, fill=False, edgecolor=colour,
                         linewidth=width, linestyle=style))  # fmt: skip
    # a tick from the centre to the front edge shows the heading
    front = c[[0, 3]].mean(axis=0)
    ax.plot([box[1], front[1]], [box[0], front[0]], color=colour, linewidth=width)


def plot_bev_frame(
    out: str | Path,
    points: np.ndarray,
    detections: FrameDetections,
    truth: GroundTruth,
    roi_m: float,
    drivable: np.ndarray | None = None,
    title: str = "",
    dpi: int = 110,
) -> None:
    """One frame, drawn at plot (y, x) with the y axis running right to left (left is left): points (N, 3)
    of the reference sweep, the drivable area raster (n, n) on the BEV grid of
    side ``roi_m`` (row 0 forward), ground truth in green and detections per class, each with its 3 s."""
    plt = _pyplot()
    half = roi_m / 2
    fig, ax = plt.subplots(figsize=(8, 8))
    ax.set_facecolor((0.06, 0.06, 0.08))
    if drivable is not None:
        ax.imshow(np.where(drivable[..., None] > 0.5, (0.2, 0.2, 0.24), (0.06, 0.06, 0.08)),
                  extent=(half, -half, -half, half), interpolation="nearest")  # fmt: skip
    inside = (np.abs(points[:, 0]) < half) & (np.abs(points[:, 1]) < half)
    p = points[inside]
    ax.scatter(p[:, 1], p[:, 0], s=0.3, c=np.clip((p[:, 2] + 2.0) / 4.0, 0, 1), cmap="Greys_r", vmin=-0.3, vmax=1.2,
               linewidths=0)  # fmt: skip
    for k in range(len(truth)):
        _box_patch(ax, truth.boxes[k], GT_COLOUR, 1.6)
        fut = truth.future[k][truth.future_valid[k]]
        if len(fut):
            path = np.vstack([truth.boxes[k, :2], fut])
            ax.plot(path[:, 1], path[:, 0], color=GT_COLOUR, linewidth=1.2, linestyle="--")
    for k in range(len(detections)):
        colour = DETECTION_COLOURS.get(int(detections.classes[k]), (1, 1, 1))
        alpha = float(np.clip(detections.scores[k], 0.3, 1.0))
        _box_patch(ax, detections.boxes[k], (*colour, alpha), 1.1)
        path = np.vstack([detections.boxes[k, :2], detections.waypoints[k]])
        ax.plot(path[:, 1], path[:, 0], color=(*colour, alpha), linewidth=1.0)
        ax.plot(path[10::10, 1], path[10::10, 0], "o", color=(*colour, alpha), markersize=2.5)
    ax.plot([0], [0], marker=(3, 0, 0), color="w", markersize=9)
    ax.set(xlim=(half, -half), ylim=(-half, half), aspect="equal", xlabel="y (m, left positive)",
           ylabel="x (m, forward)")  # fmt: skip
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=GT_COLOUR, linestyle="--", label="ground truth, 3 s future")]
    handles += [Line2D([], [], color=DETECTION_COLOURS[int(c)], label=f"{c.name.lower()}: detection, forecast")
                for c in (Semantic.VEHICLE, Semantic.PEDESTRIAN, Semantic.BICYCLE)]  # fmt: skip
    ax.legend(handles=handles, loc="lower left", fontsize=8, framealpha=0.8)
    ax.set_title(title, fontsize=10)
    _save(fig, Path(out), dpi)
    plt.close(fig)
