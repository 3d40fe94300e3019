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

Imports flow one way: :mod:`simlidar.scenario_format` (the dataclasses and the TOML reader, no
SUMO) <- :mod:`simlidar.traffic` <- this module, which puts the two together and re-exports the
format's names.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from . import scenario_format
from .scenario_format import (
    DEFAULT_SCENARIO,
    FINE_TYPES,
    FRAME_PERIOD,
    FUTURE_HORIZON,
    SUITE_PREFIX,
    VEHICLE_TYPES,
    Criteria,
    CutIn,
    Demand,
    Ego,
    GeneratedNetwork,
    GridLayout,
    Mount,
    NetworkFile,
    PedestrianCrossing,
    RandomLayout,
    RedLightRunner,
    RouteCompletion,
    Scenario,
    ScenarioError,
    ScriptedEvent,
    SensorCheck,
    SensorChoice,
    SpiderLayout,
    StoppedVehicle,
    SumoOptions,
    Traffic,
    Trigger,
    VType,
    known_sensor_presets,
    read,
    scenario_path,
    shipped_scenarios,
    suite_scenarios,
)

__all__ = [
    "DEFAULT_SCENARIO",
    "FINE_TYPES",
    "FRAME_PERIOD",
    "FUTURE_HORIZON",
    "SUITE_PREFIX",
    "VEHICLE_TYPES",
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
    "load",
    "parse",
    "read",
    "scenario_path",
    "shipped_scenarios",
    "suite_scenarios",
]


def _check_network(scenario: Scenario) -> Scenario:
    """The scenario, after :func:`simlidar.traffic.network_check.check_scenario_network`."""
    # Imported here, not at the top: simlidar.traffic loads libsumo (some 0.3 s), which merely
    # reading this module's names should not cost.
    from .traffic.network_check import check_scenario_network

    check_scenario_network(scenario)
    return scenario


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
                   that will do it themselves.
    """
    scenario = read(path_or_name, known_sensors=known_sensors)
    return _check_network(scenario) if check_network else scenario


def parse(
    data: Mapping[str, Any],
    *,
    source: Path | None = None,
    known_sensors: SensorCheck | None = None,
    check_network: bool = True,
) -> Scenario:
    """Validate parsed TOML, as :func:`load` does a file. Relative file names are relative to
    ``source``'s directory (or the working directory when there is no source)."""
    scenario = scenario_format.parse(data, source=source, known_sensors=known_sensors)
    return _check_network(scenario) if check_network else scenario
