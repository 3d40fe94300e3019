"""How well a dataset's boxes hold their actors' points: in the label frame, and as fired.

    .venv/bin/python tools/box_containment.py DIR [DIR ...]

Each actor return is carried with its actor to the sweep's end and measured in its box's frame
(``simlidar.dataset.containment.box_excess``); the distance by which it lies outside the box is
reported for the points in the label frame (``frame.level_xyz``, where boxes
are) and as fired (``frame.sweep.xyz``, the sensor frame): the two agree for a level sensor, and the
second shows what a tilted one's boxes would miss without levelling (docs/conventions.md). Prints one
JSON line per dataset.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import simlidar.dataset
from simlidar.dataset.containment import box_excess
from simlidar.sensor.spec import mount_roll_pitch


def summary(excess: np.ndarray) -> dict:
    return {
        "worst_m": round(float(excess.max(initial=0.0)), 4),
        "p99_m": round(float(np.percentile(excess, 99)) if len(excess) else 0.0, 4),
        "over_3cm_pct": round(float((excess > 0.03).mean() * 100) if len(excess) else 0.0, 2),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("datasets", nargs="+", help="dataset directories")
    for path in parser.parse_args().datasets:
        ds = simlidar.dataset.open(path)
        frames = list(ds)
        levelled = np.concatenate([box_excess(f, f.level_xyz) for f in frames])
        fired = np.concatenate([box_excess(f, f.sweep.xyz) for f in frames])
        roll_pitch = np.degrees(mount_roll_pitch(ds.level)) + 0.0  # (+ 0.0: no "-0.0")
        row = {
            "dataset": str(path),
            "roll_pitch_deg": [round(float(a), 3) for a in roll_pitch],
            "actor_points": len(levelled),
            "label_frame": summary(levelled),
            "as_fired": summary(fired),
        }
        print(json.dumps(row))


if __name__ == "__main__":
    main()
