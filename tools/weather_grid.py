"""The picture of docs/weather.md: one frame of the default scenario clear, in fog, rain and snow, and
with dual returns.

    .venv/bin/python tools/weather_grid.py --out docs/weather.png

Generates the same 10-frame sequence of `urban-grid` (hdl32e, one seed: the same traffic, world and
sensor noise) six times into a temporary directory, each with another condition, renders each last
frame with `simlidar render`'s drawing (weather returns pale cyan, second returns as rings) and lays
them out 3 x 2, each captioned with its condition and how many of its points the weather made.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
from pathlib import Path

import numpy as np
from picture_grid import save_grid  # tools/, beside this script
from PIL import Image

import simlidar.dataset
from simlidar import scenario as scenarios
from simlidar.classes import Semantic
from simlidar.generate import generate, make_plan
from simlidar.render import render_frame
from simlidar.sensor.weather import Weather

FRAMES = 10
# (caption, weather, sensor overrides)
CONDITIONS = [
    ("clear", Weather(), {}),
    ("fog, MOR 50 m", Weather("fog", visibility_m=50.0), {}),
    ("rain, 50 mm/h", Weather("rain", rate_mm_h=50.0), {}),
    ("snow, 3 mm/h", Weather("snow", rate_mm_h=3.0), {}),
    ("snow, 3 mm/h, dual returns", Weather("snow", rate_mm_h=3.0), {"returns": "dual"}),
    ("clear, dual returns, adaptive footprint", Weather(), {"returns": "dual", "footprint": "adaptive"}),
]


def _counts(frame) -> str:
    """The frame's points, those the weather made, and its second returns."""
    valid = frame.sweep.valid
    weather = int(np.count_nonzero(valid & (frame.sweep.label == Semantic.WEATHER)))
    second = frame.sweep.second
    extra = f", {int(np.count_nonzero(second.valid)):,} second" if second is not None else ""
    return f"{int(valid.sum()):,} points, {weather:,} weather{extra}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="output .png")
    parser.add_argument("--seed", type=int, default=3, help="dataset seed")
    parser.add_argument("--roi", type=float, default=60.0, help="side of each picture's square, m")
    args = parser.parse_args()
    scenario = scenarios.load("urban-grid")
    tiles = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (caption, weather, overrides) in enumerate(CONDITIONS):
            plan = make_plan(scenario, scenario.source.read_text(), frames=FRAMES, frames_per_sequence=FRAMES,
                             seed=args.seed, weather=weather)  # fmt: skip
            if overrides:
                plan = dataclasses.replace(plan, sensor=plan.spec.with_overrides(**overrides))
            out = Path(tmp) / f"ds-{k}"
            generate(out, plan, workers=1)
            frame = simlidar.dataset.open(out)[FRAMES - 1]
            png = Path(tmp) / f"{k}.png"
            render_frame(frame, png, roi=args.roi)
            tiles.append((f"{caption}: {_counts(frame)}", Image.open(png).convert("RGB")))
    save_grid(tiles, args.out)
    print(f"{args.out}: {'; '.join(c for c, _ in tiles)}")


if __name__ == "__main__":
    main()
