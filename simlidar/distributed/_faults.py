"""Test-only fault injection: lets the test suite kill or fail a sequence's task on purpose.

Nothing happens unless the workers' environment has ``$SIMLIDAR_RAY_FAULTS`` naming a directory
(the tests pass it to their Ray through ``runtime_env``). Files in it arm faults:

- ``seq-0001.kill``: the task of sequence 1 kills its own worker process (SIGKILL, as the kernel's
  OOM killer would) once it has written its first shard; the file is renamed to ``.killed`` first,
  so this happens once and the test can tell it did.
- ``seq-0001.fail``: every task of sequence 1 raises :class:`InjectedFault` as it starts, for as
  long as the file is there.
"""

from __future__ import annotations

import os
import signal
from pathlib import Path

from ..dataset.format import sequence_dir

ENV = "SIMLIDAR_RAY_FAULTS"


class InjectedFault(RuntimeError):
    """The failure a ``.fail`` file asked for."""


def _armed(index: int, kind: str) -> Path | None:
    root = os.environ.get(ENV)
    if not root:
        return None
    path = Path(root) / f"{sequence_dir(index)}.{kind}"
    return path if path.exists() else None


def at_start(index: int) -> None:
    if _armed(index, "fail") is not None:
        raise InjectedFault(f"sequence {index}: failure injected by ${ENV}")


def after_frames(index: int, frames_done: int, frames_per_shard: int) -> None:
    """Called as frames get done: past the first shard, a ``.kill`` file kills this process."""
    if frames_done <= frames_per_shard:
        return
    path = _armed(index, "kill")
    if path is None:
        return
    try:
        path.rename(path.with_suffix(".killed"))  # atomic: of two racing tasks one wins, and only once
    except FileNotFoundError:
        return
    os.kill(os.getpid(), signal.SIGKILL)
