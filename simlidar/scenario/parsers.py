"""The parsers: one per table of a scenario file, and :func:`scenario_from_mapping`, which reads a
whole parsed TOML file into a :class:`Scenario` through them. They check everything but what needs
the road network (:mod:`.network` does that).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..episode.criteria import CRITERIA_KEYS, Criteria, RouteCompletion
from ..episode.distributions import SweptParam, ValidRange
from ..episode.events import (
    EVENT_KINDS,
    UNPLACED_WHEN_TIMED,
    BrakingLead,
    CutIn,
    EventParams,
    OncomingVehicle,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    StoppedVehicle,
    Trigger,
)
from ..sensor.spec import mount_tilt_problem
from ..sensor.weather import DEFAULT_VALUES, WEATHER_KINDS, Weather
from .catalogue import known_sensor_presets
from .fleet import fleet_members
from .records import (
    FINE_TYPES,
    FRAME_PERIOD,
    VEHICLE_TYPES,
    Demand,
    Ego,
    FleetMember,
    GeneratedNetwork,
    GridLayout,
    Layout,
    Mount,
    Network,
    NetworkFile,
    RandomLayout,
    Scenario,
    ScenarioError,
    SensorChoice,
    SpiderLayout,
    SumoOptions,
    Traffic,
    VType,
    WorldStyle,
)
from .sweeps import swept_number
from .table import Table, existing_file

__all__ = ["SensorCheck", "scenario_from_mapping"]

# The sensor preset names a scenario may use: a collection, or a predicate.
SensorCheck = Collection[str] | Callable[[str], bool]

# The fine types of each traffic class (only vehicles choose among theirs).
_CLASS_TYPES = {"vehicles": VEHICLE_TYPES, "bicycles": ("bicycle",), "pedestrians": ("pedestrian",)}

_JUNCTION_TYPES = (
    "priority",
    "traffic_light",
    "right_before_left",
    "left_before_right",
    "traffic_light_right_on_red",
    "priority_stop",
    "allway_stop",
)


def _network(top: Table, base: Path) -> Network:
    t = top.table("network")
    where = t.where
    if not t.data:
        raise ScenarioError(f"{where}: missing required table [network]")
    if t.has("file") == t.has("generator"):
        raise ScenarioError(f"{where}: network: expected exactly one of 'file' (a .net.xml) or 'generator'")
    if t.has("file"):
        path = existing_file(where, t.key("file"), base, t.raw("file"), (".net.xml", ".net.xml.gz"))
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
        lane_width=_lane_width(t) if t.has("lane_width") else None,
    )
    t.finish(
        {"generator", kind, "lanes", "speed", "sidewalks", "crossings", "bike_lanes", "junctions", "traffic_lights",
         "lane_width"}
    )  # fmt: skip
    return net


LANE_WIDTHS_M = (2.5, 5.0)  # narrow urban lanes to wide motorway ones; outside is a typo


def _lane_width(t: Table) -> float:
    lo, hi = LANE_WIDTHS_M
    width = t.number("lane_width", minimum=lo)
    if width > hi:
        raise t.fail("lane_width", f"a width in [{lo:g}, {hi:g}] m", width)
    return width


def _demand(t: Table, cls: str, base: Path) -> Demand:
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
        existing_file(t.where, f"{t.key('route_files')}[{i}]", base, v, (".rou.xml", ".xml"))
        for i, v in enumerate(files_raw)
    )
    t.finish({"density", "per_hour", "initial", "route_files"} | ({"types"} if cls == "vehicles" else set()))
    return Demand(density=density, per_hour=per_hour, initial=initial, types=types, route_files=files)


def _traffic(top: Table, base: Path) -> Traffic:
    t = top.table("traffic")
    for name in t.data:
        if name not in _CLASS_TYPES:
            raise ScenarioError(
                f"{t.where}: traffic.{name}: unknown class '{name}' (expected one of {', '.join(_CLASS_TYPES)})"
            )
    demands = {cls: _demand(t.table(cls), cls, base) for cls in _CLASS_TYPES}
    t.finish(_CLASS_TYPES)
    return Traffic(**demands)


def _vtypes(top: Table) -> tuple[tuple[VType, ...], tuple[tuple[str, tuple[FleetMember, ...]], ...]]:
    """(the fine types, the fleets random traffic draws from). ``fleet = "varied"`` (the default)
    gives every fine type whose size the file leaves alone its distribution of body styles."""
    t = top.table("vtypes")
    varied = t.string("fleet", "varied", choices=("varied", "uniform")) == "varied"
    out, fleet = [], []
    for name, default in FINE_TYPES.items():
        if not t.has(name):
            out.append(default)
            if varied:
                fleet.append((name, fleet_members(default)))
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
        if name not in FINE_TYPES and name != "fleet":
            raise t.fail(name, f"a fine type, one of {', '.join(FINE_TYPES)}, or fleet", name, show=False)
    return tuple(out), tuple(fleet)


def _ego(top: Table) -> Ego:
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


def sensor_choice(top: Table, base: Path, known: SensorCheck | None) -> SensorChoice:
    """The ``[sensor]`` table (a scenario's or a mixture's)."""
    t = top.table("sensor")
    preset = t.string("preset", "hdl32e")
    if preset.endswith(".toml") or "/" in preset:
        preset = str(existing_file(t.where, t.key("preset"), base, preset, (".toml",)))
    else:
        names = known_sensor_presets() if known is None else known
        ok = names(preset) if callable(names) else preset in names
        if not ok:
            listing = "" if callable(names) else f" (known: {', '.join(sorted(names)) or 'none installed'})"
            raise ScenarioError(f"{t.where}: {t.key('preset')}: unknown sensor '{preset}'{listing}")
    m = t.table("mount")
    mount = Mount(xyz=m.triple("xyz"), rpy=m.triple("rpy"))
    if mount.rpy is not None and (why := mount_tilt_problem(mount.rpy)):
        raise ScenarioError(f"{m.where}: {m.key('rpy')}: {why}")
    m.finish({"xyz", "rpy"})
    t.finish({"preset", "mount"})
    return SensorChoice(preset=preset, mount=mount)


def _sumo(top: Table) -> SumoOptions:
    t = top.table("sumo")
    out = SumoOptions(
        collision_action=t.string("collision_action", "remove", choices=("remove", "teleport", "warn", "none")),
        time_to_teleport=t.number("time_to_teleport", 300.0),
    )
    t.finish({"collision_action", "time_to_teleport"})
    return out


def weather_choice(top: Table) -> Weather:
    """The ``[weather]`` table (a scenario's or a mixture's; clear when absent)."""
    t = top.table("weather")
    kind = t.string("kind", "clear", choices=WEATHER_KINDS)
    # each kind takes its one value; a key another kind takes is an error (unread keys are reported)
    if kind == "fog":
        weather = Weather(kind, visibility_m=t.number("visibility_m", DEFAULT_VALUES["fog"], minimum=0.0, strict=True))
    elif kind in ("rain", "snow"):
        weather = Weather(kind, rate_mm_h=t.number("rate_mm_h", DEFAULT_VALUES[kind], minimum=0.0))
    else:
        weather = Weather()
    t.finish({"kind"} | ({"visibility_m"} if kind == "fog" else {"rate_mm_h"} if kind != "clear" else set()))
    return weather


def world_style(top: Table) -> WorldStyle:
    """The ``[world]`` table (every key optional; the builder's defaults)."""
    t, d = top.table("world"), WorldStyle()
    fractions = {
        k: t.number(k, getattr(d, k), minimum=0.0) for k in ("interior_fill", "tall_fraction", "tree_probability")
    }
    for key, value in fractions.items():
        if value > 1.0:
            raise t.fail(key, "a fraction in [0, 1]", value)
    storeys = t.raw("storeys", list(d.storeys))
    ok = isinstance(storeys, list) and len(storeys) == 2 and all(type(v) is int for v in storeys)
    if not (ok and 1 <= storeys[0] <= storeys[1] <= 40):
        raise t.fail("storeys", "[low, high] whole storeys with 1 <= low <= high <= 40", storeys)
    style = WorldStyle(
        **fractions,
        storeys=(storeys[0], storeys[1]),
        light_spacing=t.number("light_spacing", d.light_spacing, minimum=5.0),
    )
    t.finish(set(d.as_dict()))
    return style


def _criteria(top: Table) -> Criteria:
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
        no_red_light=t.boolean("no_red_light", False),
        max_off_route_m=threshold("max_off_route_m"),
    )


# -- events: their numeric parameters may be swept (simlidar.scenario.sweeps) ------------------------

_NON_NEGATIVE = ValidRange(low=0.0)
_POSITIVE = ValidRange(low=0.0, low_open=True)
_ANY = ValidRange()
_DECEL = ValidRange(low=0.0, high=10.0, low_open=True)  # m/s²: about 1 g is what tyres give


def _trigger(t: Table, duration: float, swept: list[SweptParam]) -> Trigger:
    t.finish({"time_s", "distance_m"})
    if t.has("time_s") == t.has("distance_m"):
        raise ScenarioError(f"{t.where}: {t.prefix}: expected exactly one of 'time_s' or 'distance_m'")
    if t.has("distance_m"):
        return Trigger("distance", swept_number(t, "distance_m", None, _NON_NEGATIVE, swept, "trigger."))
    valid = ValidRange(low=0.0, high=duration, high_open=True)  # a time at or past the end would never fire
    time_s = swept_number(t, "time_s", None, valid, swept, "trigger.")
    if time_s >= duration:
        raise t.fail("time_s", f"a time before the end of the episode (duration = {duration:g} s)", time_s)
    return Trigger("time", time_s)


def _side(t: Table, default: str) -> Any:
    return t.string("side", default, choices=("left", "right"))


def _cut_in(t: Table, swept: list[SweptParam]) -> CutIn:
    d = CutIn()
    return CutIn(
        gap_m=swept_number(t, "gap_m", d.gap_m, _POSITIVE, swept),
        speed_mps=swept_number(t, "speed_mps", d.speed_mps, _POSITIVE, swept),
        side=_side(t, d.side),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
    )


def _pedestrian_crossing(t: Table, swept: list[SweptParam]) -> PedestrianCrossing:
    d = PedestrianCrossing()
    return PedestrianCrossing(
        offset_m=swept_number(t, "offset_m", d.offset_m, _NON_NEGATIVE, swept),
        speed_mps=swept_number(t, "speed_mps", d.speed_mps, _POSITIVE, swept),
        occluder=t.boolean("occluder", d.occluder),
        side=_side(t, d.side),
    )


def _stopped_vehicle(t: Table, swept: list[SweptParam]) -> StoppedVehicle:
    return StoppedVehicle(vtype=t.string("vtype", StoppedVehicle().vtype, choices=VEHICLE_TYPES))


def _red_light_runner(t: Table, swept: list[SweptParam]) -> RedLightRunner:
    d = RedLightRunner()
    return RedLightRunner(
        speed_mps=swept_number(t, "speed_mps", d.speed_mps, _POSITIVE, swept),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
        side=_side(t, d.side),
    )


def _braking_lead(t: Table, swept: list[SweptParam]) -> BrakingLead:
    d = BrakingLead()
    decel = swept_number(t, "decel_mps2", d.decel_mps2, _DECEL, swept)
    if not _DECEL.contains(decel):  # a plain number is checked against the minimum only
        raise t.fail("decel_mps2", f"a deceleration {_DECEL.describe()} m/s²", decel)
    return BrakingLead(
        gap_m=swept_number(t, "gap_m", d.gap_m, _POSITIVE, swept),
        decel_mps2=decel,
        brake_after_s=swept_number(t, "brake_after_s", d.brake_after_s, _NON_NEGATIVE, swept),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
    )


def _oncoming_vehicle(t: Table, swept: list[SweptParam]) -> OncomingVehicle:
    d = OncomingVehicle()
    return OncomingVehicle(
        speed_mps=swept_number(t, "speed_mps", d.speed_mps, _POSITIVE, swept),
        delay_s=swept_number(t, "delay_s", d.delay_s, _ANY, swept),
        vtype=t.string("vtype", d.vtype, choices=VEHICLE_TYPES),
    )


# Each kind's parameters: their reader and their keys. The defaults are the dataclasses' own.
_EVENT_PARAMS: Mapping[str, tuple[Callable[[Table, list[SweptParam]], EventParams], frozenset[str]]] = {
    "cut-in": (_cut_in, frozenset({"gap_m", "speed_mps", "side", "vtype"})),
    "pedestrian-crossing": (_pedestrian_crossing, frozenset({"offset_m", "speed_mps", "occluder", "side"})),
    "stopped-vehicle": (_stopped_vehicle, frozenset({"vtype"})),
    "red-light-runner": (_red_light_runner, frozenset({"speed_mps", "vtype", "side"})),
    "braking-lead": (_braking_lead, frozenset({"gap_m", "decel_mps2", "brake_after_s", "vtype"})),
    "oncoming-vehicle": (_oncoming_vehicle, frozenset({"speed_mps", "delay_s", "vtype"})),
}


def _event(t: Table, duration: float) -> ScriptedEvent:
    kind = t.string("kind", choices=EVENT_KINDS)
    reader, keys = _EVENT_PARAMS[kind]
    t.finish({"kind", "trigger", "at_m"} | keys)
    swept: list[SweptParam] = []
    trigger = _trigger(Table(t.required("trigger"), t.where, t.key("trigger")), duration, swept)
    # A time-triggered cut-in or braking lead happens wherever the ego is; every other event has a place.
    placed = kind not in UNPLACED_WHEN_TIMED or trigger.kind == "distance"
    at_m = swept_number(t, "at_m", None, _NON_NEGATIVE, swept) if t.has("at_m") else None
    if placed and at_m is None:
        raise ScenarioError(
            f"{t.where}: missing required key '{t.key('at_m')}' (where the {kind} happens, in metres along the "
            "ego's route from its start)"
        )
    if not placed and at_m is not None:
        raise t.fail(
            "at_m", f"no place for a {kind} triggered by time (it happens gap_m ahead of the ego, wherever it is)", at_m
        )
    params = reader(t, swept)
    order = list(t.data)  # the grid's order is the file's: a swept key's place among the event's keys
    swept.sort(key=lambda p: order.index(p.name.partition(".")[0]))
    return ScriptedEvent(trigger=trigger, params=params, at_m=at_m, swept=tuple(swept))


def _events(top: Table, duration: float) -> tuple[ScriptedEvent, ...]:
    raw = top.raw("events", [])
    if not isinstance(raw, list):
        raise top.fail("events", "an array of tables ([[events]])", raw)
    return tuple(_event(Table(item, top.where, f"events[{i}]"), duration) for i, item in enumerate(raw))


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
    "weather",
    "world",
}


def scenario_from_mapping(
    data: Mapping[str, Any],
    *,
    source: Path | None = None,
    known_sensors: SensorCheck | None = None,
) -> Scenario:
    """Validate parsed TOML, all but the checks that need the road network. Relative file names
    are relative to ``source``'s directory (or the working directory when there is no source)."""
    where = str(source) if source is not None else "<scenario>"
    base = source.parent if source is not None else Path.cwd()
    top = Table(dict(data), where, "")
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
    vtypes, fleet = _vtypes(top)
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
        sensor=sensor_choice(top, base, known_sensors),
        sumo=_sumo(top),
        vtypes=vtypes,
        fleet=fleet,
        criteria=_criteria(top),
        events=_events(top, duration),
        weather=weather_choice(top),
        world=world_style(top),
        source=source,
    )
