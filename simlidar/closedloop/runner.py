"""Running a policy through a scenario's episodes and judging them by the scenario's criteria.

Imports the environments (SUMO, Embree); the package's ``__init__`` does not import this module.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..envs import DriveEnv
from ..episode import CriterionResult, DrivingScore, EpisodeTrace, draw_events, evaluate_criteria, score_episode
from ..policies import Mission
from ..scenario import GeneratedNetwork, Scenario

__all__ = [
    "EpisodeResult",
    "episode_env",
    "episode_scenario",
    "mission_of",
    "route_to_complete",
    "run_episode",
    "run_scenario",
]

FRAME_EVERY = 2  # steps between the BEV frames kept for a failure's animation
FRAMES_KEPT = 40  # the last 8 s of a failed episode
_DEFAULT_SPEED_LIMIT = 13.89  # m/s, when the network is a file (its own limits vary by edge)


@dataclass(frozen=True, eq=False)
class EpisodeResult:
    """One episode: its seed, how it ended, its trace, each criterion's verdict, its driving score,
    (for a failure) BEV frames of its end (F, H, W, 3) uint8, and the values its swept event
    parameters took (key such as ``events[0].gap_m`` to value, in the file's order; empty if none)."""

    scenario: str
    seed: int
    end: str  # "goal", "collision", "off_road", "ego_removed" or "time"
    trace: EpisodeTrace
    verdicts: dict[str, CriterionResult]
    frames: np.ndarray | None
    score: DrivingScore
    params: Mapping[str, float] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(v.passed for v in self.verdicts.values())


def mission_of(env) -> Any:
    """The :class:`~simlidar.policies.Mission` of a reset :class:`~simlidar.envs.DriveEnv`."""
    drive = env.unwrapped
    sc: Scenario = drive.scenario
    ego = sc.vtype(sc.ego.vtype)
    limit = sc.network.speed if isinstance(sc.network, GeneratedNetwork) else _DEFAULT_SPEED_LIMIT
    speed = min(limit, drive.limits.max_speed_mps)
    return Mission(drive.world.route, ego.length, ego.width, drive.limits, speed, drive.world.map, drive.sensor)


def route_to_complete(scenario: Scenario) -> float | None:
    """The metres of route an episode's driving score counts as complete: the distance the
    scenario's ``route_completion`` criterion asks for; None where it sets none, and the goal is
    the scenario's duration (signalised traffic: an ego queueing at red lights does right, and its
    whole random route, hundreds of metres, is no goal within 30 s)."""
    goal = scenario.criteria.route_completion
    return goal.distance_m if goal is not None else None


def _trace_row(info: dict) -> tuple:
    """One step of the trace from the env's info: the columns of :class:`EpisodeTrace`, in order."""
    e = info["ego"]
    hit = info["collision"] or info["off_road"]  # an actor's box, or a kerb or building plot
    # a road user's box first (the env reports the costlier); a kerb or building is the static world
    kind = info["collision_with"] if info["collision"] else ("static" if info["off_road"] else "")
    return (
        info["time"],
        e.x,
        e.y,
        e.yaw,
        e.speed,
        e.accel,
        e.yaw_rate,
        e.progress_m,
        info["ttc_s"],
        hit,
        info["on_road"],
        kind,
        info["off_route_m"],
        tuple(info["link_states"]),
    )


def episode_scenario(scenario: Scenario, seed: int, point: int = 0) -> tuple[Scenario, dict[str, float]]:
    """The scenario an episode of ``seed`` at grid point ``point`` plays, its swept event parameters
    drawn (:func:`simlidar.episode.draw_events`), and the values they took. A scenario with nothing
    swept comes back as it is (the same object) with no values."""
    drawn = draw_events(scenario.events, seed, point)
    if drawn.events is scenario.events:
        return scenario, {}
    return replace(scenario, events=drawn.events), dict(drawn.values)


def run_episode(
    env, policy, seed: int, keep_frames: bool = True, params: Mapping[str, float] | None = None
) -> EpisodeResult:
    """Reset ``env`` with ``seed`` and drive ``policy`` until the episode ends. ``params``: the values
    of the swept parameters ``env``'s scenario was drawn with, recorded in the result."""
    obs, info = env.reset(seed=seed)
    mission = mission_of(env)
    policy.reset(mission)
    rows: list[tuple] = []
    frames: list[np.ndarray] = []
    end = "time"
    step = 0
    while True:
        rows.append(_trace_row(info))
        if keep_frames and step % FRAME_EVERY == 0:
            frames.append(env.render())
            del frames[:-FRAMES_KEPT]
        obs, _, terminated, truncated, info = env.step(policy.act(obs, info))
        step += 1
        if terminated or truncated:
            if info.get("ego_removed"):
                end = "ego_removed"
            else:
                end = next((k for k in ("collision", "off_road", "goal") if info[k]), "time")
                rows.append(_trace_row(info))
                if keep_frames:
                    frames.append(env.render())
            break
    cols = list(zip(*rows, strict=True))
    drive = env.unwrapped
    stop_lines = drive.world.stop_line_m
    trace = EpisodeTrace(
        time=np.array(cols[0]), ego_xy=np.column_stack([cols[1], cols[2]]), ego_yaw=np.array(cols[3]),
        speed=np.array(cols[4]), accel=np.array(cols[5]), yaw_rate=np.array(cols[6]), progress_m=np.array(cols[7]),
        min_ttc_s=np.array(cols[8]), collided=np.array(cols[9], bool), on_road=np.array(cols[10], bool),
        collision_kind=np.array(cols[11], str), off_route_m=np.array(cols[12]), stop_line_m=stop_lines,
        link_state=np.array(cols[13], "<U1").reshape(len(rows), len(stop_lines)),
        ego_length_m=mission.ego_length,
    )  # fmt: skip
    scenario = drive.scenario
    verdicts = evaluate_criteria(scenario.criteria, trace)
    score = score_episode(trace, route_to_complete(scenario), duration_s=scenario.duration)
    failed = not all(v.passed for v in verdicts.values())
    kept = np.stack(frames[-FRAMES_KEPT:]) if keep_frames and failed and frames else None
    return EpisodeResult(scenario.name, seed, end, trace, verdicts, kept, score, dict(params or {}))


def episode_env(episode: Scenario, policy, **env_kwargs) -> DriveEnv:
    """The env an episode of ``episode`` runs in: ground-truth objects on (the criteria read them), plus
    what the policy asks of the observation (``policy.env_options``: a model needs the points, the oracle
    and the careless policies no LiDAR at all)."""
    options = {"oracle_objects": True, **getattr(policy, "env_options", {}), **env_kwargs}
    return DriveEnv(episode, render_mode="rgb_array", **options)


def run_scenario(
    scenario: Scenario, policy, episodes: int, seed: int, *, keep_frames: bool = True, **env_kwargs
) -> list[EpisodeResult]:
    """``episodes`` episodes of ``scenario``: episode ``k`` has seed ``seed + k`` and grid point ``k``,
    its swept parameters drawn from that seed (:func:`episode_scenario`). A scenario with nothing
    swept runs in one env; a swept one in an env per episode (the network, world and map are made
    once per process all the same: some 0.05 s an episode)."""
    env, playing, results = None, None, []
    try:
        for k in range(episodes):
            episode, params = episode_scenario(scenario, seed + k, k)
            if episode is not playing:  # libsumo runs one episode per process: the last env goes first
                if env is not None:
                    env.close()
                env, playing = episode_env(episode, policy, **env_kwargs), episode
            results.append(run_episode(env, policy, seed + k, keep_frames, params))
        return results
    finally:
        if env is not None:
            env.close()
