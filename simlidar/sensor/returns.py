"""Multiple returns and the beam's footprint: the constants and the sub-ray pattern (docs/returns.md).

The per-pixel work is :func:`simlidar.kernels.return_rows`, a third pass of the sweep that runs only
for a sensor whose ``returns`` is not "strongest" or whose ``footprint`` is not "off"; the defaults
leave the sweep as it was, byte for byte.
"""

from __future__ import annotations

import math

import numpy as np

from .spec import FOOTPRINT_MODES, RETURN_MODES, LidarSpec
from .weather import SPEED_OF_LIGHT

__all__ = [
    "EDGE_THRESHOLD",
    "FOOTPRINT_CODES",
    "RANGE_RESOLUTION",
    "RETURN_CODES",
    "RING_RADIUS",
    "SUBRAYS",
    "edge_floor",
    "footprint_subrays",
    "pulse_length",
    "uses_third_pass",
]

RETURN_CODES = {mode: code for code, mode in enumerate(RETURN_MODES)}  # what the kernel is told
FOOTPRINT_CODES = {mode: code for code, mode in enumerate(FOOTPRINT_MODES)}
# A pixel is an edge when a neighbour's central ray hits where its own misses (or the reverse), or when
# the second difference of range along its row or its column exceeds this fraction of its range. A plane
# seen at the sensor's angular steps changes its range nearly linearly from pixel to pixel (the ground
# 20 m out seen by os1-64's rows: a second difference of about 0.9 %); a silhouette jumps by the depth
# behind it (20 cm at 20 m is caught).
EDGE_THRESHOLD = 0.01
# The floor under that (for a sensor with no range noise): Velodyne's packets give range in 2 mm units.
RANGE_RESOLUTION = 2e-3
# The footprint as HELIOS++ samples it with beamSampleQuality 2 (the central ray and floor(2 pi) = 6 on a
# ring). The profile is taken flat over the footprint's disc (the datasheets' divergence is its full
# angle), cut into 7 cells of equal area: the centre's out to radius 1/sqrt(7) of the footprint's, and six
# sectors of the ring outside, each sub-ray at its cell's root-mean-square radius, sqrt((1/7 + 1) / 2).
SUBRAYS = 7
RING_RADIUS = math.sqrt((1.0 / 7.0 + 1.0) / 2.0)  # of the footprint's radius


def footprint_subrays(spec: LidarSpec) -> tuple[np.ndarray, np.ndarray]:
    """(S, 2) the sub-rays' offsets across the beam, as tangents of their angle from the beam's axis along
    (horizontal, vertical), and (S,) each one's share of the beam's power (they sum to 1); sub-ray 0 is
    the central ray."""
    half = 0.5 * spec.beam_divergence
    phi = np.arange(SUBRAYS - 1) * (2.0 * np.pi / (SUBRAYS - 1))
    ring = math.tan(RING_RADIUS * half)
    offsets = np.zeros((SUBRAYS, 2))
    offsets[1:, 0] = ring * np.cos(phi)
    offsets[1:, 1] = ring * np.sin(phi)
    return offsets, np.full(SUBRAYS, 1.0 / SUBRAYS)


def edge_floor(spec: LidarSpec) -> float:
    """The smallest jump in range (m) that makes a pixel an edge: a footprint across a smaller one returns
    one echo between the two surfaces, within the jump of the central ray's range, so what it would change
    the sensor's range noise already hides (or, for a noiseless sensor, its range granularity)."""
    return max(spec.range_noise_std, RANGE_RESOLUTION)


def pulse_length(spec: LidarSpec) -> float:
    """L = c tau_H (m): the received pulse cos^2(pi (x - r) / L) spans L in range; two equal echoes closer
    than L / 2 (its half-power width) merge into one peak."""
    return SPEED_OF_LIGHT * spec.pulse_width


def uses_third_pass(spec: LidarSpec) -> bool:
    """Whether a sweep of ``spec`` runs :func:`simlidar.kernels.return_rows` (anything but today's sensor)."""
    return spec.returns != "strongest" or spec.footprint != "off"
