"""Compile every numba kernel once, into numba's cache beside the sources: ``python -m simlidar.precompile``.

The kernels (the LiDAR's casts and effects, the world builder's, the dataset's point codec) are compiled
on their first call and cached (``cache=True``), which costs a fresh install about 40 s of one core. Every
process that runs before the cache exists pays it again: each worker of ``generate --workers``, each Ray
task, each xdist worker of the test suite. ``tools/setup.sh`` runs this once, in two processes that
compile different kernels side by side, so nothing after it waits for the compiler.

What it runs is real work on a small scale, through the public paths: a two-frame dataset of a small
grid town (world, map, sweeps with the default effects, the shards' point codec) in one process; one
sweep of the benchmark's city with the beam footprint, dual returns, fog, rain and snow in the other.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

__all__ = ["main"]

# A 2 x 2 grid town with a little of everything: what the world builder, the traffic and the sweep meet.
_TOWN = """
name = "precompile"
description = "a small town whose dataset compiles the world's and the sweep's kernels"
seed = 1
duration = 0.3
warmup = 2.0
roi = 60.0

[network]
generator = "grid"
lanes = 1
sidewalks = true
crossings = true
grid = { x_number = 2, y_number = 2, x_length = 60.0, y_length = 60.0 }

[traffic.vehicles]
density = 600.0
initial = 6

[traffic.pedestrians]
density = 200.0
initial = 6

[ego]
route = "random"
vtype = "car"

[sensor]
preset = "hdl32e"
"""


def _world_and_dataset() -> None:
    from . import scenario as scenarios
    from .generate import generate, make_plan

    with tempfile.TemporaryDirectory(prefix="simlidar-precompile-") as tmp:
        plan = make_plan(scenarios.parse(tomllib.loads(_TOWN)), _TOWN, frames=2, frames_per_shard=2)
        # a cache of its own: the world is built (compiled), not read from the user's cache
        generate(Path(tmp) / "ds", plan, cache_dir=Path(tmp) / "cache")


def _sensor_effects() -> None:
    from .bench import run_returns_bench, run_weather_bench
    from .sensor import load_spec
    from .sensor.weather import Weather

    spec = load_spec("hdl32e")
    run_returns_bench(spec, sweeps=1, actors=4)  # footprint, dual returns, both, both in fog
    run_weather_bench(spec, [Weather("rain", rate_mm_h=10.0), Weather("snow", rate_mm_h=1.0)], sweeps=1, actors=4)


_PARTS = {"world": _world_and_dataset, "sensor": _sensor_effects}


def main(argv: list[str] | None = None) -> int:
    """Both parts side by side in subprocesses (``python -m simlidar.precompile``), or one (``... world``)."""
    args = sys.argv[1:] if argv is None else argv
    if args:
        if len(args) != 1 or args[0] not in _PARTS:
            print(f"usage: python -m simlidar.precompile [{'|'.join(_PARTS)}]", file=sys.stderr)
            return 2
        _PARTS[args[0]]()
        return 0
    parts = [subprocess.Popen([sys.executable, "-m", "simlidar.precompile", name]) for name in _PARTS]
    failed = [name for name, p in zip(_PARTS, parts, strict=True) if p.wait() != 0]
    if failed:
        print(f"simlidar.precompile: the {' and '.join(failed)} kernels did not compile (see above)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
