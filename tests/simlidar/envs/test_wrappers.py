"""simlidar.envs.wrappers: SB3's own checker passes without a warning, the observations carry what the
env's did, actions in [-1, 1] reach the env's box ends, and tools/train_ppo.py trains as documented."""

from __future__ import annotations

import runpy
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import simlidar.envs  # noqa: F401  (registers the ids)
from simlidar.envs.wrappers import MIN_IMAGE_ROWS, RLObservations, for_rl

ROOT = Path(__file__).parents[3]


@pytest.mark.xdist_group("env:urban-grid")  # the worker that checks urban-grid's ids has its world
@pytest.mark.parametrize("env_id", ["simlidar/UrbanDrive-v0", "simlidar/UrbanDriveMeta-v0"])
def test_sb3_check_env_passes_without_a_warning(env_id):
    env = for_rl(gym.make(env_id, oracle_objects=True).unwrapped)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(env)
        mine = [str(w.message) for w in caught if "stable_baselines3" in w.filename]
        assert mine == []
    finally:
        env.close()


@pytest.mark.xdist_group("env:urban-grid")
def test_the_wrapped_observation_is_the_envs_quantised_and_actions_span_the_box():
    base = gym.make("simlidar/UrbanDrive-v0", oracle_objects=True).unwrapped
    try:
        raw, _ = base.reset(seed=3)
        wrapped = RLObservations(base)
        obs = wrapped.observation(raw)
        assert wrapped.observation_space.contains(obs)
        c, h, w = raw["lidar"].shape
        assert obs["lidar"].shape == (c, max(h, MIN_IMAGE_ROWS), w) and obs["lidar"].dtype == np.uint8
        bound = base.observation_space["lidar"].high[:, 0, 0]
        want = np.rint(raw["lidar"] / bound[:, None, None] * 255.0)
        np.testing.assert_array_equal(obs["lidar"][:, :h], want.astype(np.uint8))
        assert not obs["lidar"][:, h:].any()  # the padding under the lowest beam
        np.testing.assert_array_equal(obs["map"], np.rint(raw["map"] * 255.0).astype(np.uint8))
        pose = raw["pose"]
        yaw = np.arctan2(pose[1, 0], pose[0, 0])
        np.testing.assert_allclose(obs["pose"], [pose[0, 3], pose[1, 3], np.cos(yaw), np.sin(yaw)], rtol=1e-6)
        np.testing.assert_array_equal(obs["objects"], raw["objects"].reshape(-1))
        env = for_rl(base)
        low, high = base.action_space.low, base.action_space.high
        np.testing.assert_allclose(env.action(np.array([-1.0, -1.0], np.float32)), low, rtol=1e-6)
        np.testing.assert_allclose(env.action(np.array([1.0, 1.0], np.float32)), high, rtol=1e-6)
    finally:
        base.close()


@pytest.mark.xdist_group("env:suite/stopped-vehicle")
def test_the_ppo_example_trains_and_saves_a_policy(tmp_path, capsys):
    # in this process (its main(), not a fresh interpreter that imports torch and builds the world again)
    example = runpy.run_path(str(ROOT / "tools" / "train_ppo.py"), run_name="train_ppo")
    out = tmp_path / "ppo"
    args = [
        "--env",
        "simlidar/SuiteStoppedVehicle-v0",
        "--timesteps",
        "32",
        "--n-steps",
        "16",
        "--epochs",
        "1",
        "--out",
        str(out),
    ]
    assert example["main"](args) == 0
    assert (out / "ppo.zip").stat().st_size > 10_000 and "policy:" in capsys.readouterr().out
