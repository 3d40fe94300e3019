"""One sequence of a dataset: its SUMO run scanned frame by frame into shards, in a worker process.

A worker process runs sequence after sequence and keeps what it has loaded: the compiled kernels,
and the :class:`~simlidar.scan.Scanner` with its actor assets and their BVHs; a new sequence brings
only its SUMO run and its static world (a new seed is a new world, swapped into the same LiDAR).

Every file is written whole or not at all, so a killed run resumes by running again: finished
shards are kept (SUMO is re-run from the start, which is cheap, and the LiDAR skips their frames),
and the result is byte for byte what an uninterrupted run writes.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from ..dataset.format import shard_name
from ..dataset.writer import FrameShardWriter
from ..io import atomic_write
from ..mesh import LabelledMesh
from ..scan import Scanner
from ..scenario import FRAME_PERIOD, FUTURE_HORIZON, Scenario
from ..sensor import spec_to_dict
from ..traffic import SumoInputs, TrafficSim, build_inputs, events_to_json
from ..world import WorldParams, load_static_world, map_layers_file
from .output import SEQUENCE_DONE, write_json
from .plan import GenerationPlan

__all__ = ["run_sequence"]

_scanner: tuple[tuple, Scanner] | None = None  # this process's last scanner, with what it was made for


def _scanner_for(plan: GenerationPlan, scenario: Scenario, static: LabelledMesh, threads: int, cache_dir) -> Scanner:
    """The process's scanner for ``plan`` (kept from its previous sequence where the sensor, effects
    and fleet are the same), scanning ``static``."""
    global _scanner
    key = (json.dumps(spec_to_dict(plan.spec)), plan.ideal, scenario.name, scenario.all_vtypes, scenario.roi,
           threads, str(cache_dir))  # fmt: skip
    weather = plan.weather_of(scenario)
    if _scanner is not None and _scanner[0] == key:
        scanner = _scanner[1]
        scanner.set_static(static)
        scanner.weather = weather  # a mixture's sequences may each draw their own
    else:
        _scanner = None  # its assets go before the next scanner's arrive
        scanner = Scanner(
            plan.spec, static, scenario, ideal=plan.ideal, threads=threads, cache_dir=cache_dir, weather=weather
        )
        _scanner = (key, scanner)
    return scanner


def run_sequence(
    out: Path, plan: GenerationPlan, index: int, threads: int, cache_dir: Path | None, report: Callable[[int], None]
) -> None:
    """Generate (or finish) sequence ``index``'s files in ``out``; ``report(n)`` is told of frames done."""
    seq = plan.sequences[index]
    if (out / seq.directory / SEQUENCE_DONE).is_file():
        report(seq.frames)
        return
    directory = out / seq.directory
    directory.mkdir(parents=True, exist_ok=True)
    scenario = replace(plan.scenario.with_seed(seq.seed), duration=seq.frames * FRAME_PERIOD)
    sumo_dir = directory / "sumo"
    inputs = SumoInputs.read(sumo_dir) if (sumo_dir / "inputs.json").is_file() else build_inputs(scenario, sumo_dir)
    params = WorldParams.styled(**scenario.world.as_dict())
    world = load_static_world(inputs.network, seed=seq.seed, params=params, cache_dir=cache_dir)
    map_path = directory / "map.npz"
    if not map_path.is_file():
        with atomic_write(map_path) as f, map_layers_file(inputs.network, cache_dir=cache_dir).open("rb") as entry:
            shutil.copyfileobj(entry, f)
    scanner = _scanner_for(plan, scenario, world.mesh, threads, cache_dir)
    scanner.begin(seq.seed, scenario.warmup, mount=plan.spec_of(scenario).mount)
    _scan_sequence(directory, plan, index, inputs, scenario, scanner, report)


def _scan_sequence(directory: Path, plan, index: int, inputs, scenario: Scenario, scanner: Scanner, report) -> None:
    seq, per_shard = plan.sequences[index], plan.frames_per_shard
    shards = seq.shards(per_shard)
    for stale in directory.glob(".*.tmp"):  # what a killed run was writing
        stale.unlink()
    todo = {i for i in range(len(shards)) if not (directory / shard_name(i)).is_file()}
    report(sum(b - a for i, (a, b) in enumerate(shards) if i not in todo))
    ahead = round(FUTURE_HORIZON / FRAME_PERIOD)
    writer = None
    frames = 0
    try:
        with TrafficSim(inputs) as sim:
            for state in sim.states(until=scenario.end_time + FUTURE_HORIZON):
                # Every state is pushed, also for shards already on disk: walking poses accumulate.
                step = scanner.push(state).step - ahead  # the frame whose future is now complete
                k = scanner.frame_index(step)
                if not 0 <= k < seq.frames:
                    continue
                if scanner.window.get(step).state.ego is None:
                    break  # the ego is not on the road: the sequence ends here
                frames += 1
                shard, slot = divmod(k, per_shard)
                if shard not in todo:
                    continue  # on disk already
                if writer is None:
                    writer = FrameShardWriter(directory / shard_name(shard), plan.spec)
                writer.add(scanner.frame(step))
                report(1)
                if slot == shards[shard][1] - shards[shard][0] - 1:
                    writer.commit()
                    writer = None
            events = sim.events
        if writer is not None:  # the ego left mid-shard: the shard ends where the sequence does
            writer.commit()
            writer = None
    finally:
        if writer is not None:
            writer.abort()
    with atomic_write(directory / "events.json") as f:
        f.write(events_to_json(events).encode())
    write_json(directory / SEQUENCE_DONE, {"index": seq.index, "frames": frames})
