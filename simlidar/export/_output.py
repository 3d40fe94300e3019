"""An export's output directory: built beside its target, renamed into place only when whole."""

from __future__ import annotations

import contextlib
import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..io import atomic_directory

__all__ = ["ExportResult", "check_target", "output_dir", "write_json"]


def check_target(out: Path, source: Path, force: bool) -> None:
    """Refuse an --out that exists (unless ``force``) or that overlaps the dataset being read."""
    out_r, src_r = out.resolve(), source.resolve()
    if out_r == src_r or out_r.is_relative_to(src_r) or src_r.is_relative_to(out_r):
        raise InputError(f"--out {out} overlaps the dataset {source}: export elsewhere")
    if (out.exists() or out.is_symlink()) and not force:
        raise InputError(f"--out {out} exists; pass --force to replace it")


@contextlib.contextmanager
def output_dir(out: str | Path, source: str | Path, force: bool = False) -> Iterator[Path]:
    """Yield an empty temporary directory beside ``out``; on success it becomes ``out``
    (simlidar.io.atomic_directory: ``out`` as it was on any error, never half-written)."""
    out = Path(out)
    check_target(out, Path(source), force)
    out.parent.mkdir(parents=True, exist_ok=True)
    # the target is checked again at the end: it may have appeared meanwhile
    with atomic_directory(out, replace=force, before_commit=lambda: check_target(out, Path(source), force)) as tmp:
        yield tmp


@dataclass(frozen=True)
class ExportResult:
    """What an export wrote: its directory, frames, boxes and scenes (sequences)."""

    out: Path
    frames: int
    boxes: int
    scenes: int


def _dumps(value: object) -> str:
    if isinstance(value, list) and value and all(isinstance(r, dict) for r in value):
        return "[\n" + ",\n".join(json.dumps(r, ensure_ascii=False) for r in value) + "\n]"
    return json.dumps(value, ensure_ascii=False)


def write_json(path: Path, value: object) -> None:
    """JSON with one record per line (lists of records, at the top or one level down): diffable, and
    fast (json's C encoder runs per record; a pretty-printing ``indent`` would make it pure Python)."""
    if isinstance(value, dict):
        text = "{\n" + ",\n".join(f"{json.dumps(k)}: {_dumps(v)}" for k, v in value.items()) + "\n}\n"
    else:
        text = _dumps(value) + "\n"
    path.write_text(text, encoding="utf-8")
