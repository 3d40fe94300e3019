"""What both kinds of output share: a finished sequence's record, the error, JSON as generate writes it."""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ExternalError

Report = Callable[[int], None]
THREADS = 1  # one Ray CPU per task: the engine's ray casting stays on it


@dataclass(frozen=True)
class SequenceDone:
    """A finished sequence: its frame count and, at a URL, its files' sha256s and sizes."""

    index: int
    frames: int
    files: dict[str, str] = field(default_factory=dict)
    sizes: dict[str, int] = field(default_factory=dict)


class OutputFailed(ExternalError):
    """The sequences ran, but their files are not all where the manifest would say."""


def encode_json(data) -> bytes:
    return (json.dumps(data, indent=2, sort_keys=True) + "\n").encode()  # as generate._write_json


def read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def names(indices) -> str:
    return ", ".join(str(i) for i in sorted(indices))
