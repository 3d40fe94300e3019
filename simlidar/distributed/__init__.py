"""`simlidar generate --ray`: a dataset's sequences as Ray tasks, on a local Ray or a cluster (docs/distributed.md).

Each sequence is one task in a fresh worker process (libsumo runs one simulation per process); its
seed comes from the plan, so the files are byte for byte what :func:`simlidar.generate.generate`
writes, whatever the number of workers. Output goes to a local (or shared) directory, written in
place, or to an fsspec URL (``s3://bucket/prefix``, ``file:///...``): a task then generates its
sequence in a staging directory on its worker and copies the files up. Ray and fsspec are the
``[distributed]`` extra; they are imported only when a run starts. ``import_ray`` and ``ray_session``
also serve ``simlidar closed-loop --ray`` (simlidar.closedloop.on_ray).
"""

from __future__ import annotations

from ._cluster import import_ray, ray_session
from ._driver import MAX_ATTEMPTS, MAX_RETRIES, SequencesFailed, generate_on_ray

__all__ = ["MAX_ATTEMPTS", "MAX_RETRIES", "SequencesFailed", "generate_on_ray", "import_ray", "ray_session"]
