"""The `simlidar` command line.

Every subcommand turns bad input (simlidar.errors.InputError, an unusable file) and failures outside
this code (simlidar.errors.ExternalError) into one line on stderr and exit status 2; files are written
whole or not at all. Any other exception is a bug and shows its traceback. Each command imports what
it runs inside its function, so that ``--help`` and argument errors answer without loading SUMO,
Embree or the compiled kernels.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from .errors import ExternalError, InputError, UsageError
from .io import atomic_write
from .sensor import known_presets, load_spec
from .sensor.weather import Weather, WeatherError

__all__ = ["main"]


def _pose(text: str) -> np.ndarray:
    from .geometry import pose_from_xyz_yaw

    parts = text.split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != 4 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected x,y,z,yaw_deg (4 finite numbers), got '{text}'")
    x, y, z, yaw_deg = values
    return pose_from_xyz_yaw(x, y, z, math.radians(yaw_deg))


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    return value


def _cmd_scan(args: argparse.Namespace) -> None:
    from .lidar import SpinningLidar
    from .mesh import load_mesh_file
    from .sensor import Effects

    spec = load_spec(args.sensor)
    out = Path(args.out)
    if out.suffix != ".npz":
        raise UsageError(f"--out must name a .npz file, got '{out}'")
    if not out.parent.is_dir():
        raise UsageError(f"--out directory does not exist: {out.parent}")
    mesh = load_mesh_file(args.mesh)
    lidar = SpinningLidar(spec, mesh)
    effects = Effects.ideal() if args.ideal else Effects()
    sweep = lidar.sweep(args.pose, args.pose, t_end=spec.period, effects=effects, rng=args.seed)
    arrays = sweep.arrays()
    arrays["sensor"] = np.array(spec.name)
    arrays["ideal"] = np.array(bool(args.ideal))
    arrays["seed"] = np.array(args.seed)
    with atomic_write(out) as f:
        np.savez_compressed(f, **arrays)
    print(
        f"{out}: {int(sweep.valid.sum())} returns of {sweep.valid.size} rays ({spec.name}, {spec.rows}x{spec.columns})"
    )


def _print_cost_rows(
    runs, label: tuple[str, int], ratio: tuple[str, str], as_json: bool, extra: tuple[str, ...] = ()
) -> None:
    """``bench --returns`` / ``--weather`` / ``--ego-body`` rows (an iterable of each sensor's rows), as JSON
    lines or a table with the row's ``label`` column (key, width), its ``ratio`` (key, heading) against
    today's sweep, and the ``extra`` keys' columns."""
    (key, width), (ratio_key, ratio_head) = label, ratio
    if not as_json:
        heads = "".join(f" {name:>12}" for name in extra)
        print(f"{'sensor':<10} {key:<{width}} {'rays':>7} {'actors':>6} {'ms/sweep':>9} {ratio_head:>8}{heads}")
    for rows in runs:
        for row in rows:
            if as_json:
                print(json.dumps(row), flush=True)
            else:
                print(
                    f"{row['sensor']:<10} {row[key]:<{width}} {row['rays']:>7} {row['actors']:>6} "
                    f"{row['ms_per_sweep']:>9.2f} {row[ratio_key]:>8.2f}" + "".join(f" {row[n]:>12}" for n in extra),
                    flush=True,
                )


def _cmd_bench(args: argparse.Namespace) -> None:
    from .bench import run_bench, run_ego_body_bench, run_returns_bench, run_weather_bench

    names = [args.sensor] if args.sensor else known_presets()
    specs = [load_spec(name) for name in names]  # every name checked before any work starts
    if args.ego_body:
        runs = (run_ego_body_bench(spec, args.sweeps, args.actors, args.threads, args.seed) for spec in specs)
        _print_cost_rows(runs, ("ego_body", 8), ("ratio_to_today", "x today"), args.json, ("masked", "body_cast_ms"))
        return
    if args.returns:
        runs = (run_returns_bench(spec, args.sweeps, args.actors, args.threads, args.seed) for spec in specs)
        _print_cost_rows(runs, ("variant", 26), ("ratio_to_today", "x today"), args.json)
        return
    if args.weather:
        try:
            weathers = [Weather.parse(text) for text in args.weather.split(",")]
        except WeatherError as exc:
            raise UsageError(f"--weather {args.weather}: {exc}") from None
        runs = (run_weather_bench(spec, weathers, args.sweeps, args.actors, args.threads, args.seed) for spec in specs)
        _print_cost_rows(runs, ("weather", 10), ("ratio_to_clear", "x clear"), args.json)
        return
    if not args.json:
        print(f"{'sensor':<10} {'rays':>7} {'actors':>6} {'sweeps/s':>9} {'raw sweeps/s':>13} {'ratio':>6}")
    for spec in specs:
        result = run_bench(spec, sweeps=args.sweeps, actors=args.actors, threads=args.threads, seed=args.seed)
        row = result.as_dict()
        if args.json:
            print(json.dumps(row), flush=True)
        else:
            print(
                f"{row['sensor']:<10} {row['rays']:>7} {row['actors']:>6} {row['sweeps_per_s']:>9.1f} "
                f"{row['raw_sweeps_per_s']:>13.1f} {row['ratio']:>6.2f}",
                flush=True,
            )


def _cmd_generate(args: argparse.Namespace) -> None:
    from tqdm import tqdm

    from . import scenario as scenarios
    from .generate import generate, make_plan

    scenario = scenarios.load(args.scenario)  # validated in full before anything is written
    weather = None
    if args.weather is not None:
        try:
            weather = Weather.parse(args.weather)
        except WeatherError as exc:
            raise UsageError(f"--weather {args.weather}: {exc}") from None
    out_text = str(args.out)
    is_url = "://" in out_text
    if is_url and args.ray is None:
        if not out_text.startswith("file://"):
            raise UsageError(f"--out {out_text}: an object-store URL needs --ray (local runs write local paths)")
        out_text = out_text.removeprefix("file://")
        is_url = False
    out = Path(out_text)
    if not is_url and out.exists() and not out.is_dir():
        raise UsageError(f"--out exists and is not a directory: {out}")
    plan = make_plan(
        scenario,
        scenario.source.read_text(encoding="utf-8"),
        frames=args.frames,
        seed=args.seed,
        frames_per_sequence=args.frames_per_sequence,
        frames_per_shard=args.frames_per_shard,
        ideal=args.ideal,
        sensor=args.sensor,
        weather=weather,
    )
    label = f"{scenario.name} -> {out_text}"
    with tqdm(total=plan.frames, unit="frame", desc=label, dynamic_ncols=True, disable=args.quiet) as bar:
        if args.ray is not None:
            from .distributed import generate_on_ray

            manifest = generate_on_ray(
                out_text, plan, address=args.ray or None, cache_dir=args.cache, progress=bar.update
            )
        else:
            manifest = generate(out, plan, workers=args.workers, cache_dir=args.cache, progress=bar.update)
    written = sum(manifest["frames_written"])
    short = [
        (s["index"], s["frames"], n)
        for s, n in zip(manifest["sequences"], manifest["frames_written"], strict=True)
        if n < s["frames"]
    ]
    for index, planned, n in short:
        print(
            f"sequence {index}: the ego left the road after {n} of {planned} frames (see its events.json)",
            file=sys.stderr,
        )
    print(f"{out_text}: {written} frames in {len(plan.sequences)} sequence(s), {plan.spec.name}, seed {plan.seed}")


def _cmd_validate(args: argparse.Namespace) -> None:
    from .dataset import DatasetError, validate

    try:
        problems = list(validate(args.dir))
    except DatasetError as exc:
        raise UsageError(str(exc)) from None
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        raise UsageError(f"{args.dir}: {len(problems)} problem(s) found")
    print(f"{args.dir}: ok")


def _cmd_upgrade(args: argparse.Namespace) -> None:
    from tqdm import tqdm

    from . import dataset
    from .dataset.upgrade import AlreadyCurrent, upgrade_dataset

    try:
        frames = len(dataset.open(args.dir))
        with tqdm(total=frames, unit="frame", desc=f"upgrade {args.dir}", disable=args.quiet) as bar:
            manifest = upgrade_dataset(args.dir, args.out, progress=bar.update)
    except AlreadyCurrent as exc:
        print(exc)
        return
    except dataset.DatasetError as exc:
        raise UsageError(str(exc)) from None
    where = args.out or args.dir
    print(f"{where}: {sum(manifest['frames_written'])} frames, format v{manifest['version']}")


def _open_dataset(path: str):
    from . import dataset

    try:
        return dataset.open(path)
    except dataset.DatasetError as exc:
        raise UsageError(str(exc)) from None


def _cmd_render(args: argparse.Namespace) -> None:
    from .render import render_frame

    dataset = _open_dataset(args.dir)
    if not -len(dataset) <= args.frame < len(dataset):
        raise UsageError(f"--frame {args.frame} out of range: {args.dir} has {len(dataset)} frames")
    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise UsageError(f"--out must name a .png file, got '{out}'")
    if not out.parent.is_dir():
        raise UsageError(f"--out directory does not exist: {out.parent}")
    render_frame(dataset[args.frame], out, colour=args.colour, roi=args.roi or dataset.roi)
    print(f"{out}: frame {args.frame} of {args.dir}")


def _cmd_info(args: argparse.Namespace) -> None:
    from .dataset.summary import summarize

    dataset = _open_dataset(args.dir)
    m = dataset.manifest
    spec = dataset.sensor
    summary = summarize(dataset)
    size = sum(p.stat().st_size for p in dataset.path.rglob("*") if p.is_file())
    print(f"dataset:   {dataset.path}  (format v{m['version']}, {size / 2**20:.1f} MiB on disk)")
    print(f"scenario:  {m['scenario']['name']}, seed {m['seed']}, ROI {m['roi']:g} m")
    print(f"sensor:    {spec.name}, {spec.rows} x {spec.columns}, {spec.rotation_hz:g} Hz")
    seqs = ", ".join(str(n) for n in m["frames_written"])
    print(f"frames:    {summary.frames} in {summary.sequences} sequence(s) ({seqs}), every {m['frame_period']} s")
    draws = [(s["mixture"], n) for s, n in zip(m["sequences"], m["frames_written"], strict=True) if "mixture" in s]
    for label, of in (("families", lambda d: d["family"]), ("weather", lambda d: d.get("weather", {}).get("kind"))):
        counts: dict[str, list[int]] = {}  # a mixture's: how its sequences and frames spread over what they drew
        for drawn, n in draws:
            if of(drawn) is not None:
                k = counts.setdefault(of(drawn), [0, 0])
                k[0], k[1] = k[0] + 1, k[1] + n
        if counts:
            print(f"{label + ':':<11}" + ", ".join(f"{v} {k} seq / {n} frames" for v, (k, n) in sorted(counts.items())))
    if dataset.mounts_vary:  # the reader knows where a mixture records each sequence's mount
        heights = [dataset.mount(int(s["index"]))[2, 3] for s in m["sequences"]]
        low, high, preset = min(heights), max(heights), spec.mount[2, 3]
        print(f"mount:     {low:.2f} to {high:.2f} m high over the sequences (the preset's {preset:.2f})")
    if len(summary.points):
        p = summary.points
        print(f"points:    {p.mean():.0f} per sweep (min {p.min()}, max {p.max()})")
    if len(summary.self_return):
        f = 100 * summary.self_return
        print(
            f"ego body:  {spec.ego_body}, {f.mean():.2f} % of a sweep's pixels (min {f.min():.2f}, max {f.max():.2f})"
        )
    print(f"{'class':<12}{'boxes':>8}{'per frame':>11}{'tracks':>8}")
    for c, boxes in summary.boxes.items():
        per = boxes / max(summary.frames, 1)
        print(f"{c.name.lower():<12}{boxes:>8}{per:>11.1f}{summary.sizes[c].tracks:>8}")
    print("box sizes per track, l x w x h (m): median, 5th to 95th percentile, distinct sizes")
    rows = [(c.name.lower(), s) for c, s in summary.sizes.items()]
    rows += [(f"  {t}", s) for t, s in summary.type_sizes.items()]
    for name, s in rows:
        if not s.tracks:
            continue
        mid, lo, hi = s.percentiles(50), s.percentiles(5), s.percentiles(95)
        dims = " x ".join(f"{a:.2f}" for a in mid)
        spread = " x ".join(f"{a:.2f}-{b:.2f}" for a, b in zip(lo, hi, strict=True))
        print(f"{name:<14}{dims:<22}{spread:<44}{s.distinct:>4}")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="simlidar", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    scan = sub.add_parser("scan", help="one LiDAR sweep of a mesh file, saved as .npz")
    scan.add_argument("mesh", help="mesh file trimesh can read (OBJ, PLY, GLB, STL, ...)")
    scan.add_argument("--sensor", default="hdl32e", help=f"preset ({', '.join(known_presets())}) or a spec .toml")
    scan.add_argument("--out", required=True, help="output .npz (arrays documented in docs/lidar.md)")
    scan.add_argument(
        "--pose",
        type=_pose,
        default=_pose("0,0,0,0"),
        help="sensor pose in the mesh's frame: x,y,z,yaw_deg (default 0,0,0,0)",
    )
    scan.add_argument("--ideal", action="store_true", help="no noise, drop or range cut: exact geometry")
    scan.add_argument("--seed", type=int, default=0, help="seed of the sensor effects (default 0)")
    scan.set_defaults(run=_cmd_scan)

    bench = sub.add_parser("bench", help="engine sweeps/s vs raw Embree on a synthetic city")
    bench.add_argument("--sensor", help="one preset or spec file (default: every preset)")
    bench.add_argument("--json", action="store_true", help="one JSON object per line")
    bench.add_argument("--sweeps", type=_positive_int, default=20, help="sweeps timed per sensor (default 20)")
    bench.add_argument("--actors", type=_positive_int, default=100, help="moving actors (default 100)")
    bench.add_argument("--threads", type=_positive_int, default=None, help="threads (default: all CPUs)")
    bench.add_argument("--seed", type=int, default=0, help="seed of the city and the traffic")
    bench.add_argument(
        "--weather",
        default=None,
        metavar="KIND[:VALUE],...",
        help="time these weathers against clear in one run (e.g. fog:50,rain:25,snow:1) instead of raw Embree",
    )
    bench.add_argument(
        "--ego-body",
        action="store_true",
        help="time the ego's body dropped and kept against today's sweep without it, with the fraction it masks",
    )
    bench.add_argument(
        "--returns",
        action="store_true",
        help="time the footprint, dual returns and both (and with fog) against today's sweep in one run",
    )
    bench.set_defaults(run=_cmd_bench)

    gen = sub.add_parser("generate", help="a labelled dataset from a scenario (default: the embedded urban grid)")
    gen.add_argument("scenario", nargs="?", default=None, help="a shipped scenario's name or a scenario .toml")
    gen.add_argument(
        "--out", required=True, help="dataset directory (created; a rerun resumes it); with --ray also an fsspec URL"
    )
    gen.add_argument(
        "--frames", type=_positive_int, default=None, help="frames in all (default: the scenario's duration)"
    )
    gen.add_argument("--seed", type=int, default=None, help="base seed (default: the scenario's)")
    gen.add_argument("--workers", type=_positive_int, default=1, help="worker processes, one sequence each at a time")
    gen.add_argument(
        "--frames-per-sequence",
        type=_positive_int,
        default=None,
        help="frames per SUMO run (default: the scenario's duration)",
    )
    gen.add_argument("--frames-per-shard", type=_positive_int, default=50, help="frames per shard file (default 50)")
    gen.add_argument(
        "--cache", type=Path, default=None, help="world cache directory (default $SIMLIDAR_CACHE or ~/.cache/simlidar)"
    )
    gen.add_argument(
        "--sensor",
        default=None,
        metavar="PRESET_OR_FILE",
        help=f"sensor in place of the scenario's: a preset ({', '.join(known_presets())}) or a spec .toml",
    )
    gen.add_argument("--ideal", action="store_true", help="sensor effects off (no noise or drop): exact geometry")
    gen.add_argument(
        "--weather",
        default=None,
        metavar="KIND[:VALUE]",
        help="weather in place of the scenario's: clear, fog[:MOR_M], rain[:MM_H] or snow[:MM_H] (docs/weather.md)",
    )
    gen.add_argument(
        "--ray",
        nargs="?",
        const="",
        default=None,
        metavar="ADDRESS",
        help="sequences as Ray tasks: a local Ray without ADDRESS, else that cluster (extra [distributed])",
    )
    gen.add_argument("--quiet", action="store_true", help="no progress bar")
    gen.set_defaults(run=_cmd_generate)

    val = sub.add_parser("validate", help="check every checksum, array shape and dtype of a dataset")
    val.add_argument("dir", help="dataset directory")
    val.set_defaults(run=_cmd_validate)

    upg = sub.add_parser("upgrade", help="rewrite a format-v1 dataset as v2 (2.6x smaller, reads 6x faster)")
    upg.add_argument("dir", help="dataset directory")
    upg.add_argument("--out", default=None, help="write the v2 dataset here (a new directory) instead of in place")
    upg.add_argument("--quiet", action="store_true", help="no progress bar")
    upg.set_defaults(run=_cmd_upgrade)

    ren = sub.add_parser("render", help="a PNG of one frame: BEV with map, points, boxes, tracks; the range image")
    ren.add_argument("dir", help="dataset directory")
    ren.add_argument("--frame", type=int, default=0, help="frame index (default 0; negative counts from the end)")
    ren.add_argument("--out", required=True, help="output .png")
    ren.add_argument("--colour", choices=("class", "height"), default="class", help="colour points by class or height")
    ren.add_argument("--roi", type=float, default=None, help="side of the BEV square, m (default: the dataset's ROI)")
    ren.set_defaults(run=_cmd_render)

    info = sub.add_parser("info", help="frames, classes, actor counts, points per sweep, size on disk")
    info.add_argument("dir", help="dataset directory")
    info.set_defaults(run=_cmd_info)

    from .closedloop.commands import add_commands as add_closed_loop_commands
    from .export.commands import add_commands as add_export_commands
    from .viewer.commands import add_commands as add_viewer_commands

    add_closed_loop_commands(sub)
    add_export_commands(sub)
    add_viewer_commands(sub)
    return parser


def _join_negative_values(argv: list[str], flags: tuple[str, ...] = ("--pose",)) -> list[str]:
    """``--pose -10,0,1.8,0`` as ``--pose=-10,0,1.8,0``: argparse would read the value as a flag."""
    out: list[str] = []
    it = iter(argv)
    for arg in it:
        if arg in flags:
            value = next(it, None)
            out.append(arg if value is None else f"{arg}={value}")
        else:
            out.append(arg)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(_join_negative_values(list(sys.argv[1:] if argv is None else argv)))
    run: Callable[[argparse.Namespace], None] = args.run
    try:
        run(args)
    except (InputError, ExternalError, OSError) as exc:
        print(f"simlidar {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"simlidar {args.command}: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
