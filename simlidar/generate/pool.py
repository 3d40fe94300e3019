"""``generate``: a plan's sequences in local worker processes, each running sequence after sequence."""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Callable
from pathlib import Path

from .output import finish_dataset, prepare_output
from .plan import GenerationPlan
from .sequence import run_sequence

__all__ = ["generate"]


def _worker(args) -> int:
    out, plan, index, threads, cache_dir, queue = args
    run_sequence(Path(out), plan, index, threads, cache_dir, lambda n: queue.put(n))
    return index


def generate(
    out: Path,
    plan: GenerationPlan,
    workers: int = 1,
    cache_dir: Path | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict:
    """Write (or finish) the dataset of ``plan`` in ``out``; returns the manifest.

    ``progress(n)`` is called as frames get done (including ones found done on disk). Each worker
    process takes the next sequence as it finishes one and keeps what it has loaded (simlidar.generate.sequence).
    """
    out = Path(out)
    report = progress or (lambda n: None)
    done = prepare_output(out, plan)
    if done is not None:
        report(plan.frames)
        return done
    workers = max(1, min(workers, len(plan.sequences)))
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    threads = max(1, cpus // workers)
    if workers == 1:
        for seq in plan.sequences:
            run_sequence(out, plan, seq.index, threads, cache_dir, report)
    else:
        ctx = mp.get_context("spawn")  # libsumo and thread pools do not survive fork
        with ctx.Manager() as manager:
            queue = manager.Queue()
            with ctx.Pool(workers) as pool:
                jobs = [(str(out), plan, s.index, threads, cache_dir, queue) for s in plan.sequences]
                pending = pool.map_async(_worker, jobs, chunksize=1)  # one at a time: the next goes to whoever is free
                while not pending.ready() or not queue.empty():
                    try:
                        report(queue.get(timeout=0.2))
                    except Exception:  # queue.Empty from the manager's proxy
                        pass
                pending.get()
    return finish_dataset(out, plan)
