"""LiDAR specifications: beam geometry, timing, range limits and effect parameters.

A spec is read from a TOML file; the shipped presets are such files (``presets/*.toml``),
so a custom sensor is just another file in the same format (docs/lidar.md).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..geometry import make_pose
from .rangeimage import column_azimuths

__all__ = [
    "EGO_BODY_MODES",
    "FOOTPRINT_MODES",
    "MAX_MOUNT_TILT_DEG",
    "RETURN_MODES",
    "LidarSpec",
    "SpecError",
    "known_presets",
    "level_from_sensor",
    "lifted_mount",
    "load_spec",
    "mount_pose",
    "mount_roll_pitch",
    "mount_tilt_problem",
    "rpy_matrix",
    "spec_from_dict",
    "spec_to_dict",
]


# What the sensor reports per pixel (docs/returns.md): its strongest echo, its farthest, or (Velodyne's
# dual mode) the strongest and the last (the second strongest where the strongest is the last).
RETURN_MODES = ("strongest", "last", "dual")
# The beam's footprint: one ray per pixel ("off"), or sub-rays inside the footprint where the neighbours'
# central rays disagree in range ("adaptive").
FOOTPRINT_MODES = ("off", "adaptive")
# The ego vehicle's own body in the sweep (docs/lidar.md, "The ego's body"): not in the scene ("off": a
# spec built in code, and every dataset from before it existed), in the scene with its returns removed
# as the real drivers do ("drop": the shipped presets), or in the scene with its returns kept, labelled
# Semantic.EGO ("keep").
EGO_BODY_MODES = ("off", "drop", "keep")


class SpecError(InputError):
    """A sensor specification that cannot be used; the message names the source and the key."""


@dataclass(frozen=True, eq=False)
class LidarSpec:
    """A spinning LiDAR.

    elevation:      (H,) float64 radians, one per beam in range-image row order: row 0 is the
                    highest beam, strictly descending.
    azimuth_offset: (H,) float64 radians, each beam's horizontal angle relative to the rotor's
                    encoder angle (positive = counter-clockwise). A beam with an offset fires a
                    given direction earlier or later in the rotation; the range image is
                    "destaggered": pixel (h, w) always looks along (elevation[h], azimuth[w]).
    columns:        firings (range-image columns) per rotation.
    rotation_hz:    spin rate; one sweep lasts ``1 / rotation_hz`` seconds.
    min_range, max_range: metres; returns outside are cut.
    range_noise_std:  metres, 1-sigma Gaussian range noise.
    drop_probability: the random part of ray drop, independent of the return's strength.
    range_at_10pct:   metres at which a 10 %-reflective Lambertian target at normal incidence
                      is detected half of the time (sets the detection threshold).
    attenuation:      1/m, one-way extinction coefficient of the air.
    pulse_width:      s, the laser pulse's half-power width tau_H (the weather models' pulse,
                      P(t) = P0 sin^2(pi t / (2 tau_H)) for 0 <= t <= 2 tau_H; docs/weather.md).
    overlap_start, overlap_end: m, the receiver's overlap with the beam ramps linearly from 0 at
                      ``overlap_start`` to 1 at ``overlap_end`` (what is nearer is not seen).
    beam_divergence:  rad, the beam's full divergence angle (its footprint grows as r * divergence).
    returns:        what a pixel reports (``RETURN_MODES``): "strongest" (default: today's sensor),
                    "last" (the farthest echo) or "dual" (a second return where there are two).
    footprint:      ``FOOTPRINT_MODES``: "off" (default: one ray per pixel) or "adaptive" (sub-rays
                    inside the beam's footprint at range edges, mixed by the detection rule).
    ego_body:       ``EGO_BODY_MODES``: "off" (default: the ego's body is not in the scene), "drop" (its
                    body occludes and its returns are removed) or "keep" (they are kept, as Semantic.EGO).
    mount:          (4, 4) sensor -> vehicle pose; roll and pitch within ±10 deg (``MAX_MOUNT_TILT_DEG``).
                    A tilted sensor's boxes are labelled in its level frame (``level``, docs/conventions.md).
    """

    name: str
    elevation: np.ndarray
    columns: int
    rotation_hz: float
    min_range: float
    max_range: float
    range_noise_std: float = 0.0
    drop_probability: float = 0.0
    range_at_10pct: float = 100.0
    attenuation: float = 0.0
    # Hahner et al.'s defaults (ICCV 2021 fog: 20 ns, overlap 0.9-1.0 m; CVPR 2022 snow: 3 mrad)
    pulse_width: float = 20e-9
    overlap_start: float = 0.9
    overlap_end: float = 1.0
    beam_divergence: float = 3e-3
    returns: str = "strongest"
    footprint: str = "off"
    ego_body: str = "off"
    azimuth_offset: np.ndarray | None = None
    mount: np.ndarray = field(default_factory=lambda: np.eye(4))
    description: str = ""

    def __post_init__(self) -> None:
        where = f"sensor '{self.name}'"
        elevation = np.asarray(self.elevation, dtype=np.float64)
        if elevation.ndim != 1 or elevation.size == 0:
            raise SpecError(f"{where}: elevation must be a non-empty list of beam angles")
        if not np.all(np.isfinite(elevation)):
            raise SpecError(f"{where}: elevation holds NaN or infinite values")
        if np.any(np.abs(elevation) >= np.pi / 2):
            bad = np.degrees(elevation[np.abs(elevation) >= np.pi / 2][0])
            raise SpecError(f"{where}: elevation {bad:.3f} deg is out of range (must lie strictly within ±90 deg)")
        if np.any(np.diff(elevation) >= 0):
            i = int(np.argmax(np.diff(elevation) >= 0))
            raise SpecError(
                f"{where}: elevation table is not sorted strictly descending (row 0 = highest beam): "
                f"beam {i} = {np.degrees(elevation[i]):.3f} deg, beam {i + 1} = {np.degrees(elevation[i + 1]):.3f} deg"
            )
        offset = np.zeros_like(elevation) if self.azimuth_offset is None else np.asarray(self.azimuth_offset, float)
        if offset.shape != elevation.shape:
            raise SpecError(f"{where}: azimuth_offset has {offset.size} entries for {elevation.size} beams")
        if not np.all(np.isfinite(offset)) or np.any(np.abs(offset) >= np.pi):
            raise SpecError(f"{where}: azimuth_offset must be finite and within ±180 deg")
        mount = np.asarray(self.mount, dtype=np.float64)
        if mount.shape != (4, 4) or not np.all(np.isfinite(mount)):
            raise SpecError(f"{where}: mount must be a finite 4x4 pose")
        if why := mount_tilt_problem(mount_roll_pitch(mount)):
            raise SpecError(f"{where}: mount: {why}")
        checks = [
            ("columns", isinstance(self.columns, int | np.integer) and self.columns >= 1, "an integer >= 1"),
            ("rotation_hz", _finite(self.rotation_hz) and self.rotation_hz > 0, "a positive number"),
            ("min_range", _finite(self.min_range) and self.min_range >= 0, "a number >= 0"),
            ("max_range", _finite(self.max_range) and self.max_range > self.min_range, "a number > min_range"),
            ("range_noise_std", _finite(self.range_noise_std) and self.range_noise_std >= 0, "a number >= 0"),
            ("drop_probability", _finite(self.drop_probability) and 0 <= self.drop_probability < 1, "in [0, 1)"),
            ("range_at_10pct", _finite(self.range_at_10pct) and self.range_at_10pct > 0, "a positive number"),
            ("attenuation", _finite(self.attenuation) and self.attenuation >= 0, "a number >= 0"),
            ("pulse_width", _finite(self.pulse_width) and 0 < self.pulse_width <= 1e-6, "in (0, 1e-6] s"),
            ("overlap_start", _finite(self.overlap_start) and self.overlap_start >= 0, "a number >= 0"),
            (
                "overlap_end",
                _finite(self.overlap_end) and self.overlap_end > self.overlap_start,
                "a number > overlap_start",
            ),
            ("beam_divergence", _finite(self.beam_divergence) and 0 < self.beam_divergence < 0.1, "in (0, 0.1) rad"),
            ("returns", self.returns in RETURN_MODES, "one of " + ", ".join(f"'{m}'" for m in RETURN_MODES)),
            ("footprint", self.footprint in FOOTPRINT_MODES, "one of " + ", ".join(f"'{m}'" for m in FOOTPRINT_MODES)),
            ("ego_body", self.ego_body in EGO_BODY_MODES, "one of " + ", ".join(f"'{m}'" for m in EGO_BODY_MODES)),
        ]
        for key, ok, expected in checks:
            if not ok:
                raise SpecError(f"{where}: {key} = {getattr(self, key)!r} is invalid, expected {expected}")
        object.__setattr__(self, "elevation", elevation)
        object.__setattr__(self, "azimuth_offset", offset)
        object.__setattr__(self, "mount", mount)
        object.__setattr__(self, "columns", int(self.columns))
        for key in ("rotation_hz", "min_range", "max_range", "range_noise_std", "drop_probability", "range_at_10pct"):
            object.__setattr__(self, key, float(getattr(self, key)))
        for key in ("attenuation", "pulse_width", "overlap_start", "overlap_end", "beam_divergence"):
            object.__setattr__(self, key, float(getattr(self, key)))
        for array in (elevation, offset, mount):
            array.setflags(write=False)

    @property
    def rows(self) -> int:
        return int(self.elevation.size)

    @property
    def shape(self) -> tuple[int, int]:
        """Range-image shape (H, W)."""
        return self.rows, self.columns

    @property
    def period(self) -> float:
        """Seconds per rotation (one sweep)."""
        return 1.0 / self.rotation_hz

    @property
    def azimuth(self) -> np.ndarray:
        """(W,) azimuth of each column's centre (docs/conventions.md)."""
        return column_azimuths(self.columns)

    def with_overrides(self, **changes) -> LidarSpec:
        """A copy with some fields replaced (validated again)."""
        values = {k: getattr(self, k) for k in self.__dataclass_fields__}
        values.update(changes)
        return LidarSpec(**values)

    def sensor_pose(self, vehicle_pose: np.ndarray) -> np.ndarray:
        """Sensor -> world from vehicle -> world pose(s) (..., 4, 4)."""
        return np.asarray(vehicle_pose, dtype=np.float64) @ self.mount

    @property
    def level(self) -> np.ndarray:
        """(4, 4) level <- sensor (``level_from_sensor`` of the mount): the identity for a level mount."""
        return level_from_sensor(self.mount)

    @property
    def tilted(self) -> bool:
        """Whether the mount has roll or pitch (its boxes' frame is then not the sensor frame)."""
        return not _is_level(self.mount)


def _finite(x) -> bool:
    return isinstance(x, int | float | np.integer | np.floating) and math.isfinite(x)


_KEYS = {
    "name",
    "description",
    "rotation_hz",
    "columns",
    "elevation",
    "elevation_deg",
    "azimuth_offset",
    "azimuth_offset_deg",
    "min_range",
    "max_range",
    "range_noise_std",
    "drop_probability",
    "range_at_10pct",
    "attenuation",
    "pulse_width",
    "overlap_start",
    "overlap_end",
    "beam_divergence",
    "returns",
    "footprint",
    "ego_body",
    "mount",
}
_OPTICS = ("pulse_width", "overlap_start", "overlap_end", "beam_divergence")  # the weather models' optics
# Written into a manifest only where they differ from their defaults, so that a dataset of today's
# sensor (strongest return, no footprint, no ego body) has the manifest it had before they existed
# (and an old manifest, without ego_body, reads as "off": what it was made with).
_OPTIONAL = (*_OPTICS, "returns", "footprint", "ego_body")


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation from roll, pitch, yaw (rad): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


# Boxes are exact for any tilt (they are labelled in the level frame, docs/conventions.md); the limit
# catches mountings no car has (nuScenes' LIDAR_TOP is 1.4 deg off level), above all degrees written
# where radians are read ("rpy = [0, 1.4, 0]" is 80 deg). Yaw is free.
MAX_MOUNT_TILT_DEG = 10.0


def mount_tilt_problem(rpy) -> str | None:
    """Why a mount's [roll, pitch, yaw] (rad) is refused (roll or pitch beyond ±10°), or None."""
    for name, angle in zip(("roll", "pitch"), rpy[:2], strict=True):
        if abs(math.degrees(angle)) > MAX_MOUNT_TILT_DEG:
            return f"{name} {math.degrees(angle):.1f} deg is beyond ±{MAX_MOUNT_TILT_DEG:g} deg"
    return None


def _is_level(mount: np.ndarray) -> bool:
    """Whether a pose's z axis is exactly its parent's (no roll, no pitch: ``rpy_matrix(0, 0, yaw)``)."""
    r = np.asarray(mount, dtype=np.float64)[:3, :3]
    return bool(r[2, 0] == 0.0 and r[2, 1] == 0.0 and r[2, 2] == 1.0)


def mount_roll_pitch(mount: np.ndarray) -> tuple[float, float]:
    """(roll, pitch) rad of a sensor -> vehicle pose, as ``rpy_matrix`` composes them."""
    r = np.asarray(mount, dtype=np.float64)[:3, :3]
    return float(np.arctan2(r[2, 1], r[2, 2])), float(-np.arcsin(np.clip(r[2, 0], -1.0, 1.0)))


def level_from_sensor(mount: np.ndarray) -> np.ndarray:
    """(4, 4) level <- sensor for a sensor -> vehicle ``mount``: its roll and pitch, a pure rotation.

    The level frame is where boxes are labelled: the sensor's origin, the sensor's heading (its x axis
    projected onto the vehicle's ground plane), z along the vehicle's up. For a mount
    ``rpy_matrix(roll, pitch, yaw)`` it is Ry(pitch) Rx(roll). A level mount gives the identity exactly
    (so a level sensor's labels keep their bytes).
    """
    out = np.eye(4)
    if _is_level(mount):
        return out
    r = np.asarray(mount, dtype=np.float64)[:3, :3]
    yaw = np.arctan2(r[1, 0], r[0, 0])
    out[:3, :3] = rpy_matrix(0.0, 0.0, yaw).T @ r
    return out


def mount_pose(xyz, rpy) -> np.ndarray:
    """Sensor -> vehicle pose from a position (m) and roll, pitch, yaw (rad)."""
    return make_pose(rpy_matrix(*rpy), np.asarray(xyz, dtype=np.float64))


def lifted_mount(mount: np.ndarray, dz: float) -> np.ndarray:
    """A sensor -> vehicle ``mount`` raised by ``dz`` metres along the vehicle's up (another roof or rack)."""
    out = np.array(mount, dtype=np.float64)
    out[2, 3] += float(dz)
    return out


def _angles(data: dict, key: str, source: str) -> np.ndarray | None:
    """Read an angle list given in radians (``key``) or degrees (``key_deg``), never both."""
    rad, deg = data.get(key), data.get(key + "_deg")
    if rad is not None and deg is not None:
        raise SpecError(f"{source}: give either '{key}' (radians) or '{key}_deg' (degrees), not both")
    value, unit_key = (rad, key) if rad is not None else (deg, key + "_deg")
    if value is None:
        return None
    if not isinstance(value, list) or not all(_finite(v) for v in value):
        raise SpecError(f"{source}: '{unit_key}' must be a list of numbers")
    array = np.asarray(value, dtype=np.float64)
    return np.radians(array) if unit_key.endswith("_deg") else array


def spec_from_dict(data: dict, source: str) -> LidarSpec:
    """Build a spec from parsed TOML; ``source`` names the file in every error."""
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise SpecError(f"{source}: unknown key '{unknown[0]}' (known keys: {', '.join(sorted(_KEYS))})")
    for key in ("name", "columns", "rotation_hz", "min_range", "max_range"):
        if key not in data:
            raise SpecError(f"{source}: missing required key '{key}'")
    elevation = _angles(data, "elevation", source)
    if elevation is None:
        raise SpecError(f"{source}: missing the beam table ('elevation' in radians or 'elevation_deg')")
    mount_data = data.get("mount", {})
    if not isinstance(mount_data, dict) or set(mount_data) - {"xyz", "rpy"}:
        raise SpecError(f"{source}: [mount] takes 'xyz' (m) and 'rpy' (rad)")
    xyz = mount_data.get("xyz", [0.0, 0.0, 0.0])
    rpy = mount_data.get("rpy", [0.0, 0.0, 0.0])
    for key, value in (("mount.xyz", xyz), ("mount.rpy", rpy)):
        if not (isinstance(value, list) and len(value) == 3 and all(_finite(v) for v in value)):
            raise SpecError(f"{source}: '{key}' must be a list of 3 finite numbers")
    if why := mount_tilt_problem(rpy):
        raise SpecError(f"{source}: 'mount.rpy': {why}")
    kwargs = {
        k: data[k]
        for k in ("rotation_hz", "min_range", "max_range", "range_noise_std", "drop_probability", "range_at_10pct")
        if k in data
    }
    kwargs.update({k: data[k] for k in (*_OPTIONAL, "attenuation", "description") if k in data})
    try:
        return LidarSpec(
            name=str(data["name"]),
            elevation=elevation,
            columns=data["columns"],
            azimuth_offset=_angles(data, "azimuth_offset", source),
            mount=mount_pose(xyz, rpy),
            **kwargs,
        )
    except SpecError as exc:
        raise SpecError(f"{source}: {exc}") from None


def _preset_dir():
    return resources.files(__package__) / "presets"


def known_presets() -> list[str]:
    """Names of the shipped presets."""
    return sorted(p.name[: -len(".toml")] for p in _preset_dir().iterdir() if p.name.endswith(".toml"))


def load_spec(name_or_path: str | Path) -> LidarSpec:
    """A shipped preset by name (``hdl32e``, ``os1-64``, ...) or a spec file (TOML) by path."""
    text = str(name_or_path)
    preset = _preset_dir() / f"{text}.toml"
    if "/" not in text and not text.endswith(".toml") and preset.is_file():
        source, raw = f"preset '{text}'", preset.read_text()
    else:
        path = Path(text)
        if not path.is_file():
            if path.suffix == ".toml" or "/" in text:
                raise SpecError(f"sensor spec file not found: {path}")
            raise SpecError(f"unknown sensor preset '{text}' (known: {', '.join(known_presets())})")
        source, raw = str(path), path.read_text()
    try:
        data = tomllib.loads(raw)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{source}: not valid TOML: {exc}") from None
    return spec_from_dict(data, source)


def spec_to_dict(spec: LidarSpec) -> dict:
    """A spec as plain JSON values (radians, metres): what a dataset's manifest records; ``LidarSpec(**d)``
    rebuilds it exactly. The weather optics (pulse width, overlap, divergence), the return mode and the
    footprint are written only where a spec differs from their defaults, so a manifest of a dataset made
    with none of them reads as before."""
    optics = {k: getattr(spec, k) for k in _OPTIONAL if getattr(spec, k) != LidarSpec.__dataclass_fields__[k].default}
    return {
        "name": spec.name,
        "description": spec.description,
        "elevation": spec.elevation.tolist(),
        "azimuth_offset": spec.azimuth_offset.tolist(),
        "columns": spec.columns,
        "rotation_hz": spec.rotation_hz,
        "min_range": spec.min_range,
        "max_range": spec.max_range,
        "range_noise_std": spec.range_noise_std,
        "drop_probability": spec.drop_probability,
        "range_at_10pct": spec.range_at_10pct,
        "attenuation": spec.attenuation,
        **optics,
        "mount": spec.mount.tolist(),
    }
