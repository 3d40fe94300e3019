"""`simlidar closed-loop --ray`: a scenario's episodes as Ray tasks, on a local Ray or a cluster.

Each episode is one task: it draws its swept parameters from its seed, builds its own
:class:`~simlidar.envs.DriveEnv` and policy (from the policy's name, checkpoint and device), and
returns its :class:`~.runner.EpisodeResult`. An episode is a function of its scenario and seed
alone (tested: same seed, same episode), so the results, and the report made of them, are those
of the local run whatever the number of workers; they come back in episode order. Worker
processes are reused from one episode to the next (libsumo runs one simulation per process, and
each episode closes its own), so a worker builds a network's world once. Ray is the
``[distributed]`` extra, imported only when a run starts (docs/distributed.md).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..distributed import import_ray, ray_session
from ..policies import make_policy
from ..scenario import Scenario
from .runner import EpisodeResult, episode_env, episode_scenario, run_episode

__all__ = ["PolicySpec", "run_scenario_on_ray"]


@dataclass(frozen=True)
class PolicySpec:
    """What a worker needs to make the policy: its name, and a model's checkpoint and device."""

    name: str
    checkpoint: str | None = None
    device: str = "cpu"


def _episode(scenario: Scenario, policy: PolicySpec, seed: int, point: int, keep_frames: bool) -> EpisodeResult:
    """Episode ``point`` of ``scenario``, with seed ``seed`` (as :func:`~.runner.run_scenario` plays it)."""
    episode, params = episode_scenario(scenario, seed, point)
    made = make_policy(policy.name, policy.checkpoint, policy.device)
    env = episode_env(episode, made)
    try:
        return run_episode(env, made, seed, keep_frames, params)
    finally:
        env.close()


def run_scenario_on_ray(
    scenario: Scenario,
    policy: PolicySpec,
    episodes: int,
    seed: int,
    *,
    address: str | None = None,
    num_cpus: int | None = None,
    keep_frames: bool = True,
    connect_timeout: float = 5.0,
) -> list[EpisodeResult]:
    """``episodes`` episodes of ``scenario`` as Ray tasks: episode ``k`` has seed ``seed + k`` and grid
    point ``k``. ``address``: None starts a local Ray of ``num_cpus`` CPUs (default all), else the
    cluster to join (``HOST:PORT``, ``ray://HOST:PORT``, ``auto``); a Ray the caller started is used
    as it is. A scenario file and a checkpoint must be at the same path on every worker."""
    ray = import_ray()
    with ray_session(ray, address, num_cpus, connect_timeout):
        task = ray.remote(num_cpus=1)(_episode)
        ref = ray.put(scenario)
        refs = [task.remote(ref, policy, seed + k, k, keep_frames) for k in range(episodes)]
        return ray.get(refs)
