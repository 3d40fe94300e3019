"""generate_on_ray: connect, prepare the output, run the missing sequences as tasks, write the manifest."""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from pathlib import Path

from ..generate import GenerationPlan, software_versions
from ._cluster import import_ray, ray_session
from ._common import SequenceDone
from ._output import open_output
from ._progress import Shown, Tracker
from ._task import run_sequence_task

MAX_RETRIES = 3  # Ray re-runs a task whose worker process or node died this many times itself
MAX_ATTEMPTS = 3  # runs of a sequence whose task raised, before the run gives up on that sequence
POLL_S = 0.5


class SequencesFailed(RuntimeError):
    """Some sequences could not be generated; the finished ones are kept, no manifest is written."""

    def __init__(self, out: str, failures: dict[int, str], kept: int):
        self.failures = failures
        lines = "\n".join(f"  sequence {i}: {why}" for i, why in sorted(failures.items()))
        super().__init__(
            f"{out}: sequence(s) {', '.join(map(str, sorted(failures)))} failed:\n{lines}\n"
            f"{kept} finished sequence(s) are kept and no manifest was written: run the same command again "
            "to resume"
        )


def generate_on_ray(
    out: str | Path,
    plan: GenerationPlan,
    address: str | None = None,
    cache_dir: Path | None = None,
    progress: Callable[[int], None] | None = None,
    *,
    num_cpus: int | None = None,
    storage_options: dict | None = None,
    validate: bool = True,
    connect_timeout: float = 5.0,
) -> dict:
    """Write (or finish) the dataset of ``plan`` at ``out`` with Ray; returns the manifest.

    ``address``: None starts a local Ray (of ``num_cpus`` CPUs; default all), else the cluster to
    join (``HOST:PORT``, ``ray://HOST:PORT``, ``auto``); in a process that has called ray.init
    already, that Ray is used (and left running). An unreachable address fails within
    ``connect_timeout`` seconds, before anything is written. ``out``: a directory every worker
    sees, or an fsspec URL (``storage_options`` go to fsspec, on the driver and every worker).
    ``cache_dir``: the world cache, a path on the workers. ``progress(n)`` is told of frames done.
    ``validate``: at a directory, run simlidar.dataset.validate on the result (at a URL every
    file's presence and size are checked).

    A task whose worker dies is re-run by Ray (MAX_RETRIES); one that raises is re-run here, up to
    MAX_ATTEMPTS runs; a sequence that fails for good ends the run with SequencesFailed, after the
    others have finished (kept: the same call again resumes).
    """
    ray = import_ray()
    output = open_output(out, plan, storage_options)
    if cache_dir is not None:
        cache_dir = Path(cache_dir).absolute()
    report = progress or (lambda n: None)
    shown = Shown(report)
    with ray_session(ray, address, num_cpus, connect_timeout):
        manifest = output.prepare(plan)
        if manifest is not None:
            report(plan.frames)
            return manifest
        done = output.finished(plan)
        for index, seq in done.items():
            shown.update(index, seq.frames)
        todo = [s.index for s in plan.sequences if s.index not in done]
        failures = _run(ray, plan, output, todo, cache_dir, shown, done) if todo else {}
    if failures:
        raise SequencesFailed(str(out), failures, kept=len(done))
    return output.finish(plan, done, validate)


def _run(ray, plan, output, todo: list[int], cache_dir, shown: Shown, done: dict[int, SequenceDone]) -> dict[int, str]:
    """Run sequences ``todo`` to the end; fills ``done``, returns why each failed one failed."""
    task = ray.remote(num_cpus=1, max_calls=1, max_retries=MAX_RETRIES)(run_sequence_task)
    tracker = ray.remote(num_cpus=0)(Tracker).remote()
    plan_ref = ray.put(plan)
    software = software_versions()  # the driver's, as the manifest records them
    errors: dict[int, list[str]] = {i: [] for i in todo}
    failures: dict[int, str] = {}
    pending = {}

    def submit(index: int) -> None:
        pending[task.remote(plan_ref, output, index, cache_dir, software, tracker)] = index

    polling = True

    def poll() -> dict[int, int]:
        nonlocal polling
        if not polling:
            return {}
        try:
            best, started = ray.get(tracker.snapshot.remote(), timeout=10)
        except ray.exceptions.RayError:  # progress is a nicety: without the tracker, count finished sequences
            polling = False  # (tasks keep the handle: their reports are fire and forget, to a slow or dead actor)
            return {}
        shown.update_all(best)
        return started

    for index in todo:
        submit(index)
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=POLL_S)
            started = poll()
            for ref in ready:
                index = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayTaskError as exc:  # the task raised: worth another run or two
                    errors[index].append(_why(exc))
                    if len(errors[index]) < MAX_ATTEMPTS:
                        submit(index)
                    else:
                        failures[index] = f"failed {MAX_ATTEMPTS} times; last: {errors[index][-1]}"
                except ray.exceptions.RayError as exc:  # its worker or node died, Ray's retries included
                    runs = started.get(index, MAX_RETRIES + 1)
                    failures[index] = f"its worker died; {runs} run(s) in all ({type(exc).__name__})"
                else:
                    done[index] = result
                    shown.update(index, result.frames)
    finally:
        for ref in pending:  # interrupted: stop the rest (what they wrote stays resumable)
            with contextlib.suppress(Exception):  # cleanup goes on whatever one of them says
                ray.cancel(ref, force=True)
        with contextlib.suppress(Exception):
            ray.kill(tracker)
    return failures


def _why(exc) -> str:
    """One line for a task's exception (the traceback is in the worker's log)."""
    cause = getattr(exc, "cause", None)
    if cause is not None:
        return f"{type(cause).__name__}: {cause}"
    lines = str(exc).strip().splitlines()
    return lines[-1] if lines else type(exc).__name__
