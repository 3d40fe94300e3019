"""People: a jointed body (head, neck, torso, arms, legs, feet), posed walking, standing or riding.

Proportions are fractions of stature after Drillis & Contini's segment lengths (as tabulated by
Winter, *Biomechanics and Motor Control of Human Movement*): hip joint 0.53, shoulder 0.818,
thigh 0.245, shank 0.246, ankle 0.039, upper arm 0.186, forearm 0.146, hand 0.108, foot 0.152.

Limbs are lofts through their joints (rings mitred at the knee and elbow), so a bent limb has
no gap. Joint positions come from a :class:`Skeleton`; :func:`walking_skeleton` and
:func:`riding_skeleton` pose one, :func:`body_parts` dresses it.

Walking poses: phase 0 stands (feet together, arms down); phases 1..8 are eighths of a gait
cycle. The stride follows the box length a SUMO person has (SUMO's default 0.215 m leaves
room for no stride at all; ~0.6-0.8 m, what annotated datasets give walking people, fits a
natural one), and the feet do not slide when a sequence advances one phase per
``gait_cycle_length / 8`` metres travelled.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..mesh import LabelledMesh
from . import materials as mat
from .primitives import box, ellipsoid, loft, tube, vec

__all__ = [
    "BUILDS",
    "OUTFITS",
    "PEDESTRIAN_PHASES",
    "WALK_PHASES",
    "Build",
    "Outfit",
    "Skeleton",
    "body_parts",
    "build_pedestrian",
    "gait_cycle_length",
    "head_top_offset",
    "pedestrian_variant_count",
    "riding_skeleton",
    "stride_amplitude",
    "walking_skeleton",
]

WALK_PHASES = 8
PEDESTRIAN_PHASES = 1 + WALK_PHASES  # phase 0 stands

# Joint heights and segment lengths as fractions of stature.
HIP_Z, SHOULDER_Z, NECK_TOP_Z = 0.53, 0.80, 0.88
SHOULDER_Y = 0.1  # shoulder joint off the centre line
THIGH, SHANK, ANKLE_Z = 0.245, 0.246, 0.039
UPPER_ARM, FOREARM, HAND = 0.172, 0.146, 0.09
FOOT_BACK, FOOT_FRONT = 0.038, 0.114  # heel behind / toe ahead of the ankle
HEAD_RADII = np.array([0.057, 0.047, 0.066])
HEAD_CENTRE_ABOVE_NECK = 0.054
MAX_STRIDE = 0.17  # foot travel either side of the hip at a normal walk (a 0.34 S step, ~0.6 m)
SECTIONS = 10  # limb ring points

# Torso rings: (height, half-width y, half-depth x, x offset), fractions of stature.
_TORSO = np.array(
    [
        [0.455, 0.078, 0.052, 0.0],
        [0.53, 0.094, 0.06, -0.004],
        [0.62, 0.084, 0.052, 0.0],
        [0.72, 0.097, 0.062, 0.004],
        [0.79, 0.108, 0.056, 0.0],
        [0.83, 0.058, 0.044, -0.004],
    ]
)
_TORSO_T = np.pi * (np.arange(6) + 0.5) / 6  # the mirrored ellipse's angles: 6 levels a side


@dataclass(frozen=True)
class Build:
    """Body shape: girth scales limb and torso radii, shoulders the shoulder breadth."""

    name: str
    girth: float
    shoulders: float
    coat: bool = False  # a long coat from the chest to the knees


@dataclass(frozen=True)
class Outfit:
    """Reflectivities of the clothing (see :mod:`~simlidar.assets.materials`)."""

    name: str
    top: float
    bottom: float
    short_sleeves: bool = False


BUILDS: tuple[Build, ...] = (
    Build("average", 1.0, 1.0),
    Build("slim", 0.85, 0.93),
    Build("broad", 1.2, 1.08),
    Build("coat", 1.0, 1.0, coat=True),
)
OUTFITS: tuple[Outfit, ...] = (
    Outfit("dark", mat.CLOTHING["black"], mat.CLOTHING["denim"]),
    Outfit("light", mat.CLOTHING["white"], mat.CLOTHING["khaki"], short_sleeves=True),
)


def pedestrian_variant_count() -> int:
    return len(BUILDS) * len(OUTFITS)


@dataclass(frozen=True)
class Skeleton:
    """Joint positions (metres, ground frame) of one posed body; pairs are (left, right).

    torso_origin/torso_rotation: the torso's rings are placed as ``origin + R @ (p - hip)`` where
    ``p`` is the standing ring point and ``hip`` the standing hip-centre height.
    """

    stature: float
    torso_origin: np.ndarray  # (3,)
    torso_rotation: np.ndarray  # (3, 3)
    neck: np.ndarray  # (2, 3) base, top
    head_centre: np.ndarray  # (3,)
    head_scale: float  # 1 for a bare head, > 1 for a helmet
    shoulders: np.ndarray  # (2, 3)
    elbows: np.ndarray
    wrists: np.ndarray
    fingertips: np.ndarray
    hips: np.ndarray
    knees: np.ndarray
    ankles: np.ndarray
    feet: np.ndarray  # (2, 2, 3) lo and hi corners of each foot's box


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _two_bone(root: np.ndarray, target: np.ndarray, l1: float, l2: float, hint) -> tuple[np.ndarray, np.ndarray]:
    """Middle joint and end of a two-bone chain reaching for ``target``, bending towards ``hint``.

    A target out of reach is approached along the same line as far as the bones go.
    """
    d = target - root
    dist = float(np.linalg.norm(d))
    n = d / dist if dist > 1e-9 else np.array([0.0, 0.0, -1.0])
    dist = min(max(dist, abs(l1 - l2) + 1e-3 * (l1 + l2)), 0.999 * (l1 + l2))
    a = (l1**2 - l2**2 + dist**2) / (2.0 * dist)
    height = math.sqrt(max(l1**2 - a**2, 0.0))
    hint = np.asarray(hint, dtype=np.float64)
    perp = hint - np.dot(hint, n) * n
    perp = _unit(perp) if np.linalg.norm(perp) > 1e-9 else _unit(np.cross(n, [0.0, 1.0, 0.0]))
    return root + a * n + height * perp, root + dist * n


def _rot_y(angle: float) -> np.ndarray:
    """Rotation about +y by ``angle``: positive tips +z towards +x (a forward lean)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def stride_amplitude(length: float, stature: float) -> float:
    """How far (m) each foot travels either side of the hip so that the gait fits ``length``."""
    return float(np.clip((length - (FOOT_BACK + FOOT_FRONT) * stature) / 2.0, 0.0, MAX_STRIDE * stature))


def gait_cycle_length(length: float, height: float) -> float:
    """Metres walked per gait cycle for a person of this box: four stride amplitudes (no sliding feet).

    Falls back to a natural 0.8 x stature when the box leaves no stride (the person walks in place).
    """
    s = stride_amplitude(length, height)
    return 4.0 * s if s > 0.02 * height else 0.8 * height


def head_top_offset(helmet: bool = False) -> float:
    """Head top above the neck top, per unit stature."""
    return HEAD_CENTRE_ABOVE_NECK + HEAD_RADII[2] * (1.15 if helmet else 1.0)


def _arm(shoulder: np.ndarray, swing: float, bend: float, side: float, stature: float):
    """Elbow, wrist and fingertip of an arm hanging from ``shoulder``, swung forward by ``swing``."""
    out = math.sin(math.radians(4.0)) * side  # slight abduction so that the hands clear the thighs

    def direction(angle: float) -> np.ndarray:
        return _unit(np.array([math.sin(angle), out, -math.cos(angle)]))

    elbow = shoulder + UPPER_ARM * stature * direction(swing)
    fore = direction(swing + bend)
    wrist = elbow + FOREARM * stature * fore
    return elbow, wrist, wrist + HAND * stature * fore


def walking_skeleton(stature: float, build: Build, phase: int, stride: float) -> Skeleton:
    """A pedestrian at a walking phase (0 stands), feet travelling ``stride`` m either side of the hip."""
    S = stature
    leg = (THIGH + SHANK) * S
    hip_w = 0.05 * S * build.shoulders
    # Walking, the hip rides lower by what a straight leg loses reaching the stride, the same in
    # every walking pose so that the head keeps its height; standing, the legs are straight.
    drop = leg - math.sqrt((0.995 * leg) ** 2 - (stride if phase else 0.0) ** 2)
    hip_z = HIP_Z * S - max(drop, 0.0)
    lift_max = 0.05 * S * (stride / (MAX_STRIDE * S)) if stride > 0 else 0.0
    swing_max = math.radians(24.0) * stride / (MAX_STRIDE * S) if stride > 0 else 0.0

    hips, knees, ankles, feet = [], [], [], []
    elbows, wrists, tips, shoulders = [], [], [], []
    for k, side in enumerate((1.0, -1.0)):
        if phase == 0:
            x_foot, lift = 0.0, 0.0
        else:
            u = (phase - 1) / WALK_PHASES + 0.5 * k  # the right leg is half a cycle behind
            x_foot = stride * math.cos(2 * math.pi * u)
            lift = lift_max * max(0.0, -math.sin(2 * math.pi * u))
        hip = np.array([0.0, side * hip_w, hip_z])
        ankle_target = np.array([x_foot, side * hip_w, ANKLE_Z * S + lift])
        knee, ankle = _two_bone(hip, ankle_target, THIGH * S, SHANK * S, (1.0, 0.0, 0.0))
        hips.append(hip)
        knees.append(knee)
        ankles.append(ankle)
        sole = ankle[2] - ANKLE_Z * S
        half_w = 0.028 * S * build.girth
        feet.append(
            [
                [ankle[0] - FOOT_BACK * S, ankle[1] - half_w, sole],
                [ankle[0] + FOOT_FRONT * S, ankle[1] + half_w, ankle[2] + 0.012 * S],
            ]
        )
        # Arms swing against the legs: the left arm is forward when the right foot is.
        swing = 0.0 if phase == 0 else -swing_max * math.cos(2 * math.pi * ((phase - 1) / WALK_PHASES + 0.5 * k))
        bend = math.radians(10.0) + max(swing, 0.0) * 0.8
        shoulder = np.array([0.0, side * SHOULDER_Y * S * build.shoulders, SHOULDER_Z * S - (HIP_Z * S - hip_z)])
        elbow, wrist, tip = _arm(shoulder, swing, bend, side, S)
        shoulders.append(shoulder)
        elbows.append(elbow)
        wrists.append(wrist)
        tips.append(tip)
    lowered = HIP_Z * S - hip_z
    neck = np.array([[0.0, 0.0, 0.83 * S - lowered], [0.0, 0.0, NECK_TOP_Z * S - lowered]])
    return Skeleton(
        S,
        np.array([0.0, 0.0, hip_z]),
        np.eye(3),
        neck,
        neck[1] + vec(0.0, 0.0, HEAD_CENTRE_ABOVE_NECK * S),
        1.0,
        np.array(shoulders),
        np.array(elbows),
        np.array(wrists),
        np.array(tips),
        np.array(hips),
        np.array(knees),
        np.array(ankles),
        np.array(feet),
    )


def riding_skeleton(
    stature: float, build: Build, hip: np.ndarray, lean: float, grips: np.ndarray, soles: np.ndarray, helmet: bool
) -> Skeleton:
    """A rider: hip centre at ``hip``, torso leaning forward by ``lean`` rad, hands on ``grips`` (2, 3),
    the balls of the feet on ``soles`` (2, 3) (pedals or foot pegs), head upright looking ahead."""
    S = stature
    rot = _rot_y(lean)
    hip = np.asarray(hip, dtype=np.float64)

    def upper(p) -> np.ndarray:  # a standing upper-body point, carried into the leaning torso
        return hip + rot @ (np.asarray(p, dtype=np.float64) - vec(0.0, 0.0, HIP_Z * S))

    neck = np.stack([upper([0.0, 0.0, 0.83 * S]), upper([0.0, 0.0, NECK_TOP_Z * S])])
    head = neck[1] + vec(0.0, 0.0, HEAD_CENTRE_ABOVE_NECK * S)
    hips, knees, ankles, feet, shoulders, elbows, wrists, tips = ([] for _ in range(8))
    for k, side in enumerate((1.0, -1.0)):
        h = hip + vec(0.0, side * 0.05 * S * build.shoulders, 0.0)
        # The ball of the foot sits on the pedal, the ankle a little behind and above it.
        ball = np.asarray(soles[k], dtype=np.float64)
        target = ball + vec(-(FOOT_FRONT - 0.04) * S, 0.0, ANKLE_Z * S)
        knee, ankle = _two_bone(h, target, THIGH * S, SHANK * S, (1.0, 0.0, 0.4))
        half_w = 0.028 * S * build.girth
        sole = ankle[2] - ANKLE_Z * S
        feet.append(
            [
                [ankle[0] - FOOT_BACK * S, ankle[1] - half_w, sole],
                [ankle[0] + FOOT_FRONT * S, ankle[1] + half_w, ankle[2] + 0.012 * S],
            ]
        )
        shoulder = upper([0.0, side * SHOULDER_Y * S * build.shoulders, SHOULDER_Z * S])
        grip = np.asarray(grips[k], dtype=np.float64)
        reach = _unit(grip - shoulder)
        wrist_target = grip - 0.04 * S * reach
        elbow, wrist = _two_bone(shoulder, wrist_target, UPPER_ARM * S, FOREARM * S, (0.0, 0.2 * side, -1.0))
        hips.append(h)
        knees.append(knee)
        ankles.append(ankle)
        shoulders.append(shoulder)
        elbows.append(elbow)
        wrists.append(wrist)
        tips.append(wrist + HAND * S * _unit(np.array([reach[0], 0.0, reach[2] - 0.5])))
    return Skeleton(
        S,
        hip,
        rot,
        neck,
        head,
        1.15 if helmet else 1.0,
        np.array(shoulders),
        np.array(elbows),
        np.array(wrists),
        np.array(tips),
        np.array(hips),
        np.array(knees),
        np.array(ankles),
        np.array(feet),
    )


def _limb(points: np.ndarray, radii, band_refl, sections: int = SECTIONS) -> LabelledMesh:
    """A tube through joints ``points`` (n, 3), radius per joint, rings mitred at interior joints."""
    points = np.asarray(points, dtype=np.float64)
    seg = points[1:] - points[:-1]
    seg = seg / np.linalg.norm(seg, axis=1, keepdims=True)
    normals = np.concatenate([seg[:1], seg[:-1] + seg[1:], seg[-1:]])
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    t = 2.0 * np.pi * np.arange(sections) / sections
    rings = []
    ref = np.cross(seg[0], [0.0, 1.0, 0.0])
    if np.linalg.norm(ref) < 1e-6:
        ref = np.cross(seg[0], [1.0, 0.0, 0.0])
    for p, n, r in zip(points, normals, radii, strict=True):
        u = _unit(ref - np.dot(ref, n) * n)  # carried along the limb: no twist between rings
        v = np.cross(n, u)
        rings.append(p + r * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * v))
        ref = u
    band = np.asarray(band_refl, dtype=np.float64)[:, None]
    return loft(np.stack(rings), band, band[0, 0], band[-1, 0])


def _torso(sk: Skeleton, build: Build, refl: float) -> LabelledMesh:
    S = sk.stature
    levels = -np.cos(_TORSO_T)  # front-back, rear first
    half = np.sin(_TORSO_T)
    lat = np.concatenate([half, -half[::-1]])
    lon = np.concatenate([levels, levels[::-1]])
    g = np.array([build.shoulders, build.shoulders, build.girth, build.girth, build.shoulders, 1.0])
    rings = []
    for (z, hy, hx, dx), gi in zip(_TORSO, g, strict=True):
        pts = np.stack([dx + lon * hx * build.girth, lat * hy * gi, np.full(len(lat), z)], axis=1) * S
        rings.append(sk.torso_origin + (pts - vec(0.0, 0.0, HIP_Z * S)) @ sk.torso_rotation.T)
    return loft(np.stack(rings), refl, refl, refl)


def _coat(sk: Skeleton, build: Build, refl: float) -> LabelledMesh:
    """A coat's skirt: elliptic rings flaring from the waist to just above the knees (the legs swing inside)."""
    S = sk.stature
    top = sk.torso_origin + sk.torso_rotation @ np.array([0.0, 0.0, 0.1 * S])
    bottom_z = float(np.mean(sk.knees[:, 2])) + 0.04 * S
    lat = np.concatenate([np.sin(_TORSO_T), -np.sin(_TORSO_T[::-1])])
    lon = np.concatenate([-np.cos(_TORSO_T), -np.cos(_TORSO_T[::-1])])
    rings = []
    for f, (hx, hy) in ((0.0, (0.056, 0.088)), (0.5, (0.064, 0.097)), (1.0, (0.07, 0.104))):
        z = top[2] + f * (bottom_z - top[2])
        rings.append(
            np.stack(
                [top[0] + lon * hx * S * build.girth, top[1] + lat * hy * S * build.girth, np.full(len(lat), z)], axis=1
            )
        )
    return loft(np.stack(rings), refl, refl, refl)


def body_parts(sk: Skeleton, build: Build, outfit: Outfit, helmet: float | None = None) -> list[LabelledMesh]:
    """The meshes of a posed body: skin on hands and face, clothes elsewhere, hair or a helmet on top.

    helmet: the helmet's reflectivity, or None for bare hair.
    """
    S, g = sk.stature, build.girth
    radii = HEAD_RADII * S * sk.head_scale

    def head_refl(unit: np.ndarray) -> np.ndarray:
        # Face: the front and the lower half; hair (or the helmet) above and behind.
        face = (
            (unit[:, 0] > 0.35) & (unit[:, 2] < 0.45)
            if helmet is not None
            else (unit[:, 2] < 0.3) & (unit[:, 0] > -0.5)
        )
        return np.where(face, mat.SKIN, mat.HAIR if helmet is None else helmet)

    parts = [
        ellipsoid(sk.head_centre, radii, n_lat=7, n_lon=12, reflectivity=head_refl),
        tube(sk.neck[0], sk.neck[1], 0.03 * S * g, sections=SECTIONS, reflectivity=mat.SKIN),
        _torso(sk, build, outfit.top),
    ]
    forearm = mat.SKIN if outfit.short_sleeves else outfit.top
    for k in range(2):
        arm = np.stack([sk.shoulders[k], sk.elbows[k], sk.wrists[k], sk.fingertips[k]])
        parts.append(_limb(arm, np.array([0.027, 0.021, 0.016, 0.01]) * S * g, [outfit.top, forearm, mat.SKIN]))
        leg = np.stack([sk.hips[k], sk.knees[k], sk.ankles[k]])
        parts.append(_limb(leg, np.array([0.05, 0.032, 0.021]) * S * g, [outfit.bottom, outfit.bottom]))
        parts.append(box(sk.feet[k][0], sk.feet[k][1], mat.SHOE))
    if build.coat:
        parts.append(_coat(sk, build, outfit.top))
    return parts


def build_pedestrian(
    length: float, width: float, height: float, variant: int, phase: int
) -> tuple[str, list[LabelledMesh], np.ndarray]:
    """Parts of a pedestrian in the ground frame, its name, and the gait envelope it is fitted to.

    Along x the box is the envelope of the whole gait cycle (the widest strides touch it); y and
    z are this pose's own bounds, the same in every pose by construction.
    """
    build = BUILDS[variant % len(BUILDS)]
    outfit = OUTFITS[variant // len(BUILDS)]
    parts = body_parts(_posed(length, height, build, phase), build, outfit)
    source = LabelledMesh.concatenate(parts).bounds()
    source[:, 0] = _x_envelope(length, height, variant % len(BUILDS))
    pose = "stand" if phase == 0 else f"walk{phase}"
    return f"{build.name}/{outfit.name}/{pose}", parts, source


def _posed(length: float, height: float, build: Build, phase: int) -> Skeleton:
    """The skeleton whose head top is at ``height``: the stature is solved for the pose's hip drop.

    The stride and the drop depend on the stature, so two fixed-point steps; assemble() absorbs
    the last fraction of a millimetre.
    """
    stature = height
    for _ in range(3):
        stride = stride_amplitude(length, stature)
        sk = walking_skeleton(stature, build, phase, stride)
        stature *= height / (sk.head_centre[2] + HEAD_RADII[2] * stature)
    return walking_skeleton(stature, build, phase, stride_amplitude(length, stature))


@functools.lru_cache(maxsize=512)
def _x_envelope(length: float, height: float, build_index: int) -> tuple[float, float]:
    """The gait cycle's extent along x, over every pose (clothing does not change it; cached)."""
    build = BUILDS[build_index]
    lo, hi = np.inf, -np.inf
    for p in range(PEDESTRIAN_PHASES):
        b = LabelledMesh.concatenate(body_parts(_posed(length, height, build, p), build, OUTFITS[0])).bounds()
        lo, hi = min(lo, b[0, 0]), max(hi, b[1, 0])
    return lo, hi
