"""What a training run is asked to do (``mvfusenet train``'s arguments), checked before any work."""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

from simlidar.errors import InputError

from ..config import MVFuseNetConfig, get_config
from ..overrides import apply_overrides
from .step import PRECISIONS

__all__ = ["RESUMABLE_CHANGES", "TrainOptions"]

# Options a resumed run may change without changing what it computes.
RESUMABLE_CHANGES = frozenset(
    {
        "resume",
        "stop_after",
        "workers",
        "quiet",
        "cache",
        "threads",
        "device",
        "compile",
        "out",
        "checkpoint_every",
        "keep_every",
    }
)


@dataclass(frozen=True)
class TrainOptions:
    """A training run.

    data / val:        training dataset directories (one or more) and the validation dataset.
    out:               the run directory (RUN): metrics.csv, tensorboard/, last.pt, best.pt, options.json.
    config, temporal, backbone, strategy: the named configuration and the variant (None: the config's).
    rroi:              train the paper's two phases: without the rotated ROI for ``pretrain_fraction`` of
                       the steps, then the RROI model warm-started from it; False: one phase, no RROI.
    signal_channel:    the model reads the frames' traffic signals as one more map channel
                       (``MVFuseNetConfig.signal_channel``; off by default).
    overrides:         ``KEY=VALUE`` settings on the configuration, applied last (``--set``;
                       mvfusenet.overrides), e.g. ``loss.smooth_l1_beta=0.111,1,1``.
    steps / minutes:   the budget, exactly one of them. With minutes, the step count is fixed once, from
                       a timed probe of the step and the validation before training (``budget``).
    batch_size:        global batch (split over the ranks).
    lr, end_lr:        the cosine schedule of each phase.
    val_every:         validate every this many steps (0: at the end of each phase only).
    val_frames:        at most this many validation frames, evenly spaced (0: every frame); the final
                       validation of the run uses every frame.
    checkpoint_every:  write last.pt every this many steps (and at the end, and when interrupted).
    keep_every:        also keep the model of every this many steps as ``steps/step-NNNNNN.pt`` (0: none):
                       one run's checkpoints at increasing steps, for ``closed-loop --compare``.
    workers:           DataLoader worker processes (per rank).
    device:            "cpu" or "cuda"; precision "fp32", "bf16" or "fp16" (None: bf16 on CUDA, fp32 on
                       CPU); compile: torch.compile the model's dense stages.
    seed:              model initialisation, data order and augmentation.
    resume:            continue RUN from its last.pt.
    cache:             frame cache root (None: ``frame_cache.default_cache_root()``).
    threads:           torch CPU threads (None: torch's default).
    stop_after:        stop (saving last.pt) after this global step, as if interrupted there.
    """

    data: tuple[Path, ...]
    val: Path
    out: Path
    config: str = "small"
    temporal: str | None = None
    backbone: str | None = None
    strategy: str | None = None
    rroi: bool = True
    signal_channel: bool = False
    overrides: tuple[str, ...] = ()
    steps: int | None = None
    minutes: float | None = None
    batch_size: int = 4
    lr: float = 1e-3
    end_lr: float = 2e-5
    pretrain_fraction: float = 20 / 26
    val_every: int = 0
    val_frames: int = 200
    checkpoint_every: int = 100
    keep_every: int = 0
    workers: int = 2
    device: str = "cpu"
    precision: str | None = None
    compile: bool = False
    seed: int = 0
    resume: bool = False
    cache: Path | None = None
    threads: int | None = None
    stop_after: int | None = None
    quiet: bool = False
    extra: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.data:
            raise InputError("give at least one training dataset (--data DIR)")
        if (self.steps is None) == (self.minutes is None):
            raise InputError("give exactly one budget: --steps N or --minutes M")
        if self.steps is not None and self.steps < 1:
            raise InputError(f"--steps must be at least 1, got {self.steps}")
        if self.minutes is not None and not self.minutes > 0:
            raise InputError(f"--minutes must be positive, got {self.minutes}")
        if self.batch_size < 1:
            raise InputError(f"--batch-size must be at least 1, got {self.batch_size}")
        if not 0 < self.end_lr <= self.lr:
            raise InputError("the learning rates must satisfy 0 < end_lr <= lr")
        if not 0.0 < self.pretrain_fraction < 1.0:
            raise InputError(f"--pretrain-fraction must be in (0, 1), got {self.pretrain_fraction}")
        for name in ("val_every", "val_frames", "workers", "keep_every"):
            if getattr(self, name) < 0:
                raise InputError(f"--{name.replace('_', '-')} must be non-negative")
        if self.checkpoint_every < 1:
            raise InputError("--checkpoint-every must be at least 1")
        if self.device not in ("cpu", "cuda"):
            raise InputError(f"--device must be cpu or cuda, got {self.device!r}")
        if self.precision is not None and self.precision not in PRECISIONS:
            raise InputError(f"--precision must be one of {PRECISIONS}, got {self.precision!r}")
        self.model_config()  # unknown config names and variants fail here

    def model_config(self) -> MVFuseNetConfig:
        """The configuration of the final model (with RROI when ``rroi``)."""
        changes = {k: getattr(self, k) for k in ("temporal", "backbone", "strategy") if getattr(self, k)}
        config = get_config(self.config, rroi=self.rroi, **changes)
        if self.signal_channel:
            config = dataclasses.replace(config, signal_channel=True)
        return apply_overrides(config, self.overrides)

    @property
    def resolved_precision(self) -> str:
        return self.precision or ("bf16" if self.device == "cuda" else "fp32")

    def to_json(self) -> str:
        d = dataclasses.asdict(self)
        d["data"] = [str(p) for p in self.data]
        for k in ("val", "out", "cache"):
            d[k] = None if d[k] is None else str(d[k])
        return json.dumps(d, indent=1, sort_keys=True)

    def differences(self, saved_json: str) -> list[str]:
        """The options that differ from a saved run's in ways a resume cannot take (names)."""
        saved = json.loads(saved_json)
        mine = json.loads(self.to_json())
        # an option added since the run was saved (signal_channel, overrides) had its default there (as JSON)
        fields = [f for f in dataclasses.fields(self) if f.default is not dataclasses.MISSING]
        defaults = {f.name: json.loads(json.dumps(f.default)) for f in fields}
        return sorted(k for k in mine if k not in RESUMABLE_CHANGES and saved.get(k, defaults.get(k)) != mine[k])
