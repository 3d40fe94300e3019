"""The road network as areas and lines: lane strips, junction and walking-area rings, crossings.

Both the mesh builders and the HD-map layers start here, so the map's "drivable" and the mesh's
ROAD faces come from the same polygons. The area raster packs one bit per area class per cell.
"""

from __future__ import annotations

from enum import IntFlag

import numpy as np

from .network import LaneKind, LaneShape, RoadNetwork
from .polygons import clean_ring
from .rasterize import WorldGrid, fill_polygons

__all__ = [
    "AreaBit",
    "lane_edges",
    "lane_quads",
    "lane_ring",
    "rasterize_areas",
    "vehicle_lane_lines",
]


class AreaBit(IntFlag):
    """Bits of the area raster (uint8)."""

    DRIVABLE = 1  # vehicle lanes and junctions, less walking areas
    SIDEWALK = 2  # sidewalk lanes and walking areas
    CROSSING = 4  # pedestrian crossings (also drivable: they lie on the carriageway)
    RESERVED = 8  # anything the network occupies (verges and medians too): no buildings here


def lane_edges(lane: LaneShape) -> tuple[np.ndarray, np.ndarray]:
    """The lane's left and right edge polylines (N, 3), each half its width from the centre line (read-only)."""
    return lane.edges


def lane_quads(lane: LaneShape) -> np.ndarray:
    """One counter-clockwise quad per segment of the lane's strip: (N-1, 4, 3)."""
    left, right = lane_edges(lane)
    return np.stack([right[:-1], right[1:], left[1:], left[:-1]], axis=1)


def lane_ring(lane: LaneShape) -> np.ndarray:
    """The outline of a lane as one counter-clockwise ring (M, 3); a walking area's own shape.

    A strip's ring runs along the right edge and back along the left edge.
    """
    if lane.kind == LaneKind.WALKINGAREA:
        return clean_ring(lane.points)
    left, right = lane_edges(lane)
    return np.concatenate([right, left[::-1]])


def rasterize_areas(network: RoadNetwork, grid: WorldGrid) -> np.ndarray:
    """The (ny, nx) uint8 area raster of :class:`AreaBit` flags over ``grid``.

    Junction outlines in SUMO include the corners where walking areas lie, so walking areas (and
    sidewalks) are cut out of the drivable area, and crossings keep only their part on the road.
    """
    # Each lane's polygons once (offsetting its edges is the costly part), filled into four bits below.
    shapes = [[lane.points] if lane.kind == LaneKind.WALKINGAREA else list(lane_quads(lane)) for lane in network.lanes]

    def polygons(kinds: set[LaneKind], junctions: bool) -> list[np.ndarray]:
        chosen = [p for lane, polys in zip(network.lanes, shapes, strict=True) if lane.kind in kinds for p in polys]
        return chosen + list(network.junctions) if junctions else chosen

    bits = np.zeros(grid.shape, np.uint8)
    fill_polygons(bits, grid, polygons(set(LaneKind), junctions=True), AreaBit.RESERVED)
    fill_polygons(bits, grid, polygons({LaneKind.VEHICLE}, junctions=True), AreaBit.DRIVABLE)
    fill_polygons(bits, grid, polygons({LaneKind.SIDEWALK, LaneKind.WALKINGAREA}, junctions=False), AreaBit.SIDEWALK)
    fill_polygons(bits, grid, polygons({LaneKind.CROSSING}, junctions=False), AreaBit.CROSSING)
    # Whole-raster bit arithmetic, not boolean indexing: the raster of a town has tens of millions of cells.
    on_sidewalk = (bits & np.uint8(AreaBit.SIDEWALK)) >> 1  # 1 where a sidewalk is
    bits &= ~(on_sidewalk * np.uint8(AreaBit.DRIVABLE | AreaBit.CROSSING))
    bits |= (bits & np.uint8(AreaBit.CROSSING)) >> 2  # crossings are drivable (CROSSING >> 2 is DRIVABLE)
    return bits


def vehicle_lane_lines(network: RoadNetwork) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(centre lines, boundaries) as lists of (N, 3) polylines.

    Centre lines include junction-internal lanes (the turning paths a vehicle follows); boundaries
    are the two edges of every normal vehicle lane (shared edges of neighbours coincide, harmlessly).
    """
    centres, bounds = [], []
    for lane in network.of_kind(LaneKind.VEHICLE):
        centres.append(lane.points)
        if not lane.internal:
            bounds.extend(lane_edges(lane))
    return centres, bounds
