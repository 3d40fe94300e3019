"""The ego vehicle's own body in the sweep: which pixels it blocks, and what they report (docs/lidar.md).

The body is rigid with the sensor, so in the sensor frame it does not move, whatever the rolling
shutter does to the rest of the scene: each pixel's ray is cast once against the body alone (per ego
asset, :meth:`simlidar.lidar.SpinningLidar.ego_body`), giving an :class:`EgoBody`. Per sweep a pixel
is a *self-return* where the body is nearer than what the scene cast hit (or the scene hit nothing):
:func:`self_returns`. :func:`apply_ego_body` then removes those returns (``ego_body = "drop"``, what
the real drivers do) or replaces them by the body's own, through the same effects as any other return
and with the pixel's own random draws (``"keep"``), labelled ``Semantic.EGO``, never an actor's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..classes import Semantic
from .effects import Effects, apply_effects, draws_from_bits, pixel_words_at
from .spec import LidarSpec

__all__ = ["EgoBody", "apply_ego_body", "self_returns"]


@dataclass(frozen=True, eq=False)
class EgoBody:
    """The ego's body as each of the N = H x W pixels' rays (pixels flat, row-major) meets it, sensor frame.

    dist:    (N,) float32 m along the ray to the body; inf where the ray misses it.
    reflect: (N,) float32 reflectivity of the face hit (0 on a miss).
    cos_inc: (N,) float32 |cos| of the incidence angle there (0 on a miss).
    point:   (N, 3) float64 m, the hit point in the sensor frame (0 on a miss).
    keep:    keep the self-returns (as Semantic.EGO) rather than remove them.
    """

    dist: np.ndarray
    reflect: np.ndarray
    cos_inc: np.ndarray
    point: np.ndarray
    keep: bool = False

    @property
    def blocks(self) -> np.ndarray:
        """(N,) bool: the pixels whose ray meets the body (a self-return unless the scene is nearer)."""
        return np.isfinite(self.dist)


def self_returns(body: EgoBody, scene_dist: np.ndarray) -> np.ndarray:
    """(N,) bool: the pixels where the body is nearer than the scene's nearest hit ``scene_dist`` (N,)
    (true distances before any effect, inf where nothing was hit): the nearest-hit rule of a scene
    that holds the body."""
    return body.dist < scene_dist


def apply_ego_body(
    body: EgoBody,
    mask: np.ndarray,
    out,
    second: tuple[np.ndarray, ...] | None,
    spec: LidarSpec,
    effects: Effects,
    key: np.uint64,
    u: np.ndarray,
    dirs_w: np.ndarray,
    shift: np.ndarray,
    r1: np.ndarray,
    start_in_end: np.ndarray,
) -> None:
    """Write the self-returns ``mask`` (N,) into a sweep's flat outputs, in place.

    out:    the sweep's arrays (attributes range, intensity, xyz, valid, label, instance, velocity;
            N pixels flat); second: the second return's (range, intensity, xyz, label, instance) or None.
    key:    the sweep's pixel key (sensor.effects.pixel_words); u (N,) firing times in rotations before
            the end; dirs_w (N, 3) the rays' world directions; shift (3,) the sensor's shift over the
            sweep and r1 (3, 3) its end orientation; start_in_end (4, 4) the sensor's start pose in its
            end frame (the body's motion, for the velocity of a kept return).

    A blocked beam has no second return. A kept return is measured as any other (noise, intensity
    law, drop, cut), with the draws of its own pixel word; its velocity is the body's over the sweep.
    """
    idx = np.flatnonzero(mask)
    for name in ("range", "intensity", "xyz", "velocity"):
        getattr(out, name)[idx] = 0.0
    out.valid[idx] = False
    out.label[idx] = 0
    out.instance[idx] = 0
    if second is not None:
        for array in second:
            array[idx] = 0
    if not body.keep or not len(idx):
        return
    normal, uniform = draws_from_bits(pixel_words_at(key, idx))
    measured, intensity, kept = apply_effects(
        spec, effects, body.dist[idx], body.reflect[idx], body.cos_inc[idx], normal, uniform
    )
    idx, measured, intensity = idx[kept], measured[kept].astype(np.float64), intensity[kept]
    # the point where the sensor measured it, in the end frame: u * shift + range * R1^T d_w (as the kernel)
    xyz = u[idx, None] * shift[None, :] + measured[:, None] * (dirs_w[idx].astype(np.float64) @ r1)
    p = body.point[idx]
    moved = p @ start_in_end[:3, :3].T + start_in_end[:3, 3]  # the same body point at the sweep's start
    out.range[idx] = measured
    out.intensity[idx] = intensity
    out.xyz[idx] = xyz
    out.valid[idx] = True
    out.label[idx] = Semantic.EGO
    out.velocity[idx] = (p - moved) / spec.period
