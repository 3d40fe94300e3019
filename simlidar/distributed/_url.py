"""An fsspec URL: each sequence staged on its worker, then copied up, its marker last.

A URL cannot be written as a directory is (no rename, no append), so a task generates its
sequence in a staging directory on its worker, copies the files up and then writes the
sequence's ``sequence.json`` marker, with the files' sha256s and sizes: a marker at the URL
means the whole sequence is there, and the driver builds the manifest from the markers without
reading the files back.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ..dataset.format import MANIFEST
from ..generate import SEQUENCE_DONE, GenerationError, GenerationPlan, manifest_for, prepare_output, run_sequence
from ..io import sha256_file
from ._common import THREADS, OutputFailed, Report, SequenceDone, encode_json, names, read_json


@dataclass(frozen=True)
class UrlOutput:
    """An fsspec URL: an object store (s3://, gs://, ...) or file:// (the same protocol, for tests)."""

    url: str
    storage_options: dict
    staging_key: str  # names this run's staging directory on the workers

    def _fs(self):
        import fsspec

        fs, root = fsspec.core.url_to_fs(self.url, **self.storage_options)
        return fs, root.rstrip("/")

    # -- the driver's side ------------------------------------------------------------------------------

    def prepare(self, plan: GenerationPlan) -> dict | None:
        """prepare_output at a URL: the finished manifest, None once ready, or GenerationError.

        prepare_output itself judges a shadow directory holding the URL's manifest or plan, so its
        rules (and the bytes of plan.json) are the same as for a directory; what it writes there is
        copied up.
        """
        fs, root = self._fs()
        fs.invalidate_cache()
        if fs.isfile(root):
            raise GenerationError(f"--out {self.url} is a file, not a directory")
        entries = {n.rstrip("/").rpartition("/")[2] for n in fs.ls(root, detail=False)} if fs.isdir(root) else set()
        with tempfile.TemporaryDirectory() as tmp:
            shadow = Path(tmp) / "out"
            if entries:
                shadow.mkdir()
                (shadow / ".not-empty").touch()  # what else is at the URL: prepare_output only asks whether any
                for name in (MANIFEST, "plan.json"):
                    if name in entries:
                        (shadow / name).write_bytes(fs.cat_file(f"{root}/{name}"))
            try:
                done = prepare_output(shadow, plan)
            except GenerationError as exc:
                raise GenerationError(str(exc).replace(str(shadow), self.url)) from None
            if done is not None:
                return done
            fs.makedirs(root, exist_ok=True)
            fs.pipe_file(f"{root}/plan.json", (shadow / "plan.json").read_bytes())
            if "scenario.toml" not in entries:
                fs.pipe_file(f"{root}/scenario.toml", (shadow / "scenario.toml").read_bytes())
        return None

    def finished(self, plan: GenerationPlan) -> dict[int, SequenceDone]:
        fs, root = self._fs()
        out = {}
        for seq in plan.sequences:
            marker = _read_json_url(fs, f"{root}/{seq.directory}/{SEQUENCE_DONE}")
            if marker is not None and {"frames", "files", "sizes"} <= marker.keys():
                out[seq.index] = SequenceDone(seq.index, int(marker["frames"]), marker["files"], marker["sizes"])
        return out

    def finish(self, plan: GenerationPlan, done: dict[int, SequenceDone], check: bool) -> dict:
        """Check every file is there at its size, then write the manifest finish_dataset would write."""
        fs, root = self._fs()
        fs.invalidate_cache()
        listing = {
            path.rstrip("/").removeprefix(root).lstrip("/"): info.get("size")
            for path, info in fs.find(root, detail=True).items()
        }
        bad = sorted(
            s.index
            for s in plan.sequences
            if any(listing.get(rel) != size for rel, size in done[s.index].sizes.items())
        )
        if bad:
            for index in bad:  # so that a rerun generates them again
                fs.rm_file(f"{root}/{plan.sequences[index].directory}/{SEQUENCE_DONE}")
            raise OutputFailed(
                f"{self.url}: sequence(s) {names(bad)} lack files, or hold files of the wrong size, after upload "
                "(a file:// URL that is not the same file system on every node?); run the same command again"
            )
        files = {rel: digest for s in plan.sequences for rel, digest in done[s.index].files.items()}
        files["scenario.toml"] = hashlib.sha256(plan.scenario_text.encode()).hexdigest()
        manifest = manifest_for(plan, [done[s.index].frames for s in plan.sequences], files)
        fs.pipe_file(f"{root}/{MANIFEST}", encode_json(manifest))
        with contextlib.suppress(FileNotFoundError):
            fs.rm_file(f"{root}/plan.json")
        for seq in plan.sequences:
            with contextlib.suppress(FileNotFoundError):
                fs.rm_file(f"{root}/{seq.directory}/{SEQUENCE_DONE}")
        return manifest

    # -- a task's side ----------------------------------------------------------------------------------

    def staging(self) -> Path:
        """Where this worker generates before uploading: the same for every run of this dataset on this
        node, so a task retried here after its worker was killed resumes from the shards it had written."""
        return Path(tempfile.gettempdir()) / "simlidar-staging" / self.staging_key

    def write_sequence(self, plan: GenerationPlan, index: int, cache_dir: Path | None, report: Report) -> SequenceDone:
        seq = plan.sequences[index]
        stage = self.staging()
        stage.mkdir(parents=True, exist_ok=True)
        run_sequence(stage, plan, index, THREADS, cache_dir, report)
        seq_dir = stage / seq.directory
        frames = int(read_json(seq_dir / SEQUENCE_DONE)["frames"])
        fs, root = self._fs()
        files, sizes, made = {}, {}, set()
        # The files finish_dataset would list, with the same names.
        for path in sorted(p for p in seq_dir.rglob("*") if p.is_file() and p.name != SEQUENCE_DONE):
            rel = path.relative_to(stage).as_posix()
            files[rel], sizes[rel] = sha256_file(path), path.stat().st_size
            parent = f"{root}/{rel}".rpartition("/")[0]
            if parent not in made:
                fs.makedirs(parent, exist_ok=True)
                made.add(parent)
            fs.put_file(str(path), f"{root}/{rel}")
        marker = {"index": index, "frames": frames, "files": files, "sizes": sizes}
        fs.pipe_file(f"{root}/{seq.directory}/{SEQUENCE_DONE}", encode_json(marker))  # last: the sequence is whole
        shutil.rmtree(seq_dir)
        with contextlib.suppress(OSError):
            stage.rmdir()  # the last sequence staged on this node
        return SequenceDone(index, frames, files, sizes)


def _read_json_url(fs, path: str):
    try:
        return json.loads(fs.cat_file(path))
    except (OSError, ValueError):  # FileNotFoundError is an OSError; a torn marker is a ValueError
        return None
