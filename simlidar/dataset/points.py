"""How format v2 stores a sweep's points: exactly, as a small difference from a prediction.

A point is its range along the beam, seen from where the sensor was when the beam fired:
``xyz = u shift + range Exp(u w) d`` in the end frame (simlidar.lidar; u in [-1, 0] the firing time
in rotations, ``shift`` and ``w`` the sensor's motion over the sweep, ``d`` the beam direction).
v2 predicts each point from the stored range and motion with the first-order rotation
``d + u (w x d)`` (millimetres off at most while turning) and stores the float32 difference in
units of the last place: the zig-zagged integer difference of the two bit patterns. That
difference is a few bits wide, so the points cost an eighth of what they did as float32, and
decoding gives back the very bits the engine wrote.

Prediction uses only multiplication and addition (IEEE-exact on every machine) on the beam
directions; those come from cos and sin, so a machine whose libm rounds a direction differently
by one unit would decode points a unit or two of the last place away, never more.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..sensor import LidarSpec
from ..sweep import beam_directions, firing_fractions

__all__ = ["beam_geometry", "decode_points", "encode_points", "fit_motion"]

_JIT = {"nogil": True, "cache": True, "error_model": "numpy"}


@njit(**_JIT, inline="always")
def _predict(sx, sy, sz, wx, wy, wz, r, dx, dy, dz, t, j):
    """Coordinate j of the predicted point of a pixel at range r (> 0), beam d, firing time t."""
    if j == 0:
        return t * sx + r * (dx + t * (wy * dz - wz * dy))
    if j == 1:
        return t * sy + r * (dy + t * (wz * dx - wx * dz))
    return t * sz + r * (dz + t * (wx * dy - wy * dx))


@njit(**_JIT)
def _code(rng, dirs, u, motion, src, pred, pred_bits, out, encode):
    """Encode (src: the points' int32 bits, out: uint32 codes) or decode (src: codes, out: int32 bits).

    ``pred`` (N, 3) float32 and ``pred_bits``, its int32 view, hold each prediction once rounded.
    """
    sx, sy, sz, wx, wy, wz = motion[0], motion[1], motion[2], motion[3], motion[4], motion[5]
    for i in range(rng.size):
        r = float(rng[i])
        dx, dy, dz = float(dirs[i, 0]), float(dirs[i, 1]), float(dirs[i, 2])
        for j in range(3):
            pred[i, j] = 0.0 if r == 0.0 else _predict(sx, sy, sz, wx, wy, wz, r, dx, dy, dz, u[i], j)
            p = np.int64(pred_bits[i, j])
            if encode:
                d = np.int64(src[i, j]) - p
                d = ((d + 2**31) & 0xFFFFFFFF) - 2**31  # the difference modulo 2**32, as int32
                out[i, j] = ((d << 1) ^ (d >> 63)) & 0xFFFFFFFF  # zig-zag: small magnitudes, small codes
            else:
                z = np.int64(src[i, j])
                v = (p + ((z >> 1) ^ -(z & 1))) & 0xFFFFFFFF
                out[i, j] = v - 2**32 if v >= 2**31 else v


def beam_geometry(spec: LidarSpec) -> tuple[np.ndarray, np.ndarray]:
    """What the codes of a sensor's points depend on: each pixel's beam direction (H, W, 3) float32
    in the sensor frame, and its firing time u (H, W) float64 in rotations relative to the end (-1..0)."""
    return beam_directions(spec), firing_fractions(spec) - 1.0


def _run(rng, dirs, u, motion, src, out_dtype, encode: bool) -> np.ndarray:
    n = rng.size
    pred = np.empty((n, 3), np.float32)
    out = np.empty((n, 3), out_dtype)
    _code(
        np.ascontiguousarray(rng, np.float32).reshape(-1),
        np.ascontiguousarray(dirs, np.float32).reshape(-1, 3),
        np.ascontiguousarray(u, np.float64).reshape(-1),
        np.ascontiguousarray(motion, np.float64),
        src.reshape(-1, 3),
        pred,
        pred.view(np.int32),
        out,
        encode,
    )
    return out


def encode_points(xyz: np.ndarray, rng: np.ndarray, dirs: np.ndarray, u: np.ndarray, motion: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint32 codes of the points ``xyz`` (H, W, 3) float32, given range (H, W) float32,
    beam directions (H, W, 3) float32, firing times u (H, W) float64 (rotations, -1..0) and the
    sweep's motion (6,) float64. :func:`decode_points` on the same inputs gives ``xyz`` back, bit for bit."""
    bits = np.ascontiguousarray(xyz, np.float32).view(np.int32)
    return _run(rng, dirs, u, motion, bits, np.uint32, True).reshape(np.shape(xyz))


def decode_points(
    codes: np.ndarray, rng: np.ndarray, dirs: np.ndarray, u: np.ndarray, motion: np.ndarray
) -> np.ndarray:
    """(H, W, 3) float32 points from their codes (see :func:`encode_points`)."""
    codes = np.ascontiguousarray(codes, np.uint32)
    return _run(rng, dirs, u, motion, codes, np.int32, False).view(np.float32).reshape(codes.shape)


def fit_motion(xyz: np.ndarray, rng: np.ndarray, dirs: np.ndarray, u: np.ndarray) -> np.ndarray:
    """(6,) the sweep motion (shift, rotation vector) that best predicts ``xyz`` from the ranges.

    For data that never recorded its motion (format v1): the least-squares fit of the prediction's
    linear model ``xyz - r d = u shift + r u (w x d)`` over the returns. Any motion decodes
    exactly; a good one keeps the codes small.
    """
    valid = np.asarray(rng) > 0
    if not valid.any():
        return np.zeros(6)
    t, r = u[valid], np.asarray(rng, np.float64)[valid]
    d = np.asarray(dirs, np.float64)[valid]
    res = np.asarray(xyz, np.float64)[valid] - r[:, None] * d
    a = np.zeros((len(t), 3, 6))
    a[:, [0, 1, 2], [0, 1, 2]] = t[:, None]
    ru = r * t  # w x d = (wy dz - wz dy, wz dx - wx dz, wx dy - wy dx)
    a[:, 0, 4], a[:, 0, 5] = ru * d[:, 2], -ru * d[:, 1]
    a[:, 1, 5], a[:, 1, 3] = ru * d[:, 0], -ru * d[:, 2]
    a[:, 2, 3], a[:, 2, 4] = ru * d[:, 1], -ru * d[:, 0]
    a = a.reshape(-1, 6)
    normal = a.T @ a
    if np.linalg.matrix_rank(normal) < 6:  # e.g. one column of returns: keep the shift, no rotation
        return np.concatenate([np.linalg.lstsq(a[:, :3], res.reshape(-1), rcond=None)[0], np.zeros(3)])
    return np.linalg.solve(normal, a.T @ res.reshape(-1))
