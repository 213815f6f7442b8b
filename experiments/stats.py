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


def t_quantile_975(df: int) -> float:
    """The 97.5 % quantile of Student's t with ``df`` degrees of freedom."""
    from scipy.stats import t

    return float(t.ppf(0.975, df))


def clustered_mean(sums_per_episode: np.ndarray, counts_per_episode: np.ndarray) -> dict:
    """A mean over units (robots or episodes) grouped in episodes, with a t 95% interval.

    The mean is sum(values) / count(values), a ratio estimator over episodes; its
    variance is the episode-clustered (sandwich) one, so robots of one episode that
    agree do not narrow the interval, and the interval is Student's t with
    (episodes with a value - 1) degrees of freedom. Episodes without a value
    (count 0) do not count.

    :param sums_per_episode: the sum of the values in each episode.
    :param counts_per_episode: how many values each episode has.
    :return: ``mean``, ``ci_low``, ``ci_high``, ``n`` (values); NaN where undefined.
    """
    y = np.asarray(sums_per_episode, dtype=float)
    m = np.asarray(counts_per_episode, dtype=float)
    keep = m > 0
    y, m = y[keep], m[keep]
    n_values, n_ep = int(m.sum()), len(m)
    if n_values == 0:
        return {"mean": math.nan, "ci_low": math.nan, "ci_high": math.nan, "n": 0}
    mean = y.sum() / m.sum()
    if n_ep < 2:
        return {"mean": float(mean), "ci_low": math.nan, "ci_high": math.nan, "n": n_values}
    variance = n_ep / (n_ep - 1) * np.sum((y - mean * m) ** 2) / m.sum() ** 2
    half = t_quantile_975(n_ep - 1) * math.sqrt(variance)
    return {"mean": float(mean), "ci_low": mean - half, "ci_high": mean + half, "n": n_values}
