"""``mvfusenet report RUN --data DIR --out DIR``: what a training run learned, in one markdown page.

OUT/report.md            the run, its metrics in the paper's Table 2 layout (with the constant-velocity
                         baselines beside: true and tracked velocities), the learning curves and the
                         frames below
OUT/metrics.json         the metrics as ``mvfusenet eval --json`` writes them
OUT/learning_curves.png  losses, learning rate, validation AP and L2 against the step (metrics.csv)
OUT/frame-NNNNN.png      BEV pictures of evenly spaced frames of DIR: the model's real detections and
                         forecasts, the ground truth in green (the paper's Figure 4)
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import simlidar.dataset
from simlidar.errors import InputError
from simlidar.io import atomic_write

from ..checkpoint import load_checkpoint, model_from
from ..data import WindowDataset
from ..evaluation.predictions import read_predictions
from ..evaluation.results import evaluation_json, markdown_table
from ..evaluation.runner import ModelPredictions, check_compatible, evenly_spaced, predict
from ..evaluation.scoring import dataset_ground_truth, evaluate_detections, manifest_sha256
from ..training.metrics_log import read_metrics
from .figures import plot_bev_frame, plot_learning_curves

__all__ = ["ReportPaths", "write_report"]


@dataclass(frozen=True)
class ReportPaths:
    report: Path
    metrics: Path
    curves: Path
    frames: tuple[Path, ...]


def write_report(
    run: str | Path,
    data: str | Path,
    out: str | Path,
    frames: int = 6,
    workers: int = 2,
    device: str = "cpu",
    progress: Callable[[int], None] | None = None,
    predictions: str | Path | None = None,
) -> ReportPaths:
    """Evaluate RUN's best.pt (else last.pt) on ``data`` and write the report under ``out``.

    ``predictions``: a predictions file ``mvfusenet eval --predictions`` made of that checkpoint on
    ``data``; its detections are used instead of running the model again."""

    run, out = Path(run), Path(out)
    if not run.is_dir():
        raise InputError(f"{run}: no such run directory")
    ckpt_path = run / "best.pt" if (run / "best.pt").is_file() else run / "last.pt"
    if not ckpt_path.is_file():
        raise InputError(f"{run}: no best.pt or last.pt (not a training run, or one that never saved)")
    if not (run / "metrics.csv").is_file():
        raise InputError(f"{run}: no metrics.csv (not a training run)")
    if frames < 0:
        raise InputError("--frames must be non-negative")
    rows = read_metrics(run / "metrics.csv")
    dataset = simlidar.dataset.open(data)
    ckpt = load_checkpoint(ckpt_path)
    model = model_from(ckpt, ckpt_path)
    check_compatible(model.config, dataset, str(data))
    windows = WindowDataset(dataset, dataset.sensor.elevation, model.config)
    if len(windows) == 0:
        raise InputError(f"{data}: no frame has a full window of {model.config.num_sweeps} sweeps")
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out}: exists and is not a directory")
    if predictions is not None:
        p = read_predictions(predictions)
        if p.header.dataset_sha256 != manifest_sha256(dataset):
            raise InputError(f"--predictions {predictions}: made on another dataset ({p.header.dataset}) than {data}")
        if p.header.checkpoint is None or Path(p.header.checkpoint).resolve() != ckpt_path.resolve():
            raise InputError(f"--predictions {predictions}: made by {p.header.checkpoint}, not {ckpt_path}")
    out.mkdir(parents=True, exist_ok=True)

    if predictions is not None:
        gts = dataset_ground_truth(dataset, p.header.frames, p.header.roi_m, p.header.min_points)
        result = ModelPredictions(list(p.header.frames), p.frame_detections(), gts)
    else:
        result = predict(model.to(device), windows, workers=workers, device=device, progress=progress)
    c = model.config
    ev = evaluate_detections(dataset, result.frames, result.detections, result.ground_truth, c.sweep_period_s)
    label = f"{c.name}, temporal {c.variant.temporal}, backbone {c.variant.backbone}, {c.variant.strategy}"
    paths_metrics = out / "metrics.json"
    with atomic_write(paths_metrics) as f:
        f.write((json.dumps(evaluation_json(ev, str(ckpt_path), c.name), indent=2) + "\n").encode())
    curves = out / "learning_curves.png"
    plot_learning_curves(rows, curves, title=f"{run.name}: {label}")

    pictures = []
    for k in evenly_spaced(len(result.frames), frames)[: frames or 0]:
        index = result.frames[k]
        frame = dataset[index]
        points = frame.level_xyz[frame.sweep.valid]  # where the boxes are
        raster = frame.map.rasterize(frame.label_pose, c.bev.roi_m, 0.25)  # the boxes' frame
        layers = tuple(frame.map.layers)
        drivable_layer = layers.index("drivable_area") if "drivable_area" in layers else None
        drivable = raster[drivable_layer] if drivable_layer is not None else None
        det = result.detections[k]
        shown = det.scores >= 0.3  # the confident detections, as a user would threshold them
        det = type(det)(
            det.boxes[shown], det.classes[shown], det.scores[shown], det.waypoints[shown],
            det.waypoint_scales[shown], det.scale_yaw[shown], det.z[shown], det.height[shown],
        )  # fmt: skip
        path = out / f"frame-{index:05d}.png"
        title = f"frame {index} (t = {frame.timestamp:.1f} s): {len(det)} detections (score >= 0.3), "
        title += f"{len(result.ground_truth[k])} ground truth"
        plot_bev_frame(path, points, det, result.ground_truth[k], c.bev.roi_m, drivable, title)
        pictures.append(path)

    steps = max((int(r["step"]) for r in rows), default=0)
    best = ckpt.extra.get("best")
    lines = [
        f"# Training report: {run}",
        "",
        f"- model: {label}; checkpoint `{ckpt_path}` at step {ckpt.step} of {steps} logged",
    ]
    if best:
        lines.append(f"- kept by {best['metric']} = {best['value']:.2f} on the validation frames (step {best['step']})")
    lines += [
        f"- evaluated on `{data}`: {ev.frames} frames with a full window of {c.num_sweeps} sweeps",
        "",
        "## Metrics",
        "",
        "AP in percent (vehicles at BEV IoU 0.5 / 0.7, pedestrians and bicycles at 0.1 / 0.3); L2 in cm of the "
        "true positives at the lower threshold. *cv* (constant velocity) forecasts the same true positives from "
        "their detected centres: *cv true* with their actors' true velocities (an oracle no detector has), "
        "*cv tracked* with velocities tracked from the model's own detections of the past sweeps (the fair "
        "baseline: a learned forecast must beat it).",
        "",
        markdown_table([(c.name, ev)]),
        "",
        "| class | ground truth | detections | true positives |",
        "|---|---|---|---|",
    ]
    lines += [f"| {s.name.lower()} | {m.num_gt} | {m.num_pred} | {m.num_tp} |" for s, m in ev.classes.items()]
    lines += ["", "## Learning curves", "", f"![learning curves]({curves.name})", "", "## Frames", ""]
    lines += [
        "Ground truth in green (dashed: its true 3 s future); detections with score at least 0.3 in red "
        "(vehicles), orange (pedestrians) and purple (bicycles), with their forecasts (a dot every second).",
        "",
    ]
    lines += [f"![{p.stem}]({p.name})" for p in pictures]
    report = out / "report.md"
    with atomic_write(report) as f:
        f.write(("\n".join(lines) + "\n").encode())
    return ReportPaths(report, paths_metrics, curves, tuple(pictures))
