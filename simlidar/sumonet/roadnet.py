"""The road network as the scenario checks and the traffic generator see it: which edges each
vClass may use, how they connect, and routes over them (sumolib, no simulation)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import sumolib

__all__ = ["RoadNet"]


class RoadNet:
    """A SUMO network read with sumolib. Edge lists are sorted by id so that everything drawn
    from them with a seeded generator is reproducible."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.net = sumolib.net.readNet(str(self.path))
        # Normal edges only: internal (junction), crossing and walking-area edges are not part of
        # routes a user or a generator writes.
        self._edges = {e.getID(): e for e in self.net.getEdges() if e.getFunction() == ""}
        self.usable_edges = cache(self._usable_edges)
        self._successors = cache(self._successors_for)

    def has_edge(self, edge_id: str) -> bool:
        return edge_id in self._edges

    @property
    def edge_ids(self) -> list[str]:
        return sorted(self._edges)

    @property
    def max_speed(self) -> float:
        """The highest lane speed limit (m/s)."""
        return max((lane.getSpeed() for e in self._edges.values() for lane in e.getLanes()), default=0.0)

    def _usable_edges(self, vclass: str) -> tuple[tuple[str, ...], np.ndarray]:
        """(edge ids, usable lane length in m per edge) for the edges with a lane ``vclass`` may use."""
        ids, lengths = [], []
        for eid in sorted(self._edges):
            length = sum(lane.getLength() for lane in self._edges[eid].getLanes() if lane.allows(vclass))
            if length > 0:
                ids.append(eid)
                lengths.append(length)
        return tuple(ids), np.asarray(lengths, dtype=np.float64)

    def lane_km(self, vclass: str) -> float:
        return float(self.usable_edges(vclass)[1].sum()) / 1000.0

    def _successors_for(self, vclass: str) -> dict[str, tuple[str, ...]]:
        """Edges reachable from each edge through a junction connection usable by ``vclass``."""
        out = {}
        for eid, edge in self._edges.items():
            nxt = {
                to.getID()
                for to, conns in edge.getOutgoing().items()
                if to.getID() in self._edges
                and any(c.getFromLane().allows(vclass) and c.getToLane().allows(vclass) for c in conns)
            }
            out[eid] = tuple(sorted(nxt))
        return out

    def route_problem(self, edges: tuple[str, ...], vclass: str) -> str | None:
        """Why ``edges`` is not a drivable route for ``vclass``, or None when it is."""
        for i, eid in enumerate(edges):
            if eid not in self._edges:
                return f"edge {i} '{eid}' does not exist in the network {self.path.name}"
            if not self._edges[eid].allows(vclass):
                return f"edge {i} '{eid}' has no lane that allows vClass '{vclass}'"
        successors = self._successors(vclass)
        for i in range(len(edges) - 1):
            if edges[i + 1] not in successors[edges[i]]:
                return (
                    f"edges {i} '{edges[i]}' and {i + 1} '{edges[i + 1]}' are not connected for vClass '{vclass}' "
                    f"(from '{edges[i]}' one can reach: {', '.join(successors[edges[i]]) or 'nothing'})"
                )
        return None

    def route_length(self, edges: tuple[str, ...]) -> float:
        return float(sum(self._edges[e].getLength() for e in edges))

    def _centrality(self, ids: tuple[str, ...]) -> np.ndarray:
        """(n,) weights in (0, 1]: 1 at the network's centre, 1/2 a quarter of its extent away."""
        (x0, y0), (x1, y1) = self.net.getBBoxXY()
        centre, scale = np.array([(x0 + x1) / 2, (y0 + y1) / 2]), max(x1 - x0, y1 - y0, 1.0) / 4
        mid = np.array([np.mean(self._edges[e].getShape(), axis=0)[:2] for e in ids]).reshape(-1, 2)
        return 1.0 / (1.0 + (np.linalg.norm(mid - centre, axis=1) / scale) ** 2)

    def random_route(
        self, rng: np.random.Generator, vclass: str, min_length: float, tries: int = 50
    ) -> tuple[str, ...]:
        """A random walk over the network at least ``min_length`` m long.

        Each junction continues to a successor drawn with weights that favour the network's
        centre, avoiding the U-turn onto the reverse edge unless it is the only way on (dead
        ends); the walk starts on an edge drawn the same way. Keeping the ego central keeps its
        region of interest on the network and full of traffic, rather than half over the empty
        land beyond the fringe. Edges may repeat: the ego circles the blocks for as long as
        the run lasts.
        """
        ids, lengths = self.usable_edges(vclass)
        successors = self._successors(vclass)
        central = dict(zip(ids, self._centrality(ids), strict=True))
        starts = [i for i, e in enumerate(ids) if successors[e]]
        if not starts:
            raise ValueError(f"{self.path.name}: no edge usable by vClass '{vclass}' leads anywhere")
        weights = lengths[starts] * np.array([central[ids[i]] for i in starts])
        weights /= weights.sum()
        for _ in range(tries):
            edge = ids[starts[int(rng.choice(len(starts), p=weights))]]
            route, total = [edge], self._edges[edge].getLength()
            while total < min_length:
                here = self._edges[route[-1]]
                options = successors[route[-1]]
                forward = [e for e in options if self._edges[e].getToNode() is not here.getFromNode()] or list(options)
                if not forward:
                    break
                p = np.array([central.get(e, 0.0) for e in forward]) + 1e-9
                edge = forward[int(rng.choice(len(forward), p=p / p.sum()))]
                route.append(edge)
                total += self._edges[edge].getLength()
            if total >= min_length:
                return tuple(route)
        raise ValueError(
            f"{self.path.name}: found no route of {min_length:.0f} m for vClass '{vclass}' in {tries} tries"
        )
