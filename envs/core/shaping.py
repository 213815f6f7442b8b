"""Potential-based reward shaping (Ng, Harada and Russell 1999), shared by the envs."""

import numpy as np


def shaping_term(potential, next_potential, gamma: float):
    """Potential-based shaping, F = gamma Phi(s') - Phi(s) (Ng, Harada and Russell 1999,
    eq. 2; Phi = 0 at the goal, a terminal state): adding F to every reward leaves the
    optimal policies unchanged. Scalars or arrays (one potential a robot)."""
    return gamma * np.asarray(next_potential) - np.asarray(potential)
