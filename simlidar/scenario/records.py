"""The scenario records: frozen dataclasses for what a scenario file says, their constants, and
:class:`ScenarioError`.

They hold no reading and no SUMO, so that everything else in the package (the TOML parsers, the
catalogue, the network checks), the traffic, the envs and the dataset writer can share them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

import numpy as np

from ..episode.criteria import Criteria
from ..episode.events import ScriptedEvent
from ..errors import InputError
from ..sensor.weather import Weather

__all__ = [
    "FINE_TYPES",
    "FRAME_PERIOD",
    "FUTURE_HORIZON",
    "VEHICLE_TYPES",
    "Demand",
    "Ego",
    "FleetMember",
    "GeneratedNetwork",
    "GridLayout",
    "Layout",
    "Mixture",
    "MixtureDraw",
    "MixtureFamily",
    "Mount",
    "Network",
    "NetworkFile",
    "RandomLayout",
    "Scenario",
    "ScenarioError",
    "SensorChoice",
    "SpiderLayout",
    "SumoOptions",
    "Traffic",
    "VType",
    "WorldStyle",
]

# Sweeps (and therefore traffic states) come every 0.1 s: the 10 Hz of the paper's LiDARs.
FRAME_PERIOD = 0.1
# SUMO runs this long past the last frame, so that the last frames have their 3 s of future
# trajectory (the prediction horizon, 30 waypoints at 0.1 s).
FUTURE_HORIZON = 3.0


class ScenarioError(InputError):
    """A scenario that cannot be run. The message names the file, the key and what was expected."""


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
    # driver parameters of SUMO's Krauss model; None keeps SUMO's default for the vClass
    speed_factor: tuple[float, float] | None = None  # per-driver factor ~ normc(mean, dev, 0.2, 2)
    sigma: float | None = None  # driver imperfection in [0, 1]
    tau: float | None = None  # desired time headway, s
    min_gap: float | None = None  # standstill gap to the leader, m


@dataclass(frozen=True)
class FleetMember:
    """One vType of a fine type's distribution (simlidar.scenario.fleet) and its probability."""

    vtype: VType
    probability: float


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
    lane_width: float | None = None  # m, netgenerate's --default.lanewidth; None keeps SUMO's 3.2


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
class WorldStyle:
    """How built-up and how green the static world is: the world builder's parameters of the same
    names (simlidar.world.BuildingParams and FurnitureParams; these defaults are theirs).

    interior_fill:    chance that a free plot inside a block gets a building.
    tall_fraction:    share of buildings that are towers (10-20 storeys).
    storeys:          (low, high) storeys of the other buildings.
    tree_probability: share of sidewalks lined with trees.
    light_spacing:    metres between street lights along a sidewalk.
    """

    interior_fill: float = 0.7
    tall_fraction: float = 0.1
    storeys: tuple[int, int] = (2, 8)
    tree_probability: float = 0.8
    light_spacing: float = 30.0

    def as_dict(self) -> dict:
        return {f: getattr(self, f) for f in self.__dataclass_fields__}


@dataclass(frozen=True)
class Scenario:
    """A validated scenario. Times in s, lengths in m.

    duration:    seconds of frames recorded after ``warmup``; SUMO runs
                 ``warmup + duration + FUTURE_HORIZON`` seconds.
    step_length: SUMO's step (0.1 s or 0.1/k); states come every :data:`FRAME_PERIOD`.
    roi:         side of the square region of interest around the ego.
    vtypes:      every fine type the scenario can use (defaults with its overrides applied).
    fleet:       per fine type, the vTypes its random traffic draws from (simlidar.scenario.fleet);
                 a fine type not listed drives as itself. The ego and scripted actors never draw.
    criteria:    pass/fail checks of a closed-loop episode (none set by default).
    events:      scripted events of a closed-loop episode, in the file's order (none by default).
    weather:     fog, rain or snow on the LiDAR (simlidar.sensor.weather; clear by default).
    world:       how built-up and green the static world is (the builder's defaults by default).
    source:      the file it was read from (None for a scenario built in code).
    mixture:     for a mixture's draw, the mixture (:meth:`with_seed` then draws again); else None.
    drawn:       for a mixture's draw, what was drawn (family and scales); else None.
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
    fleet: tuple[tuple[str, tuple[FleetMember, ...]], ...] = ()
    criteria: Criteria = field(default_factory=Criteria)
    events: tuple[ScriptedEvent, ...] = ()
    weather: Weather = field(default_factory=Weather)
    world: WorldStyle = WorldStyle()
    description: str = ""
    source: Path | None = None
    mixture: Mixture | None = None
    drawn: MixtureDraw | None = None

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

    @property
    def all_vtypes(self) -> tuple[VType, ...]:
        """The fine types and every fleet member: each vType SUMO may report for an actor."""
        return (*self.vtypes, *(m.vtype for _, members in self.fleet for m in members))

    def traffic_vtype(self, fine: str) -> str:
        """The SUMO type id random traffic of fine type ``fine`` names: its fleet's distribution
        (``<fine>.fleet``) where it has one, else the fine type."""
        return f"{fine}.fleet" if any(name == fine for name, _ in self.fleet) else fine

    def with_seed(self, seed: int) -> Scenario:
        """The same scenario with another seed (e.g. one per dataset sequence); a mixture's draw for
        that seed (:meth:`Mixture.draw`: another family, other scales)."""
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**31:
            raise ScenarioError(f"{self.name}: seed: expected an integer in [0, 2**31), got {seed!r}")
        if self.mixture is not None:
            return self.mixture.draw(seed)
        return replace(self, seed=seed)


# The random stream of a mixture's draws, apart from every stream SUMO, the world and the sensor use.
MIXTURE_STREAM = 0x6D6978


@dataclass(frozen=True)
class MixtureFamily:
    """One family of a mixture: a complete scenario and its weight (normalised: the weights sum to 1)."""

    scenario: Scenario
    weight: float


@dataclass(frozen=True)
class MixtureDraw:
    """What one seed of a mixture drew: the family (its scenario's name), the factor on its traffic
    (every class's density, per-hour rate and initial count), the factor on the speed limit and the
    lane width (m) of a generated network (None where the family's network is a file, whose speeds
    and widths are its own, and the width where the mixture draws none)."""

    family: str
    traffic_scale: float
    speed_scale: float | None
    lane_width: float | None = None
    world: tuple[tuple[str, float], ...] = ()  # (WorldStyle field, value) for each style drawn
    weather: Weather | None = None  # where the mixture draws the weather
    mount_dz: float | None = None  # m, added to the sensor mount's height, where the mixture draws it

    def as_dict(self) -> dict:
        out = {"family": self.family, "traffic_scale": self.traffic_scale, "speed_scale": self.speed_scale}
        if self.lane_width is not None:
            out["lane_width"] = self.lane_width
        if self.world:
            out["world"] = dict(self.world)
        if self.weather is not None:
            out["weather"] = self.weather.as_dict()
        if self.mount_dz is not None:
            out["mount_dz_m"] = self.mount_dz
        return out


@dataclass(frozen=True)
class Mixture:
    """Scenarios drawn per seed: each sequence (or episode) of a mixture is one family's scenario
    with that seed, its traffic and speed limit scaled by factors drawn uniformly from the ranges.

    The mixture's own duration, ROI, sensor, weather, name and source replace the family's, so that
    every sequence of one dataset has the same sensor, ROI and frame rate; the rest (network,
    traffic, ego, warm-up, fleet, SUMO options) is the family's.
    """

    name: str
    description: str
    seed: int
    duration: float
    roi: float
    sensor: SensorChoice
    weather: Weather
    families: tuple[MixtureFamily, ...]
    traffic_scale: tuple[float, float] = (1.0, 1.0)
    speed_scale: tuple[float, float] = (1.0, 1.0)
    lane_width: tuple[float, float] | None = None  # m, uniform; None: the families' own widths
    world: tuple[tuple[str, tuple[float, float]], ...] = ()  # (WorldStyle field, uniform range), field order
    # (kind, weight, uniform range of its value or None for clear), weights normalised; () keeps ``weather``
    weathers: tuple[tuple[str, float, tuple[float, float] | None], ...] = ()
    mount_height: tuple[float, float] | None = None  # m, uniform offset on the sensor's mounting height
    source: Path | None = None

    def draw(self, seed: int) -> Scenario:
        """The scenario of ``seed``: family, traffic and speed factors, lane width, the world's style,
        the weather and the mount's height offset from one generator of ``seed`` (in that order, each
        only where the mixture draws it), so the same seed always draws the same."""
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(MIXTURE_STREAM,))))
        weights = np.array([f.weight for f in self.families])
        family = self.families[int(rng.choice(len(weights), p=weights / weights.sum()))].scenario
        traffic_scale = round(float(rng.uniform(*self.traffic_scale)), 4)
        speed_scale = round(float(rng.uniform(*self.speed_scale)), 4)
        width = None if self.lane_width is None else round(float(rng.uniform(*self.lane_width)), 2)
        style = tuple((key, round(float(rng.uniform(*span)), 3)) for key, span in self.world)
        weather = self._draw_weather(rng) if self.weathers else None
        mount_dz = None if self.mount_height is None else round(float(rng.uniform(*self.mount_height)), 3)
        network = family.network
        generated = isinstance(network, GeneratedNetwork)
        if generated:
            network = replace(
                network, speed=round(network.speed * speed_scale, 3), lane_width=width or network.lane_width
            )

        def scaled(d: Demand) -> Demand:
            return replace(
                d, density=d.density * traffic_scale, per_hour=d.per_hour * traffic_scale,
                initial=round(d.initial * traffic_scale),
            )  # fmt: skip

        t = family.traffic
        drawn = MixtureDraw(
            family.name, traffic_scale, speed_scale if generated else None, width if generated else None, style,
            weather, mount_dz,
        )  # fmt: skip
        return replace(
            family,
            name=self.name,
            description=self.description,
            seed=seed,
            duration=self.duration,
            roi=self.roi,
            sensor=self.sensor,
            weather=self.weather if weather is None else weather,
            network=network,
            traffic=Traffic(scaled(t.vehicles), scaled(t.bicycles), scaled(t.pedestrians)),
            world=replace(family.world, **dict(style)),
            source=self.source,
            mixture=self,
            drawn=drawn,
        )

    def _draw_weather(self, rng: np.random.Generator) -> Weather:
        """A kind by its weight, then its value (fog's visibility, rain's or snow's rate) uniformly."""
        kind, _, span = self.weathers[int(rng.choice(len(self.weathers), p=[w for _, w, _ in self.weathers]))]
        if span is None:
            return Weather()
        value = round(float(rng.uniform(*span)), 1)
        return Weather(kind, visibility_m=value) if kind == "fog" else Weather(kind, rate_mm_h=value)
