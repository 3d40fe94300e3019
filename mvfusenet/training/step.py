"""Training primitives (Sec. 4.2): optimiser, cosine learning-rate schedule 1e-3 -> 2e-5, one step.

The paper names the schedule but not the optimiser; we use Adam (as MultiXNet, which the paper builds
on). ``train_step`` runs in float32, or under ``torch.autocast`` in bfloat16 / float16 (float16 with a
``torch.amp.GradScaler``); the model may be wrapped in ``DistributedDataParallel``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from ..data.sample import Batch
from ..losses import LossBreakdown, mvfusenet_loss
from ..model.mvfusenet import MVFuseNet

__all__ = ["PRECISIONS", "CosineSchedule", "StepResult", "make_optimizer", "train_step", "unwrap"]

PRECISIONS = ("fp32", "bf16", "fp16")
_DTYPES = {"bf16": torch.bfloat16, "fp16": torch.float16}


@dataclass(frozen=True)
class CosineSchedule:
    """lr(step) = end + (start - end) (1 + cos(pi step / total)) / 2, and ``end`` after ``total`` steps."""

    total_steps: int
    start_lr: float = 1e-3
    end_lr: float = 2e-5

    def __post_init__(self) -> None:
        if self.total_steps < 1:
            raise ValueError("total_steps must be at least 1")

    def __call__(self, step: int) -> float:
        t = min(max(step, 0), self.total_steps) / self.total_steps
        return self.end_lr + (self.start_lr - self.end_lr) * 0.5 * (1.0 + math.cos(math.pi * t))


def make_optimizer(model: torch.nn.Module, lr: float = 1e-3) -> torch.optim.Optimizer:
    return torch.optim.Adam(model.parameters(), lr=lr)


def unwrap(model: torch.nn.Module) -> MVFuseNet:
    """The MVFuseNet inside a DistributedDataParallel (or compiled) wrapper, or the model itself."""
    while not isinstance(model, MVFuseNet):
        inner = getattr(model, "module", None) or getattr(model, "_orig_mod", None)
        if inner is None:
            raise TypeError(f"not an MVFuseNet: {type(model).__name__}")
        model = inner
    return model


@dataclass(frozen=True)
class StepResult:
    """losses: the step's loss terms (detached); grad_norm: the gradients' total 2-norm before clipping
    (inf or NaN if they overflowed; the step is then skipped by the float16 scaler)."""

    losses: LossBreakdown
    grad_norm: float


def train_step(
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    batch: Batch,
    lr: float | None = None,
    max_grad_norm: float | None = 10.0,
    precision: str = "fp32",
    scaler: torch.amp.GradScaler | None = None,
) -> StepResult:
    """One optimisation step on ``batch`` (forecasts queried at the ground-truth objects, i.e. the RROIs
    are taken at the true boxes)."""
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    model.train()
    if lr is not None:
        for group in optimizer.param_groups:
            group["lr"] = lr
    device = batch.inputs.rv_features.device
    with torch.autocast(device.type, dtype=_DTYPES.get(precision, torch.bfloat16), enabled=precision != "fp32"):
        output = model(batch.inputs, batch.targets.objects.queries())
    # The loss in float32 whatever the forward ran in: the focal terms of 10^5 background cells and the
    # Laplace KL both lose too much in half precision.
    losses = mvfusenet_loss(output.float(), batch.targets, unwrap(model).config.loss)
    optimizer.zero_grad(set_to_none=True)
    if scaler is not None:
        scaler.scale(losses.total).backward()
        scaler.unscale_(optimizer)
    else:
        losses.total.backward()
    params = [p for p in model.parameters() if p.grad is not None]
    norm = torch.nn.utils.clip_grad_norm_(params, max_grad_norm if max_grad_norm is not None else math.inf)
    if scaler is not None:
        scaler.step(optimizer)
        scaler.update()
    else:
        optimizer.step()
    return StepResult(losses.detached(), float(norm))
