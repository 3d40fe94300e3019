"""``KEY=VALUE`` settings on a configuration: ``mvfusenet train --set loss.smooth_l1_beta=0.111,1,1``.

A key is a dotted path through the configuration's dataclasses (``loss.box_weight``,
``decode.score_threshold``, ``trajectory.horizon``, ``num_sweeps``); the value is read as the field's
present value's type: a number, ``true``/``false``, a string, or a comma-separated list for a
per-class tuple (a number field given a list becomes a tuple, where the field allows one). The
changed configuration is validated as any other, so every error names the key.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

from simlidar.errors import InputError

from .config import MVFuseNetConfig

__all__ = ["apply_overrides", "parse_assignment"]


def parse_assignment(text: str) -> tuple[str, str]:
    """``"a.b=v"`` -> ``("a.b", "v")``; an InputError for text without a key or an ``=``."""
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise InputError(f"--set {text!r}: expected KEY=VALUE (for example loss.box_weight=0.5)")
    return key.strip(), value.strip()


def apply_overrides(config: MVFuseNetConfig, assignments: Sequence[str]) -> MVFuseNetConfig:
    """``config`` with each ``KEY=VALUE`` of ``assignments`` applied in order (the last of a key wins)."""
    for text in assignments:
        key, value = parse_assignment(text)
        try:
            config = _replace(config, key.split("."), value, key)
        except InputError:
            raise
        except ValueError as exc:  # a field's own check (__post_init__)
            raise InputError(f"--set {key}: {exc}") from None
    return config


def _replace(node: Any, path: list[str], value: str, key: str) -> Any:
    names = [f.name for f in dataclasses.fields(node)]
    head = path[0]
    if head not in names:
        raise InputError(f"--set {key}: unknown key {head!r}; known here: {', '.join(names)}")
    current = getattr(node, head)
    if len(path) > 1:
        if not dataclasses.is_dataclass(current):
            raise InputError(f"--set {key}: {head!r} is a value, not a table")
        return dataclasses.replace(node, **{head: _replace(current, path[1:], value, key)})
    if dataclasses.is_dataclass(current):
        inner = ", ".join(f"{head}.{f.name}" for f in dataclasses.fields(current))
        raise InputError(f"--set {key}: {head!r} is a table; set one of its keys: {inner}")
    return dataclasses.replace(node, **{head: _parse(value, current, key)})


def _parse(text: str, like: Any, key: str) -> Any:
    """``text`` as a value of ``like``'s type (a tuple: comma-separated, each as its first element)."""
    if isinstance(like, tuple):
        if not like:
            raise InputError(f"--set {key}: an empty list's element type is unknown")
        return tuple(_scalar(part, like[0], key) for part in text.split(","))
    if "," in text and isinstance(like, int | float) and not isinstance(like, bool):
        return tuple(_scalar(part, like, key) for part in text.split(","))  # a per-class list
    return _scalar(text, like, key)


def _scalar(text: str, like: Any, key: str) -> Any:
    text = text.strip()
    kind = type(like).__name__
    if isinstance(like, bool):
        if text.lower() not in ("true", "false"):
            raise InputError(f"--set {key}: expected true or false, got {text!r}")
        return text.lower() == "true"
    try:
        if isinstance(like, int):
            return int(text)
        if isinstance(like, float):
            return float(text)
    except ValueError:
        raise InputError(f"--set {key}: expected a{'n' if kind == 'int' else ''} {kind}, got {text!r}") from None
    if isinstance(like, str):
        return text
    raise InputError(f"--set {key}: a {kind} cannot be set from the command line")
