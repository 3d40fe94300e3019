"""Swept event parameters: distributions and grids in place of numbers, and the draws that turn
a scenario's events into plain numbers for one episode.

A scenario file may give an event's numeric parameter as ``{ uniform = [low, high] }``,
``{ normal = [mean, std] }``, ``{ choice = [a, b, ...] }`` or a plain list ``[a, b, ...]`` (a grid
sweep). The parsed event keeps them in :attr:`ScriptedEvent.swept` (its ``params`` hold each one's
nominal value); :func:`draw_events` gives an episode its concrete events:

- **Random draws** (uniform, normal, choice) come from a stream of their own per episode seed and
  parameter key, ``numpy.random.default_rng([seed, crc32(key)])`` with keys such as
  ``events[0].gap_m``: the same seed draws the same values, and adding or removing a parameter
  leaves every other parameter's draws alone.
- **A normal** is truncated to the parameter's valid values (exactly, by inverting the CDF of
  the normal restricted to them), so ``speed_mps = { normal = [8, 1.5] }`` never draws a speed <= 0;
  its mean must be valid. A uniform's range and every value of a choice or grid must be valid.
- **Grid points** go to episodes in order: the grid is the cartesian product of every listed
  parameter of the scenario, events in file order and within an event its keys in file order,
  the last varying fastest (as ``itertools.product``); episode ``k`` gets point ``k mod size``.

Pure: numpy and :mod:`statistics` only.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, replace

import numpy as np

from .distributions import Grid
from .events import ScriptedEvent

__all__ = [
    "DrawnEvents",
    "draw_events",
    "grid_shape",
    "grid_size",
    "param_stream",
    "swept_keys",
]


@dataclass(frozen=True)
class DrawnEvents:
    """An episode's events with plain numbers (``swept`` empty) and the values drawn, as
    (key, value) in the order of :func:`swept_keys`."""

    events: tuple[ScriptedEvent, ...]
    values: tuple[tuple[str, float], ...]


def _key(i: int, name: str) -> str:
    return f"events[{i}].{name}"


def swept_keys(events: tuple[ScriptedEvent, ...]) -> tuple[str, ...]:
    """Every swept parameter's key (``events[0].gap_m``), events in order, each event's in file order."""
    return tuple(_key(i, p.name) for i, e in enumerate(events) for p in e.swept)


def grid_shape(events: tuple[ScriptedEvent, ...]) -> tuple[int, ...]:
    """The number of values of each grid-swept parameter, in grid order (the last varies fastest)."""
    return tuple(len(p.sweep.values) for e in events for p in e.swept if isinstance(p.sweep, Grid))


def grid_size(events: tuple[ScriptedEvent, ...]) -> int:
    """Points of the events' grid sweep: the product of :func:`grid_shape` (1 without a grid)."""
    return math.prod(grid_shape(events))


def param_stream(seed: int, key: str) -> np.random.Generator:
    """The random stream of one parameter in the episode of ``seed`` (>= 0)."""
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"an episode seed must be an integer >= 0, got {seed!r}")
    return np.random.default_rng([int(seed), zlib.crc32(key.encode())])


def _with_value(event: ScriptedEvent, name: str, value: float) -> ScriptedEvent:
    if name == "at_m":
        return replace(event, at_m=value)
    if name.startswith("trigger."):
        return replace(event, trigger=replace(event.trigger, value=value))
    return replace(event, params=replace(event.params, **{name: value}))


def draw_events(events: tuple[ScriptedEvent, ...], seed: int, point: int = 0) -> DrawnEvents:
    """The events of the episode of ``seed`` at grid point ``point`` (taken modulo the grid's size),
    every swept parameter replaced by its value. Events with nothing swept come back as they are
    (the very tuple, when none is swept)."""
    if not any(e.swept for e in events):
        return DrawnEvents(events, ())
    shape = grid_shape(events)
    index = iter(np.unravel_index(point % math.prod(shape), shape) if shape else ())
    out, values = [], []
    for i, event in enumerate(events):
        for p in event.swept:
            if isinstance(p.sweep, Grid):
                v = p.sweep.values[int(next(index))]
            else:
                v = p.sweep.sample(param_stream(seed, _key(i, p.name)), p.valid)
            event = _with_value(event, p.name, float(v))
            values.append((_key(i, p.name), float(v)))
        out.append(replace(event, swept=()))
    return DrawnEvents(tuple(out), tuple(values))
