"""Frame labels from SUMO states: boxes, classes, tracks, velocities, past and future trajectories,
and the traffic signals whose stop lines are in the ROI.

A sequence's traffic states arrive every 0.1 s. :class:`StateWindow` keeps the ones a frame
needs (0.5 s back, 3 s ahead) with every actor's track id, and :func:`frame_labels` turns the
window around one frame into that frame's labels, all in the label frame at the sweep's end: the
sensor's level frame (its origin and heading, z up; the sensor frame itself for a level mount,
docs/conventions.md).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from .geometry import invert, transform_boxes, transform_points
from .schema import FUTURE_STEPS, PAST_STEPS, FrameLabels
from .traffic import TrafficState

__all__ = ["StateWindow", "TrackRegistry", "frame_labels"]


class TrackRegistry:
    """Integer track ids (1, 2, ...) for (SUMO id, segment) pairs, in order of first appearance.

    A teleport starts a new segment, hence a new track: nothing downstream ever connects the
    positions on either side of a jump. Actors are matched to their tracks by a sorted search of
    ids; only a track's first state, and actors after a teleport, take a Python step.
    """

    def __init__(self) -> None:
        self._ids = np.array([], dtype=str)  # SUMO ids seen, sorted
        self._first = np.empty(0, np.int32)  # the track of each one's segment 0 (0: none yet)
        self._later: dict[tuple[str, int], int] = {}  # tracks of later segments (after teleports)
        self._count = 0

    def __call__(self, state: TrafficState) -> np.ndarray:
        """(N,) int32 track ids of a state's actors, registering the new ones."""
        ids = state.ids.astype(str)
        new_ids = np.setdiff1d(ids, self._ids)
        if len(new_ids):
            merged = np.concatenate([self._ids, new_ids])
            order = np.argsort(merged, kind="stable")
            self._ids = merged[order]
            self._first = np.concatenate([self._first, np.zeros(len(new_ids), np.int32)])[order]
        pos = np.searchsorted(self._ids, ids)
        out = self._first[pos].copy()
        later = state.segment != 0
        out[later] = 0
        for i in np.flatnonzero(later).tolist():
            out[i] = self._later.get((str(ids[i]), int(state.segment[i])), 0)
        for i in np.flatnonzero(out == 0).tolist():  # new tracks, numbered in the state's order
            self._count += 1
            out[i] = self._count
            if later[i]:
                self._later[(str(ids[i]), int(state.segment[i]))] = self._count
            else:
                self._first[pos[i]] = self._count
        return out

    def __len__(self) -> int:
        return self._count


@dataclass(frozen=True, eq=False)
class _Entry:
    state: TrafficState
    tracks: np.ndarray  # (N,) int32
    order: np.ndarray  # argsort of tracks, for lookups
    sorted_tracks: np.ndarray

    def rows_of(self, tracks: np.ndarray) -> np.ndarray:
        """Row of each track in this state, -1 where absent."""
        if len(self.sorted_tracks) == 0:
            return np.full(len(tracks), -1)
        pos = np.searchsorted(self.sorted_tracks, tracks)
        pos = np.minimum(pos, len(self.sorted_tracks) - 1)
        found = self.sorted_tracks[pos] == tracks
        return np.where(found, self.order[pos], -1)


class StateWindow:
    """The last ``PAST_STEPS + 1 + FUTURE_STEPS`` states, indexed by their step number round(t / 0.1)."""

    def __init__(self, registry: TrackRegistry, period: float = 0.1) -> None:
        self.registry = registry
        self.period = period
        self._entries: deque[tuple[int, _Entry]] = deque(maxlen=PAST_STEPS + 1 + FUTURE_STEPS)

    def push(self, state: TrafficState) -> int:
        """Add the next state; returns its step number."""
        step = round(state.time / self.period)
        if self._entries and step != self._entries[-1][0] + 1:
            raise ValueError(
                f"states must come every {self.period} s: got t = {state.time} after step {self._entries[-1][0]}"
            )
        tracks = self.registry(state)
        order = np.argsort(tracks, kind="stable")
        self._entries.append((step, _Entry(state, tracks, order, tracks[order])))
        return step

    def get(self, step: int) -> _Entry | None:
        if not self._entries:
            return None
        first = self._entries[0][0]
        i = step - first
        return self._entries[i][1] if 0 <= i < len(self._entries) else None


def frame_labels(
    window: StateWindow,
    step: int,
    label_pose: np.ndarray,
    roi: float,
    sizes: np.ndarray,
    instance: np.ndarray,
    fine_types: Mapping[str, str] | None = None,
) -> FrameLabels:
    """Labels of the frame at step ``step`` (the schema's FrameLabels, in its dtypes).

    label_pose:  (4, 4) label frame -> world at the frame's time (the sensor -> world pose times
                 ``inv(spec.level)``; the sensor pose itself for a level mount). Boxes stay upright in it.
    roi:         side of the square region of interest, centred on the sensor, axis-aligned in
                 the label frame; actors whose box centre lies in it are labelled, and signalised
                 links whose stop line lies in it.
    sizes:       (N, 3) the label box size of each of the step's actors (the size of the mesh the
                 LiDAR saw, which can differ from SUMO's by rounding).
    instance:    (H, W) the sweep's instance image (track ids), to count points per actor.
    fine_types:  SUMO vType -> fine type, for the vTypes of a fleet (``car.suv.m.calm`` -> ``car``);
                 a vType not in it is its own fine type (route files' own vTypes).
    """
    entry = window.get(step)
    if entry is None:
        raise ValueError(f"step {step} is not in the state window")
    fine = fine_types or {}
    state = entry.state
    to_sensor = invert(label_pose)
    centres = transform_points(to_sensor, state.center)
    half = roi / 2.0
    keep = np.flatnonzero((np.abs(centres[:, 0]) <= half) & (np.abs(centres[:, 1]) <= half))
    tracks = entry.tracks[keep]
    world_boxes = np.concatenate([state.center[keep], sizes[keep], state.yaw[keep, None]], axis=1)
    boxes = transform_boxes(to_sensor, world_boxes)
    velocities = (state.velocity[keep] @ to_sensor[:3, :3].T).astype(np.float32)
    counts = np.bincount(instance.reshape(-1), minlength=int(tracks.max(initial=0)) + 1)
    num_points = counts[tracks].astype(np.int32) if len(tracks) else np.zeros(0, np.int32)

    def trajectory(offsets: range) -> tuple[np.ndarray, np.ndarray]:
        xy = np.zeros((len(keep), len(offsets), 2), np.float32)
        ok = np.zeros((len(keep), len(offsets)), bool)
        for j, off in enumerate(offsets):
            other = window.get(step + off)
            if other is None:
                continue
            rows = other.rows_of(tracks)
            present = rows >= 0
            if present.any():
                xy[present, j] = transform_points(to_sensor, other.state.center[rows[present]])[:, :2]
                ok[present, j] = True
        return xy, ok

    future, future_valid = trajectory(range(1, FUTURE_STEPS + 1))
    past, past_valid = trajectory(range(-PAST_STEPS, 0))
    links = state.signals
    stops = transform_points(to_sensor, links.stop).reshape(-1, 3)
    lit = np.flatnonzero((np.abs(stops[:, 0]) <= half) & (np.abs(stops[:, 1]) <= half))
    heading = np.stack([np.cos(links.heading[lit]), np.sin(links.heading[lit]), np.zeros(len(lit))], axis=1)
    heading = heading @ to_sensor[:3, :3].T  # the lane's direction in the label frame's axes
    return FrameLabels(
        boxes=boxes,
        classes=state.semantic[keep].astype(np.uint8),
        types=np.array([fine.get(t, t) for t in state.vtype[keep].tolist()], dtype=str).reshape(-1),
        track_ids=tracks,
        actor_ids=state.ids[keep].astype(str),
        velocities=velocities,
        num_points=num_points,
        future=future,
        future_valid=future_valid,
        past=past,
        past_valid=past_valid,
        signal_xyz=stops[lit].astype(np.float32),
        signal_yaw=np.arctan2(heading[:, 1], heading[:, 0]).astype(np.float32),
        signal_state=state.signal_state[lit].astype(np.uint8),
        signal_lane=links.lane[lit].astype(str).reshape(-1),
        signal_to_lane=links.to_lane[lit].astype(str).reshape(-1),
    )
