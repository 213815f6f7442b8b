"""Algorithms by name: SB3's own, ours (scripted baselines, IDRL, MADDPG, Double DQN), any more.

Any class with SB3's ``learn`` / ``predict`` / ``save`` / ``load`` can be
registered with :func:`register_algo`; the CLI, configs and tables take it
from here. Each entry also says which action spaces it can act in, so that
DDPG on a ``Discrete`` env is refused by name before anything is built
(SB3 itself would stop with an ``AssertionError`` deep in its constructor).
"""

from dataclasses import dataclass

from gymnasium import spaces
from sb3_contrib import MaskablePPO, RecurrentPPO
from stable_baselines3 import A2C, DQN, PPO, SAC, TD3

from experiments.algos import ACTION_SPACES, ALGO_CLASSES
from experiments.algos.ddpg import DDPG  # SB3's, with qf_learning_rate (the critic's rate)
from experiments.algos.qrdqn import QRDQN  # sb3-contrib's, with a cheaper loss of equal bits
from experiments.algos.tqc import TQC  # the same

ANY_SPACE = (spaces.Space,)
SB3_METHODS = ("learn", "predict", "save", "load")


@dataclass(frozen=True)
class AlgoEntry:
    """One registered algorithm.

    :param cls: the class; ``cls(policy, env, **kwargs)`` builds it, ``cls.load(path)`` loads it.
    :param action_spaces: the action space types it can act in.
    """

    cls: type
    action_spaces: tuple[type[spaces.Space], ...] = ANY_SPACE


ALGOS: dict[str, AlgoEntry] = {
    "a2c": AlgoEntry(A2C, (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)),
    "ppo": AlgoEntry(PPO, (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)),
    "dqn": AlgoEntry(DQN, (spaces.Discrete,)),
    "ddpg": AlgoEntry(DDPG, (spaces.Box,)),
    "td3": AlgoEntry(TD3, (spaces.Box,)),
    "sac": AlgoEntry(SAC, (spaces.Box,)),
    # sb3-contrib, under the RL Zoo's names
    "ppo_lstm": AlgoEntry(
        RecurrentPPO, (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)
    ),
    "tqc": AlgoEntry(TQC, (spaces.Box,)),
    "qrdqn": AlgoEntry(QRDQN, (spaces.Discrete,)),
    "ppo_mask": AlgoEntry(MaskablePPO, (spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)),
}


def register_algo(name: str, cls: type, action_spaces: tuple | None = None) -> None:
    """Make ``cls`` available as ``--algo name`` and in configs and table specs.

    :param name: the registry name (lower case, as in ``zoo_configs/<name>.yml``).
    :param cls: a class with SB3's ``learn``, ``predict``, ``save`` and ``load``.
    :param action_spaces: the action space types it supports; default: the class's
        ``supported_action_spaces`` attribute, else any.
    """
    missing = [m for m in SB3_METHODS if not callable(getattr(cls, m, None))]
    if missing:
        raise TypeError(f"{cls.__name__} cannot be registered as {name!r}: it lacks {missing}")
    spaces_ = action_spaces or getattr(cls, "supported_action_spaces", None) or ANY_SPACE
    ALGOS[name] = AlgoEntry(cls, tuple(spaces_))


def get_algo(name: str) -> type:
    """The algorithm class registered as ``name``; a ``ValueError`` lists the known ones."""
    try:
        return ALGOS[name].cls
    except KeyError:
        raise ValueError(f"unknown algorithm {name!r}; known: {sorted(ALGOS)}") from None


def check_action_space(name: str, action_space: spaces.Space, env_id: str) -> None:
    """Refuse, by name, an algorithm that cannot act in ``action_space``."""
    get_algo(name)
    allowed = ALGOS[name].action_spaces
    if not isinstance(action_space, allowed):
        kinds = ", ".join(s.__name__ for s in allowed)
        raise ValueError(
            f"algorithm {name!r} acts only in {kinds} action spaces, but {env_id} has "
            f"{action_space}"
        )


for _name, _cls in ALGO_CLASSES.items():
    register_algo(_name, _cls, ACTION_SPACES.get(_name))
