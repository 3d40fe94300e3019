"""Benchmark the closed-loop suite over many seeds: per scenario, how often each policy passes.

    .venv/bin/python tools/bench_suite_seeds.py [--policy planner] [--episodes 20] [--seed 0]
        [--scenario suite/cut-in ...] [--json FILE]

Runs every suite scenario (or those named) for ``--episodes`` seeds from ``--seed`` on, as
``simlidar closed-loop suite --policy P --episodes N --seed S`` does (same env, same seeds, the same
draws of swept event parameters, same verdicts), but keeps no failure frames. Prints one line per
episode (its end, the criteria it failed, where it ended, its drawn values), then per scenario the
pass count with a 95 % Wilson interval: one seed per scenario says little about a policy, twenty say
whether it passes "nearly always". ``--json`` writes the per-episode rows and the summary.
"""

from __future__ import annotations

import argparse
import json
import time

from simlidar.closedloop.runner import run_scenario
from simlidar.episode.pass_rate import wilson_interval
from simlidar.policies import make_policy
from simlidar.scenario import load, suite_scenarios


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--policy", default="planner", help="policy name (default planner)")
    parser.add_argument("--episodes", type=int, default=20, help="seeds per scenario (default 20)")
    parser.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    parser.add_argument("--scenario", nargs="*", help="scenarios (default: the whole suite)")
    parser.add_argument("--threads", type=int, default=1, help="ray-casting threads (default 1)")
    parser.add_argument("--json", help="write the rows and summary here")
    args = parser.parse_args()

    policy = make_policy(args.policy)
    rows, summary = [], {}
    t0 = time.perf_counter()
    for name in args.scenario or suite_scenarios():
        results = run_scenario(load(name), policy, args.episodes, args.seed, keep_frames=False, threads=args.threads)
        for r in results:
            failed = [k for k, v in r.verdicts.items() if not v.passed]
            x, y = r.trace.ego_xy[-1]
            row = {"scenario": name, "seed": r.seed, "end": r.end, "failed": failed,
                   "progress_m": round(float(r.trace.progress_m[-1]), 1),
                   "end_xy": [round(float(x), 1), round(float(y), 1)], "params": dict(r.params)}  # fmt: skip
            rows.append(row)
            print(f"{name:<28} seed {r.seed:<5} {r.end:<11} {'pass' if not failed else 'FAIL ' + ', '.join(failed)}"
                  f"  progress {row['progress_m']} m at {row['end_xy']}"
                  + "".join(f"  {k} = {v:.3g}" for k, v in r.params.items()), flush=True)  # fmt: skip
        passed = sum(r.passed for r in results)
        lo, hi = wilson_interval(passed, len(results))
        summary[name] = {"passed": passed, "episodes": len(results), "wilson95": [round(lo, 3), round(hi, 3)]}
    wall = time.perf_counter() - t0
    print(f"\npolicy {args.policy}, seeds {args.seed}..{args.seed + args.episodes - 1}, {wall:.0f} s")
    for name, s in summary.items():
        lo, hi = s["wilson95"]
        print(f"{name:<28} {s['passed']:>3}/{s['episodes']:<3} pass rate 95 % CI [{lo:.2f}, {hi:.2f}]")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"policy": args.policy, "seed": args.seed, "wall_s": round(wall, 1), "summary": summary,
                       "episodes": rows}, f, indent=1)  # fmt: skip


if __name__ == "__main__":
    main()
