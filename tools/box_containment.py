"""How well a dataset's boxes hold their actors' points: in the label frame, and as fired.

    .venv/bin/python tools/box_containment.py DIR [DIR ...]

Each actor return (``sweep.instance``) is carried with its actor from its firing time to the sweep's
end (``velocities * (timestamp - time)``) and measured in its box's frame; the distance by which it
lies outside the box is reported for the points in the label frame (``frame.level_xyz``, where boxes
are) and as fired (``frame.sweep.xyz``, the sensor frame): the two agree for a level sensor, and the
second shows what a tilted one's boxes would miss without levelling (docs/conventions.md). Prints one
JSON line per dataset.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import simlidar.dataset
from simlidar.geometry import box_poses, invert, transform_points
from simlidar.sensor.spec import mount_roll_pitch


def outside(frame, xyz: np.ndarray) -> np.ndarray:
    """(M,) m by which each actor return of ``frame`` (points ``xyz`` (H, W, 3)) lies outside its box."""
    out = [np.zeros(0)]
    for j, track in enumerate(frame.track_ids):
        mine = frame.sweep.instance == track
        if mine.any():
            dt = frame.timestamp - frame.sweep.time[mine]
            points = xyz[mine].astype(np.float64) + dt[:, None] * frame.velocities[j]
            local = transform_points(invert(box_poses(frame.boxes[j])), points)
            out.append((np.abs(local) - frame.boxes[j, 3:6] / 2).max(axis=1))
    return np.concatenate(out)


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
        levelled = np.concatenate([outside(f, f.level_xyz) for f in frames])
        fired = np.concatenate([outside(f, f.sweep.xyz) for f in frames])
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
