"""Reading a mixture file: a scenario whose every sequence is drawn from several families.

A mixture file has a ``[mixture]`` table instead of ``[network]``, ``[traffic]`` and ``[ego]``::

    name = "mixture"
    seed = 1
    duration = 20.0
    roi = 100.0

    [mixture]
    families = { urban-grid = 0.3, random-town = 0.3, radial = 0.2, arterial = 0.2 }
    traffic_scale = [0.6, 1.4]   # uniform factor on every class's demand
    speed_scale = [0.8, 1.2]     # uniform factor on a generated network's speed limit
    lane_width = [3.0, 3.6]      # m, uniform, a generated network's lanes (optional)
    world = { interior_fill = [0.3, 0.95], tree_probability = [0.3, 1.0] }   # the world's style (optional)
    mount_height = [-0.1, 0.2]   # m, uniform offset on the sensor's mounting height (optional)

    [mixture.weather]            # drawn per sequence (optional; else [weather] for all)
    clear = 0.7
    fog = { weight = 0.1, visibility_m = [50, 300] }
    rain = { weight = 0.2, rate_mm_h = [2, 40] }

    [sensor]
    preset = "hdl32e"

A family is a shipped scenario's name or a scenario file (relative to the mixture's). Reading
gives the mixture's draw for its own seed (a plain :class:`~.records.Scenario` with ``mixture``
set); :meth:`~.records.Scenario.with_seed` draws again for another seed (docs/scenario-format.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .catalogue import scenario_file
from .network import check_scenario_network
from .parsers import LANE_WIDTHS_M, SensorCheck, scenario_from_mapping, sensor_choice, weather_choice
from .records import Mixture, MixtureFamily, Scenario, ScenarioError
from .table import Table, read_toml

__all__ = ["is_mixture", "mixture_from_mapping"]

_TOP_KEYS = {"name", "description", "seed", "duration", "roi", "mixture", "sensor", "weather"}
_SCALE_LIMITS = (0.1, 10.0)  # a factor outside this is a typo, not a variation
_MOUNT_HEIGHT_LIMITS = (-1.0, 1.0)  # m: another roof rack or vehicle, not a sensor on the ground or a mast
# The world's style a mixture may draw ([mixture.world]: a uniform range each), in WorldStyle's field order.
_WORLD_LIMITS = {"interior_fill": (0.0, 1.0), "tall_fraction": (0.0, 1.0), "tree_probability": (0.0, 1.0),
                 "light_spacing": (5.0, 200.0)}  # fmt: skip


def is_mixture(data: Mapping[str, Any]) -> bool:
    """Whether parsed TOML is a mixture file (it has a ``[mixture]`` table)."""
    return "mixture" in data


def mixture_from_mapping(
    data: Mapping[str, Any],
    *,
    source: Path | None = None,
    known_sensors: SensorCheck | None = None,
    check_network: bool = True,
) -> Scenario:
    """Validate a mixture file's TOML and each family's file; the mixture's draw for its own seed."""
    where = str(source) if source is not None else "<scenario>"
    base = source.parent if source is not None else Path.cwd()
    top = Table(dict(data), where, "")
    unknown = sorted(set(top.data) - _TOP_KEYS)
    if unknown:
        raise ScenarioError(
            f"{where}: unknown key '{unknown[0]}' in a mixture (known keys: {', '.join(sorted(_TOP_KEYS))})"
        )
    name = top.string("name", source.stem if source is not None else "mixture")
    description = top.string("description", "")
    seed = top.integer("seed", 0, minimum=0, maximum=2**31 - 1)
    duration = top.number("duration", 60.0, minimum=0.0, strict=True)
    roi = top.number("roi", 100.0, minimum=0.0, strict=True)
    sensor = sensor_choice(top, base, known_sensors)
    weather = weather_choice(top)

    mix = Table(top.raw("mixture"), where, "mixture")
    spec = Table(mix.required("families"), where, "mixture.families")
    if not spec.data:
        raise ScenarioError(f"{where}: mixture.families: expected at least one family")
    families = []
    for family in spec.data:
        weight = spec.number(family, minimum=0.0, strict=True)
        families.append((_family(family, base, where, known_sensors, check_network), weight))
    total = sum(w for _, w in families)
    scales = {key: _range(mix, key, _SCALE_LIMITS, [1.0, 1.0]) for key in ("traffic_scale", "speed_scale")}
    if mix.has("lane_width"):
        scales["lane_width"] = _range(mix, "lane_width", LANE_WIDTHS_M, None)
    if mix.has("mount_height"):
        scales["mount_height"] = _range(mix, "mount_height", _MOUNT_HEIGHT_LIMITS, None)
    world = mix.table("world")
    spans = [(key, _range(world, key, limits, None)) for key, limits in _WORLD_LIMITS.items() if world.has(key)]
    world.finish(set(_WORLD_LIMITS))
    weathers = _weathers(mix.table("weather")) if mix.has("weather") else ()
    if weathers and top.has("weather"):
        raise ScenarioError(f"{where}: weather: give either [weather] (every sequence's) or [mixture.weather] (drawn)")
    mix.finish()
    top.finish()
    mixture = Mixture(
        name=name,
        description=description,
        seed=seed,
        duration=duration,
        roi=roi,
        sensor=sensor,
        weather=weather,
        families=tuple(MixtureFamily(s, w / total) for s, w in families),
        world=tuple(spans),
        weathers=weathers,
        source=source,
        **scales,
    )
    return mixture.draw(seed)


def _family(name: str, base: Path, where: str, known_sensors: SensorCheck | None, check_network: bool) -> Scenario:
    key = f"mixture.families.{name}"
    try:
        path = scenario_file(base / name if name.endswith(".toml") else name)
        data = read_toml(path)
    except (ScenarioError, FileNotFoundError) as exc:
        raise ScenarioError(f"{where}: {key}: {exc}") from None
    if is_mixture(data):
        raise ScenarioError(f"{where}: {key}: a family cannot itself be a mixture ({path})")
    family = scenario_from_mapping(data, source=path.resolve(), known_sensors=known_sensors)
    if check_network:
        check_scenario_network(family)
    return family


# What each kind's range draws, and its bounds: fog's MOR (m), rain's and snow's rate (mm/h).
_WEATHER_VALUES = {"fog": ("visibility_m", (1.0, 10_000.0)), "rain": ("rate_mm_h", (0.0, 500.0)),
                   "snow": ("rate_mm_h", (0.0, 100.0))}  # fmt: skip


def _weathers(t: Table) -> tuple[tuple[str, float, tuple[float, float] | None], ...]:
    """``[mixture.weather]``: ``clear = WEIGHT``, ``fog = { weight = W, visibility_m = [lo, hi] }``,
    ``rain`` / ``snow = { weight = W, rate_mm_h = [lo, hi] }``; weights normalised."""
    out = []
    for kind in t.data:
        if kind == "clear":
            out.append(("clear", t.number("clear", minimum=0.0, strict=True), None))
            continue
        if kind not in _WEATHER_VALUES:
            raise t.fail(kind, f"one of clear, {', '.join(_WEATHER_VALUES)} (a weather kind)", show=False)
        key, limits = _WEATHER_VALUES[kind]
        k = t.table(kind)
        out.append((kind, k.number("weight", minimum=0.0, strict=True), _range(k, key, limits, None)))
        k.finish({"weight", key})
    if not out:
        raise ScenarioError(f"{t.where}: {t.prefix}: expected at least one weather kind")
    total = sum(w for _, w, _ in out)
    return tuple((kind, w / total, span) for kind, w, span in out)


def _range(t: Table, key: str, limits: tuple[float, float], default) -> tuple[float, float]:
    value = t.raw(key, default)
    lo_limit, hi_limit = limits
    expected = f"[low, high] with {lo_limit:g} <= low <= high <= {hi_limit:g}"
    if not (isinstance(value, list) and len(value) == 2):
        raise t.fail(key, expected, value)
    if any(isinstance(v, bool) or not isinstance(v, int | float) for v in value):
        raise t.fail(key, expected, value)
    lo, hi = float(value[0]), float(value[1])
    if not lo_limit <= lo <= hi <= hi_limit:
        raise t.fail(key, expected, value)
    return lo, hi
