"""A generation request split into sequences and shards: everything that determines a dataset's bytes."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np

from .. import __version__
from ..dataset.format import FORMAT_NAME, FORMAT_VERSION, sequence_dir
from ..errors import InputError
from ..scan import sensor_for
from ..scenario import FRAME_PERIOD, Scenario
from ..sensor import LidarSpec, lifted_mount, spec_to_dict
from ..sensor.weather import Weather

__all__ = [
    "DEFAULT_FRAMES_PER_SHARD",
    "GenerationError",
    "GenerationPlan",
    "SequencePlan",
    "make_plan",
    "software_versions",
]

DEFAULT_FRAMES_PER_SHARD = 50


class GenerationError(InputError):
    """A generation request that cannot be carried out; nothing has been written."""


@dataclass(frozen=True)
class SequencePlan:
    index: int
    seed: int  # the scenario seed of this sequence's SUMO run, world and sensor effects
    frames: int

    @property
    def directory(self) -> str:
        return sequence_dir(self.index)

    def shards(self, per_shard: int) -> list[tuple[int, int]]:
        """Frame ranges [a, b) of the sequence's shards."""
        return [(a, min(a + per_shard, self.frames)) for a in range(0, self.frames, per_shard)]


@dataclass(frozen=True)
class GenerationPlan:
    """Everything that determines a dataset's bytes."""

    scenario: Scenario
    scenario_text: str
    seed: int
    frames: int
    frames_per_sequence: int
    frames_per_shard: int
    sequences: tuple[SequencePlan, ...]
    ideal: bool = False  # sensor effects off: exact geometry (simlidar.sensor.Effects.ideal)
    sensor: LidarSpec | None = None  # `generate --sensor`: replaces the scenario's sensor (None: the scenario's)
    weather_override: Weather | None = None  # `generate --weather`: replaces the scenario's weather

    @property
    def weather(self) -> Weather:
        """The weather every sequence is swept in (a mixture drawing the weather: each its own, see
        :meth:`weather_of`; this is then the mixture's clear default)."""
        return self.weather_override if self.weather_override is not None else self.scenario.weather

    def weather_of(self, scenario: Scenario) -> Weather:
        """The weather a sequence of ``scenario`` (the plan's, with the sequence's seed) is swept in."""
        return self.weather_override if self.weather_override is not None else scenario.weather

    @property
    def spec(self) -> LidarSpec:
        """The sensor every sequence is swept with (a mixture drawing the mount's height: each lifts
        its mount by its own draw, see :meth:`spec_of`; the manifest records this one)."""
        return self.sensor if self.sensor is not None else sensor_for(self.scenario)

    def spec_of(self, scenario: Scenario) -> LidarSpec:
        """The sensor a sequence of ``scenario`` (the plan's, with the sequence's seed) is swept with:
        :attr:`spec`, its mount raised by what the sequence drew (``mount_dz_m`` in its manifest record)."""
        spec = self.spec
        drawn = scenario.drawn
        if drawn is None or drawn.mount_dz is None:
            return spec
        return spec.with_overrides(mount=lifted_mount(spec.mount, drawn.mount_dz))

    def as_dict(self) -> dict:
        """The plan as the manifest records it (also how a resumed run checks it is the same run)."""
        spec = self.spec
        weather = {}  # clear weather is the format's default: a clear scenario's manifest is as before weather
        if not self.weather.clear or self.weather_override is not None:
            origin = "scenario" if self.weather_override is None else "--weather"
            weather = {"weather": self.weather.as_dict(), "weather_from": origin}
        elif self.scenario.mixture is not None and self.scenario.mixture.weathers:
            weather = {"weather_from": "mixture"}  # each sequence's draw records its weather
        return {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "scenario": {
                "name": self.scenario.name,
                "file": "scenario.toml",
                "sha256": hashlib.sha256(self.scenario_text.encode()).hexdigest(),
            },
            "seed": self.seed,
            "frames": self.frames,
            "frames_per_sequence": self.frames_per_sequence,
            "frames_per_shard": self.frames_per_shard,
            "effects": "ideal" if self.ideal else "sensor",
            "frame_period": FRAME_PERIOD,
            "roi": self.scenario.roi,
            "sensor": spec_to_dict(spec),
            "sensor_from": "scenario" if self.sensor is None else "--sensor",
            # a tilted sensor's boxes are in its level frame (docs/conventions.md); a level one's manifest is as before
            **({"label_frame": "level"} if spec.tilted else {}),
            **weather,
            "sequences": [self._sequence_record(s) for s in self.sequences],
            "software": software_versions(),
        }

    def _sequence_record(self, seq: SequencePlan) -> dict:
        record = {"index": seq.index, "seed": seq.seed, "frames": seq.frames}
        if self.scenario.mixture is not None:  # what the sequence's seed drew: family, traffic and speed factors
            record["mixture"] = self.scenario.with_seed(seq.seed).drawn.as_dict()
        return record


def software_versions() -> dict[str, str]:
    """Versions of what shapes the bytes (no host names or times: files stay reproducible)."""
    out = {"simlidar": __version__}
    for dist in ("numpy", "embreex", "trimesh", "numba", "blosc2", "eclipse-sumo", "libsumo"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "absent"
    return out


def make_plan(
    scenario: Scenario,
    scenario_text: str,
    frames: int | None = None,
    seed: int | None = None,
    frames_per_sequence: int | None = None,
    frames_per_shard: int = DEFAULT_FRAMES_PER_SHARD,
    ideal: bool = False,
    sensor: str | Path | None = None,
    weather: Weather | None = None,
) -> GenerationPlan:
    """Split a request into sequences: each as long as the scenario's duration (or ``frames_per_sequence``).

    Sequence seeds come from one ``numpy.random.SeedSequence(seed)``, so they never depend on
    the number of workers. ``sensor`` (a preset name or spec file) replaces the scenario's sensor;
    the spec itself goes into the plan, so workers never need the file. ``weather`` replaces the
    scenario's weather.
    """
    per_scenario = round(scenario.duration / FRAME_PERIOD)
    per_seq = frames_per_sequence or per_scenario
    total = frames if frames is not None else per_scenario
    base = scenario.seed if seed is None else seed
    for name, value in (
        ("--frames", total),
        ("--frames-per-sequence", per_seq),
        ("--frames-per-shard", frames_per_shard),
    ):
        if not isinstance(value, int) or value < 1:
            raise GenerationError(f"{name} must be a positive integer, got {value!r}")
    if not isinstance(base, int) or not 0 <= base < 2**31:
        raise GenerationError(f"--seed must be an integer in [0, 2**31), got {base!r}")
    count = math.ceil(total / per_seq)
    children = np.random.SeedSequence(base).spawn(count)
    sequences = tuple(
        SequencePlan(i, int(child.generate_state(1)[0] % 2**31), min(per_seq, total - i * per_seq))
        for i, child in enumerate(children)
    )
    spec = None if sensor is None else sensor_for(scenario, sensor)
    return GenerationPlan(
        scenario, scenario_text, base, total, per_seq, frames_per_shard, sequences, ideal, spec, weather
    )
