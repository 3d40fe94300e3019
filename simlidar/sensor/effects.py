"""Sensor effects: range noise, return intensity, ray drop, range cut. Each one switchable.

Intensity law (the LiDAR equation for an extended Lambertian target):

    I = rho * cos(theta) * exp(-2 * alpha * r) * (r0 / max(r, r0))**2

``rho`` is the surface's reflectivity, ``theta`` the angle between the ray and the surface
normal, ``alpha`` the air's one-way extinction coefficient (two-way path, Beer-Lambert), and the
1/r^2 falloff of the returned power starts at ``r0 = NEAR_FIELD_RANGE``: inside it real
receivers' optical overlap and gain control flatten the response, so the near field reports
rho * cos(theta). The reported intensity therefore reads as calibrated reflectivity up close
and fades with range and grazing incidence beyond, which is what makes far, grazing road
returns weak and the first to be lost.

Detection: a return is detected with probability

    p(I) = 1 / (1 + (I_min / I)**DETECTION_EXPONENT)

a logistic in ln(I) (slope 4: from 27 % to 73 % over a factor 1.6 in intensity), where ``I_min``
is the intensity of a 10 %-reflective target at normal incidence at the spec's
``range_at_10pct`` (the datasheet's range figure), so such a target is seen half the time there.
On top, a random fraction ``drop_probability`` of returns is lost regardless.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .spec import LidarSpec

__all__ = [
    "DETECTION_EXPONENT",
    "NEAR_FIELD_RANGE",
    "SPLITMIX64",
    "Effects",
    "detection_probability",
    "detection_threshold",
    "draws_from_bits",
    "normal_quantile",
    "pixel_words",
    "pixel_words_at",
    "return_intensity",
]

NEAR_FIELD_RANGE = 10.0  # m
DETECTION_EXPONENT = 4  # slope of the detection logistic in ln(intensity)


# Peter Acklam's rational approximation of the standard normal quantile (relative error < 1.2e-9).
_ACKLAM_A = (-3.969683028665376e01, 2.209460984245205e02, -2.759285104469687e02, 1.383577518672690e02,
             -3.066479806614716e01, 2.506628277459239e00)  # fmt: skip
_ACKLAM_B = (-5.447609879822406e01, 1.615858368580409e02, -1.556989798598866e02, 6.680131188771972e01,
             -1.328068155288572e01)  # fmt: skip
_ACKLAM_C = (-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e00, -2.549732539343734e00,
             4.374664141464968e00, 2.938163982698783e00)  # fmt: skip
_ACKLAM_D = (7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e00, 3.754408661907416e00)
_ACKLAM_LOW = 0.02425


# SplitMix64's increment and its two multipliers (the kernels use the same ones).
SPLITMIX64 = (np.uint64(0x9E3779B97F4A7C15), np.uint64(0xBF58476D1CE4E5B9), np.uint64(0x94D049BB133111EB))
_GOLDEN, _MIX1, _MIX2 = SPLITMIX64


def pixel_words(key: int, n: int) -> np.ndarray:
    """Pixel i's random 64-bit word for a sweep seeded with ``key``: SplitMix64 output number i + 1.

    A counter-based stream: each pixel's word is a function of (key, i) alone, so the sweep's
    threads draw their own pixels' words in place, in any order, and a pixel's result never
    depends on how the image was split. The sweep takes ``key`` from its Generator (one word).
    """
    return pixel_words_at(key, np.arange(n))


def pixel_words_at(key: int, index: np.ndarray) -> np.ndarray:
    """The words of :func:`pixel_words` of the pixels ``index`` (flat pixel numbers) alone."""
    with np.errstate(over="ignore"):
        z = np.uint64(key) + ((np.asarray(index, dtype=np.uint64) + np.uint64(1)) * _GOLDEN)
        z = (z ^ (z >> np.uint64(30))) * _MIX1
        z = (z ^ (z >> np.uint64(27))) * _MIX2
    return z ^ (z >> np.uint64(31))


def draws_from_bits(bits: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A standard normal and a uniform [0, 1) draw per pixel from one random 64-bit word each.

    The high 32 bits give p in (0, 1), turned into the normal by the normal quantile; the low
    32 bits give the uniform. The sweep kernel does exactly this per pixel with the words of
    :func:`pixel_words` (the two are held equal by the tests).
    """
    bits = np.asarray(bits, dtype=np.uint64)
    p = ((bits >> np.uint64(32)).astype(np.float64) + 0.5) / 2.0**32
    uniform = (bits & np.uint64(0xFFFFFFFF)).astype(np.float64) / 2.0**32
    return normal_quantile(p), uniform


def normal_quantile(p: np.ndarray) -> np.ndarray:
    """Inverse of the standard normal CDF for p in (0, 1) (Acklam; relative error < 1.2e-9)."""
    p = np.asarray(p, dtype=np.float64)
    a, b, c, d = _ACKLAM_A, _ACKLAM_B, _ACKLAM_C, _ACKLAM_D
    out = np.empty_like(p)
    mid = (p >= _ACKLAM_LOW) & (p <= 1 - _ACKLAM_LOW)
    q = p[mid] - 0.5
    r = q * q
    num = ((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]
    den = ((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0
    out[mid] = num * q / den
    tail = ~mid
    q = np.sqrt(-2.0 * np.log(np.minimum(p[tail], 1 - p[tail])))
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / (
        (((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0
    )
    out[tail] = np.where(p[tail] < 0.5, x, -x)
    return out


@dataclass(frozen=True)
class Effects:
    """Which effects a sweep applies. The default is the real sensor; ``ideal()`` is exact geometry."""

    noise: bool = True  # Gaussian range noise with the spec's sigma
    intensity: bool = True  # the intensity law above; off: intensity = surface reflectivity
    drop: bool = True  # intensity/range-driven and random ray drop
    range_cut: bool = True  # returns outside [min_range, max_range] are removed

    @classmethod
    def ideal(cls) -> Effects:
        return cls(noise=False, intensity=False, drop=False, range_cut=False)


def return_intensity(reflectivity, cos_incidence, distance, attenuation: float) -> np.ndarray:
    """The intensity law of this module, float32 like its inputs."""
    r = np.asarray(distance, dtype=np.float32)
    falloff = np.square(np.float32(NEAR_FIELD_RANGE) / np.maximum(r, np.float32(NEAR_FIELD_RANGE)))
    out = np.asarray(reflectivity, dtype=np.float32) * np.abs(np.asarray(cos_incidence, dtype=np.float32)) * falloff
    if attenuation > 0:
        out *= np.exp(np.float32(-2.0 * attenuation) * r)
    return out


def detection_threshold(spec: LidarSpec) -> float:
    """I_min: intensity of a 10 % target at normal incidence at ``range_at_10pct``."""
    return float(return_intensity(0.1, 1.0, spec.range_at_10pct, spec.attenuation))


def detection_probability(intensity, threshold: float) -> np.ndarray:
    """Probability that a return of this intensity is detected (0.5 at the threshold)."""
    intensity = np.asarray(intensity, dtype=np.float64)
    with np.errstate(divide="ignore"):
        ratio = np.where(intensity > 0, threshold / np.where(intensity > 0, intensity, 1.0), np.inf)
    return (1.0 / (1.0 + ratio**DETECTION_EXPONENT)).astype(np.float32)


def apply_effects(
    spec: LidarSpec,
    effects: Effects,
    distance: np.ndarray,
    reflectivity: np.ndarray,
    cos_incidence: np.ndarray,
    normal: np.ndarray | None,
    uniform: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Measured range, intensity and kept-mask of returns (all (M,) float32 arrays).

    ``distance`` is the true range (``inf`` where nothing was hit). ``normal`` and ``uniform``
    are the random draws for these rays (standard normal and uniform [0, 1)); the caller
    draws them for every pixel in a fixed order, so a seed gives the same bytes whatever the
    scene or the number of threads. They may be None where the effect that uses them is off.
    """
    distance = np.asarray(distance, dtype=np.float32)
    with np.errstate(invalid="ignore", over="ignore"):
        physical = return_intensity(reflectivity, cos_incidence, distance, spec.attenuation)
        measured = distance
        if effects.noise and spec.range_noise_std > 0:
            measured = distance + normal * np.float32(spec.range_noise_std)
        keep = np.isfinite(measured) & (measured > 0)
        if effects.drop:
            p_keep = detection_probability(physical, detection_threshold(spec)) * np.float32(
                1.0 - spec.drop_probability
            )
            keep &= uniform < p_keep
        if effects.range_cut:
            keep &= (measured >= spec.min_range) & (measured <= spec.max_range)
    intensity = physical if effects.intensity else np.asarray(reflectivity, dtype=np.float32)
    return measured, intensity, keep
