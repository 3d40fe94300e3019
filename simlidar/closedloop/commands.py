"""``simlidar closed-loop`` and ``simlidar scenarios``.

Each command imports what it runs inside its function: ``--help`` and argument errors answer without
loading SUMO, Embree or the environments.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import UsageError
from .compare import checkpoint_labels

if TYPE_CHECKING:  # the policies import the environments: not for --help
    from ..policies import Policy

__all__ = ["add_commands"]

_COMPARE = ("planner", "planner-model")
# A grid sweep runs one episode per point unless --episodes says otherwise; past this many points a
# typo (a list of 100 values where 10 were meant) would run for days, so it must be asked for.
MAX_SWEEP_EPISODES = 1000


def _scenario_names(args_scenarios: list[str]) -> list[str]:
    from ..scenario import suite_scenarios

    names: list[str] = []
    for s in args_scenarios:
        names.extend(suite_scenarios() if s == "suite" else [s])
    return names


def _episodes(name: str, scenario, episodes: int | None) -> int:
    """How many episodes of ``scenario`` to run: ``--episodes``, or else one per point of its grid sweep
    (1 without one), at most :data:`MAX_SWEEP_EPISODES`."""
    from ..episode import Grid, grid_size

    if episodes is not None:
        return episodes
    size = grid_size(scenario.events)
    if size > MAX_SWEEP_EPISODES:
        lists = " x ".join(
            f"events[{i}].{p.name} {len(p.sweep.values)}"
            for i, e in enumerate(scenario.events)
            for p in e.swept
            if isinstance(p.sweep, Grid)
        )
        raise UsageError(
            f"scenario {name} ({scenario.source or 'built in code'}): its grid sweep has {size:,} points ({lists}), "
            f"more than {MAX_SWEEP_EPISODES:,} episodes: give --episodes N to run N of them"
        )
    return size


@dataclass(frozen=True)
class _Entrant:
    """One policy of a run: its report's name, the policy, and the checkpoint it was made with."""

    label: str
    policy: Policy
    checkpoint: str | None


def _entrants(args: argparse.Namespace) -> list[_Entrant]:
    """The policies to run, every one made (every checkpoint read) before anything runs: with
    ``--compare``, the oracle planner and the planner on each ``--checkpoint``; else ``--policy``."""
    from ..policies import make_policy

    checkpoints = args.checkpoint or []
    if not args.compare:
        if len(checkpoints) > 1:
            raise UsageError(f"{len(checkpoints)} --checkpoint given: several models are compared with --compare")
        ckpt = checkpoints[0] if checkpoints else None
        return [_Entrant(args.policy, make_policy(args.policy, ckpt, args.device), ckpt)]
    if not checkpoints:
        raise UsageError("--compare runs the planner on ground truth and on the model: it needs --checkpoint")
    oracle, model = _COMPARE
    labels = [model]
    if len(checkpoints) > 1:  # a directory per model: planner-model-run-a-best, planner-model-run-b-best
        labels = [f"{model}-{n.replace('/', '-')}" for n in checkpoint_labels(checkpoints)]
    made = [_Entrant(oracle, make_policy(oracle), None)]
    for label, ckpt in zip(labels, checkpoints, strict=True):
        made.append(_Entrant(label, make_policy(model, ckpt, args.device), ckpt))
    return made


def _perception(entrants: list[_Entrant], data: str | None, compare: bool) -> list[dict[str, float] | None]:
    """Each entrant's perception figures on ``data`` (None for a policy on ground truth), every
    model's check passed before the first is computed."""
    from ..policies import Perceiving

    if data is None:
        return [None] * len(entrants)
    path = Path(data)
    if not compare and not isinstance(entrants[0].policy, Perceiving):
        raise UsageError(f"--perception: policy {entrants[0].label} perceives nothing of its own (it plans on ground "
                         "truth); give a model's policy or --compare")  # fmt: skip
    perceiving = [isinstance(e.policy, Perceiving) for e in entrants]
    for e, p in zip(entrants, perceiving, strict=True):
        if p:
            e.policy.check_perception(path)
    figures = []
    for e, p in zip(entrants, perceiving, strict=True):
        if p:
            print(f"{e.label:<14} perception on {data}: ", end="", flush=True)
            figures.append(e.policy.perception(path))
            print(", ".join(f"{k} {v:.1f}" for k, v in figures[-1].items()), flush=True)
        else:
            figures.append(None)
    return figures


def _cmd_closed_loop(args: argparse.Namespace) -> None:
    from ..policies import POLICIES
    from ..scenario import load
    from .compare import write_compare
    from .report import write_report
    from .runner import run_scenario

    if args.episodes is not None and args.episodes < 1:
        raise UsageError(f"--episodes must be at least 1, got {args.episodes}")
    if args.perception is not None and not Path(args.perception, "manifest.json").is_file():
        raise UsageError(f"--perception {args.perception}: not a dataset (it has no manifest.json)")
    names = _scenario_names(args.scenario)
    scenarios = {name: load(name) for name in names}  # every file validated before anything runs
    for name, sc in scenarios.items():
        if not sc.criteria.names:
            raise UsageError(f"scenario {name}: it sets no [criteria], so there is nothing to pass or fail")
    episodes = {name: _episodes(name, sc, args.episodes) for name, sc in scenarios.items()}
    entrants = _entrants(args)
    figures = _perception(entrants, args.perception, args.compare)
    out = Path(args.out)
    reports = []
    for entrant, perception in zip(entrants, figures, strict=True):
        policy, label = entrant.policy, entrant.label
        results = {}
        for name, sc in scenarios.items():
            if args.ray is None:
                results[name] = run_scenario(sc, policy, episodes[name], args.seed)
            else:
                from .on_ray import PolicySpec, run_scenario_on_ray  # Ray is an extra, imported when asked for

                model = None if policy.name in POLICIES else entrant.checkpoint  # the built-in policies take none
                spec = PolicySpec(policy.name, model, args.device)
                results[name] = run_scenario_on_ray(sc, spec, episodes[name], args.seed, address=args.ray or None)
            for r in results[name]:
                verdict = "pass" if r.passed else "FAIL " + ", ".join(k for k, v in r.verdicts.items() if not v.passed)
                drawn = "  " + ", ".join(f"{k} = {v:.3g}" for k, v in r.params.items()) if r.params else ""
                print(f"{label:<14} {name:<28} seed {r.seed:<5} {r.end:<11} {verdict}{drawn}", flush=True)
        target = out / label if args.compare else out
        reports.append(write_report(target, label, results, checkpoint=entrant.checkpoint, perception=perception))
    if args.compare:
        write_compare(out, reports, args.perception)
    print(f"report: {out / 'report.md'}")


def _cmd_scenarios(args: argparse.Namespace) -> None:
    from ..envs.registry import env_id
    from ..scenario import load, shipped_scenarios, suite_scenarios

    print(f"{'scenario':<30}{'env id':<44}{'meta-action env id':<48}description")
    for name in shipped_scenarios() + suite_scenarios():
        sc = load(name)
        ids = ("(datasets only)", "") if sc.mixture is not None else (env_id(name), env_id(name, "meta"))
        print(f"{name:<30}{ids[0]:<44}{ids[1]:<48}{sc.description}")


def add_commands(sub) -> None:
    """Add ``closed-loop`` and ``scenarios`` to simlidar's subcommand parsers."""
    from ..policies import policy_names

    cl = sub.add_parser("closed-loop", help="run a policy through scenario tests; report.json, report.md, failure GIFs")
    cl.add_argument("scenario", nargs="+", help="shipped scenario names, .toml files, or 'suite' for the whole suite")
    cl.add_argument("--policy", default="planner", help=f"one of {', '.join(policy_names())} (default planner)")
    cl.add_argument(
        "--checkpoint",
        action="append",
        default=None,
        help="MVFuseNet checkpoint or run directory (for planner-model); with --compare, give it once per model",
    )
    cl.add_argument("--device", default="cpu", help="device of the model (default cpu)")
    cl.add_argument(
        "--episodes",
        type=int,
        default=None,
        help="episodes per scenario, each drawing its swept event parameters from its seed (default 1, or one "
        f"per point of a scenario's grid sweep, up to {MAX_SWEEP_EPISODES})",
    )
    cl.add_argument("--seed", type=int, default=0, help="seed of the first episode; the next ones count up (default 0)")
    cl.add_argument("--out", required=True, help="report directory")
    cl.add_argument(
        "--compare",
        action="store_true",
        help="the planner on ground truth and on each --checkpoint's model, side by side (report.md, compare.json)",
    )
    cl.add_argument(
        "--perception",
        default=None,
        metavar="DATA",
        help="a labelled dataset (say, simlidar generate of the suite's worlds): each model's AP on it, set against "
        "its pass rate and driving score in the report (with --compare: compare.json and compare.png)",
    )
    cl.add_argument(
        "--ray",
        nargs="?",
        const="",
        default=None,
        metavar="ADDRESS",
        help="run the episodes as Ray tasks: on a local Ray, or the cluster at ADDRESS (HOST:PORT, ray://HOST:PORT, "
        "auto); the same report as a local run (docs/distributed.md)",
    )
    cl.set_defaults(run=_cmd_closed_loop)

    sc = sub.add_parser("scenarios", help="the shipped and suite scenarios with their Gymnasium env ids")
    sc.set_defaults(run=_cmd_scenarios)
