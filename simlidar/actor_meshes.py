"""Which mesh each SUMO actor is, and where: the bridge from traffic states to the LiDAR's actors.

Shared by dataset generation and the closed-loop environments, so that an actor looks the same in
both: its asset (kind from its vType, variant picked from its id, walking or pedalling phase from
the distance it has travelled) is registered with the LiDAR once and reused.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from .assets import AssetLibrary, kind_for_vtype, phase_for_distance
from .geometry import pose_from_xyz_yaw
from .lidar import SpinningLidar
from .scenario import FRAME_PERIOD, VType
from .traffic import TrafficState

__all__ = ["ActorMeshes"]


class ActorMeshes:
    """Per-state actor assets for one LiDAR over one sequence (call once per 0.1 s state, in order).

    salt: mixed into the variant pick (the scenario name), so scenarios differ in their fleets.
    """

    def __init__(self, lidar: SpinningLidar, vtypes: Iterable[VType], salt: str) -> None:
        self.lidar = lidar
        self.salt = salt
        self.library = AssetLibrary()
        self._engine_asset: dict[int, int] = {}  # id(Asset) -> index among the LiDAR's assets
        self._vtypes = {v.name: v for v in vtypes}
        self._travelled: dict[str, float] = {}  # SUMO id -> metres, for walking and pedalling poses
        # per actor, what does not change over its life: its kind, and its asset for each pose it shows
        self._kind: dict[str, str] = {}
        self._memo: dict[tuple, tuple[int, tuple[float, float, float]]] = {}

    def new_sequence(self) -> None:
        """Forget the distances travelled: the next state starts another sequence (assets are kept)."""
        self._travelled.clear()
        self._kind.clear()
        self._memo.clear()

    def __call__(self, state: TrafficState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each actor's LiDAR asset index (N,), label box size (N, 3) and pose actor -> world (N, 4, 4)."""
        index = np.empty(len(state), np.int64)
        sizes = np.empty((len(state), 3))
        speeds = np.linalg.norm(state.velocity, axis=1)
        rows = zip(state.ids.tolist(), state.vtype.tolist(), state.vclass.tolist(), strict=True)
        for i, (actor, vtype_name, vclass) in enumerate(rows):
            kind = self._kind.get(actor)
            if kind is None:
                vtype = self._vtypes.get(vtype_name)
                kind = self._kind[actor] = kind_for_vtype(vclass, vtype.gui_shape if vtype else None)
            size = tuple(float(v) for v in state.size[i])
            distance = self._travelled[actor] = self._travelled.get(actor, 0.0) + speeds[i] * FRAME_PERIOD
            phase = phase_for_distance(kind, distance, size, bool(speeds[i] > 0.1))
            key = (actor, size, phase)
            hit = self._memo.get(key)
            if hit is None:  # first time this actor shows this pose: find (or build) its asset
                asset = self.library.for_actor(actor, kind, *size, phase=phase, salt=self.salt)
                if id(asset) not in self._engine_asset:
                    self._engine_asset[id(asset)] = self.lidar.add_asset(asset.mesh)
                hit = self._memo[key] = (self._engine_asset[id(asset)], asset.size)
            index[i], sizes[i] = hit
        poses = pose_from_xyz_yaw(state.center[:, 0], state.center[:, 1], state.center[:, 2], state.yaw)
        return index, sizes, poses
