"""Algorithms by name: SB3's own, and ours once written (a hierarchical IDRL, MADDPG, ...).

Adding an algorithm is one line here; the CLI, configs and tables take it from this dict.
"""

from stable_baselines3 import DDPG, DQN, PPO, TD3
from stable_baselines3.common.base_class import BaseAlgorithm

ALGOS: dict[str, type[BaseAlgorithm]] = {"ppo": PPO, "dqn": DQN, "ddpg": DDPG, "td3": TD3}


def get_algo(name: str) -> type[BaseAlgorithm]:
    """The algorithm class registered as ``name``; a ``ValueError`` lists the known ones."""
    try:
        return ALGOS[name]
    except KeyError:
        raise ValueError(f"unknown algorithm {name!r}; known: {sorted(ALGOS)}") from None
