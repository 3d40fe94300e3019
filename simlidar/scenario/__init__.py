"""Scenario files: what world, what traffic, what sensor, for how long; and, for closed-loop
tests, what is scripted and what must hold.

``load`` reads a scenario (format: ``docs/scenario-format.md``) and validates it completely,
including the checks that need the road network (route edges exist and connect, route files only
use known edges; for a generated network that means running netgenerate into a temporary
directory, well under a second for the shipped scenarios). Every error is a
:class:`ScenarioError` that names the file, the key and what was expected, raised before any
simulation starts or anything is written.

``load(None)`` gives the embedded default (``urban-grid``); ``load("dense-intersection")`` a
shipped scenario by name; ``load(path)`` any file. :func:`shipped_scenarios` lists the names.

The parts: :mod:`.records` (the frozen dataclasses), :mod:`.table` (the TOML checker),
:mod:`.parsers` (one per table), :mod:`.mixture` (files of several families drawn per seed),
:mod:`.fleet` (the varied fleet's vTypes), :mod:`.catalogue` (the shipped scenarios and sensor
presets) and :mod:`.network` (netgenerate and the network checks). Imports flow one way:
:mod:`simlidar.sumonet` <- this package <- :mod:`simlidar.traffic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..episode.criteria import Criteria, RouteCompletion
from ..episode.events import (
    BrakingLead,
    CutIn,
    OncomingVehicle,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    StoppedVehicle,
    Trigger,
)
from .catalogue import (
    DEFAULT_SCENARIO,
    SUITE_PREFIX,
    known_sensor_presets,
    scenario_file,
    scenario_path,
    shipped_scenarios,
    suite_scenarios,
)
from .fleet import FLEET_STYLES, fleet_members
from .mixture import is_mixture, mixture_from_mapping
from .network import check_scenario_network, generate_network, scenario_network
from .parsers import SensorCheck, scenario_from_mapping
from .records import (
    FINE_TYPES,
    FRAME_PERIOD,
    FUTURE_HORIZON,
    VEHICLE_TYPES,
    Demand,
    Ego,
    FleetMember,
    GeneratedNetwork,
    GridLayout,
    Mixture,
    MixtureDraw,
    MixtureFamily,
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
from .table import read_toml

__all__ = [
    "DEFAULT_SCENARIO",
    "FINE_TYPES",
    "FLEET_STYLES",
    "FRAME_PERIOD",
    "FUTURE_HORIZON",
    "SUITE_PREFIX",
    "VEHICLE_TYPES",
    "BrakingLead",
    "Criteria",
    "CutIn",
    "Demand",
    "Ego",
    "FleetMember",
    "GeneratedNetwork",
    "GridLayout",
    "Mixture",
    "MixtureDraw",
    "MixtureFamily",
    "Mount",
    "Network",
    "NetworkFile",
    "OncomingVehicle",
    "PedestrianCrossing",
    "RandomLayout",
    "RedLightRunner",
    "RouteCompletion",
    "Scenario",
    "ScenarioError",
    "ScriptedEvent",
    "SensorCheck",
    "SensorChoice",
    "SpiderLayout",
    "StoppedVehicle",
    "SumoOptions",
    "Traffic",
    "Trigger",
    "VType",
    "WorldStyle",
    "check_scenario_network",
    "fleet_members",
    "generate_network",
    "known_sensor_presets",
    "load",
    "parse",
    "scenario_network",
    "scenario_path",
    "shipped_scenarios",
    "suite_scenarios",
]


def load(
    path_or_name: str | Path | None = None,
    *,
    known_sensors: SensorCheck | None = None,
    check_network: bool = True,
) -> Scenario:
    """Read and validate a scenario.

    path_or_name:  a TOML file, the name of a shipped scenario, or None for the default.
    known_sensors: the sensor preset names to accept (a collection, or a predicate); by default
                   the presets shipped in ``simlidar/sensor/presets``.
    check_network: also check what needs the road network (route edges); off only for callers
                   that will do it themselves, or that only need the file's values.
    """
    path = scenario_file(path_or_name)
    return parse(read_toml(path), source=path.resolve(), known_sensors=known_sensors, check_network=check_network)


def parse(
    data: Mapping[str, Any],
    *,
    source: Path | None = None,
    known_sensors: SensorCheck | None = None,
    check_network: bool = True,
) -> Scenario:
    """Validate parsed TOML, as :func:`load` does a file. Relative file names are relative to
    ``source``'s directory (or the working directory when there is no source). A mixture file
    (:mod:`.mixture`) gives its draw for its own seed."""
    if is_mixture(data):
        return mixture_from_mapping(data, source=source, known_sensors=known_sensors, check_network=check_network)
    scenario = scenario_from_mapping(data, source=source, known_sensors=known_sensors)
    if check_network:
        # sumolib and netgenerate only, never simlidar.traffic: that loads libsumo (some 0.3 s),
        # which merely reading or checking a scenario should not cost.
        check_scenario_network(scenario)
    return scenario
