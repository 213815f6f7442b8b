"""sb3-contrib's quantile Huber loss, cheaper and equal to it bit for bit, lent to its learners.

The loss of QR-DQN (Dabney et al. 2018, eq. 10) and TQC (Kuznetsov et al. 2020)
compares every current quantile with every target quantile: a (batch, n_quantiles,
n_target) tensor, 640,000 numbers at batch 256 and 50 quantiles. sb3-contrib (2.x,
``sb3_contrib.common.utils.quantile_huber_loss``) builds the Huber term from five elementwise
operations and the weight from three more, each tracked by autograd; on one CPU thread that
loss took 45 ms of each QR-DQN gradient step, where a whole DQN step of seed 002 takes 6.4 ms.
Here the Huber term is torch's fused ``huber_loss`` (one kernel each way) and the weight
``|tau - 1{u < 0}|`` one ``where`` outside the graph: 17 ms, the same loss and gradients to
the last bit (``tests/test_quantile_loss.py``). Those times are of the loss alone, forward and
backward at 50 quantiles beside two trainings; ``make bench`` measures the training rate
against sb3-contrib's loss (``upstream_loss=True``) in the same run.

sb3-contrib's ``QRDQN.train`` and ``TQC.train`` read the loss from their modules' globals,
so :func:`lent_to` puts ours there for the length of one ``train`` call, and
:class:`BorrowsQuantileLoss` makes a learner do so (``experiments/algos/qrdqn.py``, ``tqc.py``).
"""

from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType

import torch as th
import torch.nn.functional as F
from sb3_contrib.common.utils import quantile_huber_loss as CONTRIB_LOSS

__all__ = ["CONTRIB_LOSS", "BorrowsQuantileLoss", "lent_to", "quantile_huber_loss"]


def quantile_huber_loss(
    current_quantiles: th.Tensor, target_quantiles: th.Tensor, sum_over_quantiles: bool = True
) -> th.Tensor:
    """sb3-contrib's loss with the quantile midpoints tau.

    :param current_quantiles: (batch, n_quantiles), or (batch, n_critics, n_quantiles) as TQC.
    :param target_quantiles: (batch, n_target_quantiles), or (batch, 1 or n_critics, n_target).
    :param sum_over_quantiles: True: summed over the current quantiles, averaged over batch
        and targets (QR-DQN's call); False: averaged over all (TQC's).
    """
    n = current_quantiles.shape[-1]
    tau = (th.arange(n, device=current_quantiles.device, dtype=th.float) + 0.5) / n
    tau = tau.view(*([1] * (current_quantiles.ndim - 1)), n, 1)
    current = current_quantiles.unsqueeze(-1)  # (..., n_quantiles, 1)
    target = target_quantiles.unsqueeze(-2)  # (..., 1, n_target)
    shape = th.broadcast_shapes(current.shape, target.shape)
    huber = F.huber_loss(current.expand(shape), target.expand(shape), reduction="none")
    weight = th.where(target < current.detach(), 1 - tau, tau)  # |tau - 1{target - current < 0}|
    loss = weight * huber
    return loss.sum(dim=-2).mean() if sum_over_quantiles else loss.mean()


def served_loss(current_quantiles, target_quantiles, cum_prob=None, sum_over_quantiles=True):
    """sb3-contrib's signature, served by :func:`quantile_huber_loss` (midpoint tau only)."""
    if cum_prob is not None:
        raise NotImplementedError("only the midpoint tau of QR-DQN's and TQC's own calls is served")
    return quantile_huber_loss(current_quantiles, target_quantiles, sum_over_quantiles)


@contextmanager
def lent_to(module: ModuleType) -> Iterator[None]:
    """``module.quantile_huber_loss`` is :func:`served_loss` inside, sb3-contrib's after.

    :param module: the sb3-contrib module whose ``train`` calls the loss by its global name.
    """
    module.quantile_huber_loss = served_loss
    try:
        yield
    finally:  # two models training in threads may each meet either loss: the same bits
        module.quantile_huber_loss = CONTRIB_LOSS


class BorrowsQuantileLoss:
    """A mixin: the sb3-contrib learner's ``train`` runs with our loss lent to ``contrib_module``.

    :param policy: sb3-contrib's policy argument.
    :param env: sb3-contrib's env argument.
    :param upstream_loss: True: sb3-contrib's own loss (``make bench``'s peer), the same numbers.
    :param kwargs: the learner's own arguments.
    """

    contrib_module: ModuleType

    def __init__(self, policy, env, upstream_loss: bool = False, **kwargs) -> None:
        self.upstream_loss = bool(upstream_loss)
        super().__init__(policy, env, **kwargs)

    def train(self, *args, **kwargs) -> None:
        if self.upstream_loss:
            return super().train(*args, **kwargs)
        with lent_to(self.contrib_module):
            super().train(*args, **kwargs)
