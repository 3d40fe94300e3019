"""A local Ray of 2 CPUs for this package's tests (started once per module), and the tiny plan."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="module")
def local_ray(tmp_path_factory) -> Path:
    """Ray for the module's tests; yields the directory that arms simlidar.distributed._faults."""
    ray = pytest.importorskip("ray")
    from simlidar.distributed._faults import ENV

    faults = tmp_path_factory.mktemp("faults")
    ray.init(
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        runtime_env={"env_vars": {ENV: str(faults)}},  # the workers' environment only, not this process's
    )
    yield faults
    ray.shutdown()


@pytest.fixture(scope="session")
def tiny_plan(tiny_scenario):
    """make_plan(**kw) -> the plan conftest's make_dataset generates (30 frames: 2 x 15, shards of 10)."""
    from simlidar import scenario as scenarios
    from simlidar.generate import make_plan

    def make(**kw):
        args = {"frames": 30, "frames_per_sequence": 15, "frames_per_shard": 10} | kw
        return make_plan(scenarios.load(tiny_scenario), tiny_scenario.read_text(), **args)

    return make
