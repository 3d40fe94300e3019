"""The scenarios shipped with simlidar, found by name, and the sensor presets a scenario may name.

The shipped scenario files live in the repository's ``scenarios/`` directory, which the package
reaches as ``simlidar/scenarios`` (a symbolic link in the source tree, copied as package data
when the package is built), so the same lookup works from a checkout, an editable install and a
regular install.
"""

from __future__ import annotations

from pathlib import Path

from ..sensor import known_presets
from .records import ScenarioError

__all__ = [
    "DEFAULT_SCENARIO",
    "SUITE_PREFIX",
    "known_sensor_presets",
    "scenario_file",
    "scenario_path",
    "shipped_scenarios",
    "suite_scenarios",
]

DEFAULT_SCENARIO = "urban-grid"
SUITE_PREFIX = "suite/"

# simlidar/scenarios, beside this package; resolved through the link in a checkout.
_SCENARIO_DIR = (Path(__file__).parents[1] / "scenarios").resolve()


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped with simlidar (``load(name)`` reads one)."""
    return sorted(p.stem for p in _SCENARIO_DIR.glob("*.toml"))


def suite_scenarios() -> list[str]:
    """Names of the closed-loop suite's scenarios (``scenarios/suite/*.toml``): ``suite/<name>``."""
    return sorted(SUITE_PREFIX + p.stem for p in (_SCENARIO_DIR / "suite").glob("*.toml"))


def scenario_path(name: str) -> Path:
    """The file of a shipped scenario."""
    path = _SCENARIO_DIR / f"{name}.toml"
    if not path.is_file():
        known = ", ".join(shipped_scenarios() + suite_scenarios()) or "none found"
        raise ScenarioError(f"unknown scenario '{name}' (shipped: {known})")
    return path


def scenario_file(path_or_name: str | Path | None) -> Path:
    """The file ``load`` reads: the default scenario's for None, a shipped one's for a name, else the
    path as given (a :class:`~pathlib.Path`, or text with a "/" or ending in ``.toml``)."""
    if path_or_name is None:
        return scenario_path(DEFAULT_SCENARIO)
    text = str(path_or_name)
    named = text.startswith(SUITE_PREFIX) and not text.endswith(".toml")
    looks_like_path = isinstance(path_or_name, Path) or text.endswith(".toml") or ("/" in text and not named)
    return Path(text) if looks_like_path else scenario_path(text)


def known_sensor_presets() -> set[str]:
    """Names of the sensor presets shipped with simlidar.sensor (files ``presets/*.toml``)."""
    return set(known_presets())
