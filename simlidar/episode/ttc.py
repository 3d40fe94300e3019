"""Time to collision under constant velocity, from BEV boxes ``[x, y, l, w, yaw]``."""

from __future__ import annotations

import numpy as np

from ..geometry.overlap import BEV_DIM, bev_pairs_overlap

__all__ = ["time_to_collision", "times_to_collision"]


def _as_rows(array, width: int, name: str) -> np.ndarray:
    array = np.asarray(array, dtype=np.float64)
    if array.size == 0:  # no actors
        return array.reshape(0, width)
    if array.ndim == 1:
        array = array[None]
    if array.ndim != 2 or array.shape[1] != width:
        raise ValueError(f"{name} must have shape ({width},) or (N, {width}), got {array.shape}")
    return array


def times_to_collision(
    ego_box: np.ndarray,
    ego_velocity: np.ndarray,
    boxes: np.ndarray,
    velocities: np.ndarray,
    horizon_s: float = 5.0,
    dt: float = 0.05,
) -> np.ndarray:
    """Each actor's time to collision with the ego (N,) in s.

    ego_box (5,), boxes (N, 5) or (5,): BEV boxes ``[x, y, l, w, yaw]``; ego_velocity (2,) and
    velocities (N, 2) or (2,): world-frame m/s. Every box moves on at its velocity and keeps its
    heading; the time is the first of the samples ``0, dt, 2 dt, ...`` up to ``horizon_s`` at
    which the boxes overlap (so at most ``dt`` late), 0 where they overlap now, inf where they do
    not within the horizon.
    """
    ego_box = np.asarray(ego_box, dtype=np.float64)
    ego_velocity = np.asarray(ego_velocity, dtype=np.float64)
    if ego_box.shape != (BEV_DIM,) or ego_velocity.shape != (2,):
        raise ValueError(
            f"ego_box must have shape (5,) and ego_velocity (2,), got {ego_box.shape}, {ego_velocity.shape}"
        )
    boxes, velocities = _as_rows(boxes, BEV_DIM, "boxes"), _as_rows(velocities, 2, "velocities")
    if len(boxes) != len(velocities):
        raise ValueError(f"boxes {boxes.shape} and velocities {velocities.shape} must have one row per actor")
    if not (dt > 0 and horizon_s >= 0):
        raise ValueError(f"expected dt > 0 and horizon_s >= 0, got dt={dt}, horizon_s={horizon_s}")
    # Samples as integer multiples of dt, so that the horizon itself is one when dt divides it.
    times = np.arange(int(np.floor(horizon_s / dt + 1e-9)) + 1) * dt  # (K,)
    # Only the relative motion matters: move the actors in the ego's frame of motion.
    shift = times[:, None, None] * (velocities - ego_velocity)[None]  # (K, N, 2)
    moved = np.broadcast_to(boxes, (*shift.shape[:2], BEV_DIM)).copy()
    moved[..., :2] += shift
    hit = bev_pairs_overlap(ego_box, moved)  # (K, N)
    first = np.argmax(hit, axis=0)
    return np.where(hit.any(axis=0), times[first], np.inf)


def time_to_collision(
    ego_box: np.ndarray,
    ego_velocity: np.ndarray,
    boxes: np.ndarray,
    velocities: np.ndarray,
    horizon_s: float = 5.0,
    dt: float = 0.05,
) -> float:
    """The ego's time to collision (s) with the first actor it would hit: the minimum of
    :func:`times_to_collision`, inf when there is no actor or none within the horizon."""
    times = times_to_collision(ego_box, ego_velocity, boxes, velocities, horizon_s, dt)
    return float(times.min()) if times.size else float("inf")
