"""The static world of a SUMO network: one labelled mesh, built once per scenario and cached on disk.

``build_static_world`` does the work; ``load_static_world`` returns the cached result when the
network's bytes, the builder version and every parameter (the seed included) match, and builds and
stores it otherwise. Map layers have the same pair (``build``/``load_map_layers``).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..classes import Semantic
from ..mesh import LabelledMesh
from .areas import rasterize_areas
from .buildings import BuildingParams, building_mesh, place_buildings
from .cache import cache_key, default_cache_dir, read_npz, write_npz_atomic
from .furniture import FurnitureParams, furniture_mesh
from .map_layers import MapLayers
from .network import RoadNetwork, file_sha256, read_network
from .rasterize import WorldGrid
from .surfaces import (
    crossing_mesh,
    height_at,
    kerb_mesh,
    lane_paint_mesh,
    network_height_samples,
    road_mesh,
    sidewalk_mesh,
    terrain_mesh,
)

__all__ = [
    "BUILDER_VERSION",
    "StaticWorld",
    "WorldParams",
    "build_static_world",
    "load_map_layers",
    "load_static_world",
    "map_layers_file",
]

# Bump whenever the same inputs would build a different world: it is part of every cache key.
BUILDER_VERSION = "1"
MAP_VERSION = "2"  # 2: entries written by NpzWriter, the bytes of a dataset's map.npz


@dataclass(frozen=True)
class WorldParams:
    """Everything besides the network and the seed that shapes the world. Lengths in metres."""

    kerb_height: float = 0.13
    crossing_lift: float = 0.01
    paint_lift: float = 0.005  # lane markings above the asphalt; below the crossings
    terrain_drop: float = 0.05
    terrain_margin: float = 60.0  # terrain beyond the network's bounds (room for the outer buildings)
    terrain_cell: float = 20.0
    zebra_stripe: float = 0.5
    placement_resolution: float = 0.2  # the area raster that kerbs and buildings are checked against
    buildings: BuildingParams = field(default_factory=BuildingParams)
    furniture: FurnitureParams = field(default_factory=FurnitureParams)

    def __post_init__(self) -> None:
        for name in ("kerb_height", "terrain_drop", "terrain_cell", "zebra_stripe", "placement_resolution"):
            if not getattr(self, name) > 0:
                raise ValueError(f"WorldParams.{name} must be positive, got {getattr(self, name)}")
        if self.crossing_lift < 0 or self.crossing_lift >= self.kerb_height:
            raise ValueError(f"WorldParams.crossing_lift must lie in [0, kerb_height), got {self.crossing_lift}")

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def styled(
        cls,
        interior_fill: float,
        tall_fraction: float,
        storeys: tuple[int, int],
        tree_probability: float,
        light_spacing: float,
    ) -> WorldParams:
        """The default world with a scenario's style (simlidar.scenario.WorldStyle: the same names); the
        style's defaults give exactly ``WorldParams()``, so the same world and cache entry as before."""
        return cls(
            buildings=replace(BuildingParams(), interior_fill=interior_fill, tall_fraction=tall_fraction,
                              storeys=tuple(storeys)),
            furniture=replace(FurnitureParams(), tree_probability=tree_probability, light_spacing=light_spacing),
        )  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict) -> WorldParams:
        def tuples(x):
            return {k: tuple(v) if isinstance(v, list) else v for k, v in x.items()}

        d = dict(d)
        return cls(
            **tuples({k: v for k, v in d.items() if k not in ("buildings", "furniture")}),
            buildings=BuildingParams(**tuples(d["buildings"])),
            furniture=FurnitureParams(**tuples(d["furniture"])),
        )


@dataclass(frozen=True)
class StaticWorld:
    """The static scene of a network, in the network's own frame.

    mesh:       every static triangle with its class and reflectivity.
    bounds:     (2, 3) axis-aligned min/max corner of the mesh.
    net_sha256: sha256 of the network file's bytes; with builder_version, seed and params it is the cache key.
    net_offset: SUMO's netOffset of the network (already in every coordinate; kept for the record).
    """

    mesh: LabelledMesh
    bounds: np.ndarray
    net_sha256: str
    builder_version: str
    seed: int
    params: WorldParams
    net_offset: tuple[float, float] = (0.0, 0.0)

    def class_counts(self) -> dict[Semantic, int]:
        """Faces per semantic class present."""
        ids, counts = np.unique(self.mesh.semantic, return_counts=True)
        return {Semantic(int(i)): int(c) for i, c in zip(ids, counts, strict=True)}

    def to_arrays(self) -> dict[str, np.ndarray]:
        meta = {
            "net_sha256": self.net_sha256,
            "builder_version": self.builder_version,
            "seed": self.seed,
            "params": self.params.to_dict(),
            "net_offset": list(self.net_offset),
        }
        return {
            "vertices": self.mesh.vertices,
            "faces": self.mesh.faces,
            "semantic": self.mesh.semantic,
            "reflectivity": self.mesh.reflectivity,
            "bounds": self.bounds,
            "meta": np.asarray(json.dumps(meta, sort_keys=True)),
        }

    ARRAY_KEYS: ClassVar[tuple[str, ...]] = ("vertices", "faces", "semantic", "reflectivity", "bounds", "meta")

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> StaticWorld:
        meta = json.loads(str(arrays["meta"]))
        mesh = LabelledMesh(arrays["vertices"], arrays["faces"], arrays["semantic"], arrays["reflectivity"])
        return cls(
            mesh=mesh,
            bounds=np.asarray(arrays["bounds"], np.float64),
            net_sha256=meta["net_sha256"],
            builder_version=meta["builder_version"],
            seed=int(meta["seed"]),
            params=WorldParams.from_dict(meta["params"]),
            net_offset=tuple(meta["net_offset"]),
        )


def _rng(seed: int, stream: int) -> np.random.Generator:
    """An independent generator per component, so changing one component's draws leaves the others alone."""
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(stream,))))


def build_static_world(
    network: RoadNetwork | str | Path, seed: int = 0, params: WorldParams | None = None
) -> StaticWorld:
    """Build the static world of a network (a path or an already read :class:`RoadNetwork`).

    Deterministic: the same network bytes, seed and params give bit-identical arrays.
    """
    params = params or WorldParams()
    net = network if isinstance(network, RoadNetwork) else read_network(network)
    seed = int(seed)

    areas_grid = WorldGrid.covering(net.bounds_xy, params.placement_resolution, margin=params.terrain_margin)
    areas = rasterize_areas(net, areas_grid)
    samples = network_height_samples(net)

    kerb_depth = params.kerb_height + params.terrain_drop + 0.02
    terrain, _ = terrain_mesh(net, samples, params.terrain_margin, params.terrain_cell, params.terrain_drop)

    footprints = place_buildings(
        net, areas, areas_grid, lambda xy: height_at(samples, xy), params.buildings, _rng(seed, 0)
    )
    parts = [
        road_mesh(net),
        lane_paint_mesh(net, lift=params.paint_lift),
        sidewalk_mesh(net, params.kerb_height),
        kerb_mesh(net, areas, areas_grid, params.kerb_height, kerb_depth),
        crossing_mesh(net, params.crossing_lift, params.zebra_stripe),
        terrain,
        building_mesh(footprints, params.buildings, _rng(seed, 1)),
        furniture_mesh(net, params.kerb_height, params.furniture, _rng(seed, 2)),
    ]
    mesh = LabelledMesh.concatenate([m for m in parts if m.num_faces])
    return StaticWorld(
        mesh=mesh,
        bounds=mesh.bounds(),
        net_sha256=net.sha256,
        builder_version=BUILDER_VERSION,
        seed=seed,
        params=params,
        net_offset=net.net_offset,
    )


def _world_path(cache_dir: Path, net_sha256: str, seed: int, params: WorldParams) -> Path:
    key = cache_key("world", net_sha256, BUILDER_VERSION, {"seed": seed, **params.to_dict()})
    return cache_dir / f"world-{key[:40]}.npz"


def load_static_world(
    net_path: str | Path, seed: int = 0, params: WorldParams | None = None, cache_dir: str | Path | None = None
) -> StaticWorld:
    """The static world of ``net_path``, from the cache if it holds this exact build, else built and stored.

    cache_dir: defaults to ``$SIMLIDAR_CACHE`` or ``~/.cache/simlidar``.
    """
    params = params or WorldParams()
    path = Path(net_path)
    if not path.is_file():
        raise FileNotFoundError(f"SUMO network file not found: {path}")
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    digest = file_sha256(path)
    entry = _world_path(cache, digest, int(seed), params)
    arrays = read_npz(entry, StaticWorld.ARRAY_KEYS)
    if arrays is not None:
        try:
            return StaticWorld.from_arrays(arrays)
        except (ValueError, KeyError, TypeError, json.JSONDecodeError):
            pass  # damaged entry: rebuild over it
    world = build_static_world(path, seed, params)
    if world.net_sha256 == digest:  # the file did not change under us: the entry holds what its key says
        write_npz_atomic(entry, world.to_arrays())
    return world


def load_map_layers(net_path: str | Path, resolution: float = 0.1, cache_dir: str | Path | None = None) -> MapLayers:
    """The map layers of ``net_path`` (area raster at ``resolution`` metres), cached like the world."""
    return _cached_map(net_path, resolution, cache_dir)[1]


def map_layers_file(net_path: str | Path, resolution: float = 0.1, cache_dir: str | Path | None = None) -> Path:
    """The cache entry of :func:`load_map_layers` (built and stored first on a miss): the ``.npz`` of
    ``MapLayers.to_arrays()`` in name order through :class:`~simlidar.npzfile.NpzWriter`, which is
    byte for byte a dataset's ``map.npz``, so a sequence copies it instead of compressing a town's
    raster again."""
    return _cached_map(net_path, resolution, cache_dir)[0]


def _cached_map(net_path: str | Path, resolution: float, cache_dir: str | Path | None) -> tuple[Path, MapLayers]:
    path = Path(net_path)
    if not path.is_file():
        raise FileNotFoundError(f"SUMO network file not found: {path}")
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    key = cache_key("map", file_sha256(path), MAP_VERSION, {"resolution": float(resolution)})
    entry = cache / f"map-{key[:40]}.npz"
    arrays = read_npz(entry, MapLayers.ARRAY_KEYS)
    if arrays is not None:
        try:
            return entry, MapLayers.from_arrays(arrays)
        except (ValueError, KeyError, TypeError):
            pass
    layers = MapLayers.from_network(read_network(path), resolution)
    write_npz_atomic(entry, layers.to_arrays())
    return entry, layers
