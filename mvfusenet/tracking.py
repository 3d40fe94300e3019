"""Velocities a detector can know: its own detections associated across consecutive sweeps (pure numpy).

The fair constant-velocity baseline (docs/evaluation.md) forecasts each detection with a velocity
estimated from the model's detections alone, never the ground truth:

1. **Association**: the detections of frame t are matched to those of frame t - 1 of the same sequence
   and class, greedily by BEV centre distance (the closest pair of all first; each detection matched at
   most once), within a class gate of ``speed * dt + slack`` metres (``TRACK_GATES``). Frame t - 1's
   centres are first moved into frame t's sensor frame by the ego poses, so the ego's motion cancels.
2. **Tracks**: following the links back gives each detection up to ``history`` centres (itself and
   its predecessors), a track broken by the first missed frame.
3. **Velocity**: the least-squares slope of those centres against their timestamps, in the frame of
   the detection (m/s); with two centres it is their difference over the time between them. A
   detection with no predecessor has no velocity (NaN).

``link_consecutive`` is vectorised over every frame at once (greedy matching as rounds of mutually
closest pairs, which picks exactly the pairs the one-at-a-time greedy loop picks); the tests check it
against that loop.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from simlidar.classes import Semantic

__all__ = ["TRACK_GATES", "TRACK_HISTORY", "FrameMotion", "link_consecutive", "previous_frames", "tracked_velocities"]

# (fastest plausible speed m/s, localisation slack m): the gate is speed * dt + slack. Faster than any
# road user of the scenarios (SUMO's default maximum of a passenger car is 55 m/s, but the scenarios'
# speed limits stay under 40), loose enough for a detector's centre error (tens of cm at 0 s).
TRACK_GATES: dict[int, tuple[float, float]] = {
    int(Semantic.VEHICLE): (40.0, 1.0),
    int(Semantic.PEDESTRIAN): (4.0, 0.5),
    int(Semantic.BICYCLE): (15.0, 0.7),
}
# Centres per velocity fit: the frames the model itself sees (K + 1 = 5 sweeps, 0.4 s).
TRACK_HISTORY = 5

_PAIR_CHUNK = 1 << 20  # candidate pairs built at once: bounds the temporaries


@dataclass(frozen=True)
class FrameMotion:
    """Where and when each evaluated frame is.

    index:     (F,) int64 dataset indices, ascending and distinct.
    sequence:  (F,) int64 the sequence each frame belongs to.
    timestamp: (F,) float64 seconds.
    ego_pose:  (F, 4, 4) float64 the frame the detections are in -> world at the sweep's end: the
               label frame (``Frame.label_pose``; the sensor frame, ``ego_pose``, for a level mount).
    """

    index: np.ndarray
    sequence: np.ndarray
    timestamp: np.ndarray
    ego_pose: np.ndarray

    def __post_init__(self) -> None:
        f = len(self.index)
        for name, tail in (("sequence", ()), ("timestamp", ()), ("ego_pose", (4, 4))):
            shape = np.shape(getattr(self, name))
            if shape != (f, *tail):
                raise ValueError(f"FrameMotion.{name} must have shape {(f, *tail)}, got {shape}")
        if f and np.any(np.diff(self.index) <= 0):
            raise ValueError("FrameMotion.index must be ascending and distinct")

    def __len__(self) -> int:
        return len(self.index)


def previous_frames(motion: FrameMotion) -> np.ndarray:
    """(F,) int64 position of each frame's previous frame (dataset index - 1, same sequence, earlier
    timestamp) among the listed frames; -1 where it is not listed."""
    prev = np.full(len(motion), -1, dtype=np.int64)
    if len(motion) < 2:
        return prev
    ok = (
        (np.diff(motion.index) == 1)
        & (np.diff(motion.sequence) == 0)
        & (np.diff(motion.timestamp) > 0)
    )  # fmt: skip
    prev[1:][ok] = np.nonzero(ok)[0]
    return prev


def _gates(classes: np.ndarray, dt: np.ndarray, gates: dict[int, tuple[float, float]]) -> np.ndarray:
    speed = np.zeros(256)
    slack = np.full(256, -1.0)  # a class without a gate is never associated
    for c, (v, s) in gates.items():
        speed[int(c)], slack[int(c)] = v, s
    return speed[classes] * dt + slack[classes]


def _into(pose_to: np.ndarray, pose_from: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """(N, 2) BEV centres (N, 3) of the sensor frames ``pose_from`` (N, 4, 4) in the frames ``pose_to``."""
    world = np.einsum("nij,nj->ni", pose_from[:, :3, :3], centres) + pose_from[:, :3, 3]
    rel = world - pose_to[:, :3, 3]
    return np.einsum("nji,nj->ni", pose_to[:, :3, :2], rel)  # R^T (world - t), x and y only


def _greedy(cur: np.ndarray, prev: np.ndarray, dist: np.ndarray, n: int) -> np.ndarray:
    """The greedy matching of candidate pairs (cur[k], prev[k]) at distance dist[k]: (n,) the prev each
    cur takes, -1 for none. Pairs are ranked by (distance, cur, prev); each round accepts every pair
    that is the best remaining of both its ends (the first pair the one-at-a-time loop would reach
    at each), then drops the pairs those ends were in."""
    link = np.full(n, -1, dtype=np.int64)
    order = np.lexsort((prev, cur, dist))
    cur, prev = cur[order], prev[order]
    while len(cur):
        _, best_cur = np.unique(cur, return_index=True)
        _, best_prev = np.unique(prev, return_index=True)
        both = np.intersect1d(best_cur, best_prev, assume_unique=True)
        link[cur[both]] = prev[both]
        taken_prev = np.zeros(n, dtype=bool)
        taken_prev[prev[both]] = True
        keep = (link[cur] < 0) & ~taken_prev[prev]
        cur, prev = cur[keep], prev[keep]
    return link


def link_consecutive(
    frame: np.ndarray,
    classes: np.ndarray,
    centres: np.ndarray,
    motion: FrameMotion,
    gates: dict[int, tuple[float, float]] | None = None,
) -> np.ndarray:
    """(P,) int64 index of the detection of the previous frame each detection is associated with, -1
    for none. frame (P,) position of each detection's frame in ``motion``; classes (P,) uint8 Semantic;
    centres (P, 3) box centres (m) in their frame's sensor frame."""
    gates = TRACK_GATES if gates is None else gates
    frame = np.asarray(frame, dtype=np.int64)
    classes = np.asarray(classes, dtype=np.int64)
    centres = np.asarray(centres, dtype=np.float64).reshape(-1, 3)
    p = len(frame)
    prev_frame = previous_frames(motion)
    # Detections sorted by (frame, class): a (frame, class) group is one contiguous run.
    order = np.lexsort((classes, frame))
    group = frame[order] * 256 + classes[order]
    has_prev = prev_frame[frame] >= 0
    want = np.where(has_prev, prev_frame[frame] * 256 + classes, -1)
    start = np.searchsorted(group, want, side="left")
    count = np.where(has_prev, np.searchsorted(group, want, side="right") - start, 0)
    # Where each previous-frame detection lies in the frame after it (its successor's sensor frame).
    successor = np.full(len(motion), -1, dtype=np.int64)
    successor[prev_frame[prev_frame >= 0]] = np.nonzero(prev_frame >= 0)[0]
    succ = successor[frame]
    moved = np.full((p, 2), np.nan)
    s = succ >= 0
    moved[s] = _into(motion.ego_pose[succ[s]], motion.ego_pose[frame[s]], centres[s])
    cum = np.cumsum(count)
    cuts = np.searchsorted(cum, np.arange(_PAIR_CHUNK, int(cum[-1]) if p else 0, _PAIR_CHUNK), side="right")
    bounds = np.unique(np.r_[0, cuts, p])
    pair_cur, pair_prev, pair_d = [], [], []
    for lo, hi in itertools.pairwise(bounds):
        ci = np.arange(lo, hi)
        n = count[ci]
        pc = np.repeat(ci, n)
        first = np.cumsum(n) - n
        pp = order[np.repeat(start[ci], n) + np.arange(int(n.sum())) - np.repeat(first, n)]
        d = np.hypot(centres[pc, 0] - moved[pp, 0], centres[pc, 1] - moved[pp, 1])
        dt = motion.timestamp[frame[pc]] - motion.timestamp[frame[pp]]
        ok = d <= _gates(classes[pc], dt, gates)
        pair_cur.append(pc[ok]), pair_prev.append(pp[ok]), pair_d.append(d[ok])
    if not pair_cur:
        return np.full(p, -1, dtype=np.int64)
    return _greedy(np.concatenate(pair_cur), np.concatenate(pair_prev), np.concatenate(pair_d), p)


def tracked_velocities(
    frame: np.ndarray,
    classes: np.ndarray,
    centres: np.ndarray,
    motion: FrameMotion,
    gates: dict[int, tuple[float, float]] | None = None,
    history: int = TRACK_HISTORY,
) -> np.ndarray:
    """(P, 2) float64 velocity over ground (m/s, the detection's sensor axes) of each detection from
    its track's last ``history`` centres (``link_consecutive``); NaN where it has no predecessor.
    Arguments as ``link_consecutive``."""
    if history < 2:
        raise ValueError(f"history must be at least 2 centres, got {history}")
    frame = np.asarray(frame, dtype=np.int64)
    centres = np.asarray(centres, dtype=np.float64).reshape(-1, 3)
    p = len(frame)
    link = np.r_[link_consecutive(frame, classes, centres, motion, gates), -1]  # link[-1] = -1: a sentinel
    chain = np.empty((p, history), dtype=np.int64)
    chain[:, 0] = np.arange(p)
    for h in range(1, history):
        chain[:, h] = link[chain[:, h - 1]]
    valid = chain >= 0
    c = np.repeat(np.arange(p), history).reshape(p, history)[valid]
    j = chain[valid]
    xy = np.zeros((p, history, 2))
    tau = np.zeros((p, history))
    xy[valid] = _into(motion.ego_pose[frame[c]], motion.ego_pose[frame[j]], centres[j])
    tau[valid] = motion.timestamp[frame[j]] - motion.timestamp[frame[c]]
    w = valid.astype(np.float64)
    n = w.sum(axis=1)
    tau_mean = (w * tau).sum(axis=1) / n
    xy_mean = (w[..., None] * xy).sum(axis=1) / n[:, None]
    dtau = (tau - tau_mean[:, None]) * w
    denom = (dtau * dtau).sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        v = (dtau[..., None] * (xy - xy_mean[:, None])).sum(axis=1) / denom[:, None]
    v[n < 2] = np.nan
    return v
