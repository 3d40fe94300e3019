"""Which mesh each SUMO actor is, and where: the bridge from traffic states to the LiDAR's actors.

Shared by dataset generation and the closed-loop environments, so that an actor looks the same in
both: its asset (kind from its vType, variant picked from its id, walking or pedalling phase from
the distance it has travelled) is registered with the LiDAR once and reused.

A state is read out with array operations only: what an actor is (kind, box, pose cycle) is worked
out the first time it is seen, and its asset the first time it shows each pose, and both are kept
in arrays over its life; per state, actors are matched to those arrays by a sorted search of ids.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import numpy as np

from .assets import Asset, AssetLibrary, PhaseCycle, kind_for_vtype, phase_cycle
from .geometry import pose_from_xyz_yaw
from .lidar import SpinningLidar
from .scenario import FRAME_PERIOD, VType
from .traffic import EgoState, TrafficState
from .world.cache import default_cache_dir

__all__ = ["ActorMeshes"]

_MAX_PHASES = 9  # the most poses a kind has (a pedestrian: standing and 8 walking)


class ActorMeshes:
    """Per-state actor assets for one LiDAR over one sequence (call once per 0.1 s state, in order).

    salt: mixed into the variant pick (the scenario name), so scenarios differ in their fleets.
    cache_dir: where built assets are kept for the next process (simlidar.assets.store); default, as
    for the worlds: ``$SIMLIDAR_CACHE`` or ``~/.cache/simlidar``.
    """

    def __init__(
        self, lidar: SpinningLidar, vtypes: Iterable[VType], salt: str, cache_dir: str | Path | None = None
    ) -> None:
        self.lidar = lidar
        self.salt = salt
        self.library = AssetLibrary(cache_dir=cache_dir if cache_dir is not None else default_cache_dir())
        self._engine_asset: dict[int, int] = {}  # id(Asset) -> index among the LiDAR's assets
        self._vtypes = {v.name: v for v in vtypes}  # fine types and fleet members
        self.new_sequence()

    def new_sequence(self) -> None:
        """Forget the actors and their distances travelled: the next state starts another sequence
        (assets are kept)."""
        self._ids = np.array([], dtype=str)  # the actors seen so far, sorted
        self._slot_of_id = np.empty(0, np.int64)  # their rows in the arrays below
        self._kind: list[str] = []
        self._cycle_group = np.empty(0, np.int64)  # index of each row's cycle among self._cycles
        self._cycles: list[PhaseCycle] = []
        self._size = np.empty((0, 3))
        self._travelled = np.empty(0)  # metres, for walking and pedalling poses
        self._asset = np.empty((0, _MAX_PHASES), np.int64)  # LiDAR asset per row and pose (-1: not yet)
        self._asset_size = np.empty((0, _MAX_PHASES, 3))  # its label box
        self._names: list[str] = []

    def _rows(self, state: TrafficState) -> np.ndarray:
        """Each actor's row, adding the actors seen for the first time (and any whose box changed)."""
        ids = state.ids.astype(str)
        pos = np.searchsorted(self._ids, ids)
        found = pos < len(self._ids)
        found[found] = self._ids[pos[found]] == ids[found]
        rows = np.full(len(ids), -1, np.int64)
        rows[found] = self._slot_of_id[pos[found]]
        changed = np.flatnonzero(found)
        changed = changed[np.any(self._size[rows[changed]] != state.size[changed], axis=1)]
        for i in changed:  # a box that changed size (not seen in SUMO; kept exact all the same)
            r = rows[i]
            self._size[r] = state.size[i]
            self._cycle_group[r] = self._group(phase_cycle(self._kind[r], tuple(self._size[r])))
            self._asset[r] = -1
        new = np.flatnonzero(~found)
        if len(new):
            rows[new] = len(self._kind) + np.arange(len(new))
            groups = []
            for i in new.tolist():  # once per actor over its life
                vtype = self._vtypes.get(str(state.vtype[i]))
                kind = kind_for_vtype(str(state.vclass[i]), vtype.gui_shape if vtype else None)
                groups.append(self._group(phase_cycle(kind, tuple(float(v) for v in state.size[i]))))
                self._kind.append(kind)
                self._names.append(str(ids[i]))
            self._cycle_group = np.concatenate([self._cycle_group, groups]).astype(np.int64)
            self._size = np.concatenate([self._size, state.size[new]])
            self._travelled = np.concatenate([self._travelled, np.zeros(len(new))])
            self._asset = np.concatenate([self._asset, np.full((len(new), _MAX_PHASES), -1, np.int64)])
            self._asset_size = np.concatenate([self._asset_size, np.zeros((len(new), _MAX_PHASES, 3))])
            all_ids = np.concatenate([self._ids, ids[new]])
            all_rows = np.concatenate([self._slot_of_id, rows[new]])
            order = np.argsort(all_ids, kind="stable")
            self._ids, self._slot_of_id = all_ids[order], all_rows[order]
        return rows

    def ego_asset(self, ego: EgoState) -> Asset:
        """The ego vehicle's own mesh: the asset its vType and SUMO size give, picked as any actor's (its
        id, the salt) in its first pose, so the ego looks as it would to another car's LiDAR."""
        vtype = self._vtypes.get(ego.vtype)
        kind = kind_for_vtype(ego.vclass, vtype.gui_shape if vtype else None)
        l, w, h = (float(v) for v in ego.size)
        return self.library.for_actor(ego.id, kind, l, w, h, phase=0, salt=self.salt)

    def _group(self, cycle: PhaseCycle) -> int:
        if cycle not in self._cycles:
            self._cycles.append(cycle)
        return self._cycles.index(cycle)

    def __call__(
        self, state: TrafficState, near: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each actor's LiDAR asset index (N,), label box size (N, 3) and pose actor -> world (N, 4, 4).

        near: (N,) bool, the actors the LiDAR may see; only theirs are built (the others' index
        is -1 until they come near). Default: all.
        """
        rows = self._rows(state)
        speeds = np.linalg.norm(state.velocity, axis=1)
        self._travelled[rows] += speeds * FRAME_PERIOD
        distance = self._travelled[rows]
        phase = np.zeros(len(rows), np.int64)
        groups = self._cycle_group[rows]
        for g, cycle in enumerate(self._cycles):  # a handful of distinct cycles, not one per actor
            mine = groups == g
            if cycle.count and mine.any():
                phase[mine] = cycle.phases(distance[mine], speeds[mine] > 0.1)
        index = self._asset[rows, phase]
        missing = index < 0 if near is None else (index < 0) & near
        for i in np.flatnonzero(missing).tolist():  # the first time this actor shows this pose
            r, p = rows[i], phase[i]
            l, w, h = (float(v) for v in self._size[r])
            asset = self.library.for_actor(self._names[r], self._kind[r], l, w, h, phase=int(p), salt=self.salt)
            if id(asset) not in self._engine_asset:
                self._engine_asset[id(asset)] = self.lidar.add_asset(asset.mesh)
            self._asset[r, p] = self._engine_asset[id(asset)]
            self._asset_size[r, p] = asset.size
        index = self._asset[rows, phase]
        sizes = self._asset_size[rows, phase]
        poses = pose_from_xyz_yaw(state.center[:, 0], state.center[:, 1], state.center[:, 2], state.yaw)
        return index, sizes, poses
