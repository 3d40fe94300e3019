"""The model's frame contract is the dataset's frame schema: the labels it reads are schema labels."""

from __future__ import annotations

import dataclasses

import numpy as np

from mvfusenet.data import FrameArrays, FrameLike, SweepArrays, augment_frames
from mvfusenet.evaluation.scoring import GROUND_TRUTH_ARRAYS
from simlidar.dataset import LABEL_NAMES, SWEEP_NAMES, Frame, FrameLabels, LabelAccess

_FRAME_FIELDS = ("sweep", "ego_pose", "timestamp", "labels", "map", "level")


def test_the_labels_the_model_reads_are_schema_labels():
    read = [name for name in FrameLike.__annotations__ if name not in _FRAME_FIELDS]
    assert read and set(read) <= set(LABEL_NAMES), set(read) - set(LABEL_NAMES)
    assert set(GROUND_TRUTH_ARRAYS) <= set(LABEL_NAMES)
    assert set(SweepArrays.__annotations__) <= set(SWEEP_NAMES) | {"time"}  # time: the reader's firing times
    assert tuple(f.name for f in dataclasses.fields(FrameArrays)) == _FRAME_FIELDS
    assert issubclass(FrameArrays, LabelAccess) and issubclass(Frame, LabelAccess)


def test_reader_frames_and_frame_arrays_are_frame_like():
    labels = FrameLabels.empty()
    sweep = SweepArrays(xyz=np.zeros((2, 3, 3), np.float32), valid=np.zeros((2, 3), bool), intensity=np.zeros((2, 3)))
    mine = FrameArrays(sweep=sweep, ego_pose=np.eye(4), timestamp=0.0, labels=labels, map=None)
    theirs = Frame(
        sweep=sweep, ego_pose=np.eye(4), timestamp=0.0, labels=labels, map=None, sequence=0, index_in_sequence=0
    )
    for frame in (mine, theirs):
        assert isinstance(frame, FrameLike) and len(frame) == 0 and frame.future is labels.future


def test_augmentation_moves_the_geometric_labels_and_keeps_the_others(scene_frames):
    a = np.eye(4)
    a[:2, 3] = [1.0, -0.5]
    ref = scene_frames[-1]
    (out,) = augment_frames([ref], a)
    assert set(out.labels.arrays()) == set(LABEL_NAMES)
    np.testing.assert_allclose(out.boxes[:, :2], ref.boxes[:, :2] + np.array([1.0, -0.5]))
    np.testing.assert_allclose(out.future, ref.future + np.array([1.0, -0.5]))
    for name in ("classes", "types", "track_ids", "actor_ids", "num_points", "future_valid", "past_valid"):
        assert getattr(out, name) is getattr(ref, name), name
