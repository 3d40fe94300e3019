"""The picture of docs/scenario-format.md's mixtures: one rendered frame of each of six sequences.

    .venv/bin/python tools/mixture_grid.py --out docs/mixture.png          # seed 25: all five families

Generates six 10-frame sequences of the shipped `mixture` (hdl32e) into a temporary directory,
renders each sequence's last frame with `simlidar render`'s drawing, and lays them out 3 x 2 with
each sequence's draw as its caption (PIL, which matplotlib brings).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from picture_grid import save_grid  # tools/, beside this script
from PIL import Image

import simlidar.dataset
from simlidar import scenario as scenarios
from simlidar.generate import generate, make_plan
from simlidar.render import render_frame

PER_SEQUENCE = 10


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="output .png")
    parser.add_argument("--seed", type=int, default=25, help="dataset seed (default 25 draws every family)")
    args = parser.parse_args()
    mixture = scenarios.load("mixture")
    with tempfile.TemporaryDirectory() as tmp:
        plan = make_plan(mixture, mixture.source.read_text(), frames=6 * PER_SEQUENCE,
                         frames_per_sequence=PER_SEQUENCE, seed=args.seed)  # fmt: skip
        manifest = generate(Path(tmp) / "ds", plan, workers=2)
        dataset = simlidar.dataset.open(Path(tmp) / "ds")
        tiles = []
        for k, seq in enumerate(manifest["sequences"]):
            png = Path(tmp) / f"{k}.png"
            render_frame(dataset[k * PER_SEQUENCE + PER_SEQUENCE - 1], png, roi=dataset.roi)
            tiles.append((seq["mixture"], Image.open(png).convert("RGB")))
    captions = []
    for drawn, image in tiles:
        speed = "" if drawn["speed_scale"] is None else f", speed limit x{drawn['speed_scale']:.2f}"
        mount = "" if "mount_dz_m" not in drawn else f", sensor {drawn['mount_dz_m']:+.2f} m"
        captions.append((f"{drawn['family']}: traffic x{drawn['traffic_scale']:.2f}{speed}{mount}", image))
    save_grid(captions, args.out)
    print(f"{args.out}: {', '.join(d['family'] for d, _ in tiles)}")


if __name__ == "__main__":
    main()
