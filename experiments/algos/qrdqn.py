"""sb3-contrib's QR-DQN with a cheaper quantile Huber loss, equal to sb3-contrib's bit for bit.

QR-DQN's loss (Dabney et al. 2018, eq. 10) compares every current quantile with every target
quantile: a (batch, n_quantiles, n_quantiles) tensor, 640,000 numbers at batch 256 and 50
quantiles. sb3-contrib (2.x, ``sb3_contrib.common.utils.quantile_huber_loss``) builds the
Huber term from five elementwise operations and the weight from three more, each tracked by
autograd; on one CPU thread that loss took 45 ms of each gradient step, where a whole DQN step
of seed 002 takes 6.4 ms (1592 s for 8M agent-steps, 32 a step, on a free core). Here the
Huber term is torch's fused ``huber_loss`` (one kernel each way) and the weight
``|tau - 1{u < 0}|`` is one ``where`` outside the graph: 17 ms, the same loss and gradients
to the last bit (``tests/test_qrdqn_loss.py``). Those times are of the loss alone, its
forward and backward at 50 quantiles beside two trainings; ``make bench`` measures the training
rate against sb3-contrib's loss (``upstream_loss=True``) in the same run.
"""

import torch as th
import torch.nn.functional as F
from sb3_contrib import QRDQN as ContribQRDQN
from sb3_contrib.qrdqn import qrdqn as contrib_qrdqn

CONTRIB_LOSS = contrib_qrdqn.quantile_huber_loss


def quantile_huber_loss(current_quantiles: th.Tensor, target_quantiles: th.Tensor) -> th.Tensor:
    """sb3-contrib's loss with ``sum_over_quantiles=True`` and the quantile midpoints tau.

    :param current_quantiles: (batch, n_quantiles), or (batch, n_critics, n_quantiles) as TQC.
    :param target_quantiles: (batch, n_target_quantiles), or (batch, 1 or n_critics, n_target).
    :return: the loss summed over the current quantiles, averaged over batch and targets.
    """
    n = current_quantiles.shape[-1]
    tau = (th.arange(n, device=current_quantiles.device, dtype=th.float) + 0.5) / n
    tau = tau.view(*([1] * (current_quantiles.ndim - 1)), n, 1)
    current = current_quantiles.unsqueeze(-1)  # (..., n_quantiles, 1)
    target = target_quantiles.unsqueeze(-2)  # (..., 1, n_target)
    shape = th.broadcast_shapes(current.shape, target.shape)
    huber = F.huber_loss(current.expand(shape), target.expand(shape), reduction="none")
    weight = th.where(target < current.detach(), 1 - tau, tau)  # |tau - 1{target - current < 0}|
    return (weight * huber).sum(dim=-2).mean()


def _contrib_loss(current_quantiles, target_quantiles, cum_prob=None, sum_over_quantiles=True):
    """The call ``QRDQN.train`` makes, served by :func:`quantile_huber_loss`."""
    if cum_prob is not None or not sum_over_quantiles:
        raise NotImplementedError("only QR-DQN's own call (midpoint tau, summed) is served")
    return quantile_huber_loss(current_quantiles, target_quantiles)


class QRDQN(ContribQRDQN):
    """sb3-contrib's ``QRDQN``; its gradient steps use :func:`quantile_huber_loss`.

    ``QRDQN.train`` reads the loss from its module's globals, so the subclass lends it ours for
    the length of one ``train`` call and puts sb3-contrib's back; everything else, saving and
    loading included, is sb3-contrib's (a saved agent loads with ``sb3_contrib.QRDQN.load``).

    :param policy: sb3-contrib's policy argument.
    :param env: sb3-contrib's env argument.
    :param upstream_loss: True: sb3-contrib's own loss (``make bench``'s peer), the same numbers.
    :param kwargs: sb3-contrib's ``QRDQN`` arguments.
    """

    def __init__(self, policy, env, upstream_loss: bool = False, **kwargs) -> None:
        self.upstream_loss = bool(upstream_loss)
        super().__init__(policy, env, **kwargs)

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        if self.upstream_loss:
            return super().train(gradient_steps, batch_size)
        contrib_qrdqn.quantile_huber_loss = _contrib_loss
        try:
            super().train(gradient_steps, batch_size)
        finally:  # two models training in threads may each meet either loss: the same bits
            contrib_qrdqn.quantile_huber_loss = CONTRIB_LOSS
