"""Sensor model: specifications and presets, the range-image mapping, and sensor effects."""

from .effects import Effects, apply_effects, detection_probability, detection_threshold, return_intensity
from .rangeimage import azimuth_to_column, column_azimuths, elevation_to_row, project_points
from .spec import (
    LidarSpec,
    SpecError,
    known_presets,
    level_from_sensor,
    lifted_mount,
    load_spec,
    mount_pose,
    spec_to_dict,
)

__all__ = [
    "Effects",
    "LidarSpec",
    "SpecError",
    "apply_effects",
    "azimuth_to_column",
    "column_azimuths",
    "detection_probability",
    "detection_threshold",
    "elevation_to_row",
    "known_presets",
    "level_from_sensor",
    "lifted_mount",
    "load_spec",
    "mount_pose",
    "project_points",
    "return_intensity",
    "spec_to_dict",
]
