import numpy as np
import pytest

from simlidar.sensor import LidarSpec, SpecError, known_presets, load_spec
from simlidar.sensor.spec import level_from_sensor, mount_pose, mount_roll_pitch, rpy_matrix

HDL32E_DEG = [
    10.67, 9.33, 8.00, 6.67, 5.33, 4.00, 2.67, 1.33, 0.00, -1.33, -2.67, -4.00, -5.33, -6.67, -8.00, -9.33,
    -10.67, -12.00, -13.33, -14.67, -16.00, -17.33, -18.67, -20.00, -21.33, -22.67, -24.00, -25.33, -26.67,
    -28.00, -29.33, -30.67,
]  # fmt: skip


def test_presets_exist():
    assert set(known_presets()) >= {"hdl32e", "hdl64e", "os1-64", "os1-128", "vls128"}


def test_hdl32e_beam_table_is_the_manuals():
    spec = load_spec("hdl32e")
    np.testing.assert_allclose(np.degrees(spec.elevation), HDL32E_DEG, atol=0.006)
    assert spec.shape == (32, 1085)
    assert spec.rotation_hz == 20.0
    np.testing.assert_array_equal(spec.azimuth_offset, 0.0)


@pytest.mark.parametrize(
    ("name", "rows", "columns", "top", "bottom"),
    [
        ("hdl64e", 64, None, 2.1, -24.9),
        ("os1-64", 64, 2048, 22.5, -22.5),
        ("os1-128", 128, 2048, 22.5, -22.5),
        ("vls128", 128, None, 15.0, -25.0),
    ],
)
def test_preset_beam_tables(name, rows, columns, top, bottom):
    spec = load_spec(name)
    assert spec.rows == rows
    if columns is not None:
        assert spec.columns == columns
    deg = np.degrees(spec.elevation)
    assert np.all(np.diff(deg) < 0), "row 0 must be the highest beam, strictly descending"
    assert deg[0] <= top + 1e-9 and deg[-1] >= bottom - 1e-9
    assert deg[0] - deg[-1] > 0.8 * (top - bottom), "the table must span the sensor's field of view"
    assert spec.azimuth_offset.shape == (rows,)
    assert spec.rotation_hz == 10.0


def test_vls128_exact_end_beams():
    deg = np.degrees(load_spec("vls128").elevation)
    assert deg[0] == pytest.approx(15.0, abs=1e-3)
    assert deg[-1] == pytest.approx(-25.0, abs=1e-3)


def test_column_azimuths_follow_the_convention():
    spec = load_spec("os1-64")
    az = spec.azimuth
    assert az[0] == pytest.approx(np.pi - np.pi / 2048)
    assert az[-1] == pytest.approx(-np.pi + np.pi / 2048)
    assert az[1023] > 0 > az[1024]  # forward sits between the middle columns


def write(tmp_path, text):
    path = tmp_path / "my-lidar.toml"
    path.write_text(text)
    return path


GOOD = """
name = "my-lidar"
rotation_hz = 10.0
columns = 360
elevation_deg = [2.0, 0.0, -2.0, -4.0]
min_range = 0.5
max_range = 80.0
range_noise_std = 0.01
[mount]
xyz = [0.0, 0.0, 2.0]
rpy = [0.0, 0.0, 0.0]
"""


def test_custom_spec_file(tmp_path):
    spec = load_spec(write(tmp_path, GOOD))
    assert spec.name == "my-lidar"
    np.testing.assert_allclose(spec.elevation, np.radians([2.0, 0.0, -2.0, -4.0]))
    np.testing.assert_allclose(spec.mount[:3, 3], [0.0, 0.0, 2.0])
    assert spec.period == pytest.approx(0.1)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("elevation_deg = [2.0, 0.0, -2.0, -4.0]", "elevation_deg = [2.0, -2.0, 0.0, -4.0]"), "not sorted"),
        (("elevation_deg = [2.0, 0.0, -2.0, -4.0]", "elevation_deg = [95.0, 0.0, -2.0, -4.0]"), "out of range"),
        (("columns = 360", "columns = 0"), "columns"),
        (("max_range = 80.0", "max_range = 0.1"), "max_range"),
        (("rotation_hz = 10.0", "rotation_hz = 10.0\nbeams = 4"), "unknown key 'beams'"),
        (("columns = 360", "columns = 360.5"), "columns"),
        (("range_noise_std = 0.01", "range_noise_std = nan"), "range_noise_std"),
    ],
)
def test_bad_spec_files_name_the_culprit(tmp_path, change, message):
    path = write(tmp_path, GOOD.replace(*change))
    with pytest.raises(SpecError, match=message) as info:
        load_spec(path)
    assert str(path) in str(info.value)


def test_unknown_preset_and_missing_file():
    with pytest.raises(SpecError, match=r"unknown sensor preset 'hdl99'.*hdl32e"):
        load_spec("hdl99")
    with pytest.raises(SpecError, match="not found"):
        load_spec("/nonexistent/lidar.toml")


def test_spec_validates_in_code_too():
    with pytest.raises(SpecError, match="azimuth_offset"):
        LidarSpec("x", elevation=[0.1, 0.0], columns=8, rotation_hz=10, min_range=0, max_range=10, azimuth_offset=[0.0])


@pytest.mark.parametrize(("rpy", "what"), [("[0.2, 0.0, 0.0]", "roll 11.5"), ("[0.0, -0.18, 0.0]", "pitch -10.3")])
def test_a_mount_tilted_beyond_ten_degrees_is_refused(tmp_path, rpy, what):
    with pytest.raises(SpecError, match=rf"mount\.rpy.*{what} deg is beyond ±10 deg"):
        load_spec(write(tmp_path, GOOD.replace("rpy = [0.0, 0.0, 0.0]", f"rpy = {rpy}")))
    # nuScenes' 1.4 degrees, and any yaw, are fine
    load_spec(write(tmp_path, GOOD.replace("rpy = [0.0, 0.0, 0.0]", "rpy = [0.0059, 0.0242, 3.0]")))


def test_a_spec_built_in_code_refuses_a_tilt_beyond_ten_degrees_too():
    spec = load_spec("hdl32e")
    with pytest.raises(SpecError, match=r"^sensor 'hdl32e': mount: pitch -10\.3 deg is beyond ±10 deg$"):
        spec.with_overrides(mount=mount_pose([0.0, 0.0, 1.8], [0.0, -0.18, 0.0]))


def test_the_level_frame_of_a_mount():
    # level <- sensor is Ry(pitch) Rx(roll): the yaw stays in the sensor's heading, the level frame's own
    roll, pitch, yaw = 0.02, -0.05, 2.5
    level = level_from_sensor(mount_pose([0.3, 0.0, 1.8], [roll, pitch, yaw]))
    np.testing.assert_allclose(level[:3, :3], rpy_matrix(roll, pitch, 0.0), atol=1e-12)
    assert np.all(level[:3, 3] == 0) and np.all(level[3] == [0, 0, 0, 1])
    np.testing.assert_allclose(mount_roll_pitch(mount_pose([0, 0, 0], [roll, pitch, yaw])), (roll, pitch))
    # a level mount (any yaw) gives the identity exactly, so its labels keep their bytes
    flat = load_spec("hdl32e").with_overrides(mount=mount_pose([0.0, 0.0, 1.8], [0.0, 0.0, 1.0]))
    assert not flat.tilted and np.array_equal(flat.level, np.eye(4))
