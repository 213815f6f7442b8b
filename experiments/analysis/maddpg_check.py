"""Check our MADDPG on MPE's cooperative navigation (mpe2 ``simple_spread_v3``) against a
published figure, before trusting its row in the seed 000 table.

    python -m experiments.analysis.maddpg_check --train  # train (MADDPG's paper settings), ship
    python -m experiments.analysis.maddpg_check          # evaluate the shipped agent, the table

Scales differ (docs/sources/seed000.md, the MADDPG check), so both are printed and compared
on the original one:

- mpe2's: each agent gets 0.5 x (minus the summed landmark-to-nearest-agent distance) +
  0.5 x (minus its collisions with the others), per step;
- the original MPE code's (openai/multiagent-particle-envs, which openai/maddpg trained and
  reported on): an agent's own reward is minus the summed distance, minus one per agent it
  touches *counting itself* (so -1 each step for nothing); the world is ``collaborative``, so
  every agent is paid the team's sum of these; ``train.py`` prints the mean over the last
  1000 episodes of the episode reward summed over the agents (25-step episodes), i.e.
  3 x the team sum.

The published figure is that print for MADDPG after 60,000 episodes: about -416 (the
original code run by M. Ihab, github.com/marwanihab/RL_Testing_Noise_ASRN, README; a port
reached -551). A random policy is measured on the same scale beside ours.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

from experiments.agents import make_run_dir, save_model_atomic, write_text_atomic, write_yaml_atomic
from experiments.algos.maddpg import MADDPG
from experiments.evaluate import torch_threads
from experiments.paths import ROOT
from experiments.vectorize import share_parameters

PUBLISHED = -416.0
SOURCE = (
    "openai/maddpg's train.py on simple_spread, MADDPG, 60,000 episodes, as run by M. Ihab "
    "(github.com/marwanihab/RL_Testing_Noise_ASRN, README: 'around -416')"
)
AGENT = ROOT / "results" / "trained_agents" / "maddpg" / "simple_spread_1" / "simple_spread.zip"
EPISODE = 25


def make_env(seed: int | None = None):
    from mpe2 import simple_spread_v3

    return simple_spread_v3.parallel_env(N=3, max_cycles=EPISODE, continuous_actions=True)


def original_rewards(env) -> np.ndarray:
    """Every agent's reward of this step on the original MPE code's scale."""
    world, scenario = env.unwrapped.world, env.unwrapped.scenario
    distance = sum(min(np.hypot(*(a.state.p_pos - lm.state.p_pos)) for a in world.agents)
                   for lm in world.landmarks)  # fmt: skip
    touching = [
        sum(scenario.is_collision(a, agent) for a in world.agents) for agent in world.agents
    ]
    return -distance - np.array(touching, dtype=float)


def evaluate(policy, episodes: int, seed: int) -> dict:
    """Mean episode reward on both scales; ``policy(obs batch) -> actions`` or None (random)."""
    env = make_env()
    rng = np.random.default_rng(seed)
    original, ours = [], []
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        total_original, total_ours = 0.0, 0.0
        while env.agents:
            agents = list(obs)
            if policy is None:
                actions = rng.uniform(0, 1, (len(agents), 5)).astype(np.float32)
            else:
                actions = policy(np.stack([obs[a] for a in agents]))
            obs, rewards, *_ = env.step(dict(zip(agents, actions, strict=True)))
            team = original_rewards(env).sum()  # what each agent is paid (shared reward)
            total_original += len(agents) * team  # train.py sums over the agents
            total_ours += float(np.mean(list(rewards.values())))
        original.append(total_original)
        ours.append(total_ours)
    return {"original": float(np.mean(original)), "original_std": float(np.std(original)),
            "mpe2_per_agent": float(np.mean(ours)), "episodes": episodes}  # fmt: skip


def train(n_timesteps: int, folder: Path, seed: int) -> Path:
    """MADDPG with the paper's settings (64-64, gamma 0.95, tau 0.01, batch 1024), Adam 1e-3."""
    run_dir = make_run_dir(folder, "maddpg", "simple_spread")
    venv = share_parameters(make_env(), n_envs=8, seed=seed, monitor_dir=run_dir)
    model = MADDPG("MlpPolicy", venv, n_agents=3, learning_rate=1e-3, buffer_size=500_000,
                   learning_starts=10_000, batch_size=1024, gamma=0.95, tau=0.01,
                   gradient_steps=1, seed=seed, policy_kwargs={"net_arch": [64, 64]})  # fmt: skip
    import time

    start = time.time()
    model.learn(n_timesteps)
    save_model_atomic(model, run_dir / "simple_spread.zip")
    write_yaml_atomic(run_dir / "train_info.yml", {
        "experiment": "simple_spread", "algo": "maddpg", "env": "mpe2 simple_spread_v3 (N=3)",
        "seed": seed, "n_timesteps": int(model.num_timesteps),
        "wall_time_s": round(time.time() - start, 1), "torch_threads": 1, "resumed_from": None,
    })  # fmt: skip
    venv.close()
    return run_dir


def table(ours: dict, random: dict, info: dict) -> str:
    minutes = info.get("wall_time_s", 0) / 60
    return "\n".join([
        "# MADDPG check: MPE cooperative navigation (mpe2 simple_spread_v3, 3 agents)",
        "",
        "Written by `make reproduce-beyond` (`python -m experiments.analysis.maddpg_check`), "
        f"{ours['episodes']} seeded episodes of {EPISODE} steps; our agent "
        f"`{AGENT.relative_to(ROOT)}` trained {info.get('n_timesteps')} agent-steps "
        f"({minutes:.1f} min on this machine).",
        "",
        "Scale: the original MPE code's print, the episode reward summed over the 3 agents, each",
        "paid the team's sum of (minus the summed landmark distance, minus one per agent touched,",
        "itself included).",
        "",
        "| policy | mean episode reward | std | mpe2's per-agent scale |",
        "|---|---|---|---|",
        f"| published MADDPG ({SOURCE}) | {PUBLISHED:.1f} | | |",
        f"| ours: MADDPG (experiments/algos/maddpg.py) | {ours['original']:.1f} | "
        f"{ours['original_std']:.1f} | {ours['mpe2_per_agent']:.2f} |",
        f"| random actions | {random['original']:.1f} | {random['original_std']:.1f} | "
        f"{random['mpe2_per_agent']:.2f} |",
        "",
    ]) + "\n"  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--train", action="store_true", help="train first (into -f), then evaluate")
    p.add_argument("-n", "--n-timesteps", type=int, default=1_500_000, help="agent-steps")
    p.add_argument("-f", "--folder", default="logs", help="where a training run is written")
    p.add_argument("--n-episodes", type=int, default=500, help="seeded evaluation episodes")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    agent = AGENT
    if args.train:
        agent = train(args.n_timesteps, Path(args.folder), args.seed) / "simple_spread.zip"
    if not agent.is_file():
        print(f"error: no trained agent at {agent} (train it with --train)", file=sys.stderr)
        return 2
    model = MADDPG.load(agent, device="cpu")
    with torch_threads(1):
        ours = evaluate(
            lambda o: model.predict(o, deterministic=True)[0], args.n_episodes, 1_000_000
        )
    random = evaluate(None, args.n_episodes, 1_000_000)
    import yaml

    info = yaml.safe_load((agent.parent / "train_info.yml").read_text())
    text = table(ours, random, info)
    write_text_atomic(Path(args.out) / "tables" / "maddpg_simple_spread.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
