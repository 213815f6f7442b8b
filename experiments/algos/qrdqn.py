"""sb3-contrib's QR-DQN whose gradient steps use our quantile loss of equal bits
(:mod:`experiments.algos.quantile_loss`); a saved agent loads with ``sb3_contrib.QRDQN.load``."""

import sb3_contrib
from sb3_contrib.qrdqn import qrdqn as contrib_qrdqn

from experiments.algos.quantile_loss import BorrowsQuantileLoss


class QRDQN(BorrowsQuantileLoss, sb3_contrib.QRDQN):
    """sb3-contrib's ``QRDQN`` (the loss summed over the current quantiles)."""

    contrib_module = contrib_qrdqn
