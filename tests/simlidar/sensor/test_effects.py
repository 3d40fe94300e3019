"""Sensor effects: the intensity law by hand, and each effect's statistics in full sweeps."""

import numpy as np
import pytest

from simlidar.geometry import pose_from_xyz_yaw
from simlidar.lidar import SpinningLidar
from simlidar.scenes import quad
from simlidar.sensor import Effects, LidarSpec, detection_probability, detection_threshold, return_intensity
from simlidar.sensor.effects import apply_effects, draws_from_bits, normal_quantile, pixel_words


def spec(**kw):
    values = dict(
        name="fx",
        elevation=np.radians(np.linspace(8, -8, 33)),
        columns=2048,
        rotation_hz=10.0,
        min_range=0.5,
        max_range=100.0,
        range_noise_std=0.0,
        drop_probability=0.0,
        range_at_10pct=60.0,
        attenuation=0.0,
    )
    values.update(kw)
    return LidarSpec(**values)


def wall(distance, reflectivity, half=40.0):
    """A wall facing the sensor at x = distance; only its central part is seen at near-normal incidence."""
    d = distance
    return quad([[d, -half, -half], [d, half, -half], [d, half, half], [d, -half, half]], reflectivity=reflectivity)


def sweep(lidar_spec, scene, effects, seed=0):
    p = pose_from_xyz_yaw(0, 0, 0, 0)
    return SpinningLidar(lidar_spec, scene).sweep(p, p, 1.0, effects=effects, rng=seed)


def test_intensity_law_by_hand():
    # rho cos(theta) (r0 / max(r, r0))^2 exp(-2 alpha r), r0 = 10 m
    assert return_intensity(0.5, 1.0, 20.0, 0.0) == pytest.approx(0.125)
    assert return_intensity(0.5, 0.5, 5.0, 0.0) == pytest.approx(0.25)  # inside the near field
    assert return_intensity(1.0, 1.0, 100.0, 0.001) == pytest.approx(0.01 * np.exp(-0.2), rel=1e-6)
    s = spec(range_at_10pct=50.0, attenuation=0.0)
    assert detection_threshold(s) == pytest.approx(0.1 * (10 / 50) ** 2)
    assert detection_probability(detection_threshold(s), detection_threshold(s)) == pytest.approx(0.5)
    assert detection_probability(10 * detection_threshold(s), detection_threshold(s)) > 0.99


def test_range_noise_has_the_specs_sigma():
    s = spec(range_noise_std=0.05)
    scene = wall(15.0, 0.8)
    ideal = sweep(s, scene, Effects.ideal())
    noisy = sweep(s, scene, Effects(noise=True, intensity=False, drop=False, range_cut=False), seed=1)
    both = ideal.valid & noisy.valid
    err = (noisy.range - ideal.range)[both]
    assert both.sum() > 20000
    assert abs(err.mean()) < 0.002
    assert err.std() == pytest.approx(0.05, rel=0.03)
    # Points move along their rays: the noisy point is the ideal one scaled by the noisy range.
    ratio = np.linalg.norm(noisy.xyz[both], axis=1) / np.linalg.norm(ideal.xyz[both], axis=1)
    np.testing.assert_allclose(ratio, noisy.range[both] / ideal.range[both], rtol=1e-5)


def test_random_drop_fraction():
    s = spec(drop_probability=0.2)
    scene = wall(8.0, 0.9)  # strong returns: only the random part drops
    ideal = sweep(s, scene, Effects.ideal())
    dropped = sweep(s, scene, Effects(noise=False, intensity=True, drop=True, range_cut=True), seed=2)
    seen = ideal.valid.sum()
    assert 1 - dropped.valid.sum() / seen == pytest.approx(0.2, abs=0.01)
    assert not (dropped.valid & ~ideal.valid).any()


def test_weak_returns_drop_at_the_rated_range():
    # A 10 % target at the rated range, near-normal incidence, is seen about half the time.
    s = spec(range_at_10pct=60.0)
    scene = wall(60.0, 0.1, half=6.0)
    got = sweep(s, scene, Effects(noise=False, intensity=True, drop=True, range_cut=True), seed=3)
    ideal = sweep(s, scene, Effects.ideal())
    assert ideal.valid.sum() > 500
    assert got.valid.sum() / ideal.valid.sum() == pytest.approx(0.5, abs=0.06)
    brighter = sweep(s, wall(60.0, 0.4, half=6.0), Effects(noise=False, drop=True), seed=3)
    assert brighter.valid.sum() / ideal.valid.sum() > 0.95


def test_range_cut():
    s = spec(min_range=5.0, max_range=30.0)
    assert not sweep(s, wall(3.0, 0.9, half=1.0), Effects(noise=False, drop=False)).valid.any()
    assert sweep(s, wall(3.0, 0.9, half=1.0), Effects.ideal()).valid.any()
    assert not sweep(s, wall(35.0, 0.9), Effects(noise=False, drop=False)).valid.any()
    assert sweep(s, wall(20.0, 0.9), Effects(noise=False, drop=False)).valid.any()
    assert sweep(s, wall(35.0, 0.9), Effects.ideal()).valid.any()


def test_intensity_off_reports_reflectivity():
    got = sweep(spec(), wall(30.0, 0.35), Effects(noise=False, intensity=False, drop=False))
    np.testing.assert_allclose(got.intensity[got.valid], 0.35, rtol=1e-6)
    on = sweep(spec(), wall(30.0, 0.35), Effects(noise=False, intensity=True, drop=False))
    assert on.intensity[on.valid].max() <= 0.35 * (10 / 30) ** 2 + 1e-6


def test_kernel_effects_match_the_numpy_reference():
    rng = np.random.default_rng(0)
    n = 20000
    s = spec(range_noise_std=0.03, drop_probability=0.05, attenuation=2e-4, min_range=1.0, max_range=90.0)
    dist = rng.uniform(0.0, 120.0, n).astype(np.float32)
    dist[rng.random(n) < 0.1] = np.inf
    refl = rng.uniform(0, 1, n).astype(np.float32)
    cos = rng.uniform(0, 1, n).astype(np.float32)
    key = 0x0123456789ABCDEF
    normal, uniform = draws_from_bits(pixel_words(key, n))
    for effects in (Effects(), Effects.ideal(), Effects(noise=False), Effects(drop=False), Effects(intensity=False)):
        ref_m, ref_i, ref_k = apply_effects(s, effects, dist, refl, cos, normal.astype(np.float32), uniform)
        lidar = SpinningLidar(
            s.with_overrides(elevation=[0.0], azimuth_offset=None, columns=n),
            quad([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]),
        )
        got = _finish(lidar, effects, dist, refl, cos, key)
        assert (got["valid"] != ref_k).sum() <= 2  # float32 vs float64 at the drop threshold
        both = got["valid"] & ref_k
        np.testing.assert_allclose(got["range"][both], ref_m[both], rtol=1e-6)
        np.testing.assert_allclose(got["intensity"][both], ref_i[both], rtol=1e-5)


def _finish(lidar, effects, dist, refl, cos, key):
    from simlidar import kernels
    from simlidar.sensor.effects import NEAR_FIELD_RANGE

    n = len(dist)
    s = lidar.spec
    out = {k: np.zeros(n, np.float32) for k in ("range", "intensity")}
    out["valid"] = np.zeros(n, bool)
    xyz, vel = np.zeros((n, 3), np.float32), np.zeros((n, 3), np.float32)
    label, inst = np.zeros(n, np.uint8), np.zeros(n, np.int32)
    kernels.finish_pixels(
        0, n, dist, refl, cos, np.uint64(key), s.range_noise_std, effects.noise, effects.intensity,
        effects.drop, effects.range_cut, s.attenuation, NEAR_FIELD_RANGE, detection_threshold(s),
        1.0 - s.drop_probability, s.min_range, s.max_range, np.zeros(n), np.zeros(3), np.eye(3),
        np.zeros((n, 3), np.float32), out["range"], out["intensity"], xyz, out["valid"], label, inst, vel,
    )  # fmt: skip
    return out


def test_normal_quantile_inverts_the_normal_cdf():
    from math import erfc, sqrt

    # The lower half (the upper one is its mirror image), where erfc gives the CDF to full precision.
    p = np.concatenate([np.linspace(1e-9, 0.5, 20001), np.geomspace(1e-15, 1e-3, 200), [0.02425]])
    x = normal_quantile(p)
    cdf = np.array([0.5 * erfc(-v / sqrt(2)) for v in x])
    # One Newton step on the exact CDF gives the true quantile to far better than the claim.
    exact = x - (cdf - p) / (np.exp(-0.5 * x * x) / sqrt(2 * np.pi))
    np.testing.assert_allclose(x, exact, rtol=1.2e-9, atol=1e-12)
    normal, uniform = draws_from_bits(pixel_words(12345, 200000))
    assert abs(normal.mean()) < 0.01 and normal.std() == pytest.approx(1.0, abs=0.01)
    assert 0 <= uniform.min() and uniform.max() < 1 and uniform.mean() == pytest.approx(0.5, abs=0.005)
    assert abs(np.corrcoef(normal, uniform)[0, 1]) < 0.01


def test_pixel_words_are_splitmix64():
    # SplitMix64's first outputs from seed 0 (Steele, Lea & Flood's reference values).
    assert pixel_words(0, 3).tolist() == [0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F]
    words = pixel_words(2**64 - 1, 100000)  # the counter wraps without error
    assert len(np.unique(words)) == len(words)
    # neighbouring pixels' draws are uncorrelated
    normal, uniform = draws_from_bits(words)
    assert abs(np.corrcoef(normal[:-1], normal[1:])[0, 1]) < 0.02
    assert abs(np.corrcoef(uniform[:-1], uniform[1:])[0, 1]) < 0.02
