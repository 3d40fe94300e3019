"""Rotations as the exported formats want them: unit quaternions [w, x, y, z], vectorised."""

from __future__ import annotations

import numpy as np

__all__ = ["quaternions_from_rotations", "yaw_quaternions"]


def quaternions_from_rotations(rotation: np.ndarray) -> np.ndarray:
    """(..., 4) unit quaternions [w, x, y, z] (w >= 0) of rotation matrices (..., 3, 3).

    Shepperd's method: the largest component comes from the diagonal, the others from the
    off-diagonal terms divided by it, so no division is ever by a small number (180-degree
    turns included). All four candidates are computed and the right one picked per matrix.
    """
    m = np.asarray(rotation, dtype=np.float64)
    d0, d1, d2 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    sq = np.stack([1.0 + d0 + d1 + d2, 1.0 + d0 - d1 - d2, 1.0 - d0 + d1 - d2, 1.0 - d0 - d1 + d2], axis=-1)
    big = 0.5 * np.sqrt(np.maximum(sq, 1e-300))
    s = 0.25 / big  # 1 / (4 * component)
    a21, a02, a10 = m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]
    p01, p02, p12 = m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 2] + m[..., 2, 1]
    candidates = np.stack(
        [
            np.stack([big[..., 0], a21 * s[..., 0], a02 * s[..., 0], a10 * s[..., 0]], axis=-1),
            np.stack([a21 * s[..., 1], big[..., 1], p01 * s[..., 1], p02 * s[..., 1]], axis=-1),
            np.stack([a02 * s[..., 2], p01 * s[..., 2], big[..., 2], p12 * s[..., 2]], axis=-1),
            np.stack([a10 * s[..., 3], p02 * s[..., 3], p12 * s[..., 3], big[..., 3]], axis=-1),
        ],
        axis=-2,
    )  # (..., 4 candidates, 4 components)
    pick = np.argmax(sq, axis=-1)[..., None, None]
    q = np.take_along_axis(candidates, pick, axis=-2)[..., 0, :]
    q = np.where(q[..., :1] < 0, -q, q)  # q and -q are the same rotation; nuScenes' records keep w >= 0
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def yaw_quaternions(yaw: np.ndarray) -> np.ndarray:
    """(..., 4) quaternions [w, x, y, z] of rotations by ``yaw`` about +z (w >= 0 for yaw in [-pi, pi])."""
    half = 0.5 * np.asarray(yaw, dtype=np.float64)
    zeros = np.zeros_like(half)
    return np.stack([np.cos(half), zeros, zeros, np.sin(half)], axis=-1)
