"""Labelled LiDAR datasets on disk: the format, the one reader, and validation.

ds = simlidar.dataset.open("out/")      # a Sequence of Frame
frame = ds[0]
frame.sweep.xyz, frame.boxes, frame.future, frame.map.rasterize(frame.label_pose, 100.0, 0.25)
frame.level_xyz                         # the points in the boxes' frame (docs/conventions.md)

The frame schema (simlidar.schema) and the signal-state codes (simlidar.signal_states) are re-exported
here: what reads datasets (mvfusenet) takes them from simlidar.dataset alone.
"""

from pathlib import Path

from ..schema import (
    FUTURE_STEPS,
    LABEL_NAMES,
    PAST_STEPS,
    SIGNAL_NAMES,
    SWEEP_NAMES,
    FrameArray,
    FrameLabels,
    LabelAccess,
    spec,
)
from ..signal_states import STOP_LINE_WIDTH_M, SignalState, stop_level, stop_line_segments
from .format import FORMAT_VERSION, FRAME_ARRAYS
from .level import label_pose, level_points
from .reader import Dataset, DatasetError, Frame
from .validate import Problem, validate

__all__ = [
    "FORMAT_VERSION",
    "FRAME_ARRAYS",
    "FUTURE_STEPS",
    "LABEL_NAMES",
    "PAST_STEPS",
    "SIGNAL_NAMES",
    "STOP_LINE_WIDTH_M",
    "SWEEP_NAMES",
    "Dataset",
    "DatasetError",
    "Frame",
    "FrameArray",
    "FrameLabels",
    "LabelAccess",
    "Problem",
    "SignalState",
    "label_pose",
    "level_points",
    "open",
    "spec",
    "stop_level",
    "stop_line_segments",
    "validate",
]


def open(path: str | Path) -> Dataset:  # the documented way in; shadows the builtin in this module only
    """Open a dataset directory written by ``simlidar generate`` (a ``Dataset``: a Sequence of ``Frame``)."""
    return Dataset(path)
