"""sb3-contrib's TQC whose critic steps use our quantile loss of equal bits
(:mod:`experiments.algos.quantile_loss`); a saved agent loads with ``sb3_contrib.TQC.load``."""

import sb3_contrib
from sb3_contrib.tqc import tqc as contrib_tqc

from experiments.algos.quantile_loss import BorrowsQuantileLoss


class TQC(BorrowsQuantileLoss, sb3_contrib.TQC):
    """sb3-contrib's ``TQC`` (the loss averaged over all quantile pairs)."""

    contrib_module = contrib_tqc
