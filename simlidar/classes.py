"""Semantic classes of LiDAR returns, shared by the engine, the datasets and the model."""

from __future__ import annotations

from enum import IntEnum

__all__ = ["ACTOR_CLASSES", "Semantic"]


class Semantic(IntEnum):
    """Per-point class id stored in ``Sweep.label`` (uint8). 0 means no return."""

    NONE = 0
    ROAD = 1
    SIDEWALK = 2
    CROSSING = 3
    KERB = 4
    TERRAIN = 5
    BUILDING = 6
    VEGETATION = 7
    POLE = 8
    OTHER = 9  # static geometry of no known class (e.g. a mesh given to `simlidar scan`)
    VEHICLE = 10
    PEDESTRIAN = 11
    BICYCLE = 12
    WEATHER = 13  # a return from the weather (fog, a rain drop, a snowflake): never an actor's
    EGO = 14  # a return from the ego vehicle's own body (kept only with ego_body = "keep"): never an actor's


# The classes an actor (a moving, tracked object) can have; the detector's classes.
ACTOR_CLASSES = (Semantic.VEHICLE, Semantic.PEDESTRIAN, Semantic.BICYCLE)
