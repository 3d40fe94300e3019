"""The frame cache holds exactly what the reader gives, and is built once per dataset."""

from __future__ import annotations

import numpy as np

import simlidar.dataset
from mvfusenet.training.frame_cache import FrameCache
from simlidar.dataset import LABEL_NAMES


def test_cached_frames_equal_the_reader_and_are_reused(sensor_dataset, tmp_path):
    ds = simlidar.dataset.open(sensor_dataset)
    cache = FrameCache.open_or_build(ds, tmp_path, workers=1)
    assert len(cache) == len(ds)
    np.testing.assert_array_equal(cache.timestamps(), ds.timestamps())
    for i in (0, 7, len(ds) - 1):
        a, b = cache[i], ds[i]
        for name in ("xyz", "valid", "intensity"):
            np.testing.assert_array_equal(getattr(a.sweep, name), getattr(b.sweep, name))
        np.testing.assert_array_equal(a.ego_pose, b.ego_pose)
        for name in LABEL_NAMES:  # every label of the schema, in its dtype
            x, y = getattr(a, name), getattr(b, name)
            assert x.dtype == y.dtype, name
            np.testing.assert_array_equal(x, y, err_msg=name)
        assert a.timestamp == b.timestamp and a.map is ds.map(b.sequence)
    (entry,) = [p for p in tmp_path.iterdir()]  # one directory, no temporary left
    mtime = (entry / "meta.json").stat().st_mtime_ns
    again = FrameCache.open_or_build(ds, tmp_path)
    assert again.directory == entry and (entry / "meta.json").stat().st_mtime_ns == mtime
