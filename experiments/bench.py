"""Speed of the environments beside their raw physics cost and a peer, measured in one run.

    python -m experiments.bench            # writes results/bench.json

Per env: agent-steps/s on one core with random actions; the same scene's
raw cost (pymunk step plus every robot's laser scan, no env logic); the
peer PettingZoo MPE simple_spread (mpe2, 3 agents); and SB3 PPO training
throughput (agent-steps/s including updates) for the env's config.
"""

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

import envs
from envs.core.sensors import LaserScanner
from envs.core.units import DT
from envs.core.world import World
from experiments.config import get_experiment
from experiments.vectorize import make_vec_env

ROOT = Path(__file__).resolve().parent.parent
BENCHES = [("multi_robot_navigation_v0", {"map_name": "fig6_1"}, "nav_circle3_fig6_1")]


def env_agent_steps_per_s(env, seconds: float) -> float:
    """Random-action agent-steps per second of a PettingZoo ParallelEnv."""
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    steps, episode, start = 0, 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        env.reset(seed=episode)
        episode += 1
        while env.agents:
            acts = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
            steps += len(env.step(acts)[0])
    return steps / (time.perf_counter() - start)


def raw_agent_steps_per_s(env_kwargs: dict, seconds: float) -> float:
    """The scene alone: a pymunk step with every robot moving and one scan of all robots."""
    env = envs.make("multi_robot_navigation_v0", **env_kwargs)
    env.reset(seed=0)
    world, n = World(env.robot, len(env.possible_agents)), len(env.possible_agents)
    world.set_obstacles(env.world.obstacles)
    pose = env.pose.copy()
    for i in range(n):
        world.place(i, *pose[i])
    scanner = LaserScanner(env.params.n_beams, env.scanner.max_range)
    circles = np.column_stack([pose[:, :2], np.full(n, env.robot.radius)])
    owner, seg_owner = np.arange(n), np.full(len(world.obstacle_segments), -1)
    moving = list(range(n))
    iterations, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for k in range(100):
            sign = 1.0 if (iterations + k) % 2 else -1.0  # shuttle back and forth
            pose[:, 0] += sign * 0.01
            world.move(moving, pose.tolist())
            circles[:, :2] = pose[:, :2]
            scanner.scan(
                pose[:, :2], pose[:, 2], world.obstacle_segments, seg_owner, circles, owner, owner
            )
        iterations += 100
    return iterations * n / (time.perf_counter() - start)


def peer_agent_steps_per_s(seconds: float) -> float:
    """MPE simple_spread (mpe2), 3 agents, random actions."""
    from mpe2 import simple_spread_v3

    return env_agent_steps_per_s(simple_spread_v3.parallel_env(N=3), seconds)


def train_agent_steps_per_s(exp_name: str, iterations: int = 2) -> float:
    """SB3 PPO learning with the experiment's config: agent-steps/s including updates."""
    from stable_baselines3 import PPO

    exp = get_experiment("ppo", exp_name)
    venv = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
    model = PPO(exp.policy, venv, seed=0, device="cpu", verbose=0, **exp.algo_kwargs)
    steps = iterations * model.n_steps * venv.num_envs
    start = time.perf_counter()
    model.learn(steps)
    elapsed = time.perf_counter() - start
    venv.close()
    return steps / elapsed


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=5.0, help="time per measurement")
    p.add_argument("--train-iterations", type=int, default=2, help="PPO rollouts+updates timed")
    p.add_argument("--out", default=str(ROOT / "results" / "bench.json"))
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    rows = []
    peer = peer_agent_steps_per_s(args.seconds)
    for env_id, kwargs, exp_name in BENCHES:
        env = envs.make(env_id, **kwargs)
        ours = env_agent_steps_per_s(env, args.seconds)
        raw = raw_agent_steps_per_s(kwargs, args.seconds)
        train = train_agent_steps_per_s(exp_name, args.train_iterations)
        rows.append(
            {
                "env": f"{env_id}({', '.join(f'{k}={v}' for k, v in kwargs.items())})",
                "agents": len(env.possible_agents),
                "agent_steps_per_s": round(ours),
                "raw_agent_steps_per_s": round(raw),
                "peer": "mpe2 simple_spread_v3 (N=3)",
                "peer_agent_steps_per_s": round(peer),
                "train_agent_steps_per_s": round(train),
            }
        )
        print(
            f"{rows[-1]['env']}: {ours:,.0f} agent-steps/s = {ours / peer:.2f} x simple_spread "
            f"({peer:,.0f}), {ours / raw:.2f} x the raw scene ({raw:,.0f}: pymunk step + "
            f"{len(env.possible_agents) * env.params.n_beams} rays); PPO training "
            f"{train:,.0f} agent-steps/s; dt = {DT} s"
        )
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, suffix=".tmp", delete=False) as f:
        json.dump(rows, f, indent=2)
        f.write("\n")
    os.chmod(f.name, 0o644)
    os.replace(f.name, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
