"""The TOML checker: one table at a time, typed getters whose errors name the file and the dotted
key, and a check that no key went unread, so that a typo is an error rather than a silent default.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Collection
from pathlib import Path
from typing import Any

from .records import ScenarioError

__all__ = ["Table", "existing_file", "read_toml"]


class Table:
    """One TOML table being read: typed getters whose errors name the file and the dotted key;
    unknown keys are reported at the end (so a typo is an error, not a silent default)."""

    def __init__(self, data: Any, where: str, prefix: str) -> None:
        self.where, self.prefix = where, prefix
        if not isinstance(data, dict):
            raise ScenarioError(f"{where}: {prefix or 'the file'}: expected a table, got {data!r}")
        self.data = data
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def fail(self, name: str, expected: str, value: Any = None, *, show: bool = True) -> ScenarioError:
        got = f", got {value!r}" if show else ""
        return ScenarioError(f"{self.where}: {self.key(name)}: expected {expected}{got}")

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = None) -> Any:
        self.used.add(name)
        return self.data.get(name, default)

    def required(self, name: str) -> Any:
        if name not in self.data:
            raise ScenarioError(f"{self.where}: missing required key '{self.key(name)}'")
        return self.raw(name)

    def number(
        self, name: str, default: float | None = None, *, minimum: float | None = None, strict: bool = False
    ) -> float:
        """A finite number (int or float, never a bool); ``strict`` makes the minimum exclusive.
        Without a default the key is required."""
        value = self.required(name) if default is None else self.raw(name, default)
        bound = "" if minimum is None else f" {'>' if strict else '>='} {minimum:g}"
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(name, f"a finite number{bound}", value)
        if minimum is not None and (value < minimum or (strict and value == minimum)):
            raise self.fail(name, f"a number{bound}", value)
        return float(value)

    def integer(
        self, name: str, default: int | None = None, *, minimum: int | None = None, maximum: int | None = None
    ) -> int:
        value = self.required(name) if default is None else self.raw(name, default)
        bounds = (
            f" in [{minimum}, {maximum}]" if maximum is not None else (f" >= {minimum}" if minimum is not None else "")
        )
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(name, f"an integer{bounds}", value)
        if (minimum is not None and value < minimum) or (maximum is not None and value > maximum):
            raise self.fail(name, f"an integer{bounds}", value)
        return value

    def boolean(self, name: str, default: bool) -> bool:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise self.fail(name, "true or false", value)
        return value

    def string(self, name: str, default: str | None = None, *, choices: Collection[str] | None = None) -> str:
        value = self.required(name) if default is None else self.raw(name, default)
        if not isinstance(value, str):
            raise self.fail(name, "a string", value)
        if choices is not None and value not in choices:
            raise self.fail(name, f"one of {', '.join(map(repr, sorted(choices)))}", value)
        return value

    def table(self, name: str) -> Table:
        return Table(self.raw(name, {}), self.where, self.key(name))

    def triple(self, name: str) -> tuple[float, float, float] | None:
        value = self.raw(name)
        if value is None:
            return None
        ok = isinstance(value, list) and len(value) == 3
        ok = ok and all(not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v) for v in value)
        if not ok:
            raise self.fail(name, "a list of 3 finite numbers", value)
        return (float(value[0]), float(value[1]), float(value[2]))

    def finish(self, known: Collection[str] | None = None) -> None:
        """Reject keys that were never read (or are not in ``known``)."""
        allowed = self.used if known is None else set(known)
        unknown = sorted(set(self.data) - allowed)
        if unknown:
            listing = ", ".join(sorted(allowed)) or "none"
            raise ScenarioError(f"{self.where}: unknown key '{self.key(unknown[0])}' (known keys here: {listing})")


def existing_file(where: str, key: str, base: Path, value: Any, suffixes: tuple[str, ...]) -> Path:
    """The absolute path of the file ``value`` names (relative to ``base``), which must exist and end
    in one of ``suffixes``."""
    if not isinstance(value, str) or not value:
        raise ScenarioError(f"{where}: {key}: expected a file name (string), got {value!r}")
    path = (base / value).resolve()
    if not value.endswith(suffixes):
        raise ScenarioError(f"{where}: {key}: expected a file ending in {' or '.join(suffixes)}, got {value!r}")
    if not path.is_file():
        raise ScenarioError(f"{where}: {key}: file not found: {path}")
    return path


def read_toml(path: Path) -> dict[str, Any]:
    """The file's top-level table; a file that is missing, not UTF-8 or not TOML is a :class:`ScenarioError`."""
    if not path.is_file():
        raise ScenarioError(f"scenario file not found: {path}")
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not UTF-8 text: {exc}") from None
