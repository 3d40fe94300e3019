"""Closed-loop policies: the careless baselines, and a rule-based planner on ground truth.

Policies are chosen by name (:func:`make_policy`); ``planner-model`` is MVFuseNet driving the same
planner, provided by ``mvfusenet.policy`` (torch) and found through the ``simlidar.policies``
entry point group, so this package stays torch-free.
"""

from __future__ import annotations

from importlib.metadata import entry_points

from ..errors import InputError
from .base import Mission, Perceiving, Policy
from .planner import Obstacles, RulePlanner, oracle_obstacles
from .simple import ConstantSpeed, Idle

__all__ = [
    "POLICIES",
    "ConstantSpeed",
    "Idle",
    "Mission",
    "Obstacles",
    "Perceiving",
    "Policy",
    "RulePlanner",
    "make_policy",
    "oracle_obstacles",
    "policy_names",
]

POLICIES = {"idle": Idle, "constant-speed": ConstantSpeed, "planner": RulePlanner}


def policy_names() -> list[str]:
    """Every policy name: the built-in ones and those installed packages provide."""
    return sorted(set(POLICIES) | {e.name for e in entry_points(group="simlidar.policies")})


def make_policy(name: str, checkpoint: str | None = None, device: str = "cpu") -> Policy:
    """The policy called ``name``; ``checkpoint`` only for policies that run a model."""
    if name in POLICIES:
        if checkpoint is not None:
            raise InputError(f"policy {name!r} takes no --checkpoint (it runs no model)")
        return POLICIES[name]()
    found = [e for e in entry_points(group="simlidar.policies") if e.name == name]
    if not found:
        raise InputError(f"unknown policy {name!r} (known: {', '.join(policy_names())})")
    return found[0].load()(checkpoint=checkpoint, device=device)
