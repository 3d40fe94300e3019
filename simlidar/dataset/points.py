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

__all__ = ["decode_points", "encode_points"]

_JIT = {"nogil": True, "cache": True, "error_model": "numpy"}


@njit(**_JIT)
def _predict(rng, dirs, u, motion, out):
    """out (N, 3) float32: the predicted point of each pixel of range rng (N,), 0 where rng is 0."""
    sx, sy, sz, wx, wy, wz = motion[0], motion[1], motion[2], motion[3], motion[4], motion[5]
    for i in range(rng.size):
        r = float(rng[i])
        if r == 0.0:
            out[i, 0] = 0.0
            out[i, 1] = 0.0
            out[i, 2] = 0.0
            continue
        dx, dy, dz = float(dirs[i, 0]), float(dirs[i, 1]), float(dirs[i, 2])
        t = u[i]
        out[i, 0] = t * sx + r * (dx + t * (wy * dz - wz * dy))
        out[i, 1] = t * sy + r * (dy + t * (wz * dx - wx * dz))
        out[i, 2] = t * sz + r * (dz + t * (wx * dy - wy * dx))


@njit(**_JIT)
def _encode(bits, pred_bits, out):
    for i in range(bits.size):
        d = np.int64(bits[i]) - np.int64(pred_bits[i])
        d = ((d + 2**31) & 0xFFFFFFFF) - 2**31  # the difference modulo 2**32, as int32
        out[i] = np.uint32(((d << 1) ^ (d >> 63)) & 0xFFFFFFFF)  # zig-zag: small magnitudes, small codes


@njit(**_JIT)
def _decode(codes, pred_bits, out):
    for i in range(codes.size):
        z = np.int64(codes[i])
        d = (z >> 1) ^ -(z & 1)
        v = (np.int64(pred_bits[i]) + d) & 0xFFFFFFFF
        out[i] = np.int32(v - 2**32 if v >= 2**31 else v)


def _prediction(rng: np.ndarray, dirs: np.ndarray, u: np.ndarray, motion: np.ndarray) -> np.ndarray:
    pred = np.empty((rng.size, 3), np.float32)
    _predict(rng.reshape(-1), dirs.reshape(-1, 3), u.reshape(-1), np.asarray(motion, np.float64), pred)
    return pred


def encode_points(xyz: np.ndarray, rng: np.ndarray, dirs: np.ndarray, u: np.ndarray, motion: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint32 codes of the points ``xyz`` (H, W, 3) float32, given range (H, W) float32,
    beam directions (H, W, 3) float32, firing times u (H, W) float64 (rotations, -1..0) and the
    sweep's motion (6,) float64. :func:`decode_points` on the same inputs gives ``xyz`` back, bit for bit."""
    xyz = np.ascontiguousarray(xyz, np.float32)
    pred = _prediction(np.ascontiguousarray(rng, np.float32), dirs, u, motion)
    codes = np.empty(xyz.size, np.uint32)
    _encode(xyz.reshape(-1).view(np.int32), pred.reshape(-1).view(np.int32), codes)
    return codes.reshape(xyz.shape)


def decode_points(
    codes: np.ndarray, rng: np.ndarray, dirs: np.ndarray, u: np.ndarray, motion: np.ndarray
) -> np.ndarray:
    """(H, W, 3) float32 points from their codes (see :func:`encode_points`)."""
    pred = _prediction(np.ascontiguousarray(rng, np.float32), dirs, u, motion)
    out = np.empty(codes.size, np.int32)
    _decode(np.ascontiguousarray(codes, np.uint32).reshape(-1), pred.reshape(-1).view(np.int32), out)
    return out.view(np.float32).reshape(codes.shape)
