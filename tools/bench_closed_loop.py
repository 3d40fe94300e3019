"""Benchmark the closed loop: env steps per second on the default scenario, and the suite's wall time.

    .venv/bin/python tools/bench_closed_loop.py [--steps 400] [--threads 2]

One step is what ``DriveEnv.step`` does: the ego's action through the kinematic bicycle into SUMO,
SUMO's 0.1 s, the actors' meshes, one LiDAR sweep with every effect, and the observation (range
image, ego state, pose, map raster). Resets are timed apart: by default, and with ``replay=True`` (every
warm-up state read, as dataset generation reads them). The ego follows its route at the speed limit (the
``constant-speed`` policy, whose own cost is negligible); an episode that ends is reset, outside
the timing. Then the whole suite runs with the oracle planner, one episode per scenario, timed as
``simlidar closed-loop suite --policy planner`` runs it. Prints one JSON line.
"""

from __future__ import annotations

import argparse
import json
import time

from simlidar.closedloop.runner import mission_of, run_scenario
from simlidar.envs import DriveEnv
from simlidar.policies import make_policy
from simlidar.scenario import load, suite_scenarios


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=400, help="timed env steps (default 400)")
    parser.add_argument("--threads", type=int, default=2, help="ray-casting threads (default 2)")
    args = parser.parse_args()

    env = DriveEnv(None, threads=args.threads)
    policy = make_policy("constant-speed")
    obs, info = env.reset(seed=0)
    policy.reset(mission_of(env))
    for _ in range(30):  # warm-up: the first actors' meshes are built and registered with the LiDAR
        obs, _, term, trunc, info = env.step(policy.act(obs, info))
        if term or trunc:
            obs, info = env.reset()
            policy.reset(mission_of(env))
    timed, episodes, seconds = 0, 1, 0.0
    while timed < args.steps:
        action = policy.act(obs, info)
        t0 = time.perf_counter()
        obs, _, term, trunc, info = env.step(action)
        seconds += time.perf_counter() - t0
        timed += 1
        if term or trunc:
            obs, info = env.reset()
            policy.reset(mission_of(env))
            episodes += 1
    env.close()
    steps_per_s = timed / seconds
    reset_s = {}
    for replay in (False, True):
        renv = DriveEnv(None, threads=args.threads, replay=replay)
        renv.reset(seed=0)  # the world is built here, outside the timing
        t0 = time.perf_counter()
        for seed in (1, 2, 3):
            renv.reset(seed=seed)
        reset_s[replay] = (time.perf_counter() - t0) / 3
        renv.close()

    t0 = time.perf_counter()
    planner = make_policy("planner")
    results = {name: run_scenario(load(name), planner, 1, 0, threads=args.threads) for name in suite_scenarios()}
    suite_s = time.perf_counter() - t0
    passed = sum(r.passed for rs in results.values() for r in rs)
    print(json.dumps({
        "scenario": "urban-grid", "steps": timed, "episodes": episodes, "steps_per_s": round(steps_per_s, 1),
        "x_real_time": round(steps_per_s / 10.0, 2), "reset_s": round(reset_s[False], 2),
        "reset_replay_s": round(reset_s[True], 2), "suite_scenarios": len(results), "suite_passed": passed,
        "suite_planner_s": round(suite_s, 1),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
