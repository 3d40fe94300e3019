"""A dataset directory's life around its sequences: made ready for a plan (or found finished, or
refused), and closed with its manifest once every sequence is done."""

from __future__ import annotations

import json
from pathlib import Path

from ..dataset.format import FORMAT_NAME, FORMAT_VERSION, MANIFEST
from ..io import atomic_write, sha256_file
from .plan import GenerationError, GenerationPlan

__all__ = ["SEQUENCE_DONE", "finish_dataset", "manifest_for", "prepare_output", "write_json"]

SEQUENCE_DONE = "sequence.json"  # a sequence directory's marker that all its files are written


def write_json(path: Path, data) -> None:
    """``data`` as sorted, indented JSON, written whole or not at all."""
    with atomic_write(path) as f:
        f.write((json.dumps(data, indent=2, sort_keys=True) + "\n").encode())


def prepare_output(out: Path, plan: GenerationPlan) -> dict | None:
    """Make ``out`` ready for ``plan``'s sequences: the finished manifest if it is done already, else None.

    An empty or missing ``out`` gets ``plan.json`` and ``scenario.toml``; one that holds this same
    run unfinished is resumed; one that holds anything else is refused (GenerationError).
    """
    out = Path(out)
    manifest_path = out / MANIFEST
    wanted = plan.as_dict()
    if out.exists() and any(out.iterdir()):
        done = _read_json(manifest_path) if manifest_path.is_file() else _read_json(out / "plan.json")
        if done is None:
            raise GenerationError(f"{out} is not empty and holds no simlidar dataset: choose another --out")
        if done.get("format") == FORMAT_NAME and done.get("version") != FORMAT_VERSION:
            raise GenerationError(
                f"{out} holds a format-v{done.get('version')} dataset of an earlier simlidar: it reads as it is "
                f"(simlidar.dataset.open), but this release writes v{FORMAT_VERSION} and cannot resume or extend it; "
                "use another --out"
            )
        mine = {k: v for k, v in done.items() if k not in _WRITTEN_KEYS}
        if mine != wanted:
            diff = sorted(k for k in set(mine) | set(wanted) if mine.get(k) != wanted.get(k))
            raise GenerationError(
                f"{out} holds a different dataset (differs in: {', '.join(diff)}): use another --out, or remove it"
            )
        if done.get("complete"):
            return done
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "plan.json", wanted)
    scenario_file = out / "scenario.toml"
    if not scenario_file.is_file():
        with atomic_write(scenario_file) as f:
            f.write(plan.scenario_text.encode())
    return None


_WRITTEN_KEYS = ("files", "complete", "frames_written")  # what the manifest adds to the plan


def manifest_for(plan: GenerationPlan, frames_written: list[int], files: dict[str, str]) -> dict:
    """The finished dataset's manifest: the plan, the frames each sequence has, every file's sha256."""
    manifest = dict(plan.as_dict())
    manifest["frames_written"] = list(frames_written)  # per sequence: fewer than planned where the ego left
    manifest["files"] = dict(sorted(files.items()))
    manifest["complete"] = True
    return manifest


def finish_dataset(out: Path, plan: GenerationPlan) -> dict:
    """Write the manifest once every sequence of ``plan`` is done in ``out``; returns it."""
    files = {}
    frames = []
    for seq in plan.sequences:
        seq_dir = out / seq.directory
        frames.append(_read_json(seq_dir / SEQUENCE_DONE)["frames"])
        for path in sorted(p for p in seq_dir.rglob("*") if p.is_file() and p.name != SEQUENCE_DONE):
            files[path.relative_to(out).as_posix()] = sha256_file(path)
    files["scenario.toml"] = sha256_file(out / "scenario.toml")
    manifest = manifest_for(plan, frames, files)
    write_json(out / MANIFEST, manifest)
    (out / "plan.json").unlink(missing_ok=True)
    for seq in plan.sequences:
        (out / seq.directory / SEQUENCE_DONE).unlink(missing_ok=True)
    return manifest


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None
