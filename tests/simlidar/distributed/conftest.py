"""The tiny plan of this package's tests (their local Ray is tests/conftest.py's ``local_ray``)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def tiny_plan(tiny_scenario):
    """make_plan(**kw) -> the plan conftest's make_dataset generates (30 frames: 2 x 15, shards of 10)."""
    from simlidar import scenario as scenarios
    from simlidar.generate import make_plan

    def make(**kw):
        args = {"frames": 30, "frames_per_sequence": 15, "frames_per_shard": 10} | kw
        return make_plan(scenarios.load(tiny_scenario), tiny_scenario.read_text(), **args)

    return make
