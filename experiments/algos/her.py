"""SB3's ``HerReplayBuffer`` whose relabelled transitions end where their new goal ends them.

SB3 (2.x) recomputes a relabelled transition's reward with the env's ``compute_reward``
but keeps the stored ``done`` flag (DLR-RM/stable-baselines3#627, open). In an env that
ends its episodes at the goal, a relabelled transition that reaches its new goal then
reads "reward 0, not done" and bootstraps past the goal (32-43% of the relabelled samples
on seed 004's goal variant, issue 18). This subclass asks the env's ``compute_terminated``
(Gymnasium-Robotics' ``GoalEnv`` method) for the relabelled transitions' flags instead.
"""

import numpy as np
import torch
from stable_baselines3 import HerReplayBuffer
from stable_baselines3.common.type_aliases import DictReplayBufferSamples
from stable_baselines3.common.vec_env import VecNormalize


class TerminalHerReplayBuffer(HerReplayBuffer):
    """``HerReplayBuffer`` with each relabelled transition's ``done`` recomputed as
    ``env.compute_terminated(next achieved goal, new goal, info)``.

    Takes ``HerReplayBuffer``'s arguments; ``copy_info_dict`` must be True, as the env's
    terminal flag may depend on the info (seed 004: a collision under ``collision="end"``).
    """

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        if not self.copy_info_dict:
            raise ValueError(
                "TerminalHerReplayBuffer needs copy_info_dict=True: compute_terminated reads "
                "each transition's info"
            )
        self._goals: np.ndarray | None = None

    def _sample_goals(self, batch_indices: np.ndarray, env_indices: np.ndarray) -> np.ndarray:
        self._goals = super()._sample_goals(batch_indices, env_indices)
        return self._goals

    def _get_virtual_samples(
        self,
        batch_indices: np.ndarray,
        env_indices: np.ndarray,
        env: VecNormalize | None = None,
    ) -> DictReplayBufferSamples:
        samples = super()._get_virtual_samples(batch_indices, env_indices, env)
        terminated = self.env.env_method(
            "compute_terminated",
            self.next_observations["achieved_goal"][batch_indices, env_indices],
            self._goals,
            self.infos[batch_indices, env_indices],
            indices=[0],
        )[0]
        dones = torch.as_tensor(np.asarray(terminated, dtype=np.float32), device=self.device)
        return samples._replace(dones=dones.reshape(-1, 1))
