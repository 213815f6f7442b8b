"""PPO that leaves SuperSuit's padding out of its update (seed 001, the "wasted samples").

With parameter sharing, a robot that finished its episode keeps its VecEnv slot until
the whole episode ends; ``black_death`` fills the slot with a zero observation and a zero
reward (``experiments.vectorize`` marks it ``info["padding"]``). SB3's PPO learns from
those samples like any other: they take a share of every batch and pull the value and
the policy towards an observation that never occurs. :class:`MaskedPPO` records which
samples are padding (:class:`PaddingMask`, a callback reading each step's infos) and
drops them from the minibatches; the advantages are unchanged, since a robot's own end
already cuts GAE there. The share of padding is logged as ``rollout/padding_share``.
"""

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.buffers import RolloutBuffer
from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from experiments.vectorize import PADDING


class MaskedRolloutBuffer(RolloutBuffer):
    """SB3's rollout buffer with a per-sample mask; ``get`` yields only unmasked samples."""

    def reset(self) -> None:
        super().reset()
        self.keep = np.ones((self.buffer_size, self.n_envs), dtype=bool)

    def get(self, batch_size: int | None = None):
        """SB3's minibatches, of the kept samples only."""
        keep = self.swap_and_flatten(self.keep[..., None]).reshape(-1)  # as SB3 flattens
        first = next(super().get(batch_size=1))  # flattens the buffer's arrays (SB3's code)
        del first
        chosen = np.random.permutation(np.flatnonzero(keep))
        size = batch_size or len(chosen)
        for start in range(0, len(chosen), size):
            yield self._get_samples(chosen[start : start + size])


class PaddingMask(BaseCallback):
    """Marks the samples of padded slots in the rollout buffer, step by step."""

    def __init__(self) -> None:
        super().__init__()
        self.padded, self.total = 0, 0

    def _on_step(self) -> bool:
        buffer: MaskedRolloutBuffer = self.model.rollout_buffer
        padding = np.array([PADDING in info for info in self.locals["infos"]])
        buffer.keep[buffer.pos] = ~padding  # the sample added after this callback
        self.padded += int(padding.sum())
        self.total += len(padding)
        return True

    def _on_rollout_end(self) -> None:
        if self.total:
            self.logger.record("rollout/padding_share", self.padded / self.total)
        self.padded, self.total = 0, 0


class MaskedPPO(PPO):
    """SB3's PPO without the padding samples of finished robots (module docstring).

    :param kwargs: SB3 PPO's arguments.
    """

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("rollout_buffer_class", MaskedRolloutBuffer)
        super().__init__(*args, **kwargs)

    def learn(self, total_timesteps: int, callback=None, **kwargs):
        mask = PaddingMask()
        others = callback if isinstance(callback, list) else [] if callback is None else [callback]
        callbacks = [mask, *others]
        return super().learn(total_timesteps, callback=CallbackList(callbacks), **kwargs)


def padding_share(venv, steps: int, seed: int = 0) -> float:
    """The share of a random policy's samples that are padding, over ``steps`` VecEnv steps."""
    venv.seed(seed)
    venv.reset()
    padded = total = 0
    for _ in range(steps):
        actions = np.array([venv.action_space.sample() for _ in range(venv.num_envs)])
        _, _, _, infos = venv.step(actions)
        padded += sum(PADDING in info for info in infos)
        total += len(infos)
    return padded / total
