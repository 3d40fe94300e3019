"""`simlidar render`: a picture of one frame — BEV above (map layers, points, boxes, track ids,
past and future trajectories, stop lines coloured by their signal), the range image and its labels
beneath.

Forward is up and left is left in the BEV, as in the BEV grid convention (docs/conventions.md).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .classes import Semantic
from .dataset.level import level_points
from .dataset.reader import Frame
from .geometry import bev_corners
from .io import atomic_write
from .signal_states import SignalState, stop_line_segments

__all__ = ["CLASS_COLOURS", "SIGNAL_COLOURS", "render_frame"]

# One colour per class: actors bright, the static world muted.
CLASS_COLOURS: dict[int, tuple[float, float, float]] = {
    Semantic.NONE: (0.0, 0.0, 0.0),
    Semantic.ROAD: (0.45, 0.45, 0.50),
    Semantic.SIDEWALK: (0.70, 0.62, 0.55),
    Semantic.CROSSING: (0.85, 0.85, 0.85),
    Semantic.KERB: (0.80, 0.55, 0.35),
    Semantic.TERRAIN: (0.45, 0.55, 0.35),
    Semantic.BUILDING: (0.55, 0.45, 0.65),
    Semantic.VEGETATION: (0.20, 0.60, 0.25),
    Semantic.POLE: (0.95, 0.80, 0.20),
    Semantic.OTHER: (0.60, 0.60, 0.60),
    Semantic.VEHICLE: (0.10, 0.45, 0.95),
    Semantic.PEDESTRIAN: (0.95, 0.25, 0.20),
    Semantic.BICYCLE: (0.95, 0.55, 0.05),
    Semantic.WEATHER: (0.55, 0.95, 1.00),  # fog, drops, flakes: pale cyan, apart from every surface
    Semantic.EGO: (1.00, 0.40, 0.85),  # the ego's own body (kept self-returns): pink, apart from the actors
}
# One colour per signal state, as the lights show them; off and unknown grey.
SIGNAL_COLOURS: dict[int, tuple[float, float, float]] = {
    SignalState.UNKNOWN: (0.55, 0.55, 0.55),
    SignalState.RED: (1.00, 0.10, 0.10),
    SignalState.AMBER: (1.00, 0.70, 0.00),
    SignalState.GREEN: (0.10, 0.90, 0.20),
    SignalState.GREEN_YIELD: (0.55, 1.00, 0.55),
    SignalState.RED_AMBER: (1.00, 0.45, 0.00),
    SignalState.GREEN_STOP: (0.70, 0.85, 0.10),
    SignalState.OFF_BLINKING: (1.00, 0.95, 0.40),
    SignalState.OFF: (0.80, 0.80, 0.80),
}
_MAP_TINT = {  # layer -> RGB drawn under the points: dark, so that the points stand out
    "drivable_area": (0.17, 0.17, 0.20),
    "sidewalks": (0.24, 0.21, 0.18),
    "crossings": (0.30, 0.30, 0.34),
    "lane_boundaries": (0.40, 0.40, 0.42),
    "lane_centerlines": (0.45, 0.40, 0.20),
}


def _class_rgb(label: np.ndarray) -> np.ndarray:
    table = np.zeros((256, 3))
    for k, c in CLASS_COLOURS.items():
        table[int(k)] = c
    return table[label]


def render_frame(frame: Frame, out: str | Path, colour: str = "class", roi: float = 100.0, dpi: int = 110) -> None:
    """Draw ``frame`` to a PNG at ``out`` (written atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Polygon

    if colour not in ("class", "height"):
        raise ValueError(f"colour must be 'class' or 'height', got '{colour}'")
    half = roi / 2.0
    sweep = frame.sweep
    fig = plt.figure(figsize=(9.0, 13.0), facecolor="white")
    grid = fig.add_gridspec(3, 1, height_ratios=[9.0, 1.4, 1.4], hspace=0.25)
    ax = fig.add_subplot(grid[0])

    # Map layers: an RGB image of the BEV grid (row 0 forward, column 0 left), drawn so that
    # plot x = the sensor's -y (left on the left) and plot y = the sensor's x (forward up).
    res = 0.25
    raster = frame.map.rasterize(frame.label_pose, roi, res)  # the boxes' frame (docs/conventions.md)
    image = np.full((raster.shape[1], raster.shape[2], 3), 0.08)
    for name in ("drivable_area", "sidewalks", "crossings", "lane_boundaries", "lane_centerlines"):
        if name in frame.map.layers:
            on = raster[frame.map.layers.index(name)] > 0.5
            image[on] = _MAP_TINT[name]
    ax.imshow(image, extent=(half, -half, -half, half), interpolation="nearest")

    # Points: (x, y) in the label frame (the sensor's, unless it is tilted) drawn at (-y, x)... with the
    # x axis inverted below, plot (y, x).
    valid = sweep.valid
    xyz = frame.level_xyz[valid]
    inside = (np.abs(xyz[:, 0]) < half) & (np.abs(xyz[:, 1]) < half)
    xyz = xyz[inside]
    if colour == "class":
        rgb = _class_rgb(sweep.label[valid][inside])
        ax.scatter(xyz[:, 1], xyz[:, 0], s=1.2, c=rgb, linewidths=0, zorder=2)
        if sweep.second is not None:  # a dual-return sensor's second returns: rings in their class colour
            v2 = sweep.second.valid
            xyz2 = level_points(sweep.second.xyz, frame.level)[v2]
            in2 = (np.abs(xyz2[:, 0]) < half) & (np.abs(xyz2[:, 1]) < half)
            rgb2 = _class_rgb(sweep.second.label[v2][in2])
            ax.scatter(xyz2[in2, 1], xyz2[in2, 0], s=6.0, facecolors="none", edgecolors=rgb2, linewidths=0.5, zorder=3)
    else:
        sc = ax.scatter(
            xyz[:, 1], xyz[:, 0], s=0.6, c=xyz[:, 2], cmap="viridis", vmin=-2.5, vmax=3.0, linewidths=0, zorder=2
        )
        fig.colorbar(sc, ax=ax, fraction=0.03, pad=0.01, label="height above the sensor (m)")

    # Boxes, heading ticks, track ids, past (dotted) and future (solid) centres.
    for j in range(len(frame.boxes)):
        box = frame.boxes[j]
        c = CLASS_COLOURS.get(int(frame.classes[j]), (1, 1, 1))
        corners = bev_corners(box)
        ax.add_patch(Polygon(corners[:, ::-1], closed=True, fill=False, edgecolor=c, linewidth=1.2, zorder=4))
        front = corners[[0, 3]].mean(axis=0)
        ax.plot([box[1], front[1]], [box[0], front[0]], color=c, linewidth=1.0, zorder=4)
        fut = frame.future[j][frame.future_valid[j]]
        if len(fut):
            ax.plot(np.r_[box[1], fut[:, 1]], np.r_[box[0], fut[:, 0]], color=c, linewidth=0.9, alpha=0.9, zorder=3)
        past = frame.past[j][frame.past_valid[j]]
        if len(past):
            ax.plot(
                np.r_[past[:, 1], box[1]],
                np.r_[past[:, 0], box[0]],
                color="white",
                linewidth=0.8,
                linestyle=":",
                zorder=3,
            )
        if abs(box[0]) < half - 2 and abs(box[1]) < half - 2:
            ax.text(box[1] - 1.0, box[0] + 1.0, str(int(frame.track_ids[j])), color="white", fontsize=6.5, zorder=5)
    # Stop lines: each link's piece of its lane's line, in its signal's colour (above the points).
    states = np.asarray(frame.signal_state).astype(np.int64)
    if len(states):
        from matplotlib.collections import LineCollection

        ends = stop_line_segments(frame.signal_xyz, frame.signal_yaw, frame.signal_lane)
        colours = [SIGNAL_COLOURS.get(int(c), SIGNAL_COLOURS[SignalState.UNKNOWN]) for c in states.tolist()]
        ax.add_collection(LineCollection(ends[:, :, ::-1], colors=colours, linewidths=2.2, zorder=4.5))
    ax.plot([0], [0], marker="^", color="white", markersize=7, zorder=5)
    ax.set_xlim(half, -half)  # left (+y) on the left
    ax.set_ylim(-half, half)
    ax.set_aspect("equal")
    ax.set_xlabel("y (m, left positive)")
    ax.set_ylabel("x (m, forward)")
    counts = {
        name: int(np.sum(frame.classes == cls)) for name, cls in (("vehicles", 10), ("pedestrians", 11), ("bikes", 12))
    }
    ax.set_title(
        f"sequence {frame.sequence}, frame {frame.index_in_sequence}, t = {frame.timestamp:.1f} s   "
        + "   ".join(f"{v} {k}" for k, v in counts.items()),
        fontsize=10,
    )
    handles = [Patch(color=CLASS_COLOURS[c], label=c.name.lower()) for c in Semantic if c != Semantic.NONE]
    handles += [
        Patch(color=SIGNAL_COLOURS[c], label=f"signal {SignalState(c).name.lower()}")
        for c in sorted(set(states.tolist()))
        if c in SIGNAL_COLOURS
    ]
    ax.legend(handles=handles, loc="lower left", fontsize=6.5, ncol=4, framealpha=0.6)

    # Range image and label image, full width.
    h, w = sweep.range.shape
    rng = np.where(valid, sweep.range, np.nan)
    ax_r = fig.add_subplot(grid[1])
    ax_r.imshow(
        rng,
        aspect="auto",
        cmap="turbo",
        interpolation="nearest",
        vmin=0,
        vmax=np.nanpercentile(rng, 98) if valid.any() else 1,
    )
    ax_r.set_title(f"range image ({h} x {w}; forward in the middle, row 0 the highest beam)", fontsize=9)
    ax_r.set_xticks([0, w // 4, w // 2, 3 * w // 4, w - 1], ["back", "left", "front", "right", "back"])
    ax_r.set_yticks([])
    ax_l = fig.add_subplot(grid[2])
    labels = _class_rgb(sweep.label)
    labels[~valid] = 1.0
    title = "per-point class"
    if frame.self_return is not None:  # the pixels the ego's own body blocked: the ego's colour, paler if dropped
        dropped = frame.self_return & ~valid
        labels[dropped] = 0.5 + 0.5 * np.asarray(CLASS_COLOURS[Semantic.EGO])
        title += f"; the ego's body blocks {100 * frame.self_return.mean():.1f} % of the pixels (pink)"
    ax_l.imshow(labels, aspect="auto", interpolation="nearest")
    ax_l.set_title(title, fontsize=9)
    ax_l.set_xticks([0, w // 4, w // 2, 3 * w // 4, w - 1], ["back", "left", "front", "right", "back"])
    ax_l.set_yticks([])

    out = Path(out)
    with atomic_write(out) as f:
        fig.savefig(f, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
