"""Seeded evaluation of a trained agent on the raw PettingZoo env.

Episode k is reset with ``seed + k``, whatever the batching, and actions
are the policy's deterministic ones, so an evaluation is a pure function of
(model, env arguments, seed, episodes). Many env copies step in lockstep
and all their live robots go through the policy in one batch.
"""

import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecNormalize

from experiments.agents import load_model
from experiments.config import get_experiment
from experiments.vectorize import make_parallel_env

TEST_SEED = 1_000_000
"""First seed of the table's test episodes: far from training (0...) and tuning seeds."""


def run_episodes(
    model: BaseAlgorithm,
    env_id: str,
    env_kwargs: dict,
    n_episodes: int,
    seed: int = TEST_SEED,
    n_parallel: int = 32,
    normalizer: VecNormalize | None = None,
    record_trajectories: bool = False,
) -> list[dict]:
    """Play ``n_episodes`` seeded episodes; one entry per episode with each robot's final info.

    :param model: the trained agent (any SB3 algorithm with ``predict``).
    :param env_id: registered env name.
    :param env_kwargs: the env's constructor arguments.
    :param n_episodes: episodes to play.
    :param seed: episode k is reset with ``seed + k``.
    :param n_parallel: env copies stepped together (changes speed, not results).
    :param normalizer: the run's VecNormalize statistics when it trained with them.
    :param record_trajectories: keep every robot's path in its info.
    :return: ``[{"seed": s, "robots": {agent: final info}}, ...]`` in episode order.
    """
    kwargs = {**env_kwargs, "record_trajectories": record_trajectories}
    pool = [make_parallel_env(env_id, kwargs) for _ in range(min(n_parallel, n_episodes))]
    results: list[dict | None] = [None] * n_episodes
    slots: list[tuple[int, dict, dict] | None] = [None] * len(pool)  # (episode, obs, finals)
    next_episode = 0

    def start(j: int) -> None:
        nonlocal next_episode
        if next_episode < n_episodes:
            obs, _ = pool[j].reset(seed=seed + next_episode)
            slots[j] = (next_episode, obs, {})
            next_episode += 1
        else:
            slots[j] = None

    for j in range(len(pool)):
        start(j)
    while any(s is not None for s in slots):
        keys = [(j, agent) for j, s in enumerate(slots) if s is not None for agent in s[1]]
        batch = np.stack([slots[j][1][agent] for j, agent in keys])
        if normalizer is not None:
            batch = normalizer.normalize_obs(batch)
        actions, _ = model.predict(batch, deterministic=True)
        per_env: dict[int, dict] = {}
        for (j, agent), action in zip(keys, actions, strict=True):
            per_env.setdefault(j, {})[agent] = int(action)
        for j, acts in per_env.items():
            episode, _, finals = slots[j]
            obs, _, terms, truncs, infos = pool[j].step(acts)
            for agent in acts:
                if terms[agent] or truncs[agent]:
                    finals[agent] = infos[agent]
            live = {a: o for a, o in obs.items() if not (terms[a] or truncs[a])}
            if live:
                slots[j] = (episode, live, finals)
            else:
                results[episode] = {"seed": seed + episode, "robots": finals}
                start(j)
    for env in pool:
        env.close()
    return results


def outcome_counts(episodes: list[dict]) -> Counter:
    """How many robots ended with each outcome."""
    return Counter(info["outcome"] for ep in episodes for info in ep["robots"].values())


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Evaluate a trained agent on seeded episodes.")
    p.add_argument("--algo", default="ppo")
    p.add_argument("--env", "--exp", dest="exp", required=True, help="experiment in the config")
    p.add_argument("--model", required=True, help="the agent's .zip")
    p.add_argument("-n", "--n-episodes", type=int, default=100)
    p.add_argument("--seed", type=int, default=TEST_SEED)
    p.add_argument("-conf", "--conf-file", default=None, help="config file instead of zoo_configs/")
    args = p.parse_args(argv)
    torch.set_num_threads(1)  # batches are small: threads only contend
    try:
        exp = get_experiment(args.algo, args.exp, args.conf_file)
        model = load_model(args.algo, Path(args.model))
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    episodes = run_episodes(model, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed)
    counts = outcome_counts(episodes)
    total = sum(counts.values())
    for outcome, n in sorted(counts.items()):
        print(f"{outcome:16s} {n / total:7.2%}  ({n}/{total})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
