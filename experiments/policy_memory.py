"""A policy's memory per robot slot, for loops whose batch of robots changes as robots end.

SB3's ``predict(obs, state, episode_start, deterministic)`` is stateless for feed-forward
policies (``state`` comes back None) and carries an LSTM's ``(h, c)`` for sb3-contrib's
``RecurrentPPO``. Our evaluation loops step many env copies at once and drop a robot from
the batch when its episode ends, so the batch's rows do not keep their places: this class
keeps each slot's state by a key (env copy, agent) and says which rows start an episode.
One code path then serves every policy, with memory or without, and passes the env's
action masks to a policy that takes them.
"""

import inspect
from collections.abc import Hashable, Sequence

import numpy as np


def takes_action_masks(model) -> bool:
    """Does the policy's ``predict`` take ``action_masks`` (sb3-contrib's MaskablePPO)?"""
    return "action_masks" in inspect.signature(model.predict).parameters


class PolicyMemory:
    """Each robot slot's recurrent state between calls of ``predict``."""

    def __init__(self) -> None:
        self.states: dict[Hashable, tuple[np.ndarray, ...]] = {}

    def predict(
        self,
        model,
        batch: np.ndarray,
        keys: Sequence[Hashable],
        deterministic: bool,
        action_masks: np.ndarray | None = None,
    ):
        """The batch's actions; rows whose key is new start an episode (``episode_start``).

        :param model: anything with SB3's ``predict``.
        :param batch: the observations, one row per key.
        :param keys: one key per row, e.g. ``(env copy, agent)``; a key names one robot's
            episode: :meth:`forget` it when that episode ends.
        :param deterministic: the policy's deterministic actions.
        :param action_masks: (rows, actions) allowed actions, for a policy that takes them
            (sb3-contrib's MaskablePPO; :func:`takes_action_masks`).
        """
        starts = np.array([key not in self.states for key in keys], dtype=bool)
        state = None
        if self.states:  # a feed-forward policy never stores one, and keeps passing None
            blank = tuple(np.zeros_like(t) for t in next(iter(self.states.values())))
            rows = [self.states.get(key, blank) for key in keys]
            state = tuple(np.concatenate(part, axis=1) for part in zip(*rows, strict=True))
        masks = {} if action_masks is None else {"action_masks": action_masks}
        actions, new_state = model.predict(
            batch, state=state, episode_start=starts, deterministic=deterministic, **masks
        )
        if new_state is not None:  # (h, c), each (layers, batch, hidden)
            for j, key in enumerate(keys):
                self.states[key] = tuple(s[:, j : j + 1] for s in new_state)
        return actions

    def forget(self, key: Hashable) -> None:
        """Drop the state of the episode ``key`` names (it ended)."""
        self.states.pop(key, None)
