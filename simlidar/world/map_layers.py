"""HD-map layers of a road network, rasterised as a BEV grid around any pose.

Areas (drivable area, crossings, sidewalks) are rasterised once, at a fine resolution, into a
world-aligned bit raster; a query samples it at the rotated grid's cell centres (nearest cell), so
an area edge is placed to within half the fine resolution. Lines (lane centre lines and lane
boundaries) are kept as segments and scan-converted per query in the grid's own cells, so lines
are one cell wide and unbroken at any query resolution; a thin line pre-rasterised at one
resolution and sampled at another would break up or thicken.

Output follows docs/conventions.md exactly: a (C, n, n) float32 array, cell (i, j) centred at
x = S/2 - (i + 0.5)·c, y = S/2 - (j + 0.5)·c in the grid frame: row 0 is the forward edge, column 0
the left edge. The grid frame is the pose's, levelled: only the pose's position and yaw count
(a BEV map is gravity-aligned, so roll and pitch of the pose are ignored).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .areas import AreaBit, rasterize_areas, vehicle_lane_lines
from .network import RoadNetwork
from .rasterize import WorldGrid

__all__ = ["MAP_LAYERS", "MapLayers"]

MAP_LAYERS: tuple[str, ...] = ("drivable_area", "lane_centerlines", "lane_boundaries", "crossings", "sidewalks")

# The area channels and the bit each samples.
_AREA_CHANNELS = {0: AreaBit.DRIVABLE, 3: AreaBit.CROSSING, 4: AreaBit.SIDEWALK}
_LINE_CHANNELS = {1: "centerlines", 2: "boundaries"}

_STEP = 0.5  # cells between samples along a line: < 1, so consecutive samples never skip a cell


def _segments(polylines: list[np.ndarray]) -> np.ndarray:
    """(S, 2, 2) xy segments of a list of (N, >=2) polylines; zero-length ones dropped."""
    if not polylines:
        return np.zeros((0, 2, 2))
    seg = np.concatenate([np.stack([p[:-1, :2], p[1:, :2]], axis=1) for p in polylines if len(p) >= 2])
    return seg[np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1) > 1e-9]


@dataclass(frozen=True)
class MapLayers:
    """The map of one network.

    grid / areas: the world-aligned fine raster of :class:`~simlidar.world.areas.AreaBit` flags.
    centerlines, boundaries: (S, 2, 2) float64 xy segments in the world frame.
    """

    grid: WorldGrid
    areas: np.ndarray
    centerlines: np.ndarray
    boundaries: np.ndarray

    layers: ClassVar[tuple[str, ...]] = MAP_LAYERS

    @classmethod
    def from_network(cls, network: RoadNetwork, resolution: float = 0.1, max_cells: int = 64_000_000) -> MapLayers:
        """Rasterise a network's areas at ``resolution`` metres (coarsened if the raster would exceed ``max_cells``)."""
        extent = np.prod(network.bounds_xy[1] - network.bounds_xy[0] + 2.0)
        resolution = max(resolution, float(np.sqrt(extent / max_cells)))
        grid = WorldGrid.covering(network.bounds_xy, resolution, margin=1.0)
        centres, bounds = vehicle_lane_lines(network)
        return cls(grid, rasterize_areas(network, grid), _segments(centres), _segments(bounds))

    # --- persistence (plain arrays; see cache.py) ---------------------------------------------
    def to_arrays(self) -> dict[str, np.ndarray]:
        return {
            "grid_origin": np.asarray(self.grid.origin, np.float64),
            "grid_resolution": np.asarray(self.grid.resolution, np.float64),
            "areas": self.areas,
            "centerlines": self.centerlines,
            "boundaries": self.boundaries,
        }

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> MapLayers:
        areas = np.asarray(arrays["areas"], np.uint8)
        grid = WorldGrid(
            tuple(float(v) for v in arrays["grid_origin"]), float(arrays["grid_resolution"]), tuple(areas.shape)
        )
        return cls(
            grid, areas, np.asarray(arrays["centerlines"], np.float64), np.asarray(arrays["boundaries"], np.float64)
        )

    ARRAY_KEYS: ClassVar[tuple[str, ...]] = ("grid_origin", "grid_resolution", "areas", "centerlines", "boundaries")

    # --- queries ---------------------------------------------------------------------------------
    def area_bits(self, xy: np.ndarray) -> np.ndarray:
        """The :class:`~simlidar.world.areas.AreaBit` flags under world points ``xy`` (..., 2); 0 off the raster."""
        xy = np.asarray(xy, dtype=np.float64)
        g = self.grid
        ix = np.floor((xy[..., 0] - g.origin[0]) / g.resolution).astype(np.int64)
        iy = np.floor((xy[..., 1] - g.origin[1]) / g.resolution).astype(np.int64)
        ny, nx = g.shape
        inside = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
        return np.where(inside, self.areas[np.clip(iy, 0, ny - 1), np.clip(ix, 0, nx - 1)], 0).astype(np.uint8)

    def rasterize(self, pose: np.ndarray, size_m: float, resolution_m: float) -> np.ndarray:
        """The map around ``pose`` as a (C, n, n) float32 grid of 0/1, channels in :attr:`layers` order.

        pose:         (4, 4) float64, grid-centre frame -> world.
        size_m:       side S of the square grid, a multiple of ``resolution_m``.
        resolution_m: cell size c; n = S / c.
        """
        pose = np.asarray(pose, dtype=np.float64)
        if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
            raise ValueError(f"pose must be a finite (4, 4) matrix, got shape {pose.shape}")
        if not (resolution_m > 0 and size_m > 0):
            raise ValueError(f"size_m and resolution_m must be positive, got {size_m}, {resolution_m}")
        n = round(size_m / resolution_m)
        if n < 1 or abs(n * resolution_m - size_m) > 1e-6 * max(size_m, 1.0):
            raise ValueError(f"size_m ({size_m}) must be a multiple of resolution_m ({resolution_m})")
        half, c = 0.5 * size_m, resolution_m
        yaw = np.arctan2(pose[1, 0], pose[0, 0])
        cos, sin = np.cos(yaw), np.sin(yaw)
        tx, ty = pose[0, 3], pose[1, 3]

        out = np.zeros((len(self.layers), n, n), np.float32)

        # Areas: cell centres -> world -> fine cell -> bits. x depends on the row only, y on the column only.
        xg = half - (np.arange(n) + 0.5) * c
        yg = xg  # same offsets for columns
        g = self.grid
        inv = 1.0 / g.resolution
        fx = ((tx - g.origin[0]) + cos * xg)[:, None] - (sin * yg)[None, :]
        fy = ((ty - g.origin[1]) + sin * xg)[:, None] + (cos * yg)[None, :]
        ix = np.floor(fx * inv).astype(np.int64)
        iy = np.floor(fy * inv).astype(np.int64)
        ny, nx = g.shape
        inside = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
        flat = np.where(inside, iy * nx + ix, 0)
        bits = np.where(inside, self.areas.ravel()[flat], 0).astype(np.uint8)
        for ch, bit in _AREA_CHANNELS.items():
            out[ch] = (bits & bit) != 0

        # Lines: segments near the grid, in continuous cell coordinates (cell centre (i, j) at (i, j)).
        reach = half * (abs(cos) + abs(sin)) + c
        for ch, name in _LINE_CHANNELS.items():
            seg = getattr(self, name)
            if not len(seg):
                continue
            lo, hi = seg.min(axis=1), seg.max(axis=1)
            near = (
                (hi[:, 0] >= tx - reach)
                & (lo[:, 0] <= tx + reach)
                & (hi[:, 1] >= ty - reach)
                & (lo[:, 1] <= ty + reach)
            )
            seg = seg[near]
            if not len(seg):
                continue
            dx, dy = seg[..., 0] - tx, seg[..., 1] - ty
            x_l, y_l = cos * dx + sin * dy, -sin * dx + cos * dy  # world -> grid frame
            rc = np.stack([(half - x_l) / c - 0.5, (half - y_l) / c - 0.5], axis=-1)  # (S, 2 ends, [row, col])
            _draw_segments(out[ch], rc)
        return out


def _draw_segments(channel: np.ndarray, rc: np.ndarray) -> None:
    """Draw segments one cell wide into ``channel`` (n, n); rc: (S, 2 ends, [row, col]) in cell coordinates.

    Each segment is sampled every half cell (ends included) and the cell holding each sample is set,
    as a scan-converted line: consecutive samples fall in the same or a neighbouring cell, so a
    line never breaks, and it is one cell thick across its direction.
    """
    n = channel.shape[0]
    a, b = rc[:, 0], rc[:, 1]
    # Clip the work to segments whose box touches the grid (the world-box test that chose them is loose).
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    keep = np.all(hi >= -0.5, axis=1) & np.all(lo < n - 0.5, axis=1)
    a, b = a[keep], b[keep]
    if not len(a):
        return
    samples = np.ceil(np.linalg.norm(b - a, axis=1) / _STEP).astype(np.int64) + 1
    owner = np.repeat(np.arange(len(a)), samples)
    k = np.arange(len(owner)) - np.repeat(np.cumsum(samples) - samples, samples)
    t = (k / (samples[owner] - 1))[:, None]
    cells = np.rint(a[owner] + (b[owner] - a[owner]) * t).astype(np.int64)  # nearest cell centre
    ok = np.all((cells >= 0) & (cells < n), axis=1)
    channel[cells[ok, 0], cells[ok, 1]] = 1.0
