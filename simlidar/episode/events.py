"""Scripted events of a closed-loop scenario (its ``[[events]]``): what happens, when, and where.

An event fires once, when its :class:`Trigger` is met: at a time into the episode, or when the
ego comes within a distance of the event's place. Places are metres along the ego's route from
its start (``at_m``). What each kind does is set by its parameters, one frozen dataclass per
kind; the environment that plays them out reads them from :attr:`ScriptedEvent.params`.

A numeric parameter may be swept (a distribution or a grid, :mod:`.distributions`): the event then
lists it in :attr:`ScriptedEvent.swept` and its ``params`` hold the nominal value, until
:func:`simlidar.episode.draws.draw_events` gives an episode its own numbers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from .distributions import SweptParam

__all__ = [
    "EVENT_KINDS",
    "UNPLACED_WHEN_TIMED",
    "BrakingLead",
    "CutIn",
    "EventParams",
    "OncomingVehicle",
    "PedestrianCrossing",
    "RedLightRunner",
    "ScriptedEvent",
    "ScriptedEventKind",
    "Side",
    "StoppedVehicle",
    "Trigger",
]

ScriptedEventKind = Literal[
    "cut-in", "pedestrian-crossing", "stopped-vehicle", "red-light-runner", "braking-lead", "oncoming-vehicle"
]
EVENT_KINDS: tuple[ScriptedEventKind, ...] = (
    "cut-in", "pedestrian-crossing", "stopped-vehicle", "red-light-runner", "braking-lead", "oncoming-vehicle"
)  # fmt: skip
# Kinds that, triggered by time, happen wherever the ego is then (no ``at_m``)
UNPLACED_WHEN_TIMED: frozenset[ScriptedEventKind] = frozenset({"cut-in", "braking-lead"})
Side = Literal["left", "right"]


@dataclass(frozen=True)
class Trigger:
    """``kind == "time"``: ``value`` s into the episode (0 = its first step).
    ``kind == "distance"``: when the ego is within ``value`` m (along its route) of the event's
    place ``at_m``."""

    kind: Literal["time", "distance"]
    value: float


@dataclass(frozen=True)
class CutIn:
    """A vehicle from the lane on ``side`` of the ego's lane changes into it, landing ``gap_m``
    ahead of the ego's front at ``speed_mps``."""

    gap_m: float = 10.0
    speed_mps: float = 8.0
    side: Side = "left"
    vtype: str = "car"

    kind: Literal["cut-in"] = field(default="cut-in", init=False)


@dataclass(frozen=True)
class PedestrianCrossing:
    """A pedestrian steps off the kerb on ``side`` of the road, ``offset_m`` from the centre of
    the ego's lane, and crosses the ego's path at ``speed_mps``; with ``occluder`` a parked
    vehicle at the kerb hides them until they step out."""

    offset_m: float = 3.5
    speed_mps: float = 1.4
    occluder: bool = False
    side: Side = "right"

    kind: Literal["pedestrian-crossing"] = field(default="pedestrian-crossing", init=False)


@dataclass(frozen=True)
class StoppedVehicle:
    """A vehicle of fine type ``vtype`` stands still in the ego's lane at the event's place."""

    vtype: str = "car"

    kind: Literal["stopped-vehicle"] = field(default="stopped-vehicle", init=False)


@dataclass(frozen=True)
class RedLightRunner:
    """A vehicle coming from ``side`` crosses the ego's path at the event's place at
    ``speed_mps`` without stopping, whatever its signal says."""

    speed_mps: float = 12.0
    vtype: str = "car"
    side: Side = "left"

    kind: Literal["red-light-runner"] = field(default="red-light-runner", init=False)


@dataclass(frozen=True)
class BrakingLead:
    """A vehicle appears in the ego's lane ``gap_m`` ahead of the ego's front, at the ego's speed,
    follows the route and, ``brake_after_s`` s later, brakes at ``decel_mps2`` to a stop."""

    gap_m: float = 12.0
    decel_mps2: float = 6.0
    brake_after_s: float = 2.0
    vtype: str = "car"

    kind: Literal["braking-lead"] = field(default="braking-lead", init=False)


@dataclass(frozen=True)
class OncomingVehicle:
    """A vehicle in the oncoming lane (one lane width to the left of the ego's: right-hand traffic,
    as the generated networks drive) drives towards the ego at ``speed_mps``, straight along the
    reverse of the route's heading at the event's place, timed to pass it ``delay_s`` s after the
    ego would reach it at the ego's speed when the event fired (negative: before)."""

    speed_mps: float = 10.0
    delay_s: float = 0.0
    vtype: str = "car"

    kind: Literal["oncoming-vehicle"] = field(default="oncoming-vehicle", init=False)


EventParams = CutIn | PedestrianCrossing | StoppedVehicle | RedLightRunner | BrakingLead | OncomingVehicle


@dataclass(frozen=True)
class ScriptedEvent:
    """One scripted event. ``at_m`` (m along the ego's route from its start) is where it
    happens; it is None only for a time-triggered cut-in or braking lead, which happens wherever
    the ego is.
    ``swept``: the parameters given as a distribution or a grid, in file order (empty once drawn);
    ``at_m``, ``trigger.value`` and ``params`` hold their nominal values meanwhile."""

    trigger: Trigger
    params: EventParams
    at_m: float | None = None
    swept: tuple[SweptParam, ...] = ()

    @property
    def kind(self) -> ScriptedEventKind:
        return self.params.kind
