"""What an event's numeric parameter may be swept over, as frozen records: a uniform range, a
normal (truncated to the parameter's valid values), a choice, a grid of values; and the valid
values themselves (:class:`ValidRange`), which the scenario parser checks every sweep against.

Each random kind samples one value from a generator (``sample(rng, valid)``); a grid is not
drawn (:func:`simlidar.episode.draws.draw_events` gives each episode its grid point). ``nominal``
is the value an event plays when nobody draws (an env made straight from the file): the middle
of a uniform range, a normal's mean, the first value of a choice or a grid.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from statistics import NormalDist
from typing import Literal

import numpy as np

__all__ = ["Choice", "Grid", "Normal", "Sweep", "SweptParam", "Uniform", "ValidRange"]


@dataclass(frozen=True)
class ValidRange:
    """The values a parameter may take: ``low`` (exclusive with ``low_open``) up to ``high``
    (exclusive with ``high_open``); None is unbounded."""

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def contains(self, x: float) -> bool:
        if self.low is not None and (x < self.low or (self.low_open and x == self.low)):
            return False
        return not (self.high is not None and (x > self.high or (self.high_open and x == self.high)))

    def describe(self) -> str:
        """``> 0``, ``>= 0 and < 15``: how an error states the valid values."""
        parts = []
        if self.low is not None:
            parts.append(f"{'>' if self.low_open else '>='} {self.low:g}")
        if self.high is not None:
            parts.append(f"{'<' if self.high_open else '<='} {self.high:g}")
        return " and ".join(parts) or "any number"


@dataclass(frozen=True)
class Uniform:
    """Uniform on [low, high), low < high."""

    low: float
    high: float

    kind: Literal["uniform"] = field(default="uniform", init=False)

    @property
    def nominal(self) -> float:
        return 0.5 * (self.low + self.high)

    def sample(self, rng: np.random.Generator, valid: ValidRange) -> float:
        return float(rng.uniform(self.low, self.high))


@dataclass(frozen=True)
class Normal:
    """Normal with ``mean`` and ``std`` > 0, truncated to the parameter's valid values."""

    mean: float
    std: float

    kind: Literal["normal"] = field(default="normal", init=False)

    @property
    def nominal(self) -> float:
        return self.mean

    def sample(self, rng: np.random.Generator, valid: ValidRange) -> float:
        # Inverse CDF of the truncated normal: one uniform draw per value, exactly the normal
        # restricted to the valid values (no rejection loop whose length depends on the draws).
        d = NormalDist(self.mean, self.std)
        lo = d.cdf(valid.low) if valid.low is not None else 0.0
        hi = d.cdf(valid.high) if valid.high is not None else 1.0
        u = lo + (hi - lo) * float(rng.random())
        x = d.inv_cdf(min(max(u, 1e-300), 1.0 - 1e-16))
        # a draw on an open bound (rounding of the CDF's ends) moves one float inside
        if valid.low is not None and x <= valid.low:
            x = valid.low if not valid.low_open else float(np.nextafter(valid.low, np.inf))
        if valid.high is not None and x >= valid.high:
            x = valid.high if not valid.high_open else float(np.nextafter(valid.high, -np.inf))
        return x


@dataclass(frozen=True)
class Choice:
    """One of ``values``, each as likely."""

    values: tuple[float, ...]

    kind: Literal["choice"] = field(default="choice", init=False)

    @property
    def nominal(self) -> float:
        return self.values[0]

    def sample(self, rng: np.random.Generator, valid: ValidRange) -> float:
        return self.values[int(rng.integers(len(self.values)))]


@dataclass(frozen=True)
class Grid:
    """A grid sweep's ``values``: not drawn, each episode takes the grid point of its index."""

    values: tuple[float, ...]

    kind: Literal["grid"] = field(default="grid", init=False)

    @property
    def nominal(self) -> float:
        return self.values[0]


Sweep = Uniform | Normal | Choice | Grid


@dataclass(frozen=True)
class SweptParam:
    """One swept parameter of an event: ``name`` as the file writes it inside the event (``gap_m``,
    ``at_m``, ``trigger.time_s``), what it is swept over, and its valid values."""

    name: str
    sweep: Sweep
    valid: ValidRange
