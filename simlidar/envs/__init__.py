"""The SUMO + LiDAR world as Gymnasium environments (``import simlidar.envs`` registers them).

Ids, in the ``simlidar/`` namespace, one pair per shipped scenario: ``simlidar/<Name>-v0`` with
continuous control (acceleration, steering) and ``simlidar/<Name>Meta-v0`` with SUMO-executed
meta-actions. The default scenario (urban-grid) is ``simlidar/UrbanDrive-v0``; others are the
scenario's name in CamelCase (``dense-intersection`` -> ``simlidar/DenseIntersection-v0``).
:func:`env_ids` lists them; :func:`make_vector_env` runs several in subprocesses.
"""

from __future__ import annotations

from .drive import DriveEnv, EgoReadout, Reward
from .ego_control import BicycleLimits, BicycleState, KinematicBicycle, MetaAction
from .registry import env_id, env_ids, make_vector_env, register_all

__all__ = [
    "BicycleLimits",
    "BicycleState",
    "DriveEnv",
    "EgoReadout",
    "KinematicBicycle",
    "MetaAction",
    "Reward",
    "env_id",
    "env_ids",
    "make_vector_env",
    "register_all",
]

register_all()
