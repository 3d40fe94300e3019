"""The ego's own body in the sweep (issue 17 §4): which pixels it blocks, against a hand-worked box and
against the body cast as an actor in the world scene at the ego's interpolated pose."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from simlidar.assets import make_asset
from simlidar.classes import Semantic
from simlidar.geometry import invert, make_pose, pose_from_xyz_yaw
from simlidar.lidar import ActorPoses, SpinningLidar
from simlidar.mesh import LabelledMesh
from simlidar.scenes import synthetic_city
from simlidar.sensor import Effects, LidarSpec, SpecError, load_spec, spec_to_dict
from simlidar.sensor.spec import spec_from_dict

BODY_ID = 999  # the body's instance id when the reference casts it as an actor
H = 1.5  # the car body's height (m)


def _lift(z: float) -> np.ndarray:
    return make_pose(np.eye(3), [0.0, 0.0, z])


def _box(size, semantic=Semantic.VEHICLE, centre=(0.0, 0.0, 0.0)) -> LabelledMesh:
    return LabelledMesh.from_trimesh(trimesh.creation.box(size, transform=make_pose(np.eye(3), centre)), semantic, 0.5)


def _box_sensor() -> LidarSpec:
    # 5 beams, 8 columns (azimuths ±22.5, ±67.5, ±112.5, ±157.5 deg), 2 m above the vehicle frame's origin
    return LidarSpec(
        name="box", elevation=np.radians([10.0, 0.0, -20.0, -45.0, -70.0]), columns=8, rotation_hz=10.0,
        min_range=0.1, max_range=100.0, mount=_lift(2.0), ego_body="drop",
    )  # fmt: skip


def test_a_box_body_under_the_sensor_blocks_the_pixels_worked_out_by_hand():
    spec = _box_sensor()
    ground = _box([200.0, 200.0, 1.0], Semantic.ROAD, centre=(0.0, 0.0, -0.5))  # its top at z = 0
    lidar = SpinningLidar(spec, ground, threads=1)
    # a 4 x 2 x 1.5 m box on the ground under the sensor: its roof 0.5 m below the sensor
    body = lidar.ego_body(_box([4.0, 2.0, H]), invert(spec.mount) @ _lift(H / 2))
    # a beam at elevation e < 0 meets the roof plane at horizontal distance 0.5 / tan(-e), inside the roof
    # where |d cos az| <= 2 and |d sin az| <= 1 (else it passes the roof's edge above the side and
    # misses the box): -70 and -45 deg everywhere (d = 0.18, 0.5), -20 deg (d = 1.37) only at
    # azimuth ±22.5 and ±157.5 deg; the level and upward beams never
    az = np.radians([157.5, 112.5, 67.5, 22.5, -22.5, -67.5, -112.5, -157.5])
    np.testing.assert_allclose(spec.azimuth, az)
    want = np.zeros((5, 8), bool)
    want[2] = [True, False, False, True, True, False, False, True]
    want[3:] = True
    assert np.array_equal(body.blocks.reshape(5, 8), want)
    r = np.broadcast_to(0.5 / np.sin(-spec.elevation[2:])[:, None], (3, 8))
    np.testing.assert_allclose(body.dist.reshape(5, 8)[2:][want[2:]], r[want[2:]], rtol=1e-6)

    still = spec.sensor_pose(pose_from_xyz_yaw(0.0, 0.0, 0.0, 0.0))
    sweep, mask = lidar.sweep_with_body(still, still, 1.0, effects=Effects.ideal(), body=body)
    bare = lidar.sweep(still, still, 1.0, effects=Effects.ideal())
    assert np.array_equal(mask, want)
    assert bare.valid[want].all() and (bare.label[want] == Semantic.ROAD).all()  # the ground was there
    assert not sweep.valid[mask].any() and not sweep.range[mask].any() and not sweep.label[mask].any()
    for name in ("range", "intensity", "xyz", "valid", "label", "instance", "velocity"):  # the rest as it was
        assert np.array_equal(getattr(sweep, name)[~mask], getattr(bare, name)[~mask]), name


@pytest.fixture(scope="module")
def city():
    """hdl32e over synthetic_city(0), a car's body on the ego and a parked car beside it; the ego moves
    1 m and turns 0.05 rad over the sweep (a hard turn at speed: the rolling shutter matters)."""
    spec = load_spec("hdl32e")
    car = make_asset("car", 4.6, 1.9, H).mesh
    lidar = SpinningLidar(spec, synthetic_city(0), [car], threads=2)
    v0, v1 = pose_from_xyz_yaw(0.0, 0.0, 0.0, 0.0), pose_from_xyz_yaw(1.0, 0.1, 0.0, 0.05)
    parked = pose_from_xyz_yaw(7.0, -2.8, H / 2, 0.1)
    return spec, car, lidar, v0, v1, parked


def _reference(lidar, spec, v0, v1, parked, effects):
    """The slow reference: the body added to the world scene as one more actor, at the ego's pose
    interpolated to each pixel's firing time (as any actor's), cast by the engine's actor pass."""
    actors = ActorPoses([0, 0], [3, BODY_ID], [parked, v0 @ _lift(H / 2)], [parked, v1 @ _lift(H / 2)])
    return lidar.sweep(spec.sensor_pose(v0), spec.sensor_pose(v1), 1.0, actors, effects, rng=5)


def _ours(lidar, spec, car, v0, v1, parked, effects, keep):
    body = lidar.ego_body(car, invert(spec.mount) @ _lift(H / 2), keep=keep)
    actors = ActorPoses([0], [3], [parked], [parked])
    return lidar.sweep_with_body(spec.sensor_pose(v0), spec.sensor_pose(v1), 1.0, actors, effects, 5, body=body)


def test_the_mask_equals_the_body_cast_in_the_world_scene(city):
    spec, car, lidar, v0, v1, parked = city
    ref = _reference(lidar, spec, v0, v1, parked, Effects.ideal())
    sweep, mask = _ours(lidar, spec, car, v0, v1, parked, Effects.ideal(), keep=True)
    assert 0.05 < mask.mean() < 0.2  # the roof and the bonnet below the hdl32e's lower beams
    assert np.array_equal(mask, ref.instance == BODY_ID)
    # ranges agree to the rigid link's interpolation error of the reference (the sensor and the body are
    # interpolated apart there): under a millimetre, but for a grazed edge of the body
    off = np.abs(sweep.range - ref.range)[mask]
    assert np.median(off) < 1e-5 and (off > 1e-3).sum() <= 5
    assert np.array_equal(sweep.range[~mask], ref.range[~mask]) and np.array_equal(sweep.label[~mask], ref.label[~mask])


def test_kept_self_returns_are_measured_as_the_reference_and_carry_the_ego_class(city):
    spec, car, lidar, v0, v1, parked = city
    ref = _reference(lidar, spec, v0, v1, parked, Effects())  # noise, intensity law, drop, range cut
    sweep, mask = _ours(lidar, spec, car, v0, v1, parked, Effects(), keep=True)
    # the same draws decide the same drops and cuts (the hdl32e's 1 m minimum range cuts most of the roof),
    # but at a grazed edge of the body, where the two casts may meet different faces (two pixels here)
    assert (sweep.valid[mask] != ref.valid[mask]).sum() <= 5
    kept = mask & sweep.valid & ref.valid
    assert kept.sum() > 500 and (ref.instance[kept] == BODY_ID).all()
    assert (sweep.label[kept] == Semantic.EGO).all() and not sweep.instance[mask].any()
    np.testing.assert_allclose(sweep.range[kept], ref.range[kept], atol=2e-3)
    np.testing.assert_allclose(sweep.intensity[kept], ref.intensity[kept], rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(sweep.xyz[kept], ref.xyz[kept], atol=2e-3)
    np.testing.assert_allclose(sweep.velocity[kept], ref.velocity[kept], atol=0.05)  # m/s: the same 20 m/s turn
    assert not sweep.valid[mask & (sweep.range == 0)].any()


def test_self_returns_never_carry_an_actors_instance():
    # a pedestrian right in front of the bonnet: the hdl32e's lower beams that would reach it meet the body
    spec = load_spec("hdl32e")
    car = make_asset("car", 4.6, 1.9, H).mesh
    walker = _box([0.4, 0.6, 1.2], Semantic.PEDESTRIAN)
    lidar = SpinningLidar(spec, synthetic_city(0), [walker], threads=2)
    body = lidar.ego_body(car, invert(spec.mount) @ _lift(H / 2))
    still = spec.sensor_pose(pose_from_xyz_yaw(0.0, 0.0, 0.0, 0.0))
    at = pose_from_xyz_yaw(2.6, 0.0, 0.6, 0.0)
    actors = ActorPoses([0], [7], [at], [at])
    bare = lidar.sweep(still, still, 1.0, actors, Effects.ideal())
    sweep, mask = lidar.sweep_with_body(still, still, 1.0, actors, Effects.ideal(), body=body)
    assert (bare.instance[mask] == 7).sum() > 10  # it would have been seen through the body
    assert not sweep.instance[mask].any() and (sweep.instance == 7).any()  # its top is still seen


def test_off_is_todays_sweep_and_bytes(city_sweep):
    from simlidar.lidar import SpinningLidar

    assert LidarSpec.__dataclass_fields__["ego_body"].default == "off"  # a spec made in code has no body
    assert city_sweep.digest(city_sweep.sweep()) == city_sweep.todays_sha256
    # no body given is the very sweep, and no mask
    spec = load_spec("hdl32e")
    lidar = SpinningLidar(spec, synthetic_city(0), threads=1)
    pose = spec.sensor_pose(np.eye(4))
    sweep, mask = lidar.sweep_with_body(pose, pose, 1.0, rng=3)
    assert mask is None and city_sweep.digest(sweep) == city_sweep.digest(lidar.sweep(pose, pose, 1.0, rng=3))


def test_the_switch_is_checked_and_recorded():
    spec = load_spec("os1-64")
    assert spec.ego_body == "drop"  # the presets are the real car
    assert spec_to_dict(spec)["ego_body"] == "drop" and LidarSpec(**spec_to_dict(spec)).ego_body == "drop"
    off = spec.with_overrides(ego_body="off")
    assert "ego_body" not in spec_to_dict(off)  # a manifest of an off sensor is as before it existed
    assert LidarSpec(**spec_to_dict(off)).ego_body == "off"  # and an old manifest reads as off
    with pytest.raises(SpecError, match=r"^sensor 'os1-64': ego_body = 'on' is invalid, expected one of 'off'"):
        spec.with_overrides(ego_body="on")
    data = {"name": "x", "columns": 4, "rotation_hz": 10.0, "min_range": 0.1, "max_range": 10.0, "elevation": [0.0]}
    with pytest.raises(SpecError, match=r"^mine.toml: sensor 'x': ego_body = 1 is invalid"):
        spec_from_dict({**data, "ego_body": 1}, "mine.toml")


def test_bench_times_the_body_dropped_and_kept_against_the_sweep_without_it():
    from simlidar.bench import run_ego_body_bench

    rows = run_ego_body_bench(load_spec("hdl32e"), sweeps=2, actors=3, threads=1)
    assert [r["ego_body"] for r in rows] == ["off", "drop", "keep"] and rows[0]["ratio_to_today"] == 1.0
    assert rows[0]["masked"] == 0.0 and 0.05 < rows[1]["masked"] == rows[2]["masked"] < 0.2
    assert all(r["ms_per_sweep"] > 0 for r in rows) and rows[1]["body_cast_ms"] > 0
