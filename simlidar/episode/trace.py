"""The record of one closed-loop episode, step by step: what its criteria are judged on."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

__all__ = ["EpisodeTrace"]

_BOOL_FIELDS = ("collided", "on_road")


@dataclass(frozen=True, eq=False)
class EpisodeTrace:
    """The ego's state at each of T steps of an episode (SI units, world frame).

    time:       (T,) s, strictly increasing.
    ego_xy:     (T, 2) m, the centre of the ego's footprint.
    ego_yaw:    (T,) rad, counter-clockwise from +x.
    speed:      (T,) m/s along the heading.
    accel:      (T,) m/s^2, longitudinal.
    yaw_rate:   (T,) rad/s.
    progress_m: (T,) m along the ego's route from its start.
    min_ttc_s:  (T,) s, the time to collision with the nearest threat; inf where there is none.
    collided:   (T,) bool, the ego's box overlaps an actor's box, a kerb or a building.
    on_road:    (T,) bool, the ego's footprint centre is in the drivable area.

    The arrays are copied and made read-only, so a trace stays what it was when recorded.
    """

    time: np.ndarray
    ego_xy: np.ndarray
    ego_yaw: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    yaw_rate: np.ndarray
    progress_m: np.ndarray
    min_ttc_s: np.ndarray
    collided: np.ndarray
    on_road: np.ndarray

    def __post_init__(self) -> None:
        steps = np.shape(self.time)[0] if np.ndim(self.time) == 1 else None
        if not steps:
            raise ValueError(f"time must have shape (T,) with T >= 1, got {np.shape(self.time)}")
        for f in fields(self):
            value = np.array(getattr(self, f.name))  # a copy
            shape = (steps, 2) if f.name == "ego_xy" else (steps,)
            if value.shape != shape:
                raise ValueError(f"{f.name} must have shape {shape} (T = {steps} steps), got {value.shape}")
            if f.name in _BOOL_FIELDS:
                if value.dtype != bool:
                    raise ValueError(f"{f.name} must be a bool array, got dtype {value.dtype}")
            else:
                value = value.astype(np.float64)
                # A time to collision may be infinite (no threat); nothing may be NaN.
                ok = ~np.isnan(value) if f.name == "min_ttc_s" else np.isfinite(value)
                if not ok.all():
                    raise ValueError(f"{f.name} must be {'never NaN' if f.name == 'min_ttc_s' else 'finite'}")
            value.setflags(write=False)
            object.__setattr__(self, f.name, value)
        if np.any(np.diff(self.time) <= 0):
            raise ValueError("time must be strictly increasing")
        if np.any(self.min_ttc_s < 0):
            raise ValueError("min_ttc_s must be >= 0")

    @property
    def steps(self) -> int:
        """T, the number of steps."""
        return len(self.time)

    @property
    def jerk(self) -> np.ndarray:
        """(T - 1,) m/s^3: the change of ``accel`` between consecutive steps over their interval."""
        return np.diff(self.accel) / np.diff(self.time)

    @property
    def lateral_accel(self) -> np.ndarray:
        """(T,) m/s^2: ``speed * yaw_rate``, the centripetal acceleration of the ego's path."""
        return self.speed * self.yaw_rate
