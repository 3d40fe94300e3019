"""Reading an event parameter that may be swept: a number, or in its place a distribution
(``{ uniform = [low, high] }``, ``{ normal = [mean, std] }``, ``{ choice = [...] }``) or a grid (a
plain list), checked against the parameter's valid values before anything runs.

Every error names the file and the dotted key (``events[0].gap_m.uniform``): an unknown kind, a
range reversed, a std <= 0, a range, mean or value outside the valid values (a gap of
``uniform = [-2, 5]``). The records are :mod:`simlidar.episode.distributions`'.
"""

from __future__ import annotations

import math
from typing import Any

from ..episode.distributions import Choice, Grid, Normal, Sweep, SweptParam, Uniform, ValidRange
from .records import ScenarioError
from .table import Table

__all__ = ["swept_number"]

_SWEEP_KINDS = ("uniform", "normal", "choice")
_SWEEP_FORMS = "a number, a list of numbers (a grid sweep) or a table with one of uniform, normal, choice"


def _is_number(v: Any) -> bool:
    return not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v)


def _sweep_values(t: Table, key: str, raw: Any, valid: ValidRange) -> tuple[float, ...]:
    """The values of a grid or a choice: a non-empty list, each valid."""
    if not isinstance(raw, list) or not raw:
        raise ScenarioError(f"{t.where}: {key}: expected a non-empty list of numbers, got {raw!r}")
    for j, v in enumerate(raw):
        if not _is_number(v) or not valid.contains(v):
            raise ScenarioError(f"{t.where}: {key}[{j}]: expected a finite number {valid.describe()}, got {v!r}")
    return tuple(float(v) for v in raw)


def _sweep(t: Table, name: str, valid: ValidRange) -> Sweep:
    """The distribution or grid given for ``name``, checked against the parameter's valid values."""
    raw, key = t.raw(name), t.key(name)
    if isinstance(raw, list):
        return Grid(_sweep_values(t, key, raw, valid))
    if len(raw) != 1 or next(iter(raw)) not in _SWEEP_KINDS:
        raise ScenarioError(f"{t.where}: {key}: expected {_SWEEP_FORMS}, got {raw!r}")
    kind, spec = next(iter(raw.items()))
    key = f"{key}.{kind}"
    if kind == "choice":
        return Choice(_sweep_values(t, key, spec, valid))
    form = "[low, high]" if kind == "uniform" else "[mean, std]"
    if not (isinstance(spec, list) and len(spec) == 2 and all(_is_number(v) for v in spec)):
        raise ScenarioError(f"{t.where}: {key}: expected {form}, two finite numbers, got {spec!r}")
    a, b = float(spec[0]), float(spec[1])
    if kind == "uniform":
        if not a < b:
            raise ScenarioError(f"{t.where}: {key}: expected [low, high] with low < high, got {spec!r}")
        if not (valid.contains(a) and valid.contains(b)):
            raise ScenarioError(
                f"{t.where}: {key}: expected a range inside {name}'s valid values ({valid.describe()}), got {spec!r}"
            )
        return Uniform(a, b)
    if not b > 0:
        raise ScenarioError(f"{t.where}: {key}: expected [mean, std] with std > 0, got {spec!r}")
    if not valid.contains(a):
        raise ScenarioError(
            f"{t.where}: {key}: expected a mean {valid.describe()} (draws are truncated to {name}'s valid values), "
            f"got {spec!r}"
        )
    return Normal(a, b)


def swept_number(
    t: Table, name: str, default: float | None, valid: ValidRange, swept: list[SweptParam], prefix: str = ""
) -> float:
    """An event's numeric parameter: its number, or, when swept, its nominal value (the sweep goes
    to ``swept``). ``valid``'s lower bound is also the plain number's minimum."""
    if isinstance(t.data.get(name), dict | list):
        sweep = _sweep(t, name, valid)
        swept.append(SweptParam(prefix + name, sweep, valid))
        return sweep.nominal
    return t.number(name, default, minimum=valid.low, strict=valid.low_open)
