"""A SUMO ``.net.xml`` read once (through sumolib) into plain numpy shapes the world builders share.

Nothing downstream touches sumolib: meshes, map layers and placement work on :class:`RoadNetwork`,
which holds every lane as an (N, 3) polyline with its width and kind, every junction and walking
area as an (N, 3) ring. Coordinates are the network's own frame (after SUMO's ``netOffset``);
z is the network's z where it has one (SUMO omits z == 0 in shapes, sumolib reads it back as 0).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from enum import IntEnum
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from ..errors import InputError
from .polygons import offset_polyline, offset_polylines

__all__ = ["LaneKind", "LaneShape", "NetworkError", "RoadNetwork", "RoadSide", "read_network"]

# vClasses that only ever run on tracks off the street; lanes for them alone are not road surface.
# "tram" is absent on purpose: street trams share the carriageway.
_RAIL_CLASSES = frozenset({"rail", "rail_urban", "rail_electric", "rail_fast", "cable_car", "subway"})


class NetworkError(InputError):
    """A network file that cannot be used; the message names the file."""


class LaneKind(IntEnum):
    VEHICLE = 0  # any lane a non-pedestrian road user may use (cars, bikes, buses, trams): road surface
    SIDEWALK = 1  # a lane on a normal edge that allows pedestrians only
    CROSSING = 2  # a crossing edge's lane: centre line + width across a road
    WALKINGAREA = 3  # a walking area: its shape is a polygon, not a centre line
    OTHER = 4  # no permissions (green verge, median) or rail only: no surface, but not free land either


class RoadSide(IntEnum):
    """Which side of a sidewalk (looking along its shape) its own edge's carriageway lies on."""

    NONE = 0
    LEFT = 1
    RIGHT = -1


@dataclass(frozen=True)
class LaneShape:
    """One SUMO lane.

    points:    (N, 3) float64 polyline (centre line), or for a walking area its polygon ring.
    width:     metres (SUMO's default 3.2 where the file has none).
    internal:  True for junction-internal lanes (connections, crossings, walking areas).
    road_side: for sidewalks, the side of the carriageway of the same edge (NONE if there is none).
    """

    id: str
    edge_id: str
    index: int
    kind: LaneKind
    internal: bool
    points: np.ndarray
    width: float
    road_side: RoadSide = RoadSide.NONE

    @cached_property
    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """The left and right edge polylines (N, 3), each half the width from the centre line (read-only:
        computed once, then shared by the area rasters and the meshes that all start from them)."""
        half = 0.5 * self.width
        out = offset_polyline(self.points, half), offset_polyline(self.points, -half)
        for edge in out:
            edge.setflags(write=False)
        return out


@dataclass(frozen=True)
class RoadNetwork:
    """The geometry of a SUMO network.

    lanes:       every lane of every edge, internal ones included, in file order.
    junctions:   (N, 3) polygon rings of the junctions with a proper (non-degenerate) shape.
    net_offset:  SUMO's netOffset (already applied to every coordinate here; kept for the record).
    bounds_xy:   (2, 2) min/max corner of everything paved (lanes with their widths, junctions).
    """

    path: Path
    sha256: str
    lanes: tuple[LaneShape, ...]
    junctions: tuple[np.ndarray, ...]
    net_offset: tuple[float, float]
    bounds_xy: np.ndarray

    def of_kind(self, kind: LaneKind, *, internal: bool | None = None) -> list[LaneShape]:
        """Lanes of one kind; ``internal`` True/False restricts to junction-internal or normal edges."""
        return [ln for ln in self.lanes if ln.kind == kind and (internal is None or ln.internal == internal)]

    @property
    def has_z(self) -> bool:
        """Whether any shape point leaves the z = 0 plane."""
        return any(np.any(ln.points[:, 2] != 0) for ln in self.lanes) or any(
            np.any(j[:, 2] != 0) for j in self.junctions
        )


def _prime_edges(lanes: list[LaneShape]) -> None:
    """Fill every lane's :attr:`LaneShape.edges` in two array passes: the same bits as one lane at a
    time (``offset_polylines`` is ``offset_polyline`` vectorised), a town's 2,000 lanes in 10 ms, not 0.4 s."""
    points = [ln.points for ln in lanes]
    half = np.array([0.5 * ln.width for ln in lanes])
    for lane, left, right in zip(lanes, offset_polylines(points, half), offset_polylines(points, -half), strict=True):
        left.setflags(write=False)
        right.setflags(write=False)
        lane.__dict__["edges"] = (left, right)  # where cached_property keeps its value


def file_sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _lane_kind(function: str, permissions: set[str]) -> LaneKind:
    if function == "crossing":
        return LaneKind.CROSSING
    if function == "walkingarea":
        return LaneKind.WALKINGAREA
    if permissions == {"pedestrian"}:
        return LaneKind.SIDEWALK
    if permissions - {"pedestrian"} - _RAIL_CLASSES:
        return LaneKind.VEHICLE
    return LaneKind.OTHER


def read_network(path: str | Path) -> RoadNetwork:
    """Read a ``.net.xml`` (or ``.net.xml.gz``).

    Raises ``FileNotFoundError`` when the file is missing and :class:`NetworkError` (a ``ValueError``)
    naming the file when it is not a readable SUMO network or holds no lanes.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"SUMO network file not found: {path}")
    return _read_network(path, file_sha256(path))


@lru_cache(maxsize=4)  # a sequence's world and its map layers read the same file: one parse, one set of lane edges
def _read_network(path: Path, digest: str) -> RoadNetwork:
    import sumolib  # heavy import (and it pulls in lxml); only the reader needs it

    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sax, lxml and sumolib's own KeyErrors share no base class; all mean "bad file"
        raise NetworkError(f"cannot read SUMO network {path}: {type(exc).__name__}: {exc}") from exc

    lanes: list[LaneShape] = []
    for edge in net.getEdges(withInternal=True):
        function = edge.getFunction()
        edge_lanes = edge.getLanes()
        kinds = [_lane_kind(function, set(ln.getPermissions())) for ln in edge_lanes]
        for lane, kind in zip(edge_lanes, kinds, strict=True):
            points = np.asarray(lane.getShape3D(), dtype=np.float64).reshape(-1, 3)
            if len(points) < (3 if kind == LaneKind.WALKINGAREA else 2):
                continue
            side = RoadSide.NONE
            if kind == LaneKind.SIDEWALK:
                # SUMO numbers lanes from the right (index 0) to the left of the driving direction,
                # so a carriageway lane with a higher index lies to the sidewalk's left.
                i = lane.getIndex()
                if any(k == LaneKind.VEHICLE for k in kinds[i + 1 :]):
                    side = RoadSide.LEFT
                elif any(k == LaneKind.VEHICLE for k in kinds[:i]):
                    side = RoadSide.RIGHT
            lanes.append(
                LaneShape(
                    id=lane.getID(),
                    edge_id=edge.getID(),
                    index=lane.getIndex(),
                    kind=kind,
                    internal=function != "",
                    points=points,
                    width=float(lane.getWidth()),
                    road_side=side,
                )
            )
    if not lanes:
        raise NetworkError(f"SUMO network {path} holds no lanes")
    _prime_edges(lanes)

    junctions = []
    for node in net.getNodes():
        ring = np.asarray(node.getShape3D(), dtype=np.float64).reshape(-1, 3)
        if len(ring) < 3:
            continue  # dead ends carry a two-point "shape": nothing to pave
        if np.all(ring[:, 2] == 0):
            # netconvert writes z into the node but may leave it out of the outline: use the node's height
            ring[:, 2] = node.getCoord3D()[2]
        junctions.append(ring)

    # Bounds of the paved area: lane centre lines grown by half their width (a walking area's ring is its outline).
    corners = [j[:, :2] for j in junctions]
    for ln in lanes:
        grow = 0.0 if ln.kind == LaneKind.WALKINGAREA else 0.5 * ln.width
        corners += [ln.points[:, :2].min(axis=0) - grow, ln.points[:, :2].max(axis=0) + grow]
    everything = np.vstack(corners)
    offset = net.getLocationOffset()
    return RoadNetwork(
        path=path,
        sha256=digest,
        lanes=tuple(lanes),
        junctions=tuple(junctions),
        net_offset=(float(offset[0]), float(offset[1])),
        bounds_xy=np.stack([everything.min(axis=0), everything.max(axis=0)]),
    )
