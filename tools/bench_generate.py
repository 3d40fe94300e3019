"""Dataset generation and reading speed, size on disk, memory.

    .venv/bin/python tools/bench_generate.py                                   # 1 vs 2 workers, urban-grid
    .venv/bin/python tools/bench_generate.py --scenario random-town --workers 2 --read
    .venv/bin/python tools/bench_generate.py --memory 10000                    # + RSS over a long run
    .venv/bin/python tools/bench_generate.py --sensor os1-64 --lengths 100,600 --frames 1200   # per-sequence cost
    .venv/bin/python tools/bench_generate.py --sensor os1-64 --fleet 100      # what the varied fleet's assets cost

Prints one JSON object per measurement. Speed runs generate ``--frames`` frames of the embedded
default scenario (or ``--scenario``, with ``--sensor`` in place of its own) into temporary
directories, in sequences of ``--frames-per-sequence`` (default: frames / 2); the same plan is
generated once before, so the world cache is warm and the figures are the steady cost of SUMO,
sweeps, labels and compressed writes (``cold`` runs count building each sequence's world too).
``--read`` then reads the last dataset back on one core (every array of each frame's sweep and
its labels). The memory run generates one long sequence with one worker and samples the
process's resident set size. ``--lengths A,B`` generates the same ``--frames`` as sequences of A and
of B frames, each from a cold world cache (as a new user's run, or a held-out random town, meets it),
with the largest of ``--workers`` (default 2), and prints the frames/s of each and their ratio:
what starting a sequence costs.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

from simlidar import scenario as scenarios
from simlidar.generate import generate, make_plan


def rss_mib() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def speed(plan, workers: int, cache: Path, keep: Path | None = None, measure: str = "speed") -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = keep if keep is not None else Path(tmp) / "ds"
        start = time.perf_counter()
        generate(out, plan, workers=workers, cache_dir=cache)
        wall = time.perf_counter() - start
        shards = sum(p.stat().st_size for p in out.rglob("shard-*") if p.is_file())
        size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    return {
        "measure": measure,
        "scenario": plan.scenario.name,
        "sensor": plan.spec.name,
        "workers": workers,
        "frames": plan.frames,
        "frames_per_sequence": plan.frames_per_sequence,
        "seconds": round(wall, 2),
        "frames_per_s": round(plan.frames / wall, 2),
        "shard_mib_per_frame": round(shards / plan.frames / 2**20, 3),
        "mib_per_frame": round(size / plan.frames / 2**20, 3),
    }


def read_speed(path: Path, repeats: int = 2) -> dict:
    """Frames/s reading every sweep array and the labels of each frame, pinned to one core."""
    import simlidar.dataset

    cpus = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(cpus)})
    try:
        ds = simlidar.dataset.open(path)
        best = 0.0
        for _ in range(repeats + 1):  # the first pass compiles the decoder and fills the page cache
            start = time.perf_counter()
            for i in range(len(ds)):
                f = ds[i]
                s = f.sweep
                for a in (s.range, s.intensity, s.xyz, s.valid, s.label, s.instance, s.velocity, s.time):
                    assert a.size
            best = max(best, len(ds) / (time.perf_counter() - start))
    finally:
        os.sched_setaffinity(0, cpus)
    return {"measure": "read", "sensor": ds.sensor.name, "frames": len(ds), "frames_per_s": round(best, 1)}


def lengths(scenario, text: str, frames: int, sizes: list[int], workers: int, sensor) -> dict:
    with tempfile.TemporaryDirectory() as cache:  # compiles the kernels first (numba's cache), not timed
        speed(make_plan(scenario, text, frames=5, frames_per_sequence=5, sensor=sensor), 1, Path(cache))
    rates = {}
    for size in sizes:
        plan = make_plan(scenario, text, frames=frames, frames_per_sequence=size, sensor=sensor)
        with tempfile.TemporaryDirectory() as cache:
            rates[size] = speed(plan, workers, Path(cache), measure="cold")["frames_per_s"]
    return {
        "measure": "sequence_lengths",
        "scenario": scenario.name,
        "sensor": plan.spec.name,
        "workers": workers,
        "frames": frames,
        "frames_per_s": {str(k): v for k, v in rates.items()},
        "ratio": round(rates[sizes[0]] / rates[sizes[-1]], 3),
    }


def memory(scenario, text: str, frames: int, cache: Path) -> dict:
    plan = make_plan(scenario, text, frames=frames, frames_per_sequence=frames)
    samples = []
    done = [0]
    marks = {int(frames * f) for f in (0.02, 0.1, 0.25, 0.5, 0.75, 1.0)}

    def progress(n: int) -> None:
        done[0] += n
        if done[0] in marks:
            samples.append((done[0], round(rss_mib(), 1)))

    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        generate(Path(tmp) / "ds", plan, workers=1, cache_dir=cache, progress=progress)
        wall = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {
        "measure": "memory",
        "frames": frames,
        "seconds": round(wall, 1),
        "frames_per_s": round(frames / wall, 2),
        "rss_mib_at_frame": samples,
        "peak_rss_mib": round(peak, 1),
    }


def fleet_cost(scenario, text: str, frames: int, sensor) -> list[dict]:
    """Two sequences of ``frames`` in this process from an empty cache, with the uniform and with the
    scenario's fleet: seconds each and the LiDAR assets built for it (the asset store's first run)."""
    from simlidar.assets.library import AssetLibrary
    from simlidar.generate.sequence import run_sequence

    built = [0, 0.0]
    original = AssetLibrary._load_or_build

    def counting(self, key):
        start = time.perf_counter()
        try:
            return original(self, key)
        finally:
            built[0] += 1
            built[1] += time.perf_counter() - start

    AssetLibrary._load_or_build = counting
    rows = []
    try:
        for fleet in ("uniform", "varied"):
            sc = scenario if fleet == "varied" else dataclasses.replace(scenario, fleet=())
            plan = make_plan(sc, text, frames=2 * frames, frames_per_sequence=frames, sensor=sensor)
            with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as out:
                for i in range(2):
                    built[:] = [0, 0.0]
                    start = time.perf_counter()
                    run_sequence(Path(out), plan, i, 1, Path(cache), lambda n: None)
                    rows.append({"measure": "fleet", "fleet": fleet, "sequence": i, "frames": frames,
                                 "seconds": round(time.perf_counter() - start, 2), "assets_built": built[0],
                                 "asset_seconds": round(built[1], 2)})  # fmt: skip
    finally:
        AssetLibrary._load_or_build = original
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=None, help="scenario name or file (default: the embedded default)")
    parser.add_argument("--sensor", default=None, help="sensor preset or spec file in place of the scenario's")
    parser.add_argument("--frames", type=int, default=400, help="frames per speed run (default 400)")
    parser.add_argument("--frames-per-sequence", type=int, default=None, help="(default: frames / 2)")
    parser.add_argument("--workers", default="1,2", help="worker counts to time, comma-separated (default 1,2)")
    parser.add_argument("--read", action="store_true", help="read the last dataset back on one core")
    parser.add_argument("--memory", type=int, default=0, help="frames of the long memory run (0: skip)")
    parser.add_argument("--lengths", default=None, help="A,B: frames/s with sequences of A against B frames, cold")
    parser.add_argument("--fleet", type=int, default=0, help="N: two N-frame sequences, uniform vs varied fleet")
    args = parser.parse_args()
    scenario = scenarios.load(args.scenario)
    text = scenario.source.read_text()
    if args.fleet:
        for row in fleet_cost(scenario, text, args.fleet, args.sensor):
            print(json.dumps(row), flush=True)
        return
    if args.lengths:
        sizes = [int(v) for v in args.lengths.split(",")]
        workers = max(int(w) for w in args.workers.split(","))
        print(json.dumps(lengths(scenario, text, args.frames, sizes, workers, args.sensor)), flush=True)
        return
    plan = make_plan(
        scenario, text, frames=args.frames, frames_per_sequence=args.frames_per_sequence or args.frames // 2,
        sensor=args.sensor,
    )  # fmt: skip
    with tempfile.TemporaryDirectory() as cache_dir, tempfile.TemporaryDirectory() as keep_dir:
        cache = Path(os.environ.get("SIMLIDAR_CACHE", cache_dir))
        print(json.dumps(speed(plan, 2, cache, measure="cold")), flush=True)  # warms every sequence's world
        last = None
        for workers in (int(w) for w in args.workers.split(",")):
            last = Path(keep_dir) / f"ds-{workers}"
            print(json.dumps(speed(plan, workers, cache, keep=last)), flush=True)
        if args.read and last is not None:
            print(json.dumps(read_speed(last)), flush=True)
        if args.memory:
            print(json.dumps(memory(scenario, text, args.memory, cache)), flush=True)


if __name__ == "__main__":
    sys.exit(main())
