"""Actor assets: what a kind is, how one is built to an exact size, and the cache that builds each once.

An :class:`Asset` is a :class:`~simlidar.mesh.LabelledMesh` in the actor's own frame — origin at
the box centre, +x the heading, z up, the wheels (or feet) on ``z = -h/2`` — whose vertices'
axis-aligned bounds are the box ``[-l/2, l/2] x [-w/2, w/2] x [-h/2, h/2]``, so that every LiDAR
return on it lies in its label box. The one exception is documented on :func:`make_asset`.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..classes import Semantic
from ..mesh import LabelledMesh
from .buses import build_bus, bus_variant_count
from .cars import build_car, car_variant_count
from .kinds import stable_index
from .people import (
    PEDESTRIAN_PHASES,
    build_pedestrian,
    gait_cycle_length,
    pedestrian_variant_count,
)
from .primitives import assemble
from .store import AssetStore
from .trucks import build_truck, truck_variant_count
from .two_wheelers import (
    PEDAL_PHASES,
    bicycle_variant_count,
    build_bicycle,
    build_motorcycle,
    motorcycle_variant_count,
    pedal_cycle_length,
)

__all__ = [
    "KINDS",
    "Asset",
    "AssetLibrary",
    "KindSpec",
    "PhaseCycle",
    "make_asset",
    "num_phases",
    "num_variants",
    "phase_cycle",
    "phase_for_distance",
    "pick_variant",
]

# (name, parts in the ground frame, bounds to fit to the box or None for the parts' own bounds)
Built = tuple[str, list[LabelledMesh], np.ndarray | None]


@dataclass(frozen=True)
class KindSpec:
    """What :func:`make_asset` knows about a kind.

    phases: how many poses the kind cycles through (a pedestrian's gait, a cyclist's cranks);
    0 when it has none, in which case ``phase`` must be 0 and ``Asset.phase`` is None.
    """

    semantic: Semantic
    variants: int
    phases: int
    build: Callable[[float, float, float, int, int], Built]


def _unphased(builder: Callable[[float, float, float, int], tuple[str, list[LabelledMesh]]]):
    def build(l: float, w: float, h: float, variant: int, phase: int) -> Built:
        name, parts = builder(l, w, h, variant)
        return name, parts, None

    return build


KINDS: dict[str, KindSpec] = {
    "car": KindSpec(Semantic.VEHICLE, car_variant_count(), 0, _unphased(build_car)),
    "truck": KindSpec(Semantic.VEHICLE, truck_variant_count(), 0, _unphased(build_truck)),
    "bus": KindSpec(Semantic.VEHICLE, bus_variant_count(), 0, _unphased(build_bus)),
    "motorcycle": KindSpec(Semantic.BICYCLE, motorcycle_variant_count(), 0, _unphased(build_motorcycle)),
    "bicycle": KindSpec(Semantic.BICYCLE, bicycle_variant_count(), PEDAL_PHASES, build_bicycle),
    "pedestrian": KindSpec(Semantic.PEDESTRIAN, pedestrian_variant_count(), PEDESTRIAN_PHASES, build_pedestrian),
}


@dataclass(frozen=True, eq=False)
class Asset:
    """One actor mesh, built once in its own frame and sized to its label box.

    name:     kind, shape and colour, e.g. "car/sedan/white", "pedestrian/slim/dark/walk3".
    kind:     the fine type ("car", "truck", "bus", "motorcycle", "bicycle", "pedestrian").
    semantic: the detector class every face carries (VEHICLE, BICYCLE or PEDESTRIAN).
    size:     (l, w, h) metres: the mesh's bounds are ``±size/2``.
    variant:  index into the kind's variants, ``0 <= variant < num_variants(kind)``.
    phase:    the pose index for kinds that cycle through poses, else None.
    """

    name: str
    kind: str
    semantic: Semantic
    size: tuple[float, float, float]
    mesh: LabelledMesh
    variant: int
    phase: int | None

    @property
    def num_faces(self) -> int:
        return self.mesh.num_faces


def _spec(kind: str) -> KindSpec:
    try:
        return KINDS[kind]
    except (KeyError, TypeError):
        raise ValueError(f"unknown asset kind {kind!r}; known kinds: {', '.join(KINDS)}") from None


def _check_size(kind: str, length, width, height) -> tuple[float, float, float]:
    out = []
    for name, value in (("length", length), ("width", width), ("height", height)):
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{kind}: {name} must be a number of metres, got {value!r}") from None
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{kind}: {name} must be a positive finite number of metres, got {value!r}")
        out.append(v)
    return out[0], out[1], out[2]


def _check_index(kind: str, what: str, value, count: int, hint: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not 0 <= int(value) < max(count, 1):
        raise ValueError(f"{kind}: {what} must be an integer in [0, {max(count, 1)}), got {value!r}{hint}")
    return int(value)


def num_variants(kind: str) -> int:
    """How many variants (shapes x colours) the kind has."""
    return _spec(kind).variants


def num_phases(kind: str) -> int:
    """How many poses the kind cycles through; 0 for kinds without poses."""
    return _spec(kind).phases


def make_asset(kind: str, length: float, width: float, height: float, variant: int = 0, phase: int = 0) -> Asset:
    """Build one actor asset of the given kind, sized exactly to (length, width, height).

    Every face carries the kind's semantic class and a per-part reflectivity (see
    :mod:`simlidar.assets.materials`). The mesh's bounds are exactly ``±size/2`` on every axis,
    with one documented exception: a walking pedestrian's stride changes its length from pose to
    pose, so along x the *gait cycle's* envelope fills ``±l/2`` (every pose lies inside it, the
    widest-stride poses touch it) rather than every pose being stretched to the box; y and z are
    exact for every pose.

    Raises ``ValueError`` for an unknown kind (naming the known ones), a size that is not a
    positive finite number, or a variant / phase out of range.
    """
    spec = _spec(kind)
    l, w, h = _check_size(kind, length, width, height)
    variant = _check_index(kind, "variant", variant, spec.variants, "")
    hint = "" if spec.phases else " (this kind has no poses)"
    phase = _check_index(kind, "phase", phase, spec.phases, hint)
    name, parts, source_bounds = spec.build(l, w, h, variant, phase)
    mesh = assemble(parts, spec.semantic, (l, w, h), source_bounds)
    return Asset(f"{kind}/{name}", kind, spec.semantic, (l, w, h), mesh, variant, phase if spec.phases else None)


def pick_variant(actor_id: str, kind: str, salt: str = "") -> int:
    """A variant for a SUMO actor id, the same in every process and run (a stable hash, not ``hash()``).

    ``salt`` (e.g. the scenario's name) reshuffles the assignment without touching the ids.
    """
    return stable_index(actor_id, num_variants(kind), salt)


@dataclass(frozen=True)
class PhaseCycle:
    """How a kind's poses follow the distance d travelled: ``first + floor(d / metres * count) % count``,
    or pose 0 while standing still if ``stands``. ``count`` 0: the kind has no poses (always 0)."""

    metres: float
    count: int
    first: int
    stands: bool

    def phases(self, distance: np.ndarray, moving: np.ndarray) -> np.ndarray:
        """(N,) int64 poses for distances (N,) and moving flags (N,), as :func:`phase_for_distance` gives."""
        if not self.count:
            return np.zeros(np.shape(distance), np.int64)
        phase = self.first + np.floor(np.asarray(distance) / self.metres * self.count).astype(np.int64) % self.count
        return np.where(moving, phase, 0) if self.stands else phase


def phase_cycle(kind: str, size: tuple[float, float, float]) -> PhaseCycle:
    """The pose cycle of an actor of this kind and box (see :func:`phase_for_distance`)."""
    spec = _spec(kind)
    if not spec.phases:
        return PhaseCycle(1.0, 0, 0, False)
    length, _, height = _check_size(kind, *size)
    if kind == "pedestrian":
        return PhaseCycle(gait_cycle_length(length, height), PEDESTRIAN_PHASES - 1, 1, True)
    return PhaseCycle(pedal_cycle_length(), PEDAL_PHASES, 0, False)


def phase_for_distance(kind: str, distance: float, size: tuple[float, float, float], moving: bool = True) -> int:
    """The pose of an actor that has travelled ``distance`` metres, so that a sequence cycles its poses.

    Pedestrians: walking poses 1..8 over a gait cycle that fits the box (the feet do not slide),
    or the standing pose 0 when ``moving`` is False. Bicycles: crank positions 0..7 over one
    crank revolution (they stop turning when not moving). Kinds without poses: 0.
    """
    if not math.isfinite(distance):
        raise ValueError(f"{kind}: distance must be a finite number of metres, got {distance!r}")
    return int(phase_cycle(kind, size).phases(np.array([distance]), np.array([moving]))[0])


class AssetLibrary:
    """A cache of assets keyed by (kind, size rounded to ``size_quantum``, variant, phase).

    Assets are built at the *rounded* size and report it in ``Asset.size``: label boxes should be
    written with that size (it differs from the request by at most ``size_quantum / 2``). The
    cache is thread-safe; repeated requests return the very same object.
    """

    def __init__(self, size_quantum: float = 1e-3, cache_dir: str | Path | None = None) -> None:
        """cache_dir: where built assets are kept across processes (simlidar.assets.store); None: in memory only."""
        if not (math.isfinite(size_quantum) and size_quantum > 0):
            raise ValueError(f"size_quantum must be a positive number of metres, got {size_quantum!r}")
        self.size_quantum = float(size_quantum)
        self._assets: dict[tuple, Asset] = {}
        self._lock = threading.Lock()
        self._store = None
        if cache_dir is not None:
            self._store = AssetStore(cache_dir)

    def get(self, kind: str, length: float, width: float, height: float, variant: int = 0, phase: int = 0) -> Asset:
        """The cached asset for this request, built on first use."""
        spec = _spec(kind)
        size = _check_size(kind, length, width, height)
        steps = tuple(round(s / self.size_quantum) for s in size)
        if min(steps) < 1:
            raise ValueError(f"{kind}: size {size} rounds to zero at a quantum of {self.size_quantum} m")
        variant = _check_index(kind, "variant", variant, spec.variants, "")
        phase = _check_index(kind, "phase", phase, spec.phases, "" if spec.phases else " (this kind has no poses)")
        key = (kind, steps, variant, phase)
        with self._lock:
            asset = self._assets.get(key)
            if asset is None:
                asset = self._assets[key] = self._load_or_build(key)
        return asset

    def _load_or_build(self, key: tuple) -> Asset:
        kind, steps, variant, phase = key
        spec = _spec(kind)
        stored = self._store.get(key) if self._store is not None else None
        if stored is not None:
            name, size, mesh = stored
            return Asset(name, kind, spec.semantic, size, mesh, variant, phase if spec.phases else None)
        l, w, h = (n * self.size_quantum for n in steps)
        asset = make_asset(kind, l, w, h, variant, phase)
        if self._store is not None:
            self._store.put(key, asset.name, asset.size, asset.mesh)
        return asset

    def for_actor(
        self, actor_id: str, kind: str, length: float, width: float, height: float, phase: int = 0, salt: str = ""
    ) -> Asset:
        """The asset for a SUMO actor: its variant picked from its id by :func:`pick_variant`."""
        return self.get(kind, length, width, height, pick_variant(actor_id, kind, salt), phase)

    def __len__(self) -> int:
        return len(self._assets)

    def clear(self) -> None:
        with self._lock:
            self._assets.clear()
