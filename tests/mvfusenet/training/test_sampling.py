"""The order of a training run: a function of the seed and the step, the same on any number of ranks."""

from __future__ import annotations

import pytest

from mvfusenet.training.sampling import GlobalBatches


def test_every_window_once_per_epoch_and_epochs_differ():
    s = GlobalBatches(num_windows=23, batch_size=4, seed=5, start=0, stop=10)
    assert s.per_epoch == 5  # the incomplete batch of 3 is dropped
    epoch0 = [k for step in range(5) for _, k in s.batch(step)]
    epoch1 = [k for step in range(5, 10) for _, k in s.batch(step)]
    assert len(set(epoch0)) == 20 and len(set(epoch1)) == 20
    assert epoch0 != epoch1
    assert {e for step in range(5) for e, _ in s.batch(step)} == {0}
    assert {e for step in range(5, 10) for e, _ in s.batch(step)} == {1}


def test_ranks_split_each_global_batch_and_resuming_continues_the_stream():
    one = list(GlobalBatches(40, 4, seed=1, start=0, stop=12))
    two = [GlobalBatches(40, 4, seed=1, start=0, stop=12, rank=r, world=2) for r in (0, 1)]
    for step, (a, b) in enumerate(zip(*two, strict=True)):
        assert a + b == one[step] and not set(a) & set(b)
    resumed = list(GlobalBatches(40, 4, seed=1, start=7, stop=12))
    assert resumed == one[7:]


def test_bad_sizes():
    with pytest.raises(ValueError, match="multiple of the world size"):
        GlobalBatches(10, 3, 0, 0, 1, rank=0, world=2)
    with pytest.raises(ValueError, match="cannot fill one batch"):
        GlobalBatches(3, 4, 0, 0, 1)
