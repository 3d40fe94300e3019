"""Seeded random traffic demand: Poisson departures between random origin and destination edges.

Each fine type draws from its own random stream (``SeedSequence([seed, stream])``), so changing
one class's density leaves the other classes' trips as they were. Routing is left to duarouter
(:mod:`simlidar.traffic.inputs`), which knows SUMO's permissions, walking areas and crossings.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from ..scenario import FINE_TYPES, Scenario
from ..sumonet import RoadNet

__all__ = ["Trip", "generate_trips", "random_stream", "write_trips"]

# Stream numbers for SeedSequence; the ego's route has its own stream past the fine types.
_STREAMS = {name: i for i, name in enumerate(FINE_TYPES)}
EGO_STREAM = len(_STREAMS)


def random_stream(seed: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, stream]))


@dataclass(frozen=True)
class Trip:
    """One departure: a vehicle or a walking person from ``origin`` to ``destination`` (edge ids);
    ``vtype`` is the SUMO type id it names (a fine type, or a fleet's distribution)."""

    id: str
    vtype: str
    depart: float
    origin: str
    destination: str
    person: bool


def _draw_pairs(rng: np.random.Generator, weights: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n (origin, destination) index pairs drawn by edge weight, origin != destination."""
    p = weights / weights.sum()
    origin = rng.choice(len(p), size=n, p=p)
    destination = rng.choice(len(p), size=n, p=p)
    same = origin == destination
    while same.any():  # redraw the few degenerate trips; terminates since >= 2 edges have weight
        destination[same] = rng.choice(len(p), size=int(same.sum()), p=p)
        same = origin == destination
    return origin, destination


def _share(total: int, types: tuple[tuple[str, float], ...]) -> dict[str, int]:
    exact = np.array([w for _, w in types]) * total
    counts = np.floor(exact).astype(int)
    counts[np.argsort(-(exact - counts), kind="stable")[: total - counts.sum()]] += 1
    return {name: int(c) for (name, _), c in zip(types, counts, strict=True)}


def generate_trips(scenario: Scenario, net: RoadNet) -> list[Trip]:
    """All random trips of the scenario, departing in [0, sim_end), sorted by (depart, id).

    A class's rate is ``density * lane_km + per_hour`` per hour, where lane_km counts the lanes
    its first vClass may use (cars' for vehicles); the rate is split over the fine types by
    their weights, and each fine type picks edges its own vClass may use, weighted by usable lane
    length (so a trip starts anywhere along the network, not preferentially on short edges).
    """
    trips: list[Trip] = []
    horizon = scenario.sim_end
    for _cls, demand in scenario.traffic.items():
        if not demand.active:
            continue
        lane_km = net.lane_km(scenario.vtype(demand.types[0][0]).vclass)
        for fine, weight in demand.types:
            vtype = scenario.vtype(fine)
            rng = random_stream(scenario.seed, _STREAMS[fine])
            # A Poisson process on [0, horizon): a Poisson count, then uniform times; the initial
            # population departs at t = 0. The fine type's share of the initial count is rounded
            # by largest remainder over the types so the shares add up.
            n0 = _share(demand.initial, demand.types)[fine]
            n = int(rng.poisson(demand.rate(lane_km) * weight * horizon)) + n0
            if n == 0:
                continue
            # Departures on SUMO's 10 ms grid; written with 2 decimals, so round here already.
            times = np.sort(np.concatenate([np.zeros(n0), np.round(rng.uniform(0.0, horizon, size=n - n0), 2)]))
            ids, lengths = net.usable_edges(vtype.vclass)
            origin, destination = _draw_pairs(rng, lengths, n)
            person = vtype.vclass == "pedestrian"
            sumo_type = scenario.traffic_vtype(fine)  # its fleet's distribution, or the fine type
            trips.extend(
                Trip(f"{fine}.{k}", sumo_type, float(times[k]), ids[origin[k]], ids[destination[k]], person)
                for k in range(n)
            )
    trips.sort(key=lambda t: (t.depart, t.id))
    return trips


def write_trips(trips: list[Trip], path: Path) -> None:
    """duarouter's input: ``<trip>``s and walking ``<person>``s (positions drawn by SUMO's seeded RNG)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    for t in trips:
        head = f'id={quoteattr(t.id)} type={quoteattr(t.vtype)} depart="{t.depart:.2f}"'
        if t.person:
            lines.append(f'    <person {head} departPos="random">')
            lines.append(
                f'        <walk from={quoteattr(t.origin)} to={quoteattr(t.destination)} arrivalPos="random"/>'
            )
            lines.append("    </person>")
        else:
            lines.append(
                f"    <trip {head} from={quoteattr(t.origin)} to={quoteattr(t.destination)} "
                'departLane="best" departPos="random" departSpeed="max" arrivalPos="random"/>'
            )
    lines.append("</routes>")
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")
