"""Algorithms SB3 lacks, each SB3-style (``learn`` / ``predict`` / ``save`` / ``load``)."""

from gymnasium import spaces

from experiments.algos.dqn_family import DoubleDQN, HorizonReplayBuffer, MessageDDQN
from experiments.algos.her import TerminalHerReplayBuffer
from experiments.algos.idrl import IDRL
from experiments.algos.maddpg import MADDPG
from experiments.algos.masked_ppo import MaskedPPO
from experiments.algos.scripted import (
    FrontierGreedy,
    GreedyTargets,
    PotentialField,
    TransportField,
)

ALGO_CLASSES = {
    "potential_field": PotentialField,
    "frontier_greedy": FrontierGreedy,
    "transport_field": TransportField,
    "ddqn": DoubleDQN,
    "message_ddqn": MessageDDQN,
    "idrl": IDRL,
    "maddpg": MADDPG,
    "masked_ppo": MaskedPPO,
    "greedy_targets": GreedyTargets,
}
"""Registered by :mod:`experiments.registry` under these names."""
ACTION_SPACES = {
    "ddqn": (spaces.Discrete,),
    "masked_ppo": (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary),
}
"""Action spaces of classes that do not declare ``supported_action_spaces`` themselves."""
NAMED = {
    "HorizonReplayBuffer": HorizonReplayBuffer,
    "TerminalHerReplayBuffer": TerminalHerReplayBuffer,
}
"""Short names configs may use for these classes."""
