"""Rates with 95% intervals for outcomes counted per robot and clustered by episode."""

import math

import numpy as np

Z95 = 1.959963984540054


def wilson_interval(p: float, n: float, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a proportion ``p`` over ``n`` (possibly effective) trials."""
    if n <= 0:
        return 0.0, 1.0
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def clustered_rate(hits_per_episode: np.ndarray, robots_per_episode: np.ndarray) -> dict:
    """A per-robot rate over episodes, its 95% interval allowing for robots of one episode agreeing.

    The rate is (robots with the outcome) / (robots), the thesis's definition.
    Robots of one episode are not independent, so the interval is Wilson's on
    the effective sample size robots / design effect, where the design effect
    compares the episode-clustered variance of the ratio estimator with the
    independent-robots one (never below 1; exactly Wilson's for one robot).

    :param hits_per_episode: robots with the outcome in each episode.
    :param robots_per_episode: robots in each episode.
    :return: ``rate``, ``ci_low``, ``ci_high``, ``n_robots``.
    """
    y = np.asarray(hits_per_episode, dtype=float)
    m = np.asarray(robots_per_episode, dtype=float)
    total, n_ep = m.sum(), len(m)
    p = y.sum() / total
    deff = 1.0
    if 0 < p < 1 and n_ep > 1:
        v_cluster = np.sum((y - p * m) ** 2) / total**2
        deff = max(1.0, v_cluster / (p * (1 - p) / total))
    low, high = wilson_interval(p, total / deff)
    return {"rate": float(p), "ci_low": low, "ci_high": high, "n_robots": int(total)}
