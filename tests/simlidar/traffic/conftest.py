"""A hand-made network of straight roads and helpers to run small scenarios on it."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from simlidar.scenario import Scenario, load
from simlidar.sumonet import run_tool
from simlidar.traffic import build_inputs

# Straight, far-apart roads (m): "east" runs +x with a 1 m sidewalk (one walking stripe, so
# walkers queue) and goes on as "beyond", "north" runs +y, "park" is where the ego drives out
# of the way.
NODES = """\
<nodes>
    <node id="w" x="0" y="0"/>    <node id="e" x="400" y="0"/>  <node id="f" x="900" y="0"/>
    <node id="s" x="600" y="-200"/> <node id="n" x="600" y="300"/>
    <node id="p0" x="-600" y="600"/> <node id="p1" x="-100" y="600"/>
</nodes>
"""
EDGES = """\
<edges>
    <edge id="east" from="w" to="e" numLanes="1" speed="20" sidewalkWidth="1.0"/>
    <edge id="beyond" from="e" to="f" numLanes="1" speed="20"/>
    <edge id="north" from="s" to="n" numLanes="1" speed="20"/>
    <edge id="park" from="p0" to="p1" numLanes="1" speed="5"/>
</edges>
"""


@pytest.fixture(scope="session")
def straight_net(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("straight")
    (d / "roads.nod.xml").write_text(NODES)
    (d / "roads.edg.xml").write_text(EDGES)
    run_tool(
        "netconvert",
        ["-n", "roads.nod.xml", "-e", "roads.edg.xml", "-o", "roads.net.xml", "--no-turnarounds"],
        cwd=d,
    )
    return d / "roads.net.xml"


@pytest.fixture
def probe(tmp_path, straight_net):
    """``probe(routes, duration=10.0, step_length=0.1, extra="") -> SumoInputs``: builds the
    inputs of a scenario on the straight network whose only traffic is ``routes`` (the body of
    a routes file) and whose ego parks on "park"; ``extra`` is more TOML tables."""

    def make(routes: str, *, duration: float = 10.0, step_length: float = 0.1, extra: str = "", name="inputs"):
        scenario = probe_scenario(
            tmp_path, straight_net, routes, duration=duration, step_length=step_length, extra=extra
        )
        return build_inputs(scenario, tmp_path / name)

    return make


def probe_scenario(
    tmp: Path, net: Path, routes: str, *, duration: float = 10.0, step_length: float = 0.1, extra: str = ""
) -> Scenario:
    (tmp / "probe.rou.xml").write_text(f"<routes>\n{textwrap.dedent(routes)}\n</routes>\n")
    text = f"""
        name = "probe"
        seed = 3
        duration = {duration}
        warmup = 0.0
        step_length = {step_length}
        [network]
        file = "{net}"
        [traffic.vehicles]
        route_files = ["probe.rou.xml"]
        [ego]
        route = ["park"]
        [sensor]
        preset = "hdl32e"
    """
    (tmp / "probe.toml").write_text(textwrap.dedent(text) + textwrap.dedent(extra))
    return load(tmp / "probe.toml", known_sensors={"hdl32e"})
