"""Checkpoints as plain tensors and numbers (``torch.load(..., weights_only=True)`` reads them), and the
warm start of Sec. 4.2: pre-train without the rotated ROI, then start the RROI model from those weights.
"""

from __future__ import annotations

import os
import pickle
from dataclasses import dataclass
from pathlib import Path

import torch

from simlidar.errors import InputError

from .config import MVFuseNetConfig
from .model.mvfusenet import MVFuseNet

__all__ = [
    "FORMAT_VERSION",
    "Checkpoint",
    "CheckpointError",
    "WarmStart",
    "load_checkpoint",
    "model_from",
    "resolve_checkpoint",
    "save_checkpoint",
    "warm_start",
]

FORMAT_VERSION = 1


@dataclass(frozen=True)
class Checkpoint:
    """config: the model's configuration; state_dict: its tensors (the beam table included); step; extra:
    what else the file holds (a training run's best.pt: the metric it was kept by; last.pt: the
    optimiser, schedule and RNG states)."""

    config: MVFuseNetConfig
    state_dict: dict[str, torch.Tensor]
    step: int
    extra: dict


class CheckpointError(InputError):
    """A checkpoint that cannot be used; the message names the file."""


def save_checkpoint(path: str | Path, model: MVFuseNet, step: int = 0, extra: dict | None = None) -> None:
    """Write atomically (temporary file, then rename): a killed run never leaves half a checkpoint.

    ``extra``: more plain entries (tensors, numbers, strings, lists, dicts) stored beside the model."""
    path = Path(path)
    payload = dict(extra or {})
    payload |= {
        "format": FORMAT_VERSION,
        "config": model.config.to_dict(),
        "state_dict": model.state_dict(),
        "step": step,
    }
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)


def load_checkpoint(path: str | Path, map_location: str | torch.device = "cpu") -> Checkpoint:
    """Read a checkpoint with ``weights_only=True``; a ``CheckpointError`` names a file that is not one."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        payload = torch.load(path, map_location=map_location, weights_only=True)
    except Exception as exc:  # truncated zips, pickles of non-tensor objects, ... raise many kinds
        if isinstance(exc, pickle.UnpicklingError):  # torch's message would suggest weights_only=False
            why = "it is not plain tensors and numbers, which is all weights_only=True loads"
        else:
            why = f"{type(exc).__name__}: {(str(exc).strip().splitlines() or [''])[0][:200]}"
        raise CheckpointError(f"{path}: not a readable checkpoint ({why})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT_VERSION:
        got = payload.get("format") if isinstance(payload, dict) else type(payload).__name__
        raise CheckpointError(f"{path}: checkpoint format {got!r}, this code reads {FORMAT_VERSION}")
    try:
        config = MVFuseNetConfig.from_dict(payload["config"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: its configuration does not load ({exc})") from None
    extra = {k: v for k, v in payload.items() if k not in ("format", "config", "state_dict", "step")}
    return Checkpoint(config, payload["state_dict"], int(payload["step"]), extra)


def model_from(ckpt: Checkpoint, path: str | Path = "checkpoint") -> MVFuseNet:
    """The model of a loaded checkpoint (on the CPU); a ``CheckpointError`` if its tensors do not fit its
    configuration."""
    try:
        model = MVFuseNet(ckpt.config, ckpt.state_dict["elevation"].double().cpu().numpy())
        model.load_state_dict(ckpt.state_dict)
    except (KeyError, RuntimeError, ValueError) as exc:
        raise CheckpointError(f"{path}: its weights do not fit its configuration ({exc})") from None
    return model


@dataclass(frozen=True)
class WarmStart:
    """loaded: names copied; missing: the model's tensors the source lacks (or has in another shape);
    unused: the source's tensors the model has no place for."""

    loaded: tuple[str, ...]
    missing: tuple[str, ...]
    unused: tuple[str, ...]


def warm_start(model: MVFuseNet, source: dict[str, torch.Tensor]) -> WarmStart:
    """Copy every tensor of ``source`` whose name and shape the model shares (e.g. a pre-trained model
    without RROI into one with it: all but the vehicle trajectory head)."""
    own = model.state_dict()
    take = {k: v for k, v in source.items() if k in own and own[k].shape == v.shape}
    model.load_state_dict(take, strict=False)
    return WarmStart(
        loaded=tuple(sorted(take)),
        missing=tuple(sorted(set(own) - set(take))),
        unused=tuple(sorted(set(source) - set(take))),
    )


def resolve_checkpoint(path: str | Path) -> Path:
    """A checkpoint file, or a run directory's best.pt."""
    p = Path(path)
    if p.is_dir():
        best = p / "best.pt"
        if not best.is_file():
            last = " (it has last.pt: pass RUN/last.pt to use the latest weights)" if (p / "last.pt").is_file() else ""
            raise InputError(f"--checkpoint {p}: a directory without best.pt{last}")
        return best
    if not p.is_file():
        raise InputError(f"--checkpoint {p}: no such file or run directory")
    return p
