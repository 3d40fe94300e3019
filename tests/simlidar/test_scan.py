"""The one scan step: a closed-loop episode whose ego SUMO drives sweeps the dataset's very bytes."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import simlidar.dataset
from simlidar import scenario as scenarios
from simlidar.envs import DriveEnv, MetaAction
from simlidar.generate import generate, make_plan
from simlidar.scan import first_frame_step, sensor_for

FRAMES = 12


@pytest.fixture(scope="module")
def replayed(tmp_path_factory, tiny_scenario, world_cache):
    """(dataset of one sequence of the tiny scenario, the scenario with that sequence's seed)."""
    # The env lets SUMO only warn of collisions (it judges them itself): the dataset's run does the same here.
    base = scenarios.load(tiny_scenario)
    base = replace(base, sumo=replace(base.sumo, collision_action="warn"), duration=FRAMES * 0.1)
    plan = make_plan(base, tiny_scenario.read_text(), frames=FRAMES)
    out = tmp_path_factory.mktemp("scan") / "ds"
    generate(out, plan, cache_dir=world_cache)
    return simlidar.dataset.open(out), base.with_seed(plan.sequences[0].seed)


def test_env_episode_sweeps_the_datasets_bytes(replayed, world_cache):
    ds, scenario = replayed
    assert len(ds) == FRAMES
    env = DriveEnv(scenario, action="meta", points=True, oracle_points=True, replay=True, cache_dir=world_cache)
    try:
        obs, _ = env.reset(options={"episode_seed": scenario.seed})
        for k in range(FRAMES):
            if k:
                obs, _, terminated, _, _ = env.step(int(MetaAction.KEEP_LANE))
                assert not terminated
            frame, sweep = ds[k], env.unwrapped.snapshot.sweep
            assert sweep.timestamp == frame.timestamp
            for name in ("range", "intensity", "xyz", "valid", "label", "instance", "velocity"):
                got, want = getattr(sweep, name), getattr(frame.sweep, name)
                assert got.dtype == want.dtype and got.tobytes() == want.tobytes(), f"frame {k}: {name}"
            assert np.array_equal(sweep.pose, frame.ego_pose)
            # and what the policy sees is made of those arrays
            assert np.array_equal(obs["lidar"][0], frame.sweep.range)
            assert np.array_equal(obs["points"], frame.sweep.xyz)
            assert np.array_equal(obs["lidar"][3], frame.sweep.label)
    finally:
        env.close()
    assert any(ds[k].sweep.instance.any() for k in range(FRAMES)), "no actor was seen: the test compares nothing"


def test_first_frame_step_and_the_scenario_sensor(tiny_scenario):
    assert first_frame_step(4.0) == 41  # the first state after the warm-up, at 4.1 s
    scenario = scenarios.load(tiny_scenario)
    assert sensor_for(scenario).name == "hdl32e"
    assert sensor_for(scenario, "os1-64").name == "os1-64"


def test_episode_seed_option_is_checked(tiny_scenario, world_cache):
    env = DriveEnv(tiny_scenario, cache_dir=world_cache)
    with pytest.raises(ValueError, match="unknown key 'seed'"):
        env.reset(options={"seed": 3})
    with pytest.raises(ValueError, match="episode_seed must be an integer"):
        env.reset(options={"episode_seed": -1})
    env.close()
