"""The varied fleet: body styles and sizes per fine type, and driver temperaments, as SUMO vTypes.

A scenario's random traffic draws each road user's vType from a SUMO ``vTypeDistribution`` per fine
type (``car.fleet``, ...), so SUMO's dynamics (lengths, gaps, headways) and the labels' boxes are the
same numbers: the LiDAR asset is built to the size SUMO reports for that vehicle. The ego and the
scripted actors of closed-loop events keep the fine type itself (``car`` and so on), whose size is
SUMO's default for the vClass unless the scenario's ``[vtypes]`` table sets one.

Each body style is written as a few members: for motor vehicles three sizes (a style's typical
size scaled by :data:`SIZE_SCALES` in length, half as much in width and height, weights 1:2:1) and
two driver temperaments (:data:`TEMPERAMENTS`); bicycles and pedestrians one size per style, as
each of their sizes costs an asset per pose of the gait (8 or 9) and per outfit. The members are
fixed, not drawn per sequence, so their LiDAR assets are built once and kept in the asset store.

Sources for the styles' sizes (length x width x height, metres):

* nuScenes' per-category mean boxes, as the published detectors' anchors use them (OpenPCDet's and
  CenterPoint's nuScenes configurations): car 4.63 x 1.97 x 1.74, truck 6.93 x 2.51 x 2.84, bus
  10.5 x 2.94 x 3.47, motorcycle 2.11 x 0.77 x 1.47, bicycle 1.70 x 0.60 x 1.28 (without rider),
  pedestrian 0.73 x 0.67 x 1.77. Cars there span about 3.5 to 5.5 m in length.
* KITTI's per-class means, which split what nuScenes pools: Car 3.88 x 1.63 x 1.53, Van
  5.06 x 1.90 x 2.21, Truck 10.1 x 2.59 x 3.25, Cyclist 1.76 x 0.60 x 1.74 (with rider).
* Manufacturers' dimensions for the styles' typical models (a compact hatchback, a D-segment
  saloon, a mid-size SUV, a long-wheelbase van, a full-size pickup, a 12 m city bus, a coach).

The styles' shares are chosen so that the pooled car mean (4.66 x 1.88 x 1.66 m) is close to
nuScenes' (boxes there include the mirrors, hence the wider mean). Driver parameters are SUMO's
Krauss model's (SUMO docs, "Car-Following-Models"): ``sigma`` (imperfection), ``tau`` (desired
headway, s), ``minGap`` (m) and the per-driver speed factor drawn from ``normc(mean, dev, 0.2, 2)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from .records import FleetMember, VType

__all__ = ["FLEET_STYLES", "SIZE_SCALES", "TEMPERAMENTS", "BodyStyle", "Temperament", "fleet_members"]


@dataclass(frozen=True)
class BodyStyle:
    """One style of a fine type: its share of that type's traffic and its typical box (m)."""

    name: str
    share: float
    length: float
    width: float
    height: float


@dataclass(frozen=True)
class Temperament:
    """A driver profile: SUMO's speed factor (mean, deviation), sigma, tau (s) and minGap (m)."""

    name: str
    share: float
    speed_factor: tuple[float, float]
    sigma: float
    tau: float
    min_gap: float


# length scale of a style's three sizes (width and height scale half as much), and their weights
SIZE_SCALES: tuple[tuple[str, float, float], ...] = (("s", 0.94, 0.25), ("m", 1.0, 0.5), ("l", 1.06, 0.25))

TEMPERAMENTS: tuple[Temperament, ...] = (
    Temperament("calm", 0.5, (0.95, 0.08), sigma=0.3, tau=1.4, min_gap=3.0),
    Temperament("brisk", 0.5, (1.08, 0.08), sigma=0.6, tau=0.9, min_gap=2.0),
)

FLEET_STYLES: Mapping[str, tuple[BodyStyle, ...]] = {
    "car": (
        BodyStyle("compact", 0.25, 3.95, 1.75, 1.48),
        BodyStyle("sedan", 0.30, 4.75, 1.84, 1.45),
        BodyStyle("suv", 0.25, 4.75, 1.95, 1.78),
        BodyStyle("van", 0.10, 5.10, 1.95, 2.05),
        BodyStyle("pickup", 0.10, 5.50, 2.05, 1.85),
    ),
    "truck": (
        BodyStyle("delivery", 0.35, 5.90, 2.05, 2.55),
        BodyStyle("box", 0.40, 7.50, 2.45, 3.20),
        BodyStyle("rigid", 0.25, 10.0, 2.55, 3.60),
    ),
    "bus": (
        BodyStyle("midi", 0.25, 9.00, 2.45, 3.00),
        BodyStyle("city", 0.55, 12.0, 2.55, 3.20),
        BodyStyle("coach", 0.20, 13.0, 2.55, 3.60),
    ),
    "motorcycle": (
        BodyStyle("scooter", 0.40, 1.85, 0.70, 1.35),
        BodyStyle("motorcycle", 0.60, 2.20, 0.85, 1.50),
    ),
    "bicycle": (
        BodyStyle("city", 0.60, 1.80, 0.62, 1.75),
        BodyStyle("road", 0.30, 1.70, 0.50, 1.70),
        BodyStyle("child", 0.10, 1.40, 0.55, 1.35),
    ),
    "pedestrian": (
        BodyStyle("adult-short", 0.42, 0.62, 0.58, 1.65),
        BodyStyle("adult-tall", 0.43, 0.68, 0.64, 1.80),
        BodyStyle("child", 0.15, 0.50, 0.45, 1.25),
    ),
}

_MOTOR = ("car", "truck", "bus", "motorcycle")  # have drivers with temperaments


def fleet_members(base: VType) -> tuple[FleetMember, ...]:
    """The members of fine type ``base``'s distribution (ids ``<fine>.<style>.<size>[.<temperament>]``),
    their probabilities summing to 1; the vClass, guiShape and maxSpeed are the base type's."""
    if base.name not in FLEET_STYLES:
        raise KeyError(f"no fleet for fine type {base.name!r} (fleets: {', '.join(FLEET_STYLES)})")
    motor = base.name in _MOTOR
    temperaments = TEMPERAMENTS if motor else (None,)
    members = []
    for style in FLEET_STYLES[base.name]:
        for size, scale, weight in SIZE_SCALES if motor else (("m", 1.0, 1.0),):
            across = 1.0 + 0.5 * (scale - 1.0)
            sized = replace(
                base,
                name=f"{base.name}.{style.name}.{size}",
                length=round(style.length * scale, 3),
                width=round(style.width * across, 3),
                height=round(style.height * across, 3),
            )
            for t in temperaments:
                if t is None:
                    vtype, share = replace(sized, speed_factor=(1.0, 0.1)), 1.0
                else:
                    vtype = replace(sized, name=f"{sized.name}.{t.name}", speed_factor=t.speed_factor, sigma=t.sigma,
                                    tau=t.tau, min_gap=t.min_gap)  # fmt: skip
                    share = t.share
                members.append(FleetMember(vtype, round(style.share * weight * share, 6)))
    return tuple(members)
