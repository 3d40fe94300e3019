"""Distributed data parallel under ``torchrun``: one process per rank, gloo on the CPU, NCCL on GPUs.

``torchrun --nproc-per-node N -m mvfusenet.cli train ...`` (or the ``mvfusenet`` script) sets RANK,
WORLD_SIZE, LOCAL_RANK and the rendezvous; a plain ``mvfusenet train`` is world size 1 and touches no
process group. Rank 0 alone writes (logs, checkpoints, progress); every rank reads its share of each
global batch (``sampling.GlobalBatches``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from datetime import timedelta

import torch
import torch.distributed as dist

from simlidar.errors import InputError

__all__ = ["Distributed"]


@dataclass
class Distributed:
    """This process's place in the run: rank, world size, its device."""

    rank: int = 0
    world: int = 1
    local_rank: int = 0
    device: torch.device = field(default_factory=lambda: torch.device("cpu"))

    @property
    def is_main(self) -> bool:
        return self.rank == 0

    @property
    def active(self) -> bool:
        return self.world > 1

    @classmethod
    def from_env(cls, device: str) -> Distributed:
        """Join the process group torchrun describes (if any) and pick this rank's device."""
        world = int(os.environ.get("WORLD_SIZE", "1"))
        rank = int(os.environ.get("RANK", "0"))
        local = int(os.environ.get("LOCAL_RANK", "0"))
        if device == "cuda":
            if not torch.cuda.is_available():
                raise InputError("--device cuda: no CUDA device is available")
            torch.cuda.set_device(local)
            dev = torch.device("cuda", local)
        else:
            dev = torch.device("cpu")
        if world > 1 and not dist.is_initialized():
            # Validation runs on rank 0 alone while the others wait: allow it an hour.
            dist.init_process_group("nccl" if dev.type == "cuda" else "gloo", timeout=timedelta(hours=1))
        return cls(rank=rank, world=world, local_rank=local, device=dev)

    def barrier(self) -> None:
        if self.active:
            dist.barrier()

    def min_int(self, value: int) -> int:
        """The smallest ``value`` over the ranks."""
        if not self.active:
            return value
        t = torch.tensor([value], dtype=torch.int64, device=self.device if self.device.type == "cuda" else "cpu")
        dist.all_reduce(t, op=dist.ReduceOp.MIN)
        return int(t.item())

    def any_flag(self, flag: bool) -> bool:
        """True on every rank if any rank's ``flag`` is True (e.g. an interrupt seen by one rank)."""
        if not self.active:
            return flag
        t = torch.tensor([int(flag)], device=self.device if self.device.type == "cuda" else "cpu")
        dist.all_reduce(t, op=dist.ReduceOp.MAX)
        return bool(t.item())

    def close(self) -> None:
        if self.active and dist.is_initialized():
            dist.destroy_process_group()
