"""One sequence as a Ray task, in its own worker process (Ray's ``max_calls=1``)."""

from __future__ import annotations

import socket
import uuid
from pathlib import Path

from ..errors import ExternalError
from ..generate import GenerationPlan, software_versions
from . import _faults
from ._common import SequenceDone
from ._output import Output
from ._progress import Sender


def run_sequence_task(
    plan: GenerationPlan,
    output: Output,
    index: int,
    cache_dir: Path | None,
    software: dict[str, str],
    tracker,
) -> SequenceDone:
    """Generate sequence ``index`` of ``plan`` into ``output``, reporting frames to ``tracker``."""
    tracker.started.remote(index)
    _faults.at_start(index)
    mine = software_versions()
    if mine != software:
        # Same plan, other library releases: other bytes than the manifest's software block claims.
        diff = ", ".join(f"{k} {mine.get(k)} (driver: {v})" for k, v in sorted(software.items()) if mine.get(k) != v)
        raise ExternalError(f"worker {socket.gethostname()} has other releases than the driver: {diff}")
    sender = Sender(tracker, index, uuid.uuid4().hex)
    per_shard = plan.frames_per_shard

    def report(n: int) -> None:
        sender(n)
        _faults.after_frames(index, sender.total, per_shard)

    try:
        return output.write_sequence(plan, index, cache_dir, report)
    finally:
        sender.flush()
