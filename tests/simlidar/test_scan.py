"""The one scan step: a closed-loop episode whose ego SUMO drives sweeps the dataset's very bytes."""

from __future__ import annotations

from dataclasses import replace
from importlib import resources

import numpy as np
import pytest

import simlidar.dataset
from simlidar import scenario as scenarios
from simlidar.envs import DriveEnv, MetaAction
from simlidar.generate import generate, make_plan
from simlidar.scan import first_frame_step, sensor_for
from simlidar.sensor.spec import rpy_matrix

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


def test_a_scenario_mount_keeps_what_it_leaves_out_of_the_presets(tmp_path, tiny_scenario):
    # a preset file with nuScenes' LIDAR_TOP tilt (docs/sensor-presets.md), moved by the scenario
    nuscenes_rpy = [0.0059, 0.0242, 0.0022]
    preset = (resources.files("simlidar.sensor") / "presets" / "hdl32e.toml").read_text(encoding="utf-8")
    (tmp_path / "tilted.toml").write_text(preset.replace("rpy = [0.0, 0.0, 0.0]", f"rpy = {nuscenes_rpy}"))
    base = tiny_scenario.read_text().replace('preset = "hdl32e"', 'preset = "tilted.toml"')
    for mount, rotation, position in (
        ("xyz = [0.5, 0.0, 2.0]", rpy_matrix(*nuscenes_rpy), [0.5, 0.0, 2.0]),
        ("rpy = [0.0, 0.03, 0.0]", rpy_matrix(0.0, 0.03, 0.0), [-0.346, 0.0, 1.84023]),
    ):
        (tmp_path / "s.toml").write_text(base + f"\n[sensor.mount]\n{mount}\n")
        spec = sensor_for(scenarios.load(tmp_path / "s.toml"))
        np.testing.assert_allclose(spec.mount[:3, :3], rotation, atol=1e-15)
        np.testing.assert_allclose(spec.mount[:3, 3], position, atol=1e-15)
        assert spec.tilted


def test_episode_seed_option_is_checked(tiny_scenario, world_cache):
    env = DriveEnv(tiny_scenario, cache_dir=world_cache)
    with pytest.raises(ValueError, match="unknown key 'seed'"):
        env.reset(options={"seed": 3})
    with pytest.raises(ValueError, match="episode_seed must be an integer"):
        env.reset(options={"episode_seed": -1})
    env.close()
