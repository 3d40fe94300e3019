"""`simlidar generate`: a scenario into a labelled LiDAR dataset on disk (docs/dataset-format.md).

A dataset is split into sequences, each one SUMO run (libsumo: one per process) with its own seed;
sequences are split into shards of consecutive frames.

    plan = make_plan(scenario, text, frames=1000, seed=7)     # simlidar.generate.plan: what the bytes are
    generate("out/", plan, workers=2)                        # simlidar.generate.pool: local processes

:mod:`~simlidar.generate.plan` splits a request into sequences; :mod:`~simlidar.generate.output`
prepares, resumes or refuses a directory and writes its manifest; :mod:`~simlidar.generate.sequence`
scans one sequence into shards (through :class:`simlidar.scan.Scanner`); :mod:`~simlidar.generate.pool`
runs sequences in worker processes (simlidar.distributed runs the same sequences on Ray).
"""

from .output import SEQUENCE_DONE, finish_dataset, manifest_for, prepare_output
from .plan import DEFAULT_FRAMES_PER_SHARD, GenerationError, GenerationPlan, SequencePlan, make_plan, software_versions
from .pool import generate
from .sequence import run_sequence

__all__ = [
    "DEFAULT_FRAMES_PER_SHARD",
    "SEQUENCE_DONE",
    "GenerationError",
    "GenerationPlan",
    "SequencePlan",
    "finish_dataset",
    "generate",
    "make_plan",
    "manifest_for",
    "prepare_output",
    "run_sequence",
    "software_versions",
]
