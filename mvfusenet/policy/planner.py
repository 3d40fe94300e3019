"""``ModelPlanner``: the rule-based planner on what MVFuseNet sees and forecasts, not on ground truth."""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import ClassVar

import numpy as np
import torch

import simlidar.dataset
from simlidar.dataset import FrameLabels, label_pose
from simlidar.errors import InputError
from simlidar.geometry import invert, pose_from_xyz_yaw, transform_points
from simlidar.policies import Mission, Obstacles, RulePlanner

from ..checkpoint import load_checkpoint, model_from, resolve_checkpoint
from ..data import FrameArrays, SweepArrays, window_inputs
from ..decode import detect
from ..detections import FrameDetections
from ..evaluation.results import headline
from ..evaluation.runner import eval_windows, evaluate_model

__all__ = ["ModelPlanner", "detections_to_obstacles"]

SCORE_THRESHOLD = 0.3  # detections below this centre probability are not planned around


def detections_to_obstacles(dets: FrameDetections, sensor_to_ego: np.ndarray, dt: float, min_score: float) -> Obstacles:
    """Detections in the reference sensor frame as the planner's obstacles in the ego frame.

    sensor_to_ego: (4, 4) sensor -> levelled ego frame (box centre on the ground, x forward).
    dt: the forecast step (s): waypoint k lies (k + 1) · dt ahead.
    """
    keep = dets.scores >= min_score
    boxes, way = dets.boxes[keep], dets.waypoints[keep]
    n, horizon = len(boxes), way.shape[1]

    def to_ego(xy: np.ndarray) -> np.ndarray:
        flat = xy.reshape(-1, 2)
        return transform_points(sensor_to_ego, np.column_stack([flat, np.zeros(len(flat))]))[:, :2].reshape(xy.shape)

    times = (np.arange(horizon) + 1) * dt
    every = max(round(0.5 / dt), 1)  # the planner reasons in half seconds: waypoints 0.5, 1.0, ... s ahead
    pick = np.arange(every - 1, horizon, every)
    return Obstacles(to_ego(boxes[:, :2]), boxes[:, 2].copy(), boxes[:, 3].copy(),
                     to_ego(way[:, pick]) if n else np.zeros((0, len(pick), 2)), times[pick])  # fmt: skip


class ModelPlanner(RulePlanner):
    """The rule-based planner whose obstacles are MVFuseNet's detections and forecasts.

    It keeps the last ``num_sweeps`` observations (points, intensity, validity, sensor pose) and runs
    the model on them every step; until the window is full (the first 0.4 s) it sees nothing and holds
    its speed. The env must give the points (``env_options``). It is
    :class:`~simlidar.policies.Perceiving`: ``perception(data)`` is its model's AP on a dataset, by
    ``mvfusenet eval``'s rules.
    """

    env_options: ClassVar[dict[str, bool]] = {"points": True, "oracle_objects": True}

    def __init__(self, checkpoint: str | Path, device: str = "cpu", min_score: float = SCORE_THRESHOLD) -> None:
        if checkpoint is None:
            raise InputError("policy planner-model needs --checkpoint (an MVFuseNet checkpoint or run directory)")
        path = resolve_checkpoint(checkpoint)
        self.checkpoint = path
        self.model = model_from(load_checkpoint(path), path).to(device).eval()
        self.device = torch.device(device)
        self.min_score = min_score
        self.window: deque[FrameArrays] = deque(maxlen=self.model.config.num_sweeps)
        super().__init__(perceive=self._perceive, name="planner-model")

    def check_perception(self, data: Path) -> None:
        eval_windows(self.model.config, simlidar.dataset.open(data), str(data))

    @torch.no_grad()
    def perception(self, data: Path) -> dict[str, float]:
        """Every class's AP (%) on the dataset ``data``, as ``mvfusenet eval`` reports it."""
        dataset = simlidar.dataset.open(data)
        windows = eval_windows(self.model.config, dataset, str(data))
        _, ev = evaluate_model(self.model, dataset, windows, device=self.device)
        return headline(ev)

    def reset(self, mission: Mission) -> None:
        c = self.model.config
        if mission.sensor is None or mission.map is None:
            raise ValueError("planner-model needs the mission's sensor and map")
        rows = len(mission.sensor.elevation)
        if rows != c.rv.height:
            raise InputError(
                f"{self.checkpoint}: a {c.name} model reads {c.rv.height}-beam range images; "
                f"this scenario's sensor {mission.sensor.name} has {rows} beams"
            )
        self.elevation = np.asarray(mission.sensor.elevation, dtype=np.float64)
        self.level = mission.sensor.level  # the detections' frame is the sensor's level frame
        self.window.clear()
        super().reset(mission)

    @torch.no_grad()
    def _perceive(self, obs, info) -> Obstacles:
        lidar = obs["lidar"]
        sweep = SweepArrays(xyz=obs["points"], valid=lidar[2] > 0.5, intensity=lidar[1])
        self.window.append(FrameArrays(sweep=sweep, ego_pose=obs["pose"], timestamp=float(info["time"]),
                                       labels=FrameLabels.empty(), map=self.mission.map, level=self.level))  # fmt: skip
        e = info["ego"]
        if len(self.window) < self.window.maxlen:
            return Obstacles(np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros((0, 6, 2)), np.arange(1, 7) * 0.5)
        inputs = window_inputs(list(self.window), self.elevation, self.model.config).to(self.device)
        dets = detect(self.model, inputs)[0]
        ego = pose_from_xyz_yaw(e.x, e.y, 0.0, e.yaw)
        return detections_to_obstacles(
            dets, invert(ego) @ label_pose(obs["pose"], self.level), self.model.config.sweep_period_s, self.min_score
        )

    def act(self, obs, info) -> np.ndarray:
        action = super().act(obs, info)
        if len(self.window) < self.window.maxlen:
            action[0] = 0.0  # blind for the first 0.4 s: hold speed
        return action
