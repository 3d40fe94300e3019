"""A directory every worker sees at the same path: written in place, as a local run writes it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..dataset import validate
from ..dataset.format import MANIFEST
from ..generate import SEQUENCE_DONE, GenerationPlan, finish_dataset, prepare_output, run_sequence
from ._common import THREADS, OutputFailed, Report, SequenceDone, encode_json, names, read_json


@dataclass(frozen=True)
class LocalOutput:
    """A directory every worker sees at the same path: this machine's disk for a local Ray."""

    path: str

    def prepare(self, plan: GenerationPlan) -> dict | None:
        return prepare_output(Path(self.path), plan)

    def finished(self, plan: GenerationPlan) -> dict[int, SequenceDone]:
        out = {}
        for seq in plan.sequences:
            marker = read_json(Path(self.path) / seq.directory / SEQUENCE_DONE)
            if marker is not None:
                out[seq.index] = SequenceDone(seq.index, int(marker["frames"]))
        return out

    def write_sequence(self, plan: GenerationPlan, index: int, cache_dir: Path | None, report: Report) -> SequenceDone:
        out = Path(self.path)
        run_sequence(out, plan, index, THREADS, cache_dir, report)
        marker = read_json(out / plan.sequences[index].directory / SEQUENCE_DONE)
        return SequenceDone(index, int(marker["frames"]))

    def finish(self, plan: GenerationPlan, done: dict[int, SequenceDone], check: bool) -> dict:
        out = Path(self.path)
        unseen = [s.index for s in plan.sequences if not (out / s.directory / SEQUENCE_DONE).is_file()]
        if unseen:
            raise OutputFailed(
                f"{out}: sequence(s) {names(unseen)} finished on their workers but are not in this directory: "
                "it is not on a file system every node shares; give a URL (s3://...) or a shared path"
            )
        manifest = finish_dataset(out, plan)
        if check:
            problems = list(validate(out))
            if problems:
                # Not complete after all: a rerun is allowed again, and regenerates what the user removes.
                (out / MANIFEST).unlink()
                (out / "plan.json").write_bytes(encode_json(plan.as_dict()))
                listed = "\n  ".join(problems[:20])
                raise OutputFailed(
                    f"{out}: the generated dataset fails validation; remove these files and run the same command "
                    f"again to regenerate them:\n  {listed}"
                )
        return manifest
