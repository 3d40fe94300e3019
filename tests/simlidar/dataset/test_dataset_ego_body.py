"""The ego's body in datasets: each frame's self-returns mask, a sensor with the body off as before it
existed, and kept self-returns labelled Semantic.EGO, never counted on an actor."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import simlidar.dataset
import simlidar.sensor
from simlidar import scenario as scenarios
from simlidar.classes import Semantic
from simlidar.dataset.validate import validate
from simlidar.generate import generate, make_plan

FRAMES = 2
HDL32E = Path(simlidar.sensor.__file__).parent / "presets" / "hdl32e.toml"


@pytest.fixture(scope="module")
def bodies(tmp_path_factory, tiny_scenario, world_cache) -> dict:
    """{mode: dataset}: the same two frames of the tiny scenario with hdl32e's ego_body off, drop, keep."""
    root = tmp_path_factory.mktemp("ego-body")
    scenario = scenarios.load(tiny_scenario)
    out = {}
    for mode in ("off", "drop", "keep"):
        sensor = root / f"hdl32e-{mode}.toml"
        sensor.write_text(HDL32E.read_text().replace('ego_body = "drop"', f'ego_body = "{mode}"'))
        plan = make_plan(scenario, tiny_scenario.read_text(), frames=FRAMES, frames_per_sequence=FRAMES, sensor=sensor)
        generate(root / mode, plan, cache_dir=world_cache)
        out[mode] = simlidar.dataset.open(root / mode)
    return out


SWEEP = ("range", "intensity", "xyz", "valid", "label", "instance", "velocity")


def test_frames_carry_the_mask_and_the_body_only_takes_its_pixels(bodies):
    off, drop = bodies["off"], bodies["drop"]
    assert not off.has_self_return and "self_return" not in off.array_names and off[0].self_return is None
    assert "ego_body" not in off.manifest["sensor"]  # the manifest of a dataset from before the body
    assert drop.has_self_return and drop.manifest["sensor"]["ego_body"] == "drop"
    assert not list(validate(drop.path))
    for k in range(FRAMES):
        a, b = off[k], drop[k]
        mask = b.self_return
        assert mask.dtype == bool and mask.shape == drop.sensor.shape
        assert 0.05 < mask.mean() < 0.2  # the hdl32e over the tiny scenario's car: roof and bonnet
        assert np.array_equal(mask, drop[0].self_return)  # constant for one ego, nothing comes nearer
        assert a.sweep.valid[mask].mean() > 0.9 and not b.sweep.valid[mask].any()  # the ground was seen there
        for name in SWEEP:  # the rest is the off sweep's very bytes
            assert getattr(a.sweep, name)[~mask].tobytes() == getattr(b.sweep, name)[~mask].tobytes(), name
        assert np.array_equal(a.boxes, b.boxes) and np.array_equal(a.track_ids, b.track_ids)
        assert drop.read(k, ["self_return"])["self_return"].tobytes() == mask.tobytes()


def test_kept_self_returns_carry_the_ego_class_and_are_never_counted_on_a_box(bodies):
    off, keep = bodies["off"], bodies["keep"]
    assert not list(validate(keep.path))
    for k in range(FRAMES):
        a, b = off[k], keep[k]
        mask = b.self_return
        kept = mask & b.sweep.valid
        assert kept.sum() > 100 and (b.sweep.label[kept] == Semantic.EGO).all()
        assert not b.sweep.instance[mask].any() and (b.sweep.label[~mask] != Semantic.EGO).all()
        # a box counts its actor's returns: the off frame's less those the body now blocks
        hidden = np.array([(a.sweep.instance[mask] == t).sum() for t in a.track_ids])
        assert np.array_equal(b.num_points, a.num_points - hidden)
