"""The order a training run visits its windows in: the same on any number of ranks, resumable at any step.

Epoch e is the permutation ``numpy.random.default_rng([seed, e]).permutation(N)`` of the N windows, cut
into global batches of B (the last, incomplete batch of an epoch is dropped). Global step g is batch
g mod (N // B) of epoch g // (N // B); rank r of W takes its B / W consecutive windows of that batch.
So the stream of global batches depends on the seed and the step alone: a run resumed at step g
continues with exactly the batches it would have had, and a resumed run may use another world size.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from simlidar.errors import InputError

__all__ = ["GlobalBatches"]


class GlobalBatches:
    """A ``DataLoader`` batch sampler of this rank's ``(epoch, window)`` keys for steps start .. stop - 1."""

    def __init__(
        self, num_windows: int, batch_size: int, seed: int, start: int, stop: int, rank: int = 0, world: int = 1
    ):
        if batch_size % world:
            raise InputError(f"the batch size {batch_size} must be a multiple of the world size {world}")
        if num_windows < batch_size:
            raise InputError(f"{num_windows} training windows cannot fill one batch of {batch_size}")
        self.num_windows, self.batch_size, self.seed = num_windows, batch_size, seed
        self.start, self.stop, self.rank, self.world = start, stop, rank, world
        self.per_epoch = num_windows // batch_size
        self._perm: tuple[int, np.ndarray] | None = None

    def __len__(self) -> int:
        return max(self.stop - self.start, 0)

    def epoch_of(self, step: int) -> int:
        return step // self.per_epoch

    def batch(self, step: int) -> list[tuple[int, int]]:
        """This rank's keys of global step ``step``."""
        epoch, b = divmod(step, self.per_epoch)
        if self._perm is None or self._perm[0] != epoch:
            self._perm = (epoch, np.random.default_rng([self.seed, epoch]).permutation(self.num_windows))
        share = self.batch_size // self.world
        lo = b * self.batch_size + self.rank * share
        return [(epoch, int(k)) for k in self._perm[1][lo : lo + share]]

    def __iter__(self) -> Iterator[list[tuple[int, int]]]:
        for step in range(self.start, self.stop):
            yield self.batch(step)
