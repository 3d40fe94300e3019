"""Wrappers that make a :class:`~simlidar.envs.DriveEnv` what RL libraries expect (Stable-Baselines3 and
the like): actions in [-1, 1], 1-D vectors and uint8 images.

:func:`for_rl` applies both; the wrapped env passes SB3's ``check_env`` without a warning
(tests/simlidar/envs/test_wrappers.py). What changes, observation by observation:

* ``lidar`` (C, H, W) float32 -> uint8 (C, max(H, 36), W): each channel scaled by its bound to
  0..255 (range in steps of max_range / 255, intensity and validity as they are), and rows of zeros
  appended under the lowest beam up to SB3's smallest image (36 rows for its NatureCNN; a 32-beam
  sensor gets 4). Quantisation: 0.4 m of range for a 100 m sensor, which a policy's CNN tolerates.
* ``map`` (5, n, n) in [0, 1] -> uint8 0..255.
* ``pose`` (4, 4) -> (4,) float32 ``[x, y, cos yaw, sin yaw]`` (the rest of a road pose is ~0).
* ``objects`` (K, 9) -> (9K,) float32, row after row.
* ``ego`` as it is; ``points`` (xyz per pixel, the same information as ``lidar``) is dropped.

Actions: gymnasium's :class:`~gymnasium.wrappers.RescaleAction` maps [-1, 1] onto the env's
(acceleration, steering) box; the meta-action (Discrete) envs keep theirs.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.wrappers import RescaleAction

__all__ = ["RLObservations", "for_rl"]

MIN_IMAGE_ROWS = 36  # SB3's NatureCNN needs images of at least 36 x 36


def _to_uint8_box(box: spaces.Box, rows: int) -> spaces.Box:
    c, _, w = box.shape
    return spaces.Box(0, 255, (c, rows, w), np.uint8)


class RLObservations(gym.ObservationWrapper):
    """The observation changes of this module's docstring; the env's own keys otherwise."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        src = env.observation_space
        if not isinstance(src, spaces.Dict) or "lidar" not in src.spaces:
            raise TypeError(f"RLObservations wraps a simlidar DriveEnv, got observation space {src}")
        lidar = src["lidar"]
        self._scale = np.where(lidar.high[:, :1, :1] > 0, 255.0 / lidar.high[:, :1, :1], 0.0).astype(np.float32)
        out: dict[str, spaces.Space] = {"lidar": _to_uint8_box(lidar, max(lidar.shape[1], MIN_IMAGE_ROWS))}
        out["map"] = spaces.Box(0, 255, src["map"].shape, np.uint8)
        bound = float(np.max(np.abs(src["pose"].high[:2, 3])))
        out["pose"] = spaces.Box(
            np.array([-bound, -bound, -1.0, -1.0], np.float32), np.array([bound, bound, 1.0, 1.0], np.float32)
        )
        out["ego"] = src["ego"]
        if "objects" in src.spaces:
            o = src["objects"]
            out["objects"] = spaces.Box(o.low.reshape(-1), o.high.reshape(-1), dtype=np.float32)
        self.observation_space = spaces.Dict(out)

    def observation(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        lidar = np.zeros(self.observation_space["lidar"].shape, np.uint8)
        h = obs["lidar"].shape[1]
        lidar[:, :h] = np.clip(np.rint(obs["lidar"] * self._scale), 0, 255).astype(np.uint8)
        pose = obs["pose"]
        heading = pose[:2, 0] / max(float(np.linalg.norm(pose[:2, 0])), 1e-12)
        bound = self.observation_space["pose"].high[0]
        out = {
            "lidar": lidar,
            "map": np.clip(np.rint(obs["map"] * 255.0), 0, 255).astype(np.uint8),
            "pose": np.array([*np.clip(pose[:2, 3], -bound, bound), *heading], np.float32),
            "ego": obs["ego"],
        }
        if "objects" in obs:
            out["objects"] = obs["objects"].reshape(-1)
        return out


def for_rl(env: gym.Env) -> gym.Env:
    """``env`` with :class:`RLObservations` and, for continuous actions, actions rescaled from [-1, 1]."""
    env = RLObservations(env)
    if isinstance(env.action_space, spaces.Box):
        env = RescaleAction(env, np.float32(-1.0), np.float32(1.0))
    return env
