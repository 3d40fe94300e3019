"""What a closed-loop policy is: an action from each observation, with the mission given at reset."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from ..envs.ego_control import BicycleLimits
from ..envs.route import RoutePath
from ..sensor import LidarSpec
from ..world import MapLayers

__all__ = ["Mission", "Perceiving", "Policy"]


@dataclass(frozen=True)
class Mission:
    """What a policy knows before an episode: the route to follow (world frame), the ego's box
    length and width (m), its physical limits, the speed limit it should keep (m/s), and what a
    perception stack knows a priori: the HD map and its LiDAR's model."""

    route: RoutePath
    ego_length: float
    ego_width: float
    limits: BicycleLimits
    speed_limit: float
    map: MapLayers | None = None
    sensor: LidarSpec | None = None


@runtime_checkable
class Policy(Protocol):
    """``reset(mission)`` before each episode, then ``act(obs, info)`` -> a continuous action
    ``[acceleration m/s², steering rad]`` every step (``info`` is the env's, from the same step)."""

    name: str

    def reset(self, mission: Mission) -> None: ...

    def act(self, obs: dict[str, np.ndarray], info: dict[str, Any]) -> np.ndarray: ...


@runtime_checkable
class Perceiving(Protocol):
    """A policy that perceives with a model of its own (not ground truth) and can say how well, on a
    labelled dataset: what ``closed-loop --compare --perception`` sets against each policy's pass rate.

    ``check_perception(data)`` raises an :class:`~simlidar.errors.InputError` naming ``data`` when the
    policy's model cannot read it (called for every policy before anything runs);
    ``perception(data)`` returns headline figures by name, the one to plot first (for MVFuseNet:
    ``{"vehicle AP@0.5": 23.3, ...}``, AP in percent; NaN for a class the data does not hold).
    """

    def check_perception(self, data: Path) -> None: ...

    def perception(self, data: Path) -> dict[str, float]: ...
