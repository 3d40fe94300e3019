"""Environment ids: one continuous and one meta-action id per shipped scenario (mixtures aside), and vector envs."""

from __future__ import annotations

import functools

import gymnasium as gym

from ..scenario import DEFAULT_SCENARIO, SUITE_PREFIX, scenario_path, shipped_scenarios, suite_scenarios
from ..scenario.mixture import is_mixture
from ..scenario.table import read_toml

__all__ = ["env_id", "env_ids", "make_vector_env", "register_all"]

NAMESPACE = "simlidar"
_ENTRY = "simlidar.envs.drive:DriveEnv"


def env_id(scenario: str, action: str = "continuous") -> str:
    """The id of a shipped scenario's env: ``urban-grid`` -> ``simlidar/UrbanDrive-v0`` (the default's
    name in the issue that asked for it), others CamelCase (``suite/cut-in`` -> ``simlidar/SuiteCutIn-v0``);
    ``action="meta"`` adds ``Meta``."""
    if scenario == DEFAULT_SCENARIO:
        name = "UrbanDrive"
    else:
        stem = scenario.removeprefix(SUITE_PREFIX)
        name = ("Suite" if scenario.startswith(SUITE_PREFIX) else "") + "".join(p.capitalize() for p in stem.split("-"))
    return f"{NAMESPACE}/{name}{'Meta' if action == 'meta' else ''}-v0"


def env_ids() -> dict[str, str]:
    """Every registered id -> its scenario name (a mixture has none: its seeds draw other worlds)."""
    names = [s for s in shipped_scenarios() + suite_scenarios() if not is_mixture(read_toml(scenario_path(s)))]
    return {env_id(s, a): s for s in names for a in ("continuous", "meta")}


def register_all() -> None:
    """Register every shipped scenario's ids (idempotent). Episodes end at the scenario's duration."""
    for eid, scenario in env_ids().items():
        if eid in gym.registry:
            continue
        action = "meta" if eid.endswith("Meta-v0") else "continuous"
        gym.register(eid, entry_point=_ENTRY, kwargs={"scenario": scenario, "action": action})


def make_vector_env(env: str, num_envs: int, **kwargs) -> gym.vector.AsyncVectorEnv:
    """``num_envs`` copies of registered env ``env``, each in its own subprocess (libsumo runs one
    simulation per process). Keyword arguments go to every copy's constructor."""
    if num_envs < 1:
        raise ValueError(f"num_envs must be at least 1, got {num_envs}")
    if env not in gym.registry:
        raise ValueError(f"unknown env id {env!r} (known: {', '.join(sorted(env_ids()))})")
    factory = functools.partial(_make, env, kwargs)
    return gym.vector.AsyncVectorEnv([factory] * num_envs, context="spawn")


def _make(env: str, kwargs: dict) -> gym.Env:
    """One env in a subprocess, which has to register the ids again (a spawned process starts bare)."""
    register_all()
    return gym.make(env, **kwargs)
