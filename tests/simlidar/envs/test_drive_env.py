"""DriveEnv: Gymnasium's checker on every id, seeding, termination, bad actions, the vector env."""

import gymnasium as gym
import libsumo
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import simlidar.envs
from simlidar.envs import DriveEnv, MetaAction, env_ids, make_vector_env
from simlidar.scenario import load as load_scenario

# Every scenario's continuous id, and the meta-action ids of the default and of one suite scenario: a
# meta id differs from its continuous one only in the action space, which those two check (40 ids of
# 13 resets each were a fifth of the suite's time). A scenario's ids share an xdist group: one worker
# checks both, the second reusing the network, world and map the first built (kept per process).
_CHECKED_META = {"urban-grid", "suite/cut-in"}


@pytest.mark.parametrize(
    "env_id",
    [
        pytest.param(i, marks=pytest.mark.xdist_group(f"env:{s}"))
        for i, s in sorted(env_ids().items())
        if not i.endswith("Meta-v0") or s in _CHECKED_META
    ],
)
def test_check_env_passes_for_every_registered_id(env_id):
    # The checker resets 13 times; the warm-up (large-area's 20 s of 750 road users is 26 s of SUMO steps
    # in all; urban-grid's 10 s, 13 s) is not what it checks: at most 2 s here.
    long_warmup = load_scenario(env_ids()[env_id], check_network=False).warmup > 2.0
    more = {"warmup_s": 2.0} if long_warmup else {}
    env = gym.make(env_id, render_mode="rgb_array", oracle_objects=True, oracle_points=True, points=True, **more)
    try:
        check_env(env.unwrapped)
    finally:
        env.close()
        env.close()  # twice is fine


def test_the_same_seed_gives_the_same_episode():
    # with background traffic and the stopped car in SUMO (its counterpart, simlidar.envs.sumo_actors)
    env = DriveEnv("suite/stopped-vehicle", oracle_objects=True)
    try:
        runs = []
        for _ in range(2):
            obs, _ = env.reset(seed=5)
            trace = [obs]
            for k in range(24):  # the stopped car appears after 2.1 s (at_m 79.6, trigger 55 m before it)
                obs, reward, *_ = env.step(np.array([0.5, 0.05 * np.sin(k)], np.float32))
                trace.append({**obs, "reward": np.float64(reward)})
            runs.append(trace)
            state = env.snapshot.state
            assert "event-0" in libsumo.vehicle.getIDList() and list(state.ids).count("event-0") == 1
            assert sum(i.startswith("car") for i in state.ids) >= 5  # SUMO's own cars
        for a, b in zip(*runs, strict=True):
            for key in a:
                np.testing.assert_array_equal(a[key], b[key], err_msg=key)
        other, _ = env.reset(seed=6)
        assert not np.array_equal(other["lidar"], runs[0][0]["lidar"])  # another seed, another episode
    finally:
        env.close()


def _episode(env, seed=5, steps=12):
    obs, info = env.reset(seed=seed)
    trace = [(obs, 0.0, info)]
    for k in range(steps):
        obs, reward, _, _, info = env.step(np.array([0.5, 0.05 * np.sin(k)], np.float32))
        trace.append((obs, reward, info))
    return trace


def test_without_the_lidar_an_episode_is_the_same_but_for_the_sweep():
    swept, blind = (
        DriveEnv("suite/stopped-vehicle", oracle_objects=True, lidar=on, render_mode="rgb_array")
        for on in (True, False)
    )
    try:
        with_lidar, without = _episode(swept), _episode(blind)
        assert "lidar" not in blind.observation_space.spaces and set(swept.observation_space.spaces) - {"lidar"} == set(
            blind.observation_space.spaces
        )
        for (a, reward_a, info_a), (b, reward_b, info_b) in zip(with_lidar, without, strict=True):
            assert blind.observation_space.contains(b) and "lidar" in a
            assert set(b) == set(a) - {"lidar"}
            for key in b:  # the pose too: the sensor's at the sweep's end, without a sweep
                np.testing.assert_array_equal(a[key], b[key], err_msg=key)
            assert reward_a == reward_b and info_a.keys() == info_b.keys()
            assert (
                all(np.array_equal(info_a[k], info_b[k]) for k in info_a if k != "ego")
                and info_a["ego"] == info_b["ego"]
            )
        picture = blind.render()  # the map, the route and the boxes, without points
        assert picture.dtype == np.uint8 and picture.ndim == 3 and len(np.unique(picture.reshape(-1, 3), axis=0)) > 3
    finally:
        swept.close()
        blind.close()
    with pytest.raises(ValueError, match=r"points and oracle_points .* need lidar=True"):
        DriveEnv("suite/stopped-vehicle", points=True, lidar=False)


def test_sumo_drivers_stop_behind_a_scripted_car_listed_once_where_its_script_puts_it():
    # The ego on SUMO's own driver (meta actions, keep lane) meets the stopped car as SUMO's drivers do:
    # were the car a ghost (labels only), SUMO would drive the ego into it.
    env = DriveEnv("suite/stopped-vehicle", action="meta")
    try:
        _, info = env.reset(options={"episode_seed": 0})
        at_m = info["event_params"]["events[0].at_m"]
        where = env.world.route.point_at(at_m)
        leaders, tracks = set(), set()
        for _ in range(120):
            _, _, terminated, truncated, info = env.step(int(MetaAction.KEEP_LANE))
            assert not (terminated or truncated)
            snap = env.snapshot
            ids = list(snap.state.ids)
            if "event-0" in ids:
                assert ids.count("event-0") == 1  # the script's row; SUMO's counterpart is hidden
                k = ids.index("event-0")
                np.testing.assert_allclose(snap.state.center[k, :2], where, atol=0.02)  # it creeps 1 mm/s
                tracks.add(int(snap.tracks[k]))
                lead = libsumo.vehicle.getLeader(env.world.ego_id, 100.0)
                leaders.add(lead[0] if lead else None)
        assert leaders == {"event-0"} and len(tracks) == 1
        assert info["ego"].speed < 0.05 and not info["collision"]
        # at rest behind it: the two half lengths (2.25 m each) and SUMO's minGap (2.5 m) short of its centre
        assert at_m - info["ego"].progress_m == pytest.approx(7.0, abs=0.3)
    finally:
        env.close()


def test_a_scripted_collision_terminates_with_the_flag():
    env = DriveEnv("suite/stopped-vehicle")
    try:
        env.reset(seed=0)
        for _ in range(200):
            _, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0], np.float32))
            if terminated or truncated:
                break
        assert terminated and info["collision"]
        assert reward < -50.0  # the collision penalty
    finally:
        env.close()


def test_a_swept_parameter_is_drawn_from_each_episode_seed():
    env = DriveEnv("suite/stopped-vehicle")  # at_m = { uniform = [50, 80] }
    try:
        drawn = [env.reset(options={"episode_seed": s})[1]["event_params"] for s in (1, 2, 1)]
    finally:
        env.close()
    assert drawn[0] == drawn[2] != drawn[1]
    assert all(50.0 <= d["events[0].at_m"] <= 80.0 for d in drawn)


def test_actions_outside_the_box_are_clipped_and_nan_is_refused():
    env = DriveEnv("suite/stopped-vehicle")
    try:
        env.reset(seed=1)
        _, _, _, _, a = env.step(np.array([100.0, 0.0]))  # clipped to +3 m/s²
        env.reset(seed=1)
        _, _, _, _, b = env.step(np.array([3.0, 0.0]))
        assert a["ego"].speed == b["ego"].speed
        with pytest.raises(ValueError, match="NaN"):
            env.step(np.array([np.nan, 0.0]))
        with pytest.raises(ValueError, match="shape"):
            env.step(np.array([1.0, 0.0, 0.0]))
    finally:
        env.close()
    meta = DriveEnv("suite/stopped-vehicle", action="meta")
    try:
        meta.reset(seed=1)
        meta.step(MetaAction.SLOWER)
        with pytest.raises(ValueError, match="meta action"):
            meta.step(7)
    finally:
        meta.close()


def test_a_second_env_ends_the_first_ones_episode_with_a_clear_error():
    a, b = DriveEnv("suite/stopped-vehicle"), DriveEnv("suite/stopped-vehicle")
    try:
        a.reset(seed=0)
        b.reset(seed=0)
        b.step(np.zeros(2, np.float32))
        with pytest.raises(RuntimeError, match="one simulation per process"):
            a.step(np.zeros(2, np.float32))
        a.reset(seed=0)  # and it can start again
        a.step(np.zeros(2, np.float32))
    finally:
        a.close()
        b.close()


def test_the_vector_env_steps_two_worlds_in_parallel():
    envs = make_vector_env("simlidar/SuiteStoppedVehicle-v0", 2)
    try:
        obs, _ = envs.reset(seed=[0, 1])
        assert obs["lidar"].shape[0] == 2
        for _ in range(3):
            obs, reward, *_ = envs.step(np.zeros((2, 2), np.float32))
        assert reward.shape == (2,) and obs["ego"].shape == (2, 4)
        assert not np.array_equal(obs["lidar"][0], obs["lidar"][1])  # two seeds, two worlds
    finally:
        envs.close()


def test_registration_is_in_the_simlidar_namespace():
    assert "simlidar/UrbanDrive-v0" in gym.registry
    assert simlidar.envs.env_id("suite/cut-in", "meta") == "simlidar/SuiteCutInMeta-v0"
    with pytest.raises(ValueError, match="unknown env id"):
        make_vector_env("simlidar/Nope-v0", 2)


def test_warmup_s_replaces_the_scenarios_warm_up():
    env = DriveEnv("suite/stopped-vehicle", warmup_s=1.5)
    try:
        env.reset(seed=1)
        assert env.world.inputs.warmup == 1.5 and env.snapshot.state.time == pytest.approx(1.6)
    finally:
        env.close()
    for bad in (-1.0, float("nan"), "5"):
        with pytest.raises(ValueError, match="warmup_s must be"):
            DriveEnv("suite/stopped-vehicle", warmup_s=bad)
