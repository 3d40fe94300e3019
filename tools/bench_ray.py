"""Throughput of `generate --ray` on a local Ray against the local process pool, on the same plan.

    .venv/bin/python tools/bench_ray.py                        # urban-grid, 4 sequences of 50 frames
    .venv/bin/python tools/bench_ray.py --url --repeats 3      # + a file:// URL (staging and upload)
    .venv/bin/python tools/bench_ray.py --scenario scenarios/arterial.toml --sequences 8

Runs alternate (pool, Ray, pool, Ray, ...) so that drift in the machine's speed hits both alike;
each writes a fresh temporary directory, and every Ray output is checked to be byte-identical to
the pool's. The world cache is warmed first and Ray is started once before the timed runs (its
start, a fixed cost of every `--ray` command, is printed on its own), so the figures are the
steady cost of generation: SUMO, sweeps, labels, writes, and for Ray its task and worker overhead.
Ray runs skip the final `simlidar.dataset.validate` (the pool does not validate either); its cost
is timed once at the end. Prints one JSON object per run, then a summary: frames/s of each kind
(median and best run) and Ray's ratio to the pool, as the median of the ratios of neighbouring
runs (steadier than the medians' ratio on a machine whose load changes) and of the best runs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from simlidar import scenario as scenarios
from simlidar.generate import generate, make_plan


def digest(root: Path) -> dict[str, str]:
    return {
        p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def timed(fn, *args, **kw) -> float:
    start = time.perf_counter()
    fn(*args, **kw)
    return time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=None, help="scenario name or file (default: the embedded default)")
    parser.add_argument("--sequences", type=int, default=4, help="sequences per run (default 4)")
    parser.add_argument("--frames-per-sequence", type=int, default=50, help="default 50")
    parser.add_argument("--cpus", type=int, default=2, help="pool workers and Ray CPUs (default 2)")
    parser.add_argument("--repeats", type=int, default=2, help="timed runs of each kind (default 2)")
    parser.add_argument("--url", action="store_true", help="also time Ray writing to a file:// URL")
    args = parser.parse_args()

    import ray

    from simlidar.dataset import validate
    from simlidar.distributed import generate_on_ray

    scenario = scenarios.load(args.scenario)
    text = scenario.source.read_text()
    per_seq = args.frames_per_sequence
    plan = make_plan(scenario, text, frames=args.sequences * per_seq, frames_per_sequence=per_seq)
    # The same sequence seeds with one frame each: builds every sequence's world into the cache.
    warm = make_plan(scenario, text, frames=args.sequences, frames_per_sequence=1)

    with tempfile.TemporaryDirectory() as tmp_text:
        tmp = Path(tmp_text)
        cache = tmp / "cache"
        generate(tmp / "warm", warm, workers=args.cpus, cache_dir=cache)
        ray_start = timed(ray.init, num_cpus=args.cpus, include_dashboard=False, log_to_driver=False)
        reference = None
        kinds = ["pool", "ray"] + (["ray-url"] if args.url else [])
        seconds: dict[str, list[float]] = {k: [] for k in kinds}
        for repeat in range(args.repeats):
            for kind in kinds:
                out = tmp / f"{kind}-{repeat}"
                if kind == "pool":
                    wall = timed(generate, out, plan, workers=args.cpus, cache_dir=cache)
                else:
                    target = out.as_uri() if kind == "ray-url" else out
                    wall = timed(generate_on_ray, target, plan, cache_dir=cache, validate=False)
                files = digest(out)
                reference = reference or files
                row = {
                    "run": kind,
                    "repeat": repeat,
                    "frames": plan.frames,
                    "seconds": round(wall, 2),
                    "frames_per_s": round(plan.frames / wall, 2),
                    "identical_to_pool": files == reference,
                }
                print(json.dumps(row), flush=True)
                seconds[kind].append(wall)
        validate_s = timed(lambda: list(validate(tmp / "ray-0")))
        ray.shutdown()

    rate = {k: plan.frames / statistics.median(v) for k, v in seconds.items()}
    best = {k: plan.frames / min(v) for k, v in seconds.items()}
    # Neighbouring runs share the machine's load of the moment: their ratio is steadier than the medians'.
    paired = {k: statistics.median(p / r for p, r in zip(seconds["pool"], v, strict=True)) for k, v in seconds.items()}
    summary = {
        "summary": scenario.name,
        "sensor": plan.spec.name,
        "sequences": args.sequences,
        "frames_per_sequence": per_seq,
        "cpus": args.cpus,
        "repeats": args.repeats,
        "ray_start_s": round(ray_start, 2),
        "validate_s": round(validate_s, 2),
        **{f"{k}_frames_per_s_median": round(r, 2) for k, r in rate.items()},
        **{f"{k}_frames_per_s_best": round(r, 2) for k, r in best.items()},
        **{f"{k}_vs_pool_paired_median": round(paired[k], 3) for k in kinds if k != "pool"},
        **{f"{k}_vs_pool_best": round(best[k] / best["pool"], 3) for k in kinds if k != "pool"},
    }
    print(json.dumps(summary), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
