"""SB3's DDPG with the critic's own learning rate, ``qf_learning_rate``, as DDPG's paper trains it.

Lillicrap et al. (2016, Experiment details) train the actor at 1e-4 and the critic at 1e-3.
SB3 (2.x) sets its one ``learning_rate`` on both optimisers at every update
(``TD3.train`` -> ``_update_learning_rate``); a critic rate of its own is SB3's open request
DLR-RM/stable-baselines3#338. The name and meaning are SBX's: ``qf_learning_rate`` is the
critic's constant rate, and the actor keeps ``learning_rate`` and its schedule. With
``qf_learning_rate=None`` this is SB3's DDPG, update for update.
"""

from stable_baselines3 import DDPG as SB3DDPG
from stable_baselines3.common.utils import update_learning_rate


class DDPG(SB3DDPG):
    """SB3's ``DDPG``, its critic trained at ``qf_learning_rate``.

    :param policy: SB3's policy argument.
    :param env: SB3's env argument.
    :param qf_learning_rate: the critic's Adam rate, constant; None: ``learning_rate``, as SB3.
    :param kwargs: SB3's ``DDPG`` arguments (``learning_rate`` is the actor's).
    """

    def __init__(self, policy, env, qf_learning_rate: float | None = None, **kwargs) -> None:
        if qf_learning_rate is not None and not qf_learning_rate > 0:
            raise ValueError(f"qf_learning_rate={qf_learning_rate!r} must be a rate > 0 (or None)")
        self.qf_learning_rate = qf_learning_rate
        super().__init__(policy, env, **kwargs)

    def _update_learning_rate(self, optimizers) -> None:
        super()._update_learning_rate(optimizers)
        if self.qf_learning_rate is not None:
            update_learning_rate(self.critic.optimizer, self.qf_learning_rate)
            self.logger.record("train/qf_learning_rate", self.qf_learning_rate)
