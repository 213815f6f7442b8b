"""Seeded evaluation of a trained agent on the raw env, multi-robot or single-robot.

    python -m experiments.evaluate --algo ddpg --env oa_ddpg_fixed --n-episodes 100
    python -m experiments.evaluate --env nav_car1_corridor \
        --model logs/ppo/nav_car1_corridor_1/nav_car1_corridor.zip

Episode k is reset with ``seed + k``, whatever the batching, and actions
are the policy's deterministic ones, so an evaluation is a pure function of
(model, env arguments, seed, episodes); ``--stochastic`` samples them from
torch's generator seeded with ``seed``, reproducible too. Many env copies step in lockstep
and all their live robots go through the policy in one batch, on one torch
thread (small batches only contend for more).
"""

import argparse
import contextlib
import sys
from collections.abc import Iterator

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecNormalize

import envs
from experiments import cli
from experiments.metrics import outcome_shares, summarize
from experiments.policy_memory import PolicyMemory, takes_action_masks

TEST_SEED = cli.TEST_SEED
SINGLE_AGENT = "robot_0"
"""The agent name a single-robot env's episodes use."""


@contextlib.contextmanager
def torch_threads(n: int) -> Iterator[None]:
    """Run the block with ``n`` torch threads, then restore the caller's setting."""
    before = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


class SingleAgentEpisodes:
    """A Gymnasium env seen as a one-robot ParallelEnv, so one evaluator serves both kinds."""

    def __init__(self, env) -> None:
        self.env = env
        self.agents: list[str] = []
        self.action_space = lambda agent: env.action_space

    def reset(self, seed: int | None = None):
        obs, info = self.env.reset(seed=seed)
        self.agents = [SINGLE_AGENT]
        return {SINGLE_AGENT: obs}, {SINGLE_AGENT: info}

    def step(self, actions: dict):
        obs, reward, term, trunc, info = self.env.step(actions[SINGLE_AGENT])
        if term or trunc:
            self.agents = []
        wrap = lambda x: {SINGLE_AGENT: x}  # noqa: E731
        return wrap(obs), wrap(reward), wrap(term), wrap(trunc), wrap(info)

    def render(self):
        return self.env.render()

    @property
    def metadata(self) -> dict:
        return self.env.unwrapped.metadata

    def close(self) -> None:
        self.env.close()


def make_episode_env(env_id: str, env_kwargs: dict):
    """The env as a ParallelEnv (a single-robot env wrapped in :class:`SingleAgentEpisodes`)."""
    env = envs.make(env_id, **env_kwargs)
    return env if envs.is_multi_agent(env_id) else SingleAgentEpisodes(env)


def stack(observations: list):
    """Observations (arrays, or dicts of arrays) stacked into one batch."""
    if isinstance(observations[0], dict):
        return {k: np.stack([o[k] for o in observations]) for k in observations[0]}
    return np.stack(observations)


def run_episodes(
    model,
    env_id: str,
    env_kwargs: dict,
    n_episodes: int,
    seed: int = TEST_SEED,
    n_parallel: int = 32,
    normalizer: VecNormalize | None = None,
    recorded: int = 0,
    deterministic: bool = True,
) -> list[dict]:
    """Play ``n_episodes`` seeded episodes; one entry per episode with each robot's final info.

    :param model: the trained agent (anything with SB3's ``predict``).
    :param env_id: registered env name.
    :param env_kwargs: the env's constructor arguments.
    :param n_episodes: episodes to play.
    :param seed: episode k is reset with ``seed + k``.
    :param n_parallel: env copies stepped together: speed, and the batches the policy sees
        (a policy whose float arithmetic depends on its batch, as BLAS's may, can act
        differently in the last bits; scripted controllers here compute row by row).
    :param normalizer: the run's VecNormalize statistics when it trained with them.
    :param recorded: the first this many episodes keep every robot's path and the arena
        in their infos (``n_episodes``: all; a trajectory figure needs only a few, and
        recording costs memory).
    :param deterministic: the policy's deterministic actions; False samples them, from
        torch's generator seeded with ``seed`` (then the episodes are reproducible for the
        same ``n_parallel``, the batches' order being part of the draw).
    :return: ``[{"seed": s, "robots": {agent: final info}}, ...]`` in episode order.
    """
    size = min(n_parallel, n_episodes)
    recording = [j < recorded for j in range(size)]  # episode j < size starts on copy j
    pool = [
        make_episode_env(env_id, {**env_kwargs, "record_trajectories": rec}) for rec in recording
    ]
    results: list[dict | None] = [None] * n_episodes
    slots: list[tuple[int, dict, dict] | None] = [None] * len(pool)  # (episode, obs, finals)
    next_episode = 0

    def start(j: int) -> None:
        nonlocal next_episode
        if next_episode < n_episodes:
            if recording[j] and next_episode >= recorded:  # a fresh copy that does not record
                pool[j].close()
                pool[j] = make_episode_env(env_id, {**env_kwargs, "record_trajectories": False})
                recording[j] = False
            obs, _ = pool[j].reset(seed=seed + next_episode)
            slots[j] = (next_episode, obs, {})
            next_episode += 1
        else:
            slots[j] = None

    memory = PolicyMemory()  # a recurrent policy's state per (env copy, robot)
    masked = takes_action_masks(model)
    if masked and not hasattr(pool[0], "action_masks"):
        raise ValueError(
            f"{type(model).__name__} needs action masks; {env_id} has no action_masks()"
        )
    with torch_threads(1), torch.random.fork_rng():
        torch.manual_seed(seed)
        for j in range(len(pool)):
            start(j)
        while any(s is not None for s in slots):
            keys = [(j, agent) for j, s in enumerate(slots) if s is not None for agent in s[1]]
            batch = stack([slots[j][1][agent] for j, agent in keys])
            if normalizer is not None:
                batch = normalizer.normalize_obs(batch)
            masks = None
            if masked:
                env_masks = {j: pool[j].action_masks() for j in {j for j, _ in keys}}
                masks = np.stack([env_masks[j][agent] for j, agent in keys])
            actions = memory.predict(model, batch, keys, deterministic, masks)
            discrete = isinstance(pool[0].action_space(keys[0][1]), spaces.Discrete)
            per_env: dict[int, dict] = {}
            for (j, agent), action in zip(keys, actions, strict=True):
                per_env.setdefault(j, {})[agent] = int(action) if discrete else action
            for j, acts in per_env.items():
                episode, _, finals = slots[j]
                obs, _, terms, truncs, infos = pool[j].step(acts)
                for agent in acts:
                    if terms[agent] or truncs[agent]:
                        finals[agent] = infos[agent]
                        memory.forget((j, agent))
                live = {a: o for a, o in obs.items() if not (terms[a] or truncs[a])}
                if live:
                    slots[j] = (episode, live, finals)
                else:
                    results[episode] = {"seed": seed + episode, "robots": finals}
                    start(j)
    for env in pool:
        env.close()
    return results


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__,
        formatter_class=argparse.RawTextHelpFormatter,
        parents=[
            cli.experiment_parent(), cli.agent_parent(), cli.acting_parent(),
            cli.episodes_parent(100),
        ],
    )  # fmt: skip
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args)
    if loaded is None:
        return 2
    exp, _, model, normalizer = loaded
    episodes = run_episodes(
        model, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed, normalizer=normalizer,
        deterministic=not args.stochastic,
    )  # fmt: skip
    for outcome, share in outcome_shares(episodes).items():
        print(f"{outcome:16s} {share:7.2%}")
    for metric in envs.env_class(exp.env_id).metrics:
        s = summarize(exp.env_id, metric.name, episodes)
        scale, unit = (100, " %") if metric.shown_as_percent else (1, f" {metric.unit}")
        print(
            f"{metric.name:16s} {scale * s['value']:8.3f}{unit}  95% "
            f"[{scale * s['ci_low']:.3f}, {scale * s['ci_high']:.3f}]  (n={s['n']})"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
