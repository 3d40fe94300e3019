"""The scenario format: its frozen dataclasses and its TOML reader.

A scenario is a TOML file (format: ``docs/scenario-format.md``) read into frozen dataclasses and
validated completely, except for what needs the road network: every error is a
:class:`ScenarioError` that names the file, the key and what was expected, and it is raised
before any simulation starts or anything is written.

This module knows nothing of SUMO: :mod:`simlidar.traffic` builds on it, and
:func:`simlidar.scenario.load` (the loader to use) adds the checks that need the network (route
edges exist and connect, route files only use known edges) on top of both. ``read`` and
``parse`` here are for callers that check the network themselves or not at all.

``read(None)`` gives the embedded default (``urban-grid``); ``read("dense-intersection")`` a
shipped scenario by name; ``read(path)`` any file. :func:`shipped_scenarios` lists the names.

The shipped scenario files live in the repository's ``scenarios/`` directory, which the package
reaches as ``simlidar/scenarios`` (a symbolic link in the source tree, copied as package data
when the package is built), so the same lookup works from a checkout, an editable install and a
regular install.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from .episode.criteria import CRITERIA_KEYS, Criteria, RouteCompletion
from .episode.events import (
    EVENT_KINDS,
    CutIn,
    EventParams,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    StoppedVehicle,
    Trigger,
)

__all__ = [
    "DEFAULT_SCENARIO",
    "FINE_TYPES",
    "FRAME_PERIOD",
    "FUTURE_HORIZON",
    "SUITE_PREFIX",
    "Criteria",
    "CutIn",
    "Demand",
    "Ego",
    "GeneratedNetwork",
    "GridLayout",
    "Mount",
    "NetworkFile",
    "PedestrianCrossing",
    "RandomLayout",
    "RedLightRunner",
    "RouteCompletion",
    "Scenario",
    "ScenarioError",
    "ScriptedEvent",
    "SensorChoice",
    "SpiderLayout",
    "StoppedVehicle",
    "SumoOptions",
    "Traffic",
    "Trigger",
    "VType",
    "known_sensor_presets",
    "parse",
    "read",
    "scenario_path",
    "shipped_scenarios",
    "suite_scenarios",
]

# Sweeps (and therefore traffic states) come every 0.1 s: the 10 Hz of the paper's LiDARs.
FRAME_PERIOD = 0.1
# SUMO runs this long past the last frame, so that the last frames have their 3 s of future
# trajectory (the prediction horizon, 30 waypoints at 0.1 s).
FUTURE_HORIZON = 3.0
DEFAULT_SCENARIO = "urban-grid"

_SCENARIO_DIR = (Path(__file__).parent / "scenarios").resolve()  # through the link in a checkout
_SENSOR_PRESET_DIR = Path(__file__).resolve().parent / "sensor" / "presets"


class ScenarioError(ValueError):
    """A scenario that cannot be run. The message names the file, the key and what was expected."""


# ---------------------------------------------------------------------------------------------
# The dataclasses


@dataclass(frozen=True)
class VType:
    """A SUMO vType: one fine type of actor. Its SUMO id is ``name``.

    Sizes in metres are the box the LiDAR and the labels use. ``max_speed`` (m/s) is None to
    keep SUMO's default for the vClass.
    """

    name: str
    vclass: str
    length: float
    width: float
    height: float
    max_speed: float | None = None
    gui_shape: str = ""


# The fine types a scenario can name, with SUMO's default sizes for their vClass (SUMO docs,
# "Vehicle Type Parameter Defaults"). Which coarse class (Semantic) each maps to is decided in
# simlidar.traffic from the vClass, so route files with their own vTypes are treated alike.
FINE_TYPES: Mapping[str, VType] = {
    v.name: v
    for v in (
        VType("car", "passenger", 4.5, 1.8, 1.5, gui_shape="passenger"),
        VType("truck", "truck", 7.1, 2.4, 2.4, gui_shape="truck"),
        VType("bus", "bus", 12.0, 2.5, 3.4, gui_shape="bus"),
        VType("motorcycle", "motorcycle", 2.2, 0.9, 1.5, gui_shape="motorcycle"),
        VType("bicycle", "bicycle", 1.6, 0.65, 1.7, gui_shape="bicycle"),
        # SUMO's default person is 0.215 m long, shorter than a foot: a walking person's box (legs
        # apart) is some 0.6 m long in annotated datasets, and the asset needs that room for its gait.
        VType("pedestrian", "pedestrian", 0.6, 0.6, 1.75, gui_shape="pedestrian"),
    )
}
VEHICLE_TYPES = ("car", "truck", "bus", "motorcycle")
_CLASS_TYPES = {"vehicles": VEHICLE_TYPES, "bicycles": ("bicycle",), "pedestrians": ("pedestrian",)}


@dataclass(frozen=True)
class GridLayout:
    """netgenerate --grid: ``x_number`` by ``y_number`` junctions, streets of the given lengths (m)."""

    x_number: int = 4
    y_number: int = 4
    x_length: float = 100.0
    y_length: float = 100.0
    attach_length: float = 0.0

    kind: Literal["grid"] = field(default="grid", init=False)


@dataclass(frozen=True)
class SpiderLayout:
    """netgenerate --spider: ``arms`` spokes, ``circles`` rings ``radius`` m apart."""

    arms: int = 6
    circles: int = 3
    radius: float = 100.0
    omit_center: bool = False
    attach_length: float = 0.0

    kind: Literal["spider"] = field(default="spider", init=False)


@dataclass(frozen=True)
class RandomLayout:
    """netgenerate --rand: ``iterations`` edge insertions, edges ``min_distance``..``max_distance`` m."""

    iterations: int = 50
    min_distance: float = 100.0
    max_distance: float = 250.0
    grid: bool = False

    kind: Literal["random"] = field(default="random", init=False)


Layout = GridLayout | SpiderLayout | RandomLayout


@dataclass(frozen=True)
class GeneratedNetwork:
    """A network built by SUMO's netgenerate from parameters (seeded with the scenario's seed)."""

    layout: Layout
    lanes: int = 1
    speed: float = 13.89
    sidewalks: bool = True
    crossings: bool = True
    bike_lanes: bool = False
    junctions: str | None = None  # netgenerate's --default.junctions.type; None keeps its default
    # Signals at every junction where three or more roads meet: "none", or SUMO's fixed-cycle
    # ("static") or vehicle-actuated ("actuated") programs.
    traffic_lights: Literal["none", "static", "actuated"] = "none"


@dataclass(frozen=True)
class NetworkFile:
    """A ``.net.xml`` shipped beside the scenario (absolute path after loading)."""

    path: Path


Network = GeneratedNetwork | NetworkFile


@dataclass(frozen=True)
class Demand:
    """Traffic of one class.

    density:     departures per hour per km of lane usable by the class (Poisson).
    per_hour:    departures per hour over the whole network (Poisson). At most one of the two.
    initial:     actors departing at t = 0 at random places along the network, so that a short
                 warm-up already shows traffic (split over the fine types by weight).
    types:       (fine type, weight) pairs, weights normalised to sum 1 (vehicles only; the other
                 classes have a single fine type).
    route_files: SUMO route files (absolute paths) added as they are.
    """

    density: float = 0.0
    per_hour: float = 0.0
    initial: int = 0
    types: tuple[tuple[str, float], ...] = ()
    route_files: tuple[Path, ...] = ()

    def rate(self, lane_km: float) -> float:
        """Departures per second given the lane length (km) usable by the class."""
        return (self.density * lane_km + self.per_hour) / 3600.0

    @property
    def active(self) -> bool:
        """Whether the scenario generates trips of this class."""
        return self.density > 0 or self.per_hour > 0 or self.initial > 0


@dataclass(frozen=True)
class Traffic:
    vehicles: Demand = Demand(types=(("car", 1.0),))
    bicycles: Demand = Demand(types=(("bicycle", 1.0),))
    pedestrians: Demand = Demand(types=(("pedestrian", 1.0),))

    def items(self) -> tuple[tuple[str, Demand], ...]:
        return (("vehicles", self.vehicles), ("bicycles", self.bicycles), ("pedestrians", self.pedestrians))


@dataclass(frozen=True)
class Ego:
    """The ego vehicle: SUMO id ``id``, fine type ``vtype``, route as edge ids or None for a
    seeded random route long enough for the whole run."""

    vtype: str = "car"
    route: tuple[str, ...] | None = None
    id: str = "ego"


@dataclass(frozen=True)
class Mount:
    """Sensor mounting override in the ego's vehicle frame: xyz in m, roll/pitch/yaw in rad.
    A None part keeps the preset's value."""

    xyz: tuple[float, float, float] | None = None
    rpy: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class SensorChoice:
    """``preset`` is a preset name (e.g. ``hdl32e``) or the absolute path of a sensor spec file."""

    preset: str = "hdl32e"
    mount: Mount = Mount()


@dataclass(frozen=True)
class SumoOptions:
    """What SUMO does with the rare accidents of microsimulation (see docs/scenario-format.md).

    collision_action: SUMO's --collision.action. "remove" (default) takes both parties out, so a
                      track ends instead of jumping; "teleport", "warn" and "none" as in SUMO.
    time_to_teleport: SUMO's --time-to-teleport (s) for vehicles stuck in a jam; <= 0 disables.
    """

    collision_action: str = "remove"
    time_to_teleport: float = 300.0


@dataclass(frozen=True)
class Scenario:
    """A validated scenario. Times in s, lengths in m.

    duration:    seconds of frames recorded after ``warmup``; SUMO runs
                 ``warmup + duration + FUTURE_HORIZON`` seconds.
    step_length: SUMO's step (0.1 s or 0.1/k); states come every :data:`FRAME_PERIOD`.
    roi:         side of the square region of interest around the ego.
    vtypes:      every fine type the scenario can use (defaults with its overrides applied).
    criteria:    pass/fail checks of a closed-loop episode (none set by default).
    events:      scripted events of a closed-loop episode, in the file's order (none by default).
    source:      the file it was read from (None for a scenario built in code).
    """

    name: str
    seed: int
    duration: float
    warmup: float
    step_length: float
    roi: float
    network: Network
    traffic: Traffic
    ego: Ego
    sensor: SensorChoice
    sumo: SumoOptions = SumoOptions()
    vtypes: tuple[VType, ...] = tuple(FINE_TYPES.values())
    criteria: Criteria = field(default_factory=Criteria)
    events: tuple[ScriptedEvent, ...] = ()
    description: str = ""
    source: Path | None = None

    @property
    def end_time(self) -> float:
        """Time of the last frame (s)."""
        return self.warmup + self.duration

    @property
    def sim_end(self) -> float:
        """Where SUMO stops: the last frame plus :data:`FUTURE_HORIZON`."""
        return self.end_time + FUTURE_HORIZON

    @property
    def substeps(self) -> int:
        """SUMO steps per frame period."""
        return round(FRAME_PERIOD / self.step_length)

    def vtype(self, name: str) -> VType:
        for v in self.vtypes:
            if v.name == name:
                return v
        raise KeyError(name)

    def with_seed(self, seed: int) -> Scenario:
        """The same scenario with another seed (e.g. one per dataset shard)."""
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**31:
            raise ScenarioError(f"{self.name}: seed: expected an integer in [0, 2**31), got {seed!r}")
        return replace(self, seed=seed)


# ---------------------------------------------------------------------------------------------
# Finding scenarios and sensors


SUITE_PREFIX = "suite/"


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped with simlidar (``load(name)`` reads one)."""
    return sorted(p.stem for p in _SCENARIO_DIR.glob("*.toml"))


def suite_scenarios() -> list[str]:
    """Names of the closed-loop suite's scenarios (``scenarios/suite/*.toml``): ``suite/<name>``."""
    return sorted(SUITE_PREFIX + p.stem for p in (_SCENARIO_DIR / "suite").glob("*.toml"))


def scenario_path(name: str) -> Path:
    """The file of a shipped scenario."""
    path = _SCENARIO_DIR / f"{name}.toml"
    if not path.is_file():
        known = ", ".join(shipped_scenarios() + suite_scenarios()) or "none found"
        raise ScenarioError(f"unknown scenario '{name}' (shipped: {known})")
    return path


def known_sensor_presets() -> set[str]:
    """Names of the sensor presets shipped with simlidar.sensor (files ``presets/*.toml``)."""
    return {p.stem for p in _SENSOR_PRESET_DIR.glob("*.toml")}


SensorCheck = Collection[str] | Callable[[str], bool]


def read(path_or_name: str | Path | None = None, *, known_sensors: SensorCheck | None = None) -> Scenario:
    """Read and validate a scenario, all but the checks that need its road network
    (:func:`simlidar.scenario.load` does those too).

    path_or_name:  a TOML file, the name of a shipped scenario, or None for the default.
    known_sensors: the sensor preset names to accept (a collection, or a predicate); by default
                   the presets shipped in ``simlidar/sensor/presets``.
    """
    if path_or_name is None:
        path = scenario_path(DEFAULT_SCENARIO)
    else:
        text = str(path_or_name)
        named = text.startswith(SUITE_PREFIX) and not text.endswith(".toml")
        looks_like_path = isinstance(path_or_name, Path) or text.endswith(".toml") or ("/" in text and not named)
        path = Path(text) if looks_like_path else scenario_path(text)
    if not path.is_file():
        raise ScenarioError(f"scenario file not found: {path}")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not UTF-8 text: {exc}") from None
    return parse(data, source=path.resolve(), known_sensors=known_sensors)


# ---------------------------------------------------------------------------------------------
# Parsing and validation


class _Table:
    """One TOML table being read: typed getters whose errors name the file and the dotted key;
    unknown keys are reported at the end (so a typo is an error, not a silent default)."""

    def __init__(self, data: Any, where: str, prefix: str) -> None:
        self.where, self.prefix = where, prefix
        if not isinstance(data, dict):
            raise ScenarioError(f"{where}: {prefix or 'the file'}: expected a table, got {data!r}")
        self.data = data
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def fail(self, name: str, expected: str, value: Any = None, *, show: bool = True) -> ScenarioError:
        got = f", got {value!r}" if show else ""
        return ScenarioError(f"{self.where}: {self.key(name)}: expected {expected}{got}")

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = None) -> Any:
        self.used.add(name)
        return self.data.get(name, default)

    def required(self, name: str) -> Any:
        if name not in self.data:
            raise ScenarioError(f"{self.where}: missing required key '{self.key(name)}'")
        return self.raw(name)

    def number(
        self, name: str, default: float | None = None, *, minimum: float | None = None, strict: bool = False
    ) -> float:
        """A finite number (int or float, never a bool); ``strict`` makes the minimum exclusive.
        Without a default the key is required."""
        value = self.required(name) if default is None else self.raw(name, default)
        bound = "" if minimum is None else f" {'>' if strict else '>='} {minimum:g}"
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(name, f"a finite number{bound}", value)
        if minimum is not None and (value < minimum or (strict and value == minimum)):
            raise self.fail(name, f"a number{bound}", value)
        return float(value)

    def integer(
        self, name: str, default: int | None = None, *, minimum: int | None = None, maximum: int | None = None
    ) -> int:
        value = self.required(name) if default is None else self.raw(name, default)
        bounds = (
            f" in [{minimum}, {maximum}]" if maximum is not None else (f" >= {minimum}" if minimum is not None else "")
        )
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(name, f"an integer{bounds}", value)
        if (minimum is not None and value < minimum) or (maximum is not None and value > maximum):
            raise self.fail(name, f"an integer{bounds}", value)
        return value

    def boolean(self, name: str, default: bool) -> bool:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise self.fail(name, "true or false", value)
        return value

    def string(self, name: str, default: str | None = None, *, choices: Collection[str] | None = None) -> str:
        value = self.required(name) if default is None else self.raw(name, default)
        if not isinstance(value, str):
            raise self.fail(name, "a string", value)
        if choices is not None and value not in choices:
            raise self.fail(name, f"one of {', '.join(map(repr, sorted(choices)))}", value)
        return value

    def table(self, name: str) -> _Table:
        return _Table(self.raw(name, {}), self.where, self.key(name))

    def triple(self, name: str) -> tuple[float, float, float] | None:
        value = self.raw(name)
        if value is None:
            return None
        ok = isinstance(value, list) and len(value) == 3
        ok = ok and all(not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v) for v in value)
        if not ok:
            raise self.fail(name, "a list of 3 finite numbers", value)
        return (float(value[0]), float(value[1]), float(value[2]))

    def finish(self, known: Collection[str] | None = None) -> None:
        """Reject keys that were never read (or are not in ``known``)."""
        allowed = self.used if known is None else set(known)
        unknown = sorted(set(self.data) - allowed)
        if unknown:
            listing = ", ".join(sorted(allowed)) or "none"
            raise ScenarioError(f"{self.where}: unknown key '{self.key(unknown[0])}' (known keys here: {listing})")


def _file(where: str, key: str, base: Path, value: Any, suffixes: tuple[str, ...]) -> Path:
    if not isinstance(value, str) or not value:
        raise ScenarioError(f"{where}: {key}: expected a file name (string), got {value!r}")
    path = (base / value).resolve()
    if not value.endswith(suffixes):
        raise ScenarioError(f"{where}: {key}: expected a file ending in {' or '.join(suffixes)}, got {value!r}")
    if not path.is_file():
        raise ScenarioError(f"{where}: {key}: file not found: {path}")
    return path


_JUNCTION_TYPES = (
    "priority",
    "traffic_light",
    "right_before_left",
    "left_before_right",
    "traffic_light_right_on_red",
    "priority_stop",
    "allway_stop",
)


def _network(top: _Table, base: Path) -> Network:
    t = top.table("network")
    where = t.where
    if not t.data:
        raise ScenarioError(f"{where}: missing required table [network]")
    if t.has("file") == t.has("generator"):
        raise ScenarioError(f"{where}: network: expected exactly one of 'file' (a .net.xml) or 'generator'")
    if t.has("file"):
        path = _file(where, t.key("file"), base, t.raw("file"), (".net.xml", ".net.xml.gz"))
        t.finish()
        return NetworkFile(path)
    kind = t.string("generator", choices=("grid", "spider", "random"))
    p = t.table(kind)
    if kind == "grid":
        layout: Layout = GridLayout(
            x_number=p.integer("x_number", 4, minimum=2, maximum=50),
            y_number=p.integer("y_number", 4, minimum=2, maximum=50),
            x_length=p.number("x_length", 100.0, minimum=10.0),
            y_length=p.number("y_length", 100.0, minimum=10.0),
            attach_length=p.number("attach_length", 0.0, minimum=0.0),
        )
    elif kind == "spider":
        layout = SpiderLayout(
            arms=p.integer("arms", 6, minimum=3, maximum=32),
            circles=p.integer("circles", 3, minimum=1, maximum=30),
            radius=p.number("radius", 100.0, minimum=10.0),
            omit_center=p.boolean("omit_center", False),
            attach_length=p.number("attach_length", 0.0, minimum=0.0),
        )
    else:
        layout = RandomLayout(
            iterations=p.integer("iterations", 50, minimum=1, maximum=5000),
            min_distance=p.number("min_distance", 100.0, minimum=10.0),
            max_distance=p.number("max_distance", 250.0, minimum=10.0),
            grid=p.boolean("grid", False),
        )
        if layout.max_distance < layout.min_distance:
            raise p.fail("max_distance", f"a number >= min_distance ({layout.min_distance:g})", layout.max_distance)
    p.finish()
    sidewalks = t.boolean("sidewalks", True)
    crossings = t.boolean("crossings", sidewalks)
    if crossings and not sidewalks:
        raise t.fail("crossings", "false when sidewalks = false (crossings join sidewalks)", crossings)
    net = GeneratedNetwork(
        layout=layout,
        lanes=t.integer("lanes", 1, minimum=1, maximum=8),
        speed=t.number("speed", 13.89, minimum=0.0, strict=True),
        sidewalks=sidewalks,
        crossings=crossings,
        bike_lanes=t.boolean("bike_lanes", False),
        junctions=t.string("junctions", choices=_JUNCTION_TYPES) if t.has("junctions") else None,
        traffic_lights=t.string("traffic_lights", "none", choices=("none", "static", "actuated")),
    )
    t.finish(
        {"generator", kind, "lanes", "speed", "sidewalks", "crossings", "bike_lanes", "junctions", "traffic_lights"}
    )
    return net


def _demand(t: _Table, cls: str, base: Path) -> Demand:
    density = t.number("density", 0.0, minimum=0.0)
    per_hour = t.number("per_hour", 0.0, minimum=0.0)
    initial = t.integer("initial", 0, minimum=0, maximum=100_000)
    if t.has("density") and t.has("per_hour"):
        raise ScenarioError(f"{t.where}: {t.prefix}: expected at most one of 'density' and 'per_hour'")
    if cls == "vehicles":
        types_t = t.table("types")
        if not types_t.data:
            types: tuple[tuple[str, float], ...] = (("car", 1.0),)
        else:
            for name in types_t.data:
                if name not in VEHICLE_TYPES:
                    raise types_t.fail(name, f"a vehicle type, one of {', '.join(VEHICLE_TYPES)}", name, show=False)
            weights = {name: types_t.number(name, minimum=0.0) for name in types_t.data}
            total = sum(weights.values())
            if total <= 0:
                raise ScenarioError(f"{t.where}: {types_t.prefix}: expected at least one positive weight")
            types = tuple((name, w / total) for name, w in sorted(weights.items()) if w > 0)
    else:
        types = ((_CLASS_TYPES[cls][0], 1.0),)
    files_raw = t.raw("route_files", [])
    if not isinstance(files_raw, list):
        raise t.fail("route_files", "a list of route file names", files_raw)
    files = tuple(
        _file(t.where, f"{t.key('route_files')}[{i}]", base, v, (".rou.xml", ".xml")) for i, v in enumerate(files_raw)
    )
    t.finish({"density", "per_hour", "initial", "route_files"} | ({"types"} if cls == "vehicles" else set()))
    return Demand(density=density, per_hour=per_hour, initial=initial, types=types, route_files=files)


def _traffic(top: _Table, base: Path) -> Traffic:
    t = top.table("traffic")
    for name in t.data:
        if name not in _CLASS_TYPES:
            raise ScenarioError(
                f"{t.where}: traffic.{name}: unknown class '{name}' (expected one of {', '.join(_CLASS_TYPES)})"
            )
    demands = {cls: _demand(t.table(cls), cls, base) for cls in _CLASS_TYPES}
    t.finish(_CLASS_TYPES)
    return Traffic(**demands)


def _vtypes(top: _Table) -> tuple[VType, ...]:
    t = top.table("vtypes")
    out = []
    for name, default in FINE_TYPES.items():
        if not t.has(name):
            out.append(default)
            continue
        o = t.table(name)
        out.append(
            replace(
                default,
                length=o.number("length", default.length, minimum=0.0, strict=True),
                width=o.number("width", default.width, minimum=0.0, strict=True),
                height=o.number("height", default.height, minimum=0.0, strict=True),
                max_speed=o.number("max_speed", minimum=0.0, strict=True) if o.has("max_speed") else None,
            )
        )
        o.finish({"length", "width", "height", "max_speed"})
    for name in t.data:
        if name not in FINE_TYPES:
            raise t.fail(name, f"a fine type, one of {', '.join(FINE_TYPES)}", name, show=False)
    return tuple(out)


def _ego(top: _Table) -> Ego:
    t = top.table("ego")
    vtype = t.string("vtype", "car", choices=VEHICLE_TYPES)
    route = t.raw("route", "random")
    if route == "random":
        edges = None
    elif isinstance(route, list) and route and all(isinstance(e, str) and e for e in route):
        edges = tuple(route)
    else:
        raise t.fail("route", '"random" or a non-empty list of edge ids', route)
    ego_id = t.string("id", "ego")
    t.finish({"vtype", "route", "id"})
    return Ego(vtype=vtype, route=edges, id=ego_id)


def _sensor(top: _Table, base: Path, known: SensorCheck | None) -> SensorChoice:
    t = top.table("sensor")
    preset = t.string("preset", "hdl32e")
    if preset.endswith(".toml") or "/" in preset:
        preset = str(_file(t.where, t.key("preset"), base, preset, (".toml",)))
    else:
        names = known_sensor_presets() if known is None else known
        ok = names(preset) if callable(names) else preset in names
        if not ok:
            listing = "" if callable(names) else f" (known: {', '.join(sorted(names)) or 'none installed'})"
            raise ScenarioError(f"{t.where}: {t.key('preset')}: unknown sensor '{preset}'{listing}")
    m = t.table("mount")
    mount = Mount(xyz=m.triple("xyz"), rpy=m.triple("rpy"))
    m.finish({"xyz", "rpy"})
    t.finish({"preset", "mount"})
    return SensorChoice(preset=preset, mount=mount)


def _sumo(top: _Table) -> SumoOptions:
    t = top.table("sumo")
    out = SumoOptions(
        collision_action=t.string("collision_action", "remove", choices=("remove", "teleport", "warn", "none")),
        time_to_teleport=t.number("time_to_teleport", 300.0),
    )
    t.finish({"collision_action", "time_to_teleport"})
    return out


def _criteria(top: _Table) -> Criteria:
    t = top.table("criteria")
    t.finish(CRITERIA_KEYS)  # unknown keys first: a misspelt criterion is never silently unchecked

    def threshold(name: str) -> float | None:
        return t.number(name, minimum=0.0, strict=True) if t.has(name) else None

    route = None
    if t.has("route_completion"):
        r = t.table("route_completion")
        r.finish({"distance_m", "within_s"})
        route = RouteCompletion(
            distance_m=r.number("distance_m", minimum=0.0, strict=True),
            within_s=r.number("within_s", minimum=0.0, strict=True),
        )
    return Criteria(
        no_collision=t.boolean("no_collision", False),
        min_ttc_s=threshold("min_ttc_s"),
        stay_on_road=t.boolean("stay_on_road", False),
        route_completion=route,
        max_jerk=threshold("max_jerk"),
        max_lateral_accel=threshold("max_lateral_accel"),
    )


def _trigger(t: _Table, duration: float) -> Trigger:
    t.finish({"time_s", "distance_m"})
    if t.has("time_s") == t.has("distance_m"):
        raise ScenarioError(f"{t.where}: {t.prefix}: expected exactly one of 'time_s' or 'distance_m'")
    if t.has("distance_m"):
        return Trigger("distance", t.number("distance_m", minimum=0.0))
    time_s = t.number("time_s", minimum=0.0)
    if time_s >= duration:  # it would never fire
        raise t.fail("time_s", f"a time before the end of the episode (duration = {duration:g} s)", time_s)
    return Trigger("time", time_s)


def _side(t: _Table, default: str) -> Any:
    return t.string("side", default, choices=("left", "right"))


def _cut_in(t: _Table) -> CutIn:
    d = CutIn()
    return CutIn(
        gap_m=t.number("gap_m", d.gap_m, minimum=0.0, strict=True),
        speed_mps=t.number("speed_mps", d.speed_mps, minimum=0.0, strict=True),
        side=_side(t, d.side),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
    )


def _pedestrian_crossing(t: _Table) -> PedestrianCrossing:
    d = PedestrianCrossing()
    return PedestrianCrossing(
        offset_m=t.number("offset_m", d.offset_m, minimum=0.0),
        speed_mps=t.number("speed_mps", d.speed_mps, minimum=0.0, strict=True),
        occluder=t.boolean("occluder", d.occluder),
        side=_side(t, d.side),
    )


def _stopped_vehicle(t: _Table) -> StoppedVehicle:
    return StoppedVehicle(vtype=t.string("vtype", StoppedVehicle().vtype, choices=VEHICLE_TYPES))


def _red_light_runner(t: _Table) -> RedLightRunner:
    d = RedLightRunner()
    return RedLightRunner(
        speed_mps=t.number("speed_mps", d.speed_mps, minimum=0.0, strict=True),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
        side=_side(t, d.side),
    )


# Each kind's parameters: their reader and their keys. The defaults are the dataclasses' own.
_EVENT_PARAMS: Mapping[str, tuple[Callable[[_Table], EventParams], frozenset[str]]] = {
    "cut-in": (_cut_in, frozenset({"gap_m", "speed_mps", "side", "vtype"})),
    "pedestrian-crossing": (_pedestrian_crossing, frozenset({"offset_m", "speed_mps", "occluder", "side"})),
    "stopped-vehicle": (_stopped_vehicle, frozenset({"vtype"})),
    "red-light-runner": (_red_light_runner, frozenset({"speed_mps", "vtype", "side"})),
}


def _event(t: _Table, duration: float) -> ScriptedEvent:
    kind = t.string("kind", choices=EVENT_KINDS)
    reader, keys = _EVENT_PARAMS[kind]
    t.finish({"kind", "trigger", "at_m"} | keys)
    trigger = _trigger(_Table(t.required("trigger"), t.where, t.key("trigger")), duration)
    # A time-triggered cut-in happens wherever the ego is; every other event has a place.
    placed = kind != "cut-in" or trigger.kind == "distance"
    at_m = t.number("at_m", minimum=0.0) if t.has("at_m") else None
    if placed and at_m is None:
        raise ScenarioError(
            f"{t.where}: missing required key '{t.key('at_m')}' (where the {kind} happens, in metres along the "
            "ego's route from its start)"
        )
    if not placed and at_m is not None:
        raise t.fail(
            "at_m", "no place for a cut-in triggered by time (it happens gap_m ahead of the ego, wherever it is)", at_m
        )
    return ScriptedEvent(trigger=trigger, params=reader(t), at_m=at_m)


def _events(top: _Table, duration: float) -> tuple[ScriptedEvent, ...]:
    raw = top.raw("events", [])
    if not isinstance(raw, list):
        raise top.fail("events", "an array of tables ([[events]])", raw)
    return tuple(_event(_Table(item, top.where, f"events[{i}]"), duration) for i, item in enumerate(raw))


_TOP_KEYS = {
    "name",
    "description",
    "seed",
    "duration",
    "warmup",
    "step_length",
    "roi",
    "network",
    "traffic",
    "ego",
    "sensor",
    "sumo",
    "vtypes",
    "criteria",
    "events",
}


def parse(
    data: Mapping[str, Any],
    *,
    source: Path | None = None,
    known_sensors: SensorCheck | None = None,
) -> Scenario:
    """Validate parsed TOML, all but the checks that need the road network. Relative file names
    are relative to ``source``'s directory (or the working directory when there is no source)."""
    where = str(source) if source is not None else "<scenario>"
    base = source.parent if source is not None else Path.cwd()
    top = _Table(dict(data), where, "")
    unknown = sorted(set(top.data) - _TOP_KEYS)
    if unknown:
        raise ScenarioError(f"{where}: unknown key '{unknown[0]}' (known keys: {', '.join(sorted(_TOP_KEYS))})")
    name = top.string("name", source.stem if source is not None else "scenario")
    step = top.number("step_length", FRAME_PERIOD, minimum=0.0, strict=True)
    # SUMO keeps time in integer milliseconds: the step must be a whole number of ms that
    # divides the 100 ms frame period, so that states fall exactly on every 0.1 s.
    step_ms = step * 1000.0
    if abs(step_ms - round(step_ms)) > 1e-6 or round(step_ms) == 0 or 100 % round(step_ms) != 0:
        raise top.fail("step_length", "0.1 or 0.1/k s in whole milliseconds (0.1, 0.05, 0.025, 0.02, 0.01, ...)", step)
    description = top.string("description", "")
    seed = top.integer("seed", 0, minimum=0, maximum=2**31 - 1)
    duration = top.number("duration", 60.0, minimum=0.0, strict=True)  # the events' time triggers need it
    return Scenario(
        name=name,
        description=description,
        seed=seed,
        duration=duration,
        warmup=top.number("warmup", 30.0, minimum=0.0),
        step_length=round(step_ms) / 1000.0,
        roi=top.number("roi", 100.0, minimum=0.0, strict=True),
        network=_network(top, base),
        traffic=_traffic(top, base),
        ego=_ego(top),
        sensor=_sensor(top, base, known_sensors),
        sumo=_sumo(top),
        vtypes=_vtypes(top),
        criteria=_criteria(top),
        events=_events(top, duration),
        source=source,
    )
