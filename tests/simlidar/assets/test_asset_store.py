"""Assets kept on disk: a new library loads what an earlier one built, exactly; damage is rebuilt."""

import numpy as np
import pytest

import simlidar.assets.library as library
from simlidar.assets import AssetLibrary
from simlidar.assets.store import AssetStore, builder_digest


def _same(a, b):
    assert (a.name, a.kind, a.semantic, a.size, a.variant, a.phase) == (
        b.name,
        b.kind,
        b.semantic,
        b.size,
        b.variant,
        b.phase,
    )
    for field in ("vertices", "faces", "semantic", "reflectivity"):
        x, y = getattr(a.mesh, field), getattr(b.mesh, field)
        assert x.dtype == y.dtype and np.array_equal(x, y), field


REQUESTS = [("car", 4.5, 1.8, 1.5, 2, 0), ("pedestrian", 0.5, 0.6, 1.75, 1, 3), ("bicycle", 1.7, 0.65, 1.6, 0, 5)]


def test_a_new_library_loads_what_an_earlier_one_built(tmp_path, monkeypatch):
    built = [AssetLibrary(cache_dir=tmp_path).get(*r) for r in REQUESTS]
    assert len(list((tmp_path / f"assets-{builder_digest()[:16]}").glob("*.npz"))) == len(REQUESTS)

    def no_building(*args, **kwargs):
        raise AssertionError("built again although it is on disk")

    monkeypatch.setattr(library, "make_asset", no_building)
    again = AssetLibrary(cache_dir=tmp_path)
    for request, first in zip(REQUESTS, built, strict=True):
        _same(again.get(*request), first)
    with pytest.raises(AssertionError, match="built again"):
        again.get("truck", 8.0, 2.5, 3.2)  # not on disk: built


def test_a_damaged_entry_is_built_again(tmp_path):
    first = AssetLibrary(cache_dir=tmp_path).get(*REQUESTS[0])
    (entry,) = AssetStore(tmp_path).root.glob("*.npz")
    entry.write_bytes(entry.read_bytes()[:100])
    _same(AssetLibrary(cache_dir=tmp_path).get(*REQUESTS[0]), first)
    assert AssetStore(tmp_path).get(("car", (4500, 1800, 1500), 2, 0)) is not None  # and stored whole again
