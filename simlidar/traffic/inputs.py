"""The SUMO inputs of a scenario, written to a directory: network, vehicle types, routes, config.

Everything is a pure function of the scenario and its seed: the same seed gives byte-identical
files (no dates, no absolute paths inside them), and ``sumo -c simulation.sumocfg`` in that
directory replays exactly the traffic :class:`~simlidar.traffic.TrafficSim` produced from it.

Layout of the directory:

    network.net.xml    the road network (netgenerate output, or a copy of the scenario's file)
    vtypes.add.xml     the scenario's vehicle and person types (sizes the labels use)
    ego.rou.xml        the ego vehicle and its route
    traffic.rou.xml    the routed random traffic (duarouter output), when there is any
    extra-<i>-<name>   the scenario's own route files, copied
    simulation.sumocfg the configuration tying them together (seed, step length, end)
    inputs.json        what simlidar needs to run them (ego id, warm-up, ...)
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from ..scenario import GeneratedNetwork, Scenario, ScenarioError, VType, check_scenario_network, generate_network
from ..sumonet import RoadNet, replace_generated_header, run_tool
from .demand import EGO_STREAM, generate_trips, random_stream, write_trips

__all__ = ["CONFIG_NAME", "SumoInputs", "build_inputs"]

CONFIG_NAME = "simulation.sumocfg"
MANIFEST_NAME = "inputs.json"
MANIFEST_VERSION = 1

# The random ego route is this much longer than the distance the ego can cover at the network's
# highest speed limit (SUMO's default speed factors draw up to ~1.2x the limit), plus a margin.
_EGO_ROUTE_SLACK = 1.3
_EGO_ROUTE_MARGIN = 100.0


@dataclass(frozen=True)
class SumoInputs:
    """A directory of SUMO inputs and what simlidar needs to run them.

    files:     the SUMO input files, relative to ``directory`` (config first).
    trips:     random trips generated; ``routed`` of them duarouter could route (the others had
               no path between their edges for their vClass and were dropped).
    """

    directory: Path
    scenario: str
    seed: int
    step_length: float
    warmup: float
    end_time: float
    sim_end: float
    ego_id: str
    ego_vtype: str
    ego_route: tuple[str, ...]
    trips: int
    routed: int
    files: tuple[str, ...]

    @property
    def config(self) -> Path:
        return self.directory / CONFIG_NAME

    @property
    def network(self) -> Path:
        return self.directory / next(f for f in self.files if ".net.xml" in f)

    @property
    def substeps(self) -> int:
        return round(0.1 / self.step_length)

    @classmethod
    def read(cls, directory: str | Path) -> SumoInputs:
        """The inputs written earlier by :func:`build_inputs` (e.g. kept beside a dataset)."""
        directory = Path(directory)
        path = directory / MANIFEST_NAME
        if not path.is_file():
            raise FileNotFoundError(f"{directory}: no {MANIFEST_NAME}: not a simlidar SUMO input directory")
        data = json.loads(path.read_text(encoding="utf-8"))
        if data.pop("version", None) != MANIFEST_VERSION:
            raise ValueError(f"{path}: unsupported inputs manifest version")
        data["ego_route"] = tuple(data["ego_route"])
        data["files"] = tuple(data["files"])
        return cls(directory=directory, **data)

    def _write_manifest(self, directory: Path) -> None:
        data = {k: v for k, v in asdict(self).items() if k != "directory"}
        data["version"] = MANIFEST_VERSION
        text = json.dumps(data, indent=2, sort_keys=True, default=list) + "\n"
        (directory / MANIFEST_NAME).write_text(text, encoding="utf-8")


def build_inputs(scenario: Scenario, directory: str | Path) -> SumoInputs:
    """Write the scenario's SUMO inputs into ``directory`` (which must not exist or be empty).

    The files are made in a temporary sibling directory that is renamed into place at the end:
    a failure (a :class:`ScenarioError` for demand or routes the network cannot carry, or a SUMO
    tool error) leaves ``directory`` as it was.
    """
    directory = Path(directory).absolute()  # SUMO's tools run in other working directories
    if directory.exists() and (not directory.is_dir() or any(directory.iterdir())):
        raise FileExistsError(f"{directory}: exists and is not an empty directory")
    directory.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{directory.name}.partial-", dir=directory.parent))
    staging.chmod(0o755)  # mkdtemp makes it private; the inputs are ordinary output files
    try:
        inputs = _build(scenario, staging)
        if directory.exists():
            directory.rmdir()
        os.replace(staging, directory)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return SumoInputs(**{**asdict(inputs), "directory": directory})


def _build(scenario: Scenario, out: Path) -> SumoInputs:
    scratch = out / ".scratch"  # duarouter's side outputs and its input; removed at the end
    scratch.mkdir()
    files = [CONFIG_NAME]
    if isinstance(scenario.network, GeneratedNetwork):
        network = generate_network(scenario.network, scenario.seed, out / "network.net.xml")
    else:
        source = scenario.network.path
        network = out / ("network.net.xml.gz" if source.name.endswith(".gz") else "network.net.xml")
        shutil.copyfile(source, network)
    files.append(network.name)
    net = RoadNet(network)
    check_scenario_network(scenario, net)

    _write_vtypes(scenario, out / "vtypes.add.xml")
    files.append("vtypes.add.xml")

    ego_route = _ego_route(scenario, net)
    _write_ego(scenario, ego_route, out / "ego.rou.xml")
    routes = ["ego.rou.xml"]

    trips = generate_trips(scenario, net)
    routed = 0
    if trips:
        write_trips(trips, scratch / "trips.xml")
        run_tool(
            "duarouter",
            [
                "--net-file", network.name,
                "--additional-files", "vtypes.add.xml",
                "--route-files", str(scratch / "trips.xml"),
                "--output-file", "traffic.rou.xml",
                "--vtype-output", str(scratch / "vtypes.out.xml"),
                "--alternatives-output", str(scratch / "traffic.alt.xml"),
                f"--seed={scenario.seed}",
                "--ignore-errors",  # a trip with no path for its vClass is dropped, and counted
                "--no-step-log",
                "--no-warnings",
            ],
            cwd=out,
        )  # fmt: skip
        replace_generated_header(
            out / "traffic.rou.xml", f"routed by SUMO duarouter for simlidar.traffic, seed {scenario.seed}"
        )
        root = ET.parse(out / "traffic.rou.xml").getroot()
        routed = sum(1 for e in root if e.tag in ("vehicle", "person"))
        routes.append("traffic.rou.xml")
    for i, demand_file in enumerate(f for _, d in scenario.traffic.items() for f in d.route_files):
        name = f"extra-{i}-{demand_file.name}"
        shutil.copyfile(demand_file, out / name)
        routes.append(name)
    files += routes
    shutil.rmtree(scratch)

    _write_config(scenario, network.name, routes, out / CONFIG_NAME)
    inputs = SumoInputs(
        directory=out,
        scenario=scenario.name,
        seed=scenario.seed,
        step_length=scenario.step_length,
        warmup=scenario.warmup,
        end_time=scenario.end_time,
        sim_end=scenario.sim_end,
        ego_id=scenario.ego.id,
        ego_vtype=scenario.ego.vtype,
        ego_route=ego_route,
        trips=len(trips),
        routed=routed,
        files=(*files, MANIFEST_NAME),
    )
    inputs._write_manifest(out)
    return inputs


def _ego_route(scenario: Scenario, net: RoadNet) -> tuple[str, ...]:
    if scenario.ego.route is not None:
        return scenario.ego.route
    vclass = scenario.vtype(scenario.ego.vtype).vclass
    min_length = scenario.sim_end * net.max_speed * _EGO_ROUTE_SLACK + _EGO_ROUTE_MARGIN
    try:
        return net.random_route(random_stream(scenario.seed, EGO_STREAM), vclass, min_length)
    except ValueError as exc:
        where = scenario.source or scenario.name
        raise ScenarioError(f"{where}: ego.route: cannot draw a random route: {exc}") from None


def _num(x: float) -> str:
    return f"{x:.6g}"


def _comment(text: str) -> str:
    return "<!-- " + text.replace("--", "- -") + " -->"


def _write_vtypes(scenario: Scenario, path: Path) -> None:
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        _comment(f"vehicle and person types of scenario {scenario.name}"),
    ]
    lines.append("<additional>")
    lines += [f"    <vType {_vtype_attrs(v)}/>" for v in scenario.vtypes]
    # random traffic names a fine type's distribution; SUMO draws each vehicle's member (seeded)
    for fine, members in scenario.fleet:
        lines.append(f"    <vTypeDistribution id={quoteattr(scenario.traffic_vtype(fine))}>")
        lines += [f'        <vType {_vtype_attrs(m.vtype)} probability="{_num(m.probability)}"/>' for m in members]
        lines.append("    </vTypeDistribution>")
    lines.append("</additional>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def _vtype_attrs(v: VType) -> str:
    attrs = (
        f'id={quoteattr(v.name)} vClass={quoteattr(v.vclass)} length="{_num(v.length)}" '
        f'width="{_num(v.width)}" height="{_num(v.height)}"'
    )
    if v.max_speed is not None:
        attrs += f' maxSpeed="{_num(v.max_speed)}"'
    if v.gui_shape:
        attrs += f" guiShape={quoteattr(v.gui_shape)}"
    if v.speed_factor is not None:
        attrs += f' speedFactor="normc({_num(v.speed_factor[0])},{_num(v.speed_factor[1])},0.2,2)"'
    for name, value in (("sigma", v.sigma), ("tau", v.tau), ("minGap", v.min_gap)):
        if value is not None:
            attrs += f' {name}="{_num(value)}"'
    return attrs


def _write_ego(scenario: Scenario, route: tuple[str, ...], path: Path) -> None:
    ego = scenario.ego
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        _comment(f"the ego vehicle of scenario {scenario.name}"),
        "<routes>",
        f'    <vehicle id={quoteattr(ego.id)} type={quoteattr(ego.vtype)} depart="0.00" departLane="best" '
        'departSpeed="max">',
        f"        <route edges={quoteattr(' '.join(route))}/>",
        "    </vehicle>",
        "</routes>",
    ]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def _write_config(scenario: Scenario, network: str, routes: list[str], path: Path) -> None:
    s = scenario
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        _comment(
            f"SUMO inputs of scenario {s.name}, seed {s.seed}, written by simlidar.traffic; replay: sumo -c {path.name}"
        ),
        "<configuration>",
        "    <input>",
        f"        <net-file value={quoteattr(network)}/>",
        '        <additional-files value="vtypes.add.xml"/>',
        f"        <route-files value={quoteattr(','.join(routes))}/>",
        "    </input>",
        "    <time>",
        '        <begin value="0"/>',
        f'        <end value="{_num(s.sim_end)}"/>',
        f'        <step-length value="{_num(s.step_length)}"/>',
        "    </time>",
        "    <processing>",
        f"        <collision.action value={quoteattr(s.sumo.collision_action)}/>",
        f'        <time-to-teleport value="{_num(s.sumo.time_to_teleport)}"/>',
        "    </processing>",
        "    <random_number>",
        f'        <seed value="{s.seed}"/>',
        "    </random_number>",
        "    <report>",
        '        <no-step-log value="true"/>',
        "    </report>",
        "</configuration>",
    ]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
