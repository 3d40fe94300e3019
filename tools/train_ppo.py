"""Train Stable-Baselines3's PPO on a simlidar closed-loop env (needs the ``rl`` extra).

    .venv/bin/python tools/train_ppo.py                                     # 4096 steps on UrbanDrive-v0
    .venv/bin/python tools/train_ppo.py --env simlidar/SuiteStoppedVehicle-v0 --timesteps 20000 --out runs/ppo
    .venv/bin/python tools/train_ppo.py --timesteps 32 --n-steps 16 --epochs 1   # a smoke run (the test suite's)

The env is wrapped by :func:`simlidar.envs.wrappers.for_rl` (actions in [-1, 1], uint8 range image
and map, flat pose and objects) and fed to SB3's ``MultiInputPolicy``: a NatureCNN per image, an MLP
for the vectors. Prints the mean return and length of the episodes that ended, and saves the policy
to ``--out/ppo.zip``. One SUMO runs per process, so one env: for more, use SB3's ``SubprocVecEnv``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor

import simlidar.envs  # registers the env ids
from simlidar.envs.wrappers import for_rl


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--env", default="simlidar/UrbanDrive-v0", help="a simlidar env id (simlidar scenarios)")
    p.add_argument("--timesteps", type=int, default=4096, help="environment steps to train (0.1 s each)")
    p.add_argument("--n-steps", type=int, default=512, help="PPO's rollout length per update")
    p.add_argument("--epochs", type=int, default=10, help="PPO's passes over each rollout (SB3's default 10)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="runs/ppo", help="directory for ppo.zip")
    args = p.parse_args(argv)
    if args.env not in simlidar.envs.env_ids():
        p.error(f"--env {args.env}: not a simlidar env id (known: {', '.join(sorted(simlidar.envs.env_ids()))})")
    if args.timesteps < 1 or args.n_steps < 2 or args.epochs < 1:
        p.error("--timesteps and --epochs must be >= 1, --n-steps >= 2")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    env = Monitor(for_rl(gym.make(args.env).unwrapped))
    try:
        batch = min(64, args.n_steps)
        model = PPO("MultiInputPolicy", env, n_steps=args.n_steps, batch_size=batch, n_epochs=args.epochs,
                    seed=args.seed, verbose=0)  # fmt: skip
        model.learn(total_timesteps=args.timesteps)
        model.save(out / "ppo.zip")
        returns, lengths = env.get_episode_rewards(), env.get_episode_lengths()
    finally:
        env.close()
    if returns:
        print(f"{len(returns)} episodes: mean return {np.mean(returns):.2f}, mean length {np.mean(lengths):.0f} steps")
    else:
        print("no episode ended within the steps trained")
    print(f"policy: {out / 'ppo.zip'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
