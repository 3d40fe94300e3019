"""Scenario checks that need the road network: run on load, before any simulation or output."""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..scenario_format import GeneratedNetwork, Scenario, ScenarioError
from ..sumonet import RoadNet, SumoToolError
from .netgen import generate_network

__all__ = ["check_scenario_network", "scenario_network"]

# Attributes of SUMO route-file elements that name edges (space-separated lists).
_EDGE_ATTRIBUTES = ("edges", "from", "to", "via")


def _where(scenario: Scenario) -> str:
    return str(scenario.source) if scenario.source is not None else f"<scenario {scenario.name}>"


@contextmanager
def scenario_network(scenario: Scenario) -> Iterator[RoadNet]:
    """The scenario's network, generated into a temporary directory when it is generated."""
    if not isinstance(scenario.network, GeneratedNetwork):
        try:
            net = RoadNet(scenario.network.path)
        except Exception as exc:  # sumolib raises whatever its XML parser raises
            raise ScenarioError(
                f"{_where(scenario)}: network.file: cannot read {scenario.network.path}: {exc}"
            ) from exc
        yield net
        return
    with tempfile.TemporaryDirectory(prefix="simlidar-net-") as tmp:
        try:
            path = generate_network(scenario.network, scenario.seed, Path(tmp) / "network.net.xml")
        except SumoToolError as exc:
            raise ScenarioError(f"{_where(scenario)}: network: netgenerate rejected the parameters: {exc}") from exc
        yield RoadNet(path)


def check_scenario_network(scenario: Scenario, net: RoadNet | None = None) -> None:
    """Raise :class:`ScenarioError` for demand the network cannot carry, an ego route that is not
    a route, or route files that use edges the network does not have."""
    if net is None:
        with scenario_network(scenario) as generated:
            check_scenario_network(scenario, generated)
        return
    where = _where(scenario)
    for cls, demand in scenario.traffic.items():
        if demand.active:
            key = "density" if demand.density > 0 else "per_hour" if demand.per_hour > 0 else "initial"
            for fine, _ in demand.types:
                vclass = scenario.vtype(fine).vclass
                if len(net.usable_edges(vclass)[0]) < 2:
                    raise ScenarioError(
                        f"{where}: traffic.{cls}.{key}: the network {net.path.name} has fewer than two edges with a "
                        f"lane that allows vClass '{vclass}' (for {fine}); expected a network that can carry this "
                        "traffic" + (" (set network.sidewalks = true)" if vclass == "pedestrian" else "")
                    )
        for i, path in enumerate(demand.route_files):
            _check_route_file(where, f"traffic.{cls}.route_files[{i}]", path, net)
    vclass = scenario.vtype(scenario.ego.vtype).vclass
    if scenario.ego.route is not None:
        problem = net.route_problem(scenario.ego.route, vclass)
        if problem is not None:
            raise ScenarioError(f"{where}: ego.route: expected a connected route of existing edges; {problem}")
    elif not net.usable_edges(vclass)[0]:
        raise ScenarioError(f"{where}: ego.vtype: no edge of {net.path.name} allows vClass '{vclass}'")


def _check_route_file(where: str, key: str, path: Path, net: RoadNet) -> None:
    try:
        tree = ET.parse(path)
    except ET.ParseError as exc:
        raise ScenarioError(f"{where}: {key}: {path} is not valid XML: {exc}") from None
    for element in tree.iter():
        for attribute in _EDGE_ATTRIBUTES:
            for edge in element.get(attribute, "").split():
                if not net.has_edge(edge):
                    raise ScenarioError(
                        f"{where}: {key}: {path.name}: <{element.tag} id='{element.get('id', '?')}'> uses edge "
                        f"'{edge}' ({attribute}=) that does not exist in the network {net.path.name}"
                    )
