"""Actor meshes: cars, trucks, buses, motorcycles and bicycles with riders, pedestrians.

Each asset is built once, in the actor's own frame (origin at the box centre, +x the heading),
sized exactly to the SUMO vType's or person's length, width and height, with every face labelled
with the actor's class and a material reflectivity. ``docs/assets.md`` describes the kinds,
their variants and poses, the sizing rules and the reflectivities.
"""

from .kinds import GUI_SHAPE_KINDS, VCLASS_KINDS, kind_for_vclass, kind_for_vtype, stable_index
from .library import (
    KINDS,
    Asset,
    AssetLibrary,
    KindSpec,
    PhaseCycle,
    make_asset,
    num_phases,
    num_variants,
    phase_cycle,
    phase_for_distance,
    pick_variant,
)

__all__ = [
    "GUI_SHAPE_KINDS",
    "KINDS",
    "VCLASS_KINDS",
    "Asset",
    "AssetLibrary",
    "KindSpec",
    "PhaseCycle",
    "kind_for_vclass",
    "kind_for_vtype",
    "make_asset",
    "num_phases",
    "num_variants",
    "phase_cycle",
    "phase_for_distance",
    "pick_variant",
    "stable_index",
]
